#pragma once
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::control {

/// Comfort and mechanical limits from which speed-aware path bounds follow.
struct ComfortLimits {
  double lateral_acceleration_max = 1.0;  ///< a_max [m/s²]
  double lateral_jerk_max = 0.5;          ///< j_max [m/s³]
  double curvature_max = 0.2;             ///< κmech, the steering limit [1/m]
  double sharpness_min = 1e-6;            ///< σmin the road design allows [1/m²]
};

/// At constant speed a = v²κ and j = v³σ (dcc-method.md), so
/// κmax(v) = min(κmech, a_max/v²), σmax(v) = j_max/v³, and σmin is capped at σmax.
geometry::CurvatureBounds speedAwareBounds(double speed_mps, const ComfortLimits& limits);

/// speedAwareBounds for a manoeuvre between configurations of curvature κa and
/// κb: a_max bounds what the manoeuvre adds to the lane's own curvature (UN R79
/// counts a lane change's added lateral acceleration), κmax = min(κmech, a_max/v²
/// + max(|κa|, |κb|)); a lane curving more than κmech is still followed.
geometry::CurvatureBounds manoeuvreBounds(double speed_mps, const ComfortLimits& limits, double kappa_a,
                                          double kappa_b);

/// Pure pursuit (the paper's baseline): κ = 2 sin(α)/LA toward the look-ahead
/// point, α measured from the heading, clipped to ±kappa_max. No sharpness bound.
double purePursuitCurvature(const geometry::Configuration& q, double target_x, double target_y,
                            double kappa_max);

}  // namespace ccpilot::control
