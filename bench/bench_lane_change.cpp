// planLaneChange on road-scale lane changes in curves (R 500 m to straight,
// either way, 15-35 m/s): a new plan, and the replan a controller makes one
// step later from the rest of it (warm start). Seeded, fixed query set.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "ccpilot/geometry/lane_change.hpp"

namespace {

using ccpilot::geometry::Configuration;
using ccpilot::geometry::CurvatureBounds;
using ccpilot::geometry::Path;

struct LaneChangeQuery {
  Configuration start, goal;
  CurvatureBounds bounds;
  double base_kappa;
};

constexpr std::size_t kQueries = 256;  // power of two: index by masking
constexpr double kLaneWidthM = 3.5;

const std::vector<LaneChangeQuery>& queries() {
  static const std::vector<LaneChangeQuery> set = [] {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> speed(15.0, 35.0), curvature(-1.0 / 500.0, 1.0 / 500.0), coin(0.0, 1.0);
    std::vector<LaneChangeQuery> out;
    while (out.size() < kQueries) {
      const double v = speed(rng), kappa = curvature(rng);
      const double width = coin(rng) < 0.5 ? kLaneWidthM : -kLaneWidthM;
      const CurvatureBounds bounds{std::abs(kappa) + 1.0 / (v * v), 1e-6, 0.5 / (v * v * v)};
      const double length = 1.2 * std::cbrt(32.0 * kLaneWidthM / (0.9 * bounds.sigma_max));
      const Configuration start{0.0, 0.0, 0.0, kappa};
      const double target_kappa = kappa / (1.0 - width * kappa);
      const Path target_lane({0.0, width, 0.0, target_kappa}, {{2.0 * length, target_kappa, 0.0}});
      out.push_back({start, target_lane.at(length * (1.0 - width * kappa)), bounds, kappa});
    }
    return out;
  }();
  return set;
}

void BM_LaneChange_New(benchmark::State& state) {
  const auto& set = queries();
  std::size_t i = 0, ok = 0, runs = 0;
  for (auto _ : state) {
    const LaneChangeQuery& q = set[i++ & (kQueries - 1)];
    const auto r = ccpilot::geometry::planLaneChange(q.start, q.goal, q.bounds, q.base_kappa);
    ok += r.ok();
    ++runs;
    benchmark::DoNotOptimize(r);
  }
  state.counters["ok"] = double(ok) / double(runs);
}

void BM_LaneChange_Replan(benchmark::State& state) {
  // One control step (v·0.1 s) into each plan, replanned from the rest of it.
  struct Replan {
    LaneChangeQuery query;
    Path rest;
  };
  std::vector<Replan> replans;
  for (const LaneChangeQuery& q : queries()) {
    const auto r = ccpilot::geometry::planLaneChange(q.start, q.goal, q.bounds, q.base_kappa);
    if (!r.ok()) continue;
    const double step = 0.1 * std::cbrt(0.5 / q.bounds.sigma_max);  // v·dt, v from σmax = j/v³
    LaneChangeQuery later = q;
    later.start = r.path.at(step);
    replans.push_back({later, r.path.tail(step)});
  }
  std::size_t i = 0, ok = 0, runs = 0;
  for (auto _ : state) {
    const Replan& p = replans[i++ % replans.size()];
    const auto r = ccpilot::geometry::planLaneChange(p.query.start, p.query.goal, p.query.bounds,
                                                     p.query.base_kappa, p.rest);
    ok += r.ok();
    ++runs;
    benchmark::DoNotOptimize(r);
  }
  state.counters["ok"] = double(ok) / double(runs);
}

}  // namespace

BENCHMARK(BM_LaneChange_New);
BENCHMARK(BM_LaneChange_Replan);
