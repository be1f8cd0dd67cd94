#pragma once
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::geometry {

/// Line-free lane change about a base curvature κb (the road's): four
/// clothoids of one sharpness σ, κ going κ0 → κb + s·k1 → κb → κb − s·k2 → κ1
/// (s = ±1, first toward the left or the right of the base arc). With κb = 0
/// and κ0 = κ1 = 0 this is the line-free DCC of planSmoothDcc; unlike the
/// paper's DCC, whose two turns meet at κ = 0 (eq. 13–14), on a curved road the
/// turns meet at κb, so the path never straightens out inside a curve.
///
/// σ, the first and the third clothoid's lengths are solved so the path ends
/// exactly at goal (the other two follow from the curvature at the junction
/// and at the goal), first toward the goal's side of the base arc, the other
/// way only if that fails. ok only if σ lies in [sigma_min, sigma_max] and
/// |κ| ≤ kappa_max. Bad input is an error naming the field.
///
/// Replanning the same manoeuvre (same goal and κb) from anywhere in the
/// profile finds the rest of it again. `previous` is then the rest of the last
/// plan from about `start`: its unknowns are the first guess (no Newton step
/// when the vehicle is still on it) and its σ the first sharpness tried.
PlanResult planLaneChange(const Configuration& start, const Configuration& goal, const CurvatureBounds& bounds,
                          double base_kappa, const Path& previous = Path());

}  // namespace ccpilot::geometry
