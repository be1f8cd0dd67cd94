// The SUMO run's controller step (decision, DCC lane-change plan, exact
// advance) without SUMO: a 3-lane straight road and a truck to overtake. One
// iteration is a whole 40 s overtake (400 steps); the per-step median is the
// `step_median_us` counter. Pure pursuit on the same road is the baseline.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "ccpilot/control/highway_controller.hpp"

namespace {

using namespace ccpilot::control;

// A straight 5 km three-lane road as one route edge.
std::shared_ptr<const Corridor> straightRoad() {
  RouteEdge edge{"road", {}, {}};
  for (int i = 0; i < 3; ++i) {
    const double y = 3.5 * i;
    edge.lanes.push_back({"road_" + std::to_string(i), i, 3.5, 33.33, {{0.0, y}, {5000.0, y}}});
  }
  return std::make_shared<const Corridor>(std::vector<RouteEdge>{edge});
}

// A route of `km` kilometres: 300 m edges of three lanes whose polylines kink
// every 25 m, joined by 10 m junction lanes (the corridor is built over all of it).
std::vector<RouteEdge> longRoute(double km) {
  std::vector<RouteEdge> route;
  double x = 0.0;
  for (int e = 0; x < km * 1000.0; ++e) {
    RouteEdge edge{"e" + std::to_string(e), {}, {}};
    for (int i = 0; i < 3; ++i) {
      NetLane lane{edge.id + "_" + std::to_string(i), i, 3.5, 33.33, {}};
      for (double u = 0.0; u <= 300.0; u += 25.0)
        lane.shape.emplace_back(x + u, 3.5 * i + 0.3 * std::sin(0.01 * (x + u)) + (int(u / 25) % 2) * 0.05);
      edge.lanes.push_back(lane);
    }
    if (!route.empty())
      for (std::size_t i = 0; i < 3; ++i)
        route.back().links.push_back({i, i, {{":j" + std::to_string(e) + "_" + std::to_string(i), 0, 3.5, 33.33,
                                              {route.back().lanes[i].shape.back(), edge.lanes[i].shape.front()}}}});
    route.push_back(edge);
    x += 310.0;
  }
  return route;
}

void BM_CorridorBuild(benchmark::State& state) {
  const std::vector<RouteEdge> route = longRoute(double(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(Corridor(route));
  state.counters["edges"] = double(route.size());
}
BENCHMARK(BM_CorridorBuild)->Arg(5)->Arg(50)->Unit(benchmark::kMillisecond);

void runHighway(benchmark::State& state, LateralController lateral) {
  HighwayParams params;
  params.lateral = lateral;
  const std::shared_ptr<const Corridor> road = straightRoad();
  constexpr double kStep = 0.1;  // [s]
  constexpr int kSteps = 400;
  std::vector<double> step_us;
  int overtakes = 0;
  for (auto _ : state) {
    HighwayController controller(road, params, {});
    controller.reset({20.0, 0.0, 0.0, 0.0}, 30.0);
    for (int i = 0; i < kSteps; ++i) {
      const double t = i * kStep;
      const std::vector<TrafficVehicle> traffic{{"truck", 132.0 + 20.0 * t, 0.0, 20.0, 12.0, 2.5}};
      const auto start = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(controller.step(t, kStep, traffic));
      step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    }
    overtakes = controller.counts().overtakes_completed;
  }
  std::nth_element(step_us.begin(), step_us.begin() + std::ptrdiff_t(step_us.size() / 2), step_us.end());
  state.counters["step_median_us"] = step_us[step_us.size() / 2];
  state.counters["overtakes"] = overtakes;
}

void BM_HighwayControllerStep(benchmark::State& state) { runHighway(state, LateralController::dcc); }
void BM_HighwayPurePursuitStep(benchmark::State& state) { runHighway(state, LateralController::pure_pursuit); }

BENCHMARK(BM_HighwayControllerStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HighwayPurePursuitStep)->Unit(benchmark::kMillisecond);

}  // namespace
