// The SUMO run's controller step (decision, DCC lane-change plan, exact
// advance) without SUMO: a 3-lane straight road and a truck to overtake. One
// iteration is a whole 40 s overtake (400 steps); the per-step median is the
// `step_median_us` counter. Pure pursuit on the same road is the baseline.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "ccpilot/control/highway_controller.hpp"

namespace {

using namespace ccpilot::control;

RoadModel straightRoad() {
  RoadModel road;
  for (int i = 0; i < 3; ++i) {
    const double y = 3.5 * i;
    road.lanes.push_back({"road_" + std::to_string(i), i, 3.5, 33.33,
                          SmoothCurve({{0.0, y}, {5000.0, y}}), y});
  }
  return road;
}

void runHighway(benchmark::State& state, LateralController lateral) {
  HighwayParams params;
  params.lateral = lateral;
  const RoadModel road = straightRoad();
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
