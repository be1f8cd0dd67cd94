#pragma once
// Independent checks of planned paths, shared by the geometry tests: the end
// pose by Gauss–Legendre quadrature of eq. 1 (not the closed form under test),
// curvature continuity and the bounds.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "ccpilot/geometry/path.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::geometry::testing {

/// Integrates x' = cos θ, y' = sin θ with θ(t) = θ0 + κ0 t + σ t²/2 over
/// [0, s] by composite 8-point Gauss–Legendre quadrature, ≤ 0.02 rad a panel.
inline Configuration integrateSegment(const Configuration& q, double sigma, double s) {
  static constexpr std::array<double, 8> node{-0.9602898564975363, -0.7966664774136267,
                                              -0.5255324099163290, -0.1834346424956498,
                                              0.1834346424956498,  0.5255324099163290,
                                              0.7966664774136267,  0.9602898564975363};
  static constexpr std::array<double, 8> weight{0.1012285362903763, 0.2223810344533745,
                                                0.3137066458778873, 0.3626837833783620,
                                                0.3626837833783620, 0.3137066458778873,
                                                0.2223810344533745, 0.1012285362903763};
  const double max_kappa = std::max(std::abs(q.kappa), std::abs(q.kappa + sigma * s));
  const int panels = 1 + int(std::ceil(max_kappa * std::abs(s) / 0.02));
  const double h = s / panels;
  long double x = q.x, y = q.y;
  for (int p = 0; p < panels; ++p) {
    for (int k = 0; k < 8; ++k) {
      const double t = (p + 0.5 + 0.5 * node[k]) * h;
      const double theta = q.theta + q.kappa * t + 0.5 * sigma * t * t;
      x += 0.5L * h * weight[k] * std::cos(theta);
      y += 0.5L * h * weight[k] * std::sin(theta);
    }
  }
  return {double(x), double(y), q.theta + q.kappa * s + 0.5 * sigma * s * s, q.kappa + sigma * s};
}

inline constexpr double kEndPositionTolerance = 1e-6;   // [m]
inline constexpr double kEndHeadingTolerance = 1e-6;    // [rad]
inline constexpr double kCurvatureJumpTolerance = 1e-9; // [1/m]
inline constexpr double kBoundsRelativeTolerance = 1e-12;

/// Empty string when the path is a valid continuous-curvature path from start
/// to goal within the bounds; otherwise what is wrong.
inline std::string pathDefects(const Path& path, const Configuration& start,
                               const Configuration& goal, const CurvatureBounds& bounds) {
  std::ostringstream out;
  const Configuration& s0 = path.start();
  if (s0.x != start.x || s0.y != start.y || s0.theta != start.theta)
    out << "path does not start at the start pose; ";
  Configuration q = start;
  double kappa = start.kappa;
  const double kappa_limit = bounds.kappa_max * (1.0 + kBoundsRelativeTolerance);
  for (std::size_t i = 0; i < path.segments().size(); ++i) {
    const Segment& seg = path.segments()[i];
    if (!(seg.length >= 0.0)) out << "segment " << i << " length " << seg.length << " < 0; ";
    if (std::abs(seg.kappa - kappa) > kCurvatureJumpTolerance)
      out << "curvature jump " << seg.kappa - kappa << " at segment " << i << "; ";
    if (seg.sigma != 0.0 &&
        (std::abs(seg.sigma) < bounds.sigma_min * (1.0 - kBoundsRelativeTolerance) ||
         std::abs(seg.sigma) > bounds.sigma_max * (1.0 + kBoundsRelativeTolerance)))
      out << "segment " << i << " sharpness " << seg.sigma << " outside bounds; ";
    kappa = seg.kappa + seg.sigma * seg.length;
    if (std::abs(seg.kappa) > kappa_limit || std::abs(kappa) > kappa_limit)
      out << "segment " << i << " curvature exceeds kappa_max; ";
    q.kappa = seg.kappa;
    q = integrateSegment(q, seg.sigma, seg.length);
  }
  if (std::abs(kappa - goal.kappa) > kCurvatureJumpTolerance)
    out << "end curvature " << kappa << " != goal " << goal.kappa << "; ";
  const double miss = std::hypot(q.x - goal.x, q.y - goal.y);
  if (!(miss <= kEndPositionTolerance)) out << "end position misses goal by " << miss << " m; ";
  const double heading_miss = std::abs(wrapAngle(q.theta - goal.theta));
  if (!(heading_miss <= kEndHeadingTolerance))
    out << "end heading misses goal by " << heading_miss << " rad; ";
  return out.str();
}

}  // namespace ccpilot::geometry::testing
