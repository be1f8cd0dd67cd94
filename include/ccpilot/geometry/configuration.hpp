#pragma once
// The one frame used inside ccpilot: x east, y north [m], heading theta
// counter-clockwise from +x [rad], curvature kappa [1/m], positive = turning left.

namespace ccpilot::geometry {

inline constexpr double kPi = 3.14159265358979323846;

/// Extended configuration q = (x, y, θ, κ) of the paper's kinematic model (eq. 1).
struct Configuration {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double kappa = 0.0;
};

namespace detail {
/// wrapAngle for angles outside (−π, π], by std::remainder.
double wrapAngleByRemainder(double angle);
}  // namespace detail

/// Wraps an angle to (−π, π]. Inline: most angles are there already, and a
/// path's every segment and the planners' scans wrap one.
inline double wrapAngle(double angle) {
  return angle > -kPi && angle <= kPi ? angle : detail::wrapAngleByRemainder(angle);
}

}  // namespace ccpilot::geometry
