// Neighbour queries for fleet runs (issue #12): one step's work is building the
// SpatialGrid from every vehicle's position and one radius query per vehicle.
// Against the all-pairs loop (bruteForceQuery per vehicle) in the same run.
// Counters: per_vehicle = time per vehicle and step, neighbours = mean hits per query.
//   Fixed road: N = 10, 100, 1000 on a 5 km three-lane motorway (denser with N).
//   Same density: 20 vehicles per km (motorway_fleet's), the road 0.5, 5, 50 km long.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "ccpilot/control/spatial_grid.hpp"

namespace {

using namespace ccpilot::control;

constexpr double kRadiusM = 100.0;  // a gap check's reach ahead and behind
constexpr double kLaneWidthM = 3.5;

/// N vehicles at uniform random stations on a straight three-lane road of road_m
/// along +x (left border y = 0), on the lane centres ± 0.3 m.
std::vector<PlanePoint> motorway(std::size_t n, double road_m) {
  std::mt19937_64 rng(n);
  std::uniform_real_distribution<double> station(0.0, road_m), wander(-0.3, 0.3);
  std::uniform_int_distribution<int> lane(0, 2);
  std::vector<PlanePoint> points(n);
  for (auto& p : points) p = {station(rng), -(lane(rng) + 0.5) * kLaneWidthM + wander(rng)};
  return points;
}

void report(benchmark::State& state, std::size_t n, std::size_t hits) {
  state.counters["per_vehicle"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                                                 benchmark::Counter::kInvert);
  state.counters["neighbours"] = static_cast<double>(hits) / static_cast<double>(n);
}

void gridStep(benchmark::State& state, double road_m) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto points = motorway(n, road_m);
  SpatialGrid grid(kRadiusM);
  std::vector<std::size_t> found;
  std::size_t hits = 0;
  for (auto _ : state) {
    grid.build(points);
    hits = 0;
    for (const auto& p : points) {
      grid.query(p.x, p.y, kRadiusM, found);
      hits += found.size();
    }
    benchmark::DoNotOptimize(hits);
  }
  report(state, n, hits);
}

void bruteForceStep(benchmark::State& state, double road_m) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto points = motorway(n, road_m);
  std::vector<std::size_t> found;
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const auto& p : points) {
      bruteForceQuery(points, p.x, p.y, kRadiusM, found);
      hits += found.size();
    }
    benchmark::DoNotOptimize(hits);
  }
  report(state, n, hits);
}

double sameDensityRoad(benchmark::State& state) { return static_cast<double>(state.range(0)) * 50.0; }

void BM_GridFixedRoad(benchmark::State& state) { gridStep(state, 5000.0); }
void BM_BruteForceFixedRoad(benchmark::State& state) { bruteForceStep(state, 5000.0); }
void BM_GridSameDensity(benchmark::State& state) { gridStep(state, sameDensityRoad(state)); }
void BM_BruteForceSameDensity(benchmark::State& state) { bruteForceStep(state, sameDensityRoad(state)); }

}  // namespace

BENCHMARK(BM_GridFixedRoad)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_BruteForceFixedRoad)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_GridSameDensity)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_BruteForceSameDensity)->Arg(10)->Arg(100)->Arg(1000);
