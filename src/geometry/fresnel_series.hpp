#pragma once
#include "ccpilot/geometry/fresnel.hpp"

namespace ccpilot::geometry::detail {

/// C(x)/x and S(x)/x³ as the power series in w = x⁴ that fresnel(x) sums for
/// |x| < 1 (0 ≤ w < 1): a clothoid piece leaving κ = 0 needs exactly these,
/// without the roots that x = ⁴√w would take.
FresnelCS fresnelSeriesSums(double w);

}  // namespace ccpilot::geometry::detail
