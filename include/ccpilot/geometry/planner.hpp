#pragma once
#include <string>
#include <string_view>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/path.hpp"

namespace ccpilot::geometry {

/// |κ| ≤ kappa_max and, on every clothoid, sigma_min ≤ |σ| ≤ sigma_max.
struct CurvatureBounds {
  double kappa_max = 1.0;  ///< [1/m]
  double sigma_min = 0.1;  ///< [1/m²]
  double sigma_max = 1.0;  ///< [1/m²]
};

/// The paper's design parameters α ∈ [0, 1] for clothoids A1, A2, B1, B2:
/// σ = α (σmax − σmin) + σmin (eq. 2–5).
struct ClothoidAlphas {
  double a1 = 0.5;
  double a2 = 0.5;
  double b1 = 0.5;
  double b2 = 0.5;
};

/// Sharpness of a clothoid chosen by α (eq. 2–5).
double sharpnessFromAlpha(double alpha, const CurvatureBounds& bounds);

enum class PlanStatus { ok, no_solution, error };
std::string_view toString(PlanStatus status);

/// Outcome of a planning query. "No feasible path" is a normal result; bad
/// input (a non-finite field, |κ| > kappa_max, a position beyond ±1e9 m, bounds
/// or α out of range) is an error whose message names the field.
struct PlanResult {
  PlanStatus status = PlanStatus::error;
  std::string message;
  Path path;
  bool ok() const { return status == PlanStatus::ok; }
};

/// SCC path (paper §2.2): line, clothoid A1, arc, clothoid A2, line, from
/// start to goal, both with κ = 0. Line lengths are solved exactly; no_solution
/// when one would be negative.
PlanResult planScc(const Configuration& start, const Configuration& goal,
                   const CurvatureBounds& bounds, double alpha1 = 0.5, double alpha2 = 0.5);

/// Shortest DCC path (paper §2.2, eq. 13–24) from start to goal, each with any
/// admissible curvature: starts exactly at start.kappa, ends exactly at goal.kappa.
/// Solutions longer than 10 × (distance + 4 circles at kappa_max + 4 clothoids
/// 0 → kappa_max at sigma_min) are near-singular and reported as no_solution.
/// Replanned from a point of its own plan (Path::at) to the same goal with the
/// same bounds and one α for all four clothoids, it returns ok and a path no
/// longer than the plan's rest (up to rounding): the receding-horizon premise.
/// Each turn goes the short way (|δ| ≤ π, the paper's eq. 13–18); only where
/// no such path exists, and with Loops::when_needed, a turn goes the long way
/// round (a loop, |δ| > π), so that every goal is reached (the paper: any
/// target configuration), nearly parallel and antiparallel ones behind or
/// beside the start among them. Loops::never answers no_solution there instead.
enum class Loops { when_needed, never };
PlanResult planDcc(const Configuration& start, const Configuration& goal,
                   const CurvatureBounds& bounds, const ClothoidAlphas& alphas = {},
                   Loops loops = Loops::when_needed);

/// Line-free DCC for lane changes: four clothoids (plus arcs where |κ| reaches
/// kappa_max) of one common sharpness, solved for that sharpness and θC so the
/// path ends exactly at goal. Picks the smallest sharpness that works; ok only
/// if it lies in [sigma_min, sigma_max]. `sigma_hint` (> 0) is the previous
/// plan's sharpness when replanning a manoeuvre: a path at that sharpness
/// comes first, so replanned from a point of its own plan (Path::at) to the
/// same goal with the same bounds and that hint, it returns the plan's rest
/// (same sharpness, same length up to rounding), to its last clothoid.
PlanResult planSmoothDcc(const Configuration& start, const Configuration& goal,
                         const CurvatureBounds& bounds, double sigma_hint = 0.0);

}  // namespace ccpilot::geometry
