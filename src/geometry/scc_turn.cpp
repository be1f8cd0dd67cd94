#include "scc_turn.hpp"

#include <algorithm>
#include <cmath>

namespace ccpilot::geometry::planning {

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
