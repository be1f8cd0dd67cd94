#include "dcc_ends.hpp"

#include <cmath>

namespace ccpilot::geometry::planning {

// A sitting end whose |κ| is this close to κmax (relative) sits on the arc of
// a capped turn: its turn peaks at |κ| itself, so that the rest of a plan at
// κmax is still one when the caller raises κmax to admit that curvature (as
// the highway controller does by 1e-9).
constexpr double kOnTheCap = 1e-6;

End makeStartEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max) {
  End e;
  e.kind = kind;
  e.core = q;
  if (kind == EndKind::plain) return e;
  const double sign = q.kappa > 0.0 ? 1.0 : -1.0;
  if (kind == EndKind::sitting) {
    // Walk A1 back to κ = 0 for its origin qA (eq. 22); lA = 0.
    e.skipped_length = std::abs(q.kappa) / sigma_sit;
    e.core = advance(q, sign * sigma_sit, -e.skipped_length);
    e.line_allowed = false;
    e.required_sign = sign;
    e.required_peak = std::abs(q.kappa);
    if (e.required_peak >= kappa_max * (1.0 - kOnTheCap)) e.peak_limit = e.required_peak;
  } else {
    e.transition = {std::abs(q.kappa) / sigma_transition, q.kappa, -sign * sigma_transition};
    e.core = advance(q, e.transition.sigma, e.transition.length);
  }
  e.core.kappa = 0.0;
  return e;
}

End makeGoalEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max) {
  End e;
  e.kind = kind;
  e.core = q;
  if (kind == EndKind::plain) return e;
  const double sign = q.kappa > 0.0 ? 1.0 : -1.0;
  if (kind == EndKind::sitting) {
    // Walk B2 on to κ = 0 for the virtual end qB (eq. 23); lB = 0.
    e.skipped_length = std::abs(q.kappa) / sigma_sit;
    e.core = advance(q, -sign * sigma_sit, e.skipped_length);
    e.line_allowed = false;
    e.required_sign = sign;
    e.required_peak = std::abs(q.kappa);
    if (e.required_peak >= kappa_max * (1.0 - kOnTheCap)) e.peak_limit = e.required_peak;
  } else {
    const double length = std::abs(q.kappa) / sigma_transition;
    e.transition = {length, 0.0, sign * sigma_transition};
    e.core = advance(q, e.transition.sigma, -length);
  }
  e.core.kappa = 0.0;
  return e;
}

EndKinds endKinds(double kappa) {
  if (kappa == 0.0) return {{EndKind::plain, EndKind::plain}, 1};
  return {{EndKind::sitting, EndKind::transition}, 2};
}

double fixedLength(const End& e) {
  return (e.kind == EndKind::transition ? e.transition.length : 0.0) - e.skipped_length;
}

}  // namespace ccpilot::geometry::planning
