#include "ccpilot/control/speed_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ccpilot::control {

geometry::CurvatureBounds speedAwareBounds(double speed_mps, const ComfortLimits& limits) {
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps)) {
    std::ostringstream msg;
    msg << "speed-aware bounds need a finite speed > 0 m/s (got " << speed_mps << ")";
    throw std::invalid_argument(msg.str());
  }
  const double v2 = speed_mps * speed_mps;
  geometry::CurvatureBounds b;
  b.kappa_max = std::min(limits.curvature_max, limits.lateral_acceleration_max / v2);
  b.sigma_max = limits.lateral_jerk_max / (v2 * speed_mps);
  b.sigma_min = std::min(limits.sharpness_min, b.sigma_max);
  return b;
}

geometry::CurvatureBounds manoeuvreBounds(double speed_mps, const ComfortLimits& limits, double kappa_a,
                                          double kappa_b) {
  geometry::CurvatureBounds b = speedAwareBounds(speed_mps, limits);
  const double lane = std::max(std::abs(kappa_a), std::abs(kappa_b));
  b.kappa_max = std::max(std::min(limits.curvature_max, b.kappa_max + lane), lane * (1 + 1e-9));
  return b;
}

double purePursuitCurvature(const geometry::Configuration& q, double target_x, double target_y,
                            double kappa_max) {
  const double dx = target_x - q.x, dy = target_y - q.y;
  const double distance = std::hypot(dx, dy);
  if (distance == 0.0) return 0.0;
  const double alpha = std::atan2(dy, dx) - q.theta;
  return std::clamp(2.0 * std::sin(alpha) / distance, -kappa_max, kappa_max);
}

}  // namespace ccpilot::control
