#pragma once
#include <cmath>

namespace ccpilot::geometry::detail {

/// sin(z)/z, exact at 0: the chord of an arc of turn z per unit length.
inline double sinc(double z) { return std::abs(z) < 1e-8 ? 1.0 - z * z / 6.0 : std::sin(z) / z; }

}  // namespace ccpilot::geometry::detail
