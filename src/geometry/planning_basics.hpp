#pragma once
// What the planners' sections share (internal to the geometry layer): plane
// vector helpers, the tolerances every section agrees on, and a plan drafted
// with the start at the origin.
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/path.hpp"
#include "ccpilot/geometry/planner.hpp"
#include "ccpilot/geometry/unit_vector.hpp"
#include "vec2.hpp"

namespace ccpilot::geometry::planning {

using Vec = detail::Vec2;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline Vec unit(double theta) {
  const UnitVector u = unitVector(theta);
  return {u.cos, u.sin};
}
inline double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
// Rotation by the angle whose unit vector is u = (cos, sin).
inline Vec rotate(const Vec& v, const Vec& u) { return {u.x() * v.x() - u.y() * v.y(), u.y() * v.x() + u.x() * v.y()}; }
inline Vec rotate(const Vec& v, double theta) { return rotate(v, unit(theta)); }
inline Vec position(const Configuration& q) { return {q.x, q.y}; }
// wrapAngle without std::remainder for angles within a turn of (−π, π], as
// differences of wrapped angles are; ±2π is exact there (Sterbenz).
inline double wrapNear(double angle) {
  if (angle > kPi && angle <= 3.0 * kPi) return angle - 2.0 * kPi;
  if (angle <= -kPi && angle > -3.0 * kPi) return angle + 2.0 * kPi;
  return wrapAngle(angle);
}

// Relative slack for lengths and bounds that come out of rounding.
constexpr double kRoundingSlack = 1e-12;
// A plan must land on its goal this closely, or it is reported as an error.
constexpr double kClosureTolerance = 1e-8;  // [m] and [rad]
// A solution at a degenerate point of the core (a vanished turn, two parallel
// lines, no line at all) may miss closure by this much, a tenth of the above:
// the rest of an earlier plan, replanned from a point on it, lands there with
// that plan's own miss (below 1e-10 m) and the rounding of its end pieces.
constexpr double kDegenerateMiss = 1e-9;  // [m]
// Turns of smaller deflection are no turn: the heading they would add is
// far below kClosureTolerance, and a turn of rounding size (1e-16 rad) would
// still be 2·sqrt(1e-16/σ) long (1e-5 m at σ = 1e-6), which no line absorbs
// when the path has none.
constexpr double kNegligibleDeflection = 1e-12;  // [rad]

// A plan made with the start at the origin (see planFromOrigin in
// planner.cpp): its segments, or why there are none.
struct Draft {
  PlanStatus status = PlanStatus::ok;
  std::string message;
  std::vector<Segment> segments;
};
inline Draft noSolution(std::string message) { return {PlanStatus::no_solution, std::move(message), {}}; }

}  // namespace ccpilot::geometry::planning
