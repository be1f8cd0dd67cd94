#pragma once
// The workload steering_functions (hbanzhaf) times its CC-Dubins on, drawn
// as /work/shared/anchors/sf_timing.cpp and dcc_same_queries.cpp draw it, so
// that the figures here compare with the peer's (docs/benchmarks.md): 20000
// start/goal pairs, x and y uniform in [−20, 20] m, headings uniform in
// [−π, π], κ = 0 at both ends ("flat") or κ uniform in [−1, 1] at each
// ("curved", the same poses); κmax = 1, σ = 1 (σmin = σmax, α = 1).
// Shared by bench/bench_planner.cpp and tests/geometry/planner_test.cpp.
#include <random>
#include <vector>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::peer_workload {

constexpr int kQueries = 20000;
constexpr unsigned kSeed = 20241213u;
constexpr double kRegion = 20.0;  // [m], half the square's side
inline const geometry::CurvatureBounds kBounds{1.0, 1.0, 1.0};
inline const geometry::ClothoidAlphas kAlphas{1.0, 1.0, 1.0, 1.0};

struct Queries {
  std::vector<geometry::Configuration> starts, goals;
};

// Both sets, in the peer's order of draws: every pose first, then the
// curved set's curvatures, start and goal of each query in turn.
inline void makeQueries(Queries& flat, Queries& curved) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> position(-kRegion, kRegion), heading(-geometry::kPi, geometry::kPi),
      curvature(-kBounds.kappa_max, kBounds.kappa_max);
  flat = {};
  for (int i = 0; i < kQueries; ++i) {
    const double sx = position(rng), sy = position(rng), st = heading(rng);
    const double gx = position(rng), gy = position(rng), gt = heading(rng);
    flat.starts.push_back({sx, sy, st, 0.0});
    flat.goals.push_back({gx, gy, gt, 0.0});
  }
  curved = flat;
  for (int i = 0; i < kQueries; ++i) {
    curved.starts[i].kappa = curvature(rng);
    curved.goals[i].kappa = curvature(rng);
  }
}

}  // namespace ccpilot::peer_workload
