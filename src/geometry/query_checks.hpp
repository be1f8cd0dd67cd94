#pragma once
// Input checks shared by the planners (internal to the geometry layer): each
// returns the message naming the bad field and its value, or nothing.
#include <optional>
#include <string>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::geometry::detail {

/// Finite fields, positions within ±1e9 m, |κ| ≤ kappa_max; `name` prefixes the field ("start").
std::optional<std::string> checkConfiguration(const Configuration& q, const char* name, double kappa_max);

/// kappa_max > 0, 0 < sigma_min ≤ sigma_max, all finite.
std::optional<std::string> checkBounds(const CurvatureBounds& b);

}  // namespace ccpilot::geometry::detail
