#include "dcc_ends.hpp"

#include <cmath>

namespace ccpilot::geometry::planning {

// A sitting end whose |κ| is this close to κmax (relative) sits on the arc of
// a capped turn: its turn peaks at |κ| itself, so that the rest of a plan at
// κmax is still one when the caller raises κmax to admit that curvature (as
// the highway controller does by 1e-9).
constexpr double kOnTheCap = 1e-6;

namespace {
// One end of a DCC, the start's (`along` = −1: the path leaves q) or the
// goal's (+1: it reaches q): the two are mirror images along the path.
End makeEnd(double along, EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition,
            double kappa_max) {
  End e;
  e.kind = kind;
  e.core = q;
  if (kind == EndKind::plain) return e;
  const double sign = q.kappa > 0.0 ? 1.0 : -1.0;
  if (kind == EndKind::sitting) {
    // Walk A1 back (B2 on) to κ = 0 for the origin qA (virtual end qB),
    // eq. 22–23; lA = 0 (lB = 0).
    e.skipped_length = std::abs(q.kappa) / sigma_sit;
    e.core = advance(q, -along * sign * sigma_sit, along * e.skipped_length);
    e.line_allowed = false;
    e.required_sign = sign;
    e.required_peak = std::abs(q.kappa);
    if (e.required_peak >= kappa_max * (1.0 - kOnTheCap)) e.peak_limit = e.required_peak;
  } else {
    // Unwind κ to 0 after the start (wind it up from 0 before the goal).
    const double length = std::abs(q.kappa) / sigma_transition;
    e.transition = {length, along < 0.0 ? q.kappa : 0.0, along * sign * sigma_transition};
    e.core = advance(q, e.transition.sigma, -along * length);
  }
  e.core.kappa = 0.0;
  return e;
}
}  // namespace

End makeStartEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max) {
  return makeEnd(-1.0, kind, q, sigma_sit, sigma_transition, kappa_max);
}

End makeGoalEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max) {
  return makeEnd(+1.0, kind, q, sigma_sit, sigma_transition, kappa_max);
}

EndKinds endKinds(double kappa) {
  if (kappa == 0.0) return {{EndKind::plain, EndKind::plain}, 1};
  return {{EndKind::sitting, EndKind::transition}, 2};
}

double fixedLength(const End& e) {
  return (e.kind == EndKind::transition ? e.transition.length : 0.0) - e.skipped_length;
}

}  // namespace ccpilot::geometry::planning
