#pragma once
// Curvature at the ends of a DCC (paper eq. 22–23): how the path leaves the
// start (reaches the goal) when its curvature there is not 0.
#include <array>

#include "scc_turn.hpp"

namespace ccpilot::geometry::planning {

enum class EndKind {
  plain,     // κ = 0 there: the DCC core starts (ends) right at it
  sitting,   // on clothoid A1 (B2), as the paper assumes (eq. 22–23)
  transition // unwind κR to 0 (wind up 0 → κT) with an admissible clothoid first
};

struct End {
  EndKind kind = EndKind::plain;
  Configuration core;             // qA (qB): κ = 0
  bool line_allowed = true;       // lA (lB) may be > 0
  double required_sign = 0.0;     // sitting: the turn must bend this way ...
  double required_peak = 0.0;     // ... and reach this |κ|
  double skipped_length = 0.0;    // sitting: part of A1 (B2) behind the start (past the goal)
  Segment transition;             // transition: the clothoid driven before qA (after qB)
  double peak_limit = kInf;       // sitting on the arc of a turn capped there: its turn peaks at |κ|
};

// The start side: `q` is the start configuration; A1 has sharpness sigma_sit.
End makeStartEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max);
// The goal side: `q` is the goal configuration; B2 has sharpness sigma_sit.
End makeGoalEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max);

// The end treatments a curvature admits (one or two).
struct EndKinds {
  std::array<EndKind, 2> kinds;
  int size;
  const EndKind* begin() const { return kinds.data(); }
  const EndKind* end() const { return kinds.data() + size; }
};
EndKinds endKinds(double kappa);

// Length the end adds to the core's (a transition) or takes from it (a
// sitting end's skipped part).
double fixedLength(const End& e);

// Whether a clothoid that bends `sign`-wards up to |κ| = peak can be the one
// a sitting end is on.
// (Both tests taken, by & rather than &&: the scan's answers are not predictable.)
inline bool reaches(const End& e, double sign, double peak) {
  return (sign == e.required_sign) & (peak >= e.required_peak * (1.0 - kRoundingSlack));
}

inline bool turnMeets(const Turn& t, const End& e) {
  return e.kind != EndKind::sitting || reaches(e, t.sign, t.peak);
}

}  // namespace ccpilot::geometry::planning
