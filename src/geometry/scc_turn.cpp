#include "scc_turn.hpp"

#include <algorithm>
#include <cmath>

namespace ccpilot::geometry::planning {

ShapeGeometry shapeGeometry(double sigma1, double sigma2, double kappa_max) {
  struct Made {
    double sigma1, sigma2, kappa_max;  // the shape it is of
    ShapeGeometry geometry;
  };
  constexpr std::size_t kKept = 4;
  thread_local std::vector<Made> made;  // the oldest first
  for (const Made& m : made)
    if (m.sigma1 == sigma1 && m.sigma2 == sigma2 && m.kappa_max == kappa_max) return m.geometry;
  const TurnShape shape(sigma1, sigma2, kappa_max);
  const CappedTurn capped(sigma1, sigma2, kappa_max);
  // The turn just past the cap bounds those below it.
  const double cap = kappa_max * kappa_max / shape.sigma_peak;
  const double reach = cap >= kPi ? turnLengths(kPi, shape).total()
                                  : std::max(turnLengths(cap * (1.0 + 1e-9), shape).total(),
                                             capped.centre.norm() + capped.end_from_centre.norm());
  if (made.size() == kKept) made.erase(made.begin());
  made.push_back({sigma1, sigma2, kappa_max, {capped, reach}});
  return made.back().geometry;
}

Turn makeTurn(double deflection, double sigma1, double sigma2, double kappa_max) {
  return makeTurn(deflection, unit(deflection), TurnShape(sigma1, sigma2, kappa_max));
}

void appendSegment(std::vector<Segment>& out, double length, double kappa, double sigma) {
  if (length > 0.0) out.push_back({length, kappa, sigma});
}

void appendTurn(std::vector<Segment>& out, const Turn& t) {
  appendSegment(out, t.length1, 0.0, t.sign * t.sigma1);
  appendSegment(out, t.arc_length, t.sign * t.peak, 0.0);
  appendSegment(out, t.length2, t.sign * t.peak, -t.sign * t.sigma2);
}

}  // namespace ccpilot::geometry::planning
