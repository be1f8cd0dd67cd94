// Cost of one planning query. Each benchmark cycles through a fixed, seeded set of
// pre-generated queries, so the figure is a per-query mean over a whole family
// (feasible and infeasible alike) rather than the cost of one lucky pose. The
// "ok" counter is the fraction of the set that has a path.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <random>
#include <vector>

#include "ccpilot/control/speed_bounds.hpp"
#include "ccpilot/geometry/planner.hpp"
#include "peer_workload.hpp"

namespace {

using ccpilot::geometry::Configuration;
using ccpilot::geometry::CurvatureBounds;
using ccpilot::geometry::kPi;
using ccpilot::geometry::PlanResult;

struct Query {
  Configuration start, goal;
};

constexpr std::size_t kQueryCount = 1024;  // power of two: replans are indexed by masking
// The paper's robot-scale bounds (§3) and the `ccpilot plan` defaults.
const CurvatureBounds kPaperBounds{1.0, 0.1, 1.0};
// Highway lane change: ~190 m at 30 m/s changes lane in about 6 s.
constexpr double kRoadSpeed = 30.0;  // [m/s]

/// kQueryCount queries from `draw`, seeded per family so sets never change.
std::vector<Query> makeQueries(unsigned seed,
                               const std::function<Query(std::mt19937_64&)>& draw) {
  std::mt19937_64 rng(seed);
  std::vector<Query> queries(kQueryCount);
  for (Query& q : queries) q = draw(rng);
  return queries;
}

double between(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
double randomSign(std::mt19937_64& rng) { return between(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0; }

// Robot-scale lane change (paper fig. 5b): straight ahead 3–20 m, 0.5–4 m to a side.
Query robotLaneChange(std::mt19937_64& rng) {
  return {{0, 0, 0, 0}, {between(rng, 3, 20), randomSign(rng) * between(rng, 0.5, 4), 0, 0}};
}

// General straight-ended poses in a 30 m square.
Query generalPose(std::mt19937_64& rng) {
  return {{between(rng, -5, 5), between(rng, -5, 5), between(rng, -kPi, kPi), 0},
          {between(rng, -15, 15), between(rng, -15, 15), between(rng, -kPi, kPi), 0}};
}

// General poses whose start and goal curvatures are not zero (eq. 22–24 and the
// unwinding transitions: four end combinations are tried per query).
Query curvedEnds(std::mt19937_64& rng) {
  return {{0, 0, between(rng, -kPi, kPi), between(rng, -1, 1)},
          {between(rng, -15, 15), between(rng, -15, 15), between(rng, -kPi, kPi), between(rng, -1, 1)}};
}

// Highway lane change: one 3.5 m lane to a side, about 190 m ahead (four clothoids
// at σmax need ≥ (32 d / σmax)^(1/3) ≈ 185 m for d = 3.7 m, dcc-method.md).
Query roadLaneChange(std::mt19937_64& rng) {
  return {{0, 0, 0, 0}, {between(rng, 188, 200), randomSign(rng) * between(rng, 3.3, 3.7), 0, 0}};
}

const CurvatureBounds& roadBounds() {
  // κmax = 1/900 1/m, σ ∈ [1e-6, 0.5/27000] 1/m² with the default comfort limits.
  static const CurvatureBounds bounds =
      ccpilot::control::speedAwareBounds(kRoadSpeed, ccpilot::control::ComfortLimits{});
  return bounds;
}

template <typename Planner>
void runQueries(benchmark::State& state, const std::vector<Query>& queries, Planner plan) {
  std::size_t ok = 0;
  for (const Query& q : queries) ok += plan(q).ok() ? 1 : 0;
  std::size_t i = 0;
  for (auto _ : state) {
    PlanResult r = plan(queries[i]);
    benchmark::DoNotOptimize(r);
    if (++i == queries.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ok"] = double(ok) / double(queries.size());
}

// General poses that have an SCC path (only about one in six does): SCC has no
// search, so infeasible queries would only time the early exit.
Query sccPose(std::mt19937_64& rng) {
  for (;;) {
    const Query q = generalPose(rng);
    if (ccpilot::geometry::planScc(q.start, q.goal, kPaperBounds).ok()) return q;
  }
}

void BM_SCC(benchmark::State& state) {
  static const std::vector<Query> queries = makeQueries(101, sccPose);
  runQueries(state, queries, [](const Query& q) {
    return ccpilot::geometry::planScc(q.start, q.goal, kPaperBounds);
  });
}

void BM_DCC_LaneChange(benchmark::State& state) {
  static const std::vector<Query> queries = makeQueries(102, robotLaneChange);
  runQueries(state, queries, [](const Query& q) {
    return ccpilot::geometry::planDcc(q.start, q.goal, kPaperBounds);
  });
}

void BM_DCC_General(benchmark::State& state) {
  static const std::vector<Query> queries = makeQueries(103, generalPose);
  runQueries(state, queries, [](const Query& q) {
    return ccpilot::geometry::planDcc(q.start, q.goal, kPaperBounds);
  });
}

void BM_DCC_CurvedEnds(benchmark::State& state) {
  static const std::vector<Query> queries = makeQueries(104, curvedEnds);
  runQueries(state, queries, [](const Query& q) {
    return ccpilot::geometry::planDcc(q.start, q.goal, kPaperBounds);
  });
}

void BM_DCC_LaneChangeRoad(benchmark::State& state) {
  static const std::vector<Query> queries = makeQueries(105, roadLaneChange);
  // α = 1 (σ = σmax): at the default α = 0.5 a 190 m lane change is infeasible.
  const ccpilot::geometry::ClothoidAlphas sharpest{1.0, 1.0, 1.0, 1.0};
  runQueries(state, queries, [&](const Query& q) {
    return ccpilot::geometry::planDcc(q.start, q.goal, roadBounds(), sharpest);
  });
}

void BM_SmoothDcc_LaneChangeRoad(benchmark::State& state) {
  static const std::vector<Query> queries = makeQueries(105, roadLaneChange);
  runQueries(state, queries, [](const Query& q) {
    return ccpilot::geometry::planSmoothDcc(q.start, q.goal, roadBounds());
  });
}

// Replans of a manoeuvre, as the highway controller makes them every period:
// from a point of the plan (5–95 % of its length) to its end point, same
// bounds; planSmoothDcc gets the plan's sharpness as its hint.
struct Replan {
  Configuration start, goal;
  double sigma_hint;
};

template <typename Planner>
std::vector<Replan> makeReplans(const std::vector<Query>& queries, Planner plan) {
  std::vector<Replan> replans;
  for (std::size_t i = 0; replans.size() < kQueryCount; ++i) {
    const Query& q = queries[i % queries.size()];
    const PlanResult whole = plan(q.start, q.goal, 0.0);
    if (!whole.ok()) continue;
    const double fraction = 0.05 + 0.9 * double(i % 19) / 18.0;
    double sigma = 0.0;
    for (const auto& segment : whole.path.segments())
      if (segment.sigma != 0.0 && sigma == 0.0) sigma = std::abs(segment.sigma);
    replans.push_back({whole.path.at(fraction * whole.path.length()), q.goal, sigma});
  }
  return replans;
}

template <typename Planner>
void runReplans(benchmark::State& state, const std::vector<Replan>& replans, Planner plan) {
  std::size_t ok = 0;
  for (const Replan& r : replans) ok += plan(r.start, r.goal, r.sigma_hint).ok() ? 1 : 0;
  std::size_t i = 0;
  for (auto _ : state) {
    PlanResult r = plan(replans[i].start, replans[i].goal, replans[i].sigma_hint);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & (replans.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ok"] = double(ok) / double(replans.size());
}

PlanResult planRoadDcc(const Configuration& start, const Configuration& goal, double) {
  return ccpilot::geometry::planDcc(start, goal, roadBounds(), {1.0, 1.0, 1.0, 1.0});
}

PlanResult planRoadSmoothDcc(const Configuration& start, const Configuration& goal, double sigma_hint) {
  return ccpilot::geometry::planSmoothDcc(start, goal, roadBounds(), sigma_hint);
}

void BM_DCC_ReplanRoad(benchmark::State& state) {
  static const std::vector<Replan> replans = makeReplans(makeQueries(105, roadLaneChange), planRoadDcc);
  runReplans(state, replans, planRoadDcc);
}

void BM_SmoothDcc_ReplanRoad(benchmark::State& state) {
  static const std::vector<Replan> replans = makeReplans(makeQueries(105, roadLaneChange), planRoadSmoothDcc);
  runReplans(state, replans, planRoadSmoothDcc);
}

// steering_functions' own workload (peer_workload.hpp), all 20000 queries
// of a set in turn: the mean over the very queries the peer is timed on.
std::vector<Query> peerQueries(bool curved) {
  namespace peer = ccpilot::peer_workload;
  peer::Queries flat, curved_ends;
  peer::makeQueries(flat, curved_ends);
  const peer::Queries& set = curved ? curved_ends : flat;
  std::vector<Query> queries;
  for (int i = 0; i < peer::kQueries; ++i) queries.push_back({set.starts[i], set.goals[i]});
  return queries;
}

PlanResult planPeer(const Query& q) {
  return ccpilot::geometry::planDcc(q.start, q.goal, ccpilot::peer_workload::kBounds, ccpilot::peer_workload::kAlphas);
}

void BM_DCC_PeerFlat(benchmark::State& state) {
  static const std::vector<Query> queries = peerQueries(false);
  runQueries(state, queries, planPeer);
}

void BM_DCC_PeerCurved(benchmark::State& state) {
  static const std::vector<Query> queries = peerQueries(true);
  runQueries(state, queries, planPeer);
}

// Laying a planned path out alone (Path's constructor, as planFromOrigin does
// with the planner's segments): planDcc's paths for the peer workload in turn.
// Each iteration copies the segments first (one allocation), as a Path takes them by value.
void runPathLayout(benchmark::State& state, bool curved) {
  struct Plan {
    Configuration start;
    std::vector<ccpilot::geometry::Segment> segments;
  };
  std::vector<Plan> plans;
  for (const Query& q : peerQueries(curved)) {
    const PlanResult r = planPeer(q);
    if (r.ok()) plans.push_back({r.path.start(), r.path.segments()});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    ccpilot::geometry::Path path(plans[i].start, plans[i].segments);
    benchmark::DoNotOptimize(path);
    if (++i == plans.size()) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Path_PeerFlat(benchmark::State& state) { runPathLayout(state, false); }
void BM_Path_PeerCurved(benchmark::State& state) { runPathLayout(state, true); }

}  // namespace

BENCHMARK(BM_SCC);
BENCHMARK(BM_DCC_LaneChange);
BENCHMARK(BM_DCC_General);
BENCHMARK(BM_DCC_CurvedEnds);
BENCHMARK(BM_DCC_PeerFlat);
BENCHMARK(BM_DCC_PeerCurved);
BENCHMARK(BM_Path_PeerFlat);
BENCHMARK(BM_Path_PeerCurved);
BENCHMARK(BM_DCC_LaneChangeRoad);
BENCHMARK(BM_SmoothDcc_LaneChangeRoad);
BENCHMARK(BM_DCC_ReplanRoad);
BENCHMARK(BM_SmoothDcc_ReplanRoad);
