#pragma once
// Input checks shared by the planners (internal to the geometry layer): each
// returns the message naming the bad field and its value, or nothing. The
// tests are inline and the messages built apart, only on failure: a good query
// pays a few comparisons, where a stream would cost more than a plan's scan.
#include <cmath>
#include <optional>
#include <string>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::geometry::detail {

// Positions farther out are a units or initialisation error, not a pose: a
// double resolves them to 1e-7 m or worse, and their squares overflow from 1e154.
inline constexpr double kMaxCoordinate = 1e9;  // [m]

/// The messages for a configuration, bounds and an α that fail their checks below.
std::string describeBadConfiguration(const Configuration& q, const char* name, double kappa_max);
std::string describeBadBounds(const CurvatureBounds& b);
std::string describeBadAlpha(double alpha, const char* name);

/// Finite fields, positions within ±1e9 m, |κ| ≤ kappa_max; `name` prefixes the field ("start").
inline std::optional<std::string> checkConfiguration(const Configuration& q, const char* name, double kappa_max) {
  // NaN and ±∞ fail the bounds on x and y.
  if (std::abs(q.x) <= kMaxCoordinate && std::abs(q.y) <= kMaxCoordinate && std::isfinite(q.theta) &&
      std::isfinite(q.kappa) && !(std::abs(q.kappa) > kappa_max))
    return std::nullopt;
  return describeBadConfiguration(q, name, kappa_max);
}

/// kappa_max > 0, 0 < sigma_min ≤ sigma_max, all finite.
inline std::optional<std::string> checkBounds(const CurvatureBounds& b) {
  if (std::isfinite(b.kappa_max) && b.kappa_max > 0.0 && std::isfinite(b.sigma_min) && b.sigma_min > 0.0 &&
      std::isfinite(b.sigma_max) && b.sigma_max >= b.sigma_min)
    return std::nullopt;
  return describeBadBounds(b);
}

/// alpha in [0, 1] (a clothoid's sharpness between sigma_min and sigma_max); `name` as "a1".
inline std::optional<std::string> checkAlpha(double alpha, const char* name) {
  if (alpha >= 0.0 && alpha <= 1.0) return std::nullopt;  // NaN fails too
  return describeBadAlpha(alpha, name);
}

}  // namespace ccpilot::geometry::detail
