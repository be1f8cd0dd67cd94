#include "dubins_bound.hpp"

#include <algorithm>
#include <cmath>

#include "ccpilot/geometry/unit_vector.hpp"
#include "planning_basics.hpp"

namespace ccpilot::geometry::planning {

namespace {

// A straight part of rounding size is none: p² comes out of rounding
// slightly below zero where the word is exactly two arcs (or one).
constexpr double kNoStraight = -1e-9;
double straight(double p2) { return std::sqrt(std::max(p2, 0.0)); }

// Into [0, 2π); a turn within rounding of a full one is none, so that a word
// whose arc vanishes is not taken a circle longer (the bound only loosens).
// By floor rather than fmod: the angles here are sums of a few headings.
double turnOf(double angle) {
  double a = angle - 2.0 * kPi * std::floor(angle * (0.5 / kPi));
  if (a < 0.0) a += 2.0 * kPi;
  return a > 2.0 * kPi - 1e-9 ? 0.0 : a;
}

}  // namespace

double dubinsLength(const Configuration& from, const Configuration& to, double kappa_max) {
  // In units of the turning radius, in the frame of the chord (α, β: the
  // headings from it, d: its length), as Shkel & Lumelsky write the words.
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double d = std::hypot(dx, dy) * kappa_max;
  const double phi = d > 0.0 ? std::atan2(dy, dx) : 0.0;
  const double alpha = turnOf(from.theta - phi), beta = turnOf(to.theta - phi);
  const UnitVector ua = unitVector(alpha), ub = unitVector(beta);
  const double sa = ua.sin, ca = ua.cos, sb = ub.sin, cb = ub.cos;
  const double cab = ca * cb + sa * sb;  // cos(α − β)
  double best = kInf;
  auto keep = [&](double t, double p, double q) { best = std::min(best, t + p + q); };
  // LSL, RSR: the outer tangents.
  if (const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb); p2 >= kNoStraight) {
    const double tangent = std::atan2(cb - ca, d + sa - sb);
    keep(turnOf(tangent - alpha), straight(p2), turnOf(beta - tangent));
  }
  if (const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa); p2 >= kNoStraight) {
    const double tangent = std::atan2(ca - cb, d - sa + sb);
    keep(turnOf(alpha - tangent), straight(p2), turnOf(tangent - beta));
  }
  // LSR, RSL: the inner tangents, where the circles do not overlap.
  if (const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb); p2 >= kNoStraight) {
    const double p = straight(p2);
    const double tangent = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    keep(turnOf(tangent - alpha), p, turnOf(tangent - beta));
  }
  if (const double p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb); p2 >= kNoStraight) {
    const double p = straight(p2);
    const double tangent = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    keep(turnOf(alpha - tangent), p, turnOf(beta - tangent));
  }
  // RLR, LRL: three arcs, where the ends are close.
  if (const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0; std::abs(c) <= 1.0 + 1e-12) {
    const double p = turnOf(2.0 * kPi - std::acos(std::clamp(c, -1.0, 1.0)));
    const double t = turnOf(alpha - std::atan2(ca - cb, d - sa + sb) + 0.5 * p);
    keep(t, p, turnOf(alpha - beta - t + p));
  }
  if (const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0; std::abs(c) <= 1.0 + 1e-12) {
    const double p = turnOf(2.0 * kPi - std::acos(std::clamp(c, -1.0, 1.0)));
    const double t = turnOf(-alpha - std::atan2(ca - cb, d + sa - sb) + 0.5 * p);
    keep(t, p, turnOf(beta - alpha - t + p));
  }
  return best / kappa_max * (1.0 - 1e-9);
}

}  // namespace ccpilot::geometry::planning
