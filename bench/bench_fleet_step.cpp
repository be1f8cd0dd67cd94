// A fleet's control step without SUMO (issue #12): N vehicles, each with its
// own HighwayController, on one shared 3-lane corridor at a fixed density
// (20 vehicles per km and lane, the road as long as N needs), each step as the
// fleet run does it: every vehicle projected onto the corridor once, the
// neighbours within 200 m from a spatial grid, then each controller's step.
// One iteration is one step of the whole fleet; counters: the controller's
// per-vehicle step median (`controller_median_us`) and the whole step's cost
// per vehicle (`per_vehicle_us`). Flat from 10 to 1000 means the cost per
// vehicle does not grow with the fleet.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "ccpilot/control/highway_controller.hpp"
#include "ccpilot/control/spatial_grid.hpp"

namespace {

using namespace ccpilot::control;

constexpr double kVehiclesPerKmAndLane = 20.0;
constexpr double kRangeM = 200.0;
constexpr double kStepS = 0.1;

std::shared_ptr<const Corridor> straightRoad(double length_m) {
  RouteEdge edge{"road", {}, {}};
  for (int i = 0; i < 3; ++i) {
    const double y = 3.5 * i;
    edge.lanes.push_back({"road_" + std::to_string(i), i, 3.5, 33.33, {{0.0, y}, {length_m, y}}});
  }
  return std::make_shared<const Corridor>(std::vector<RouteEdge>{edge});
}

void BM_FleetStep(benchmark::State& state) {
  const auto n = std::size_t(state.range(0));
  const double spacing = 1000.0 / kVehiclesPerKmAndLane;  // per lane [m]
  const double occupied = spacing * double((n + 2) / 3);
  // Room to drive on for the iterations: 30 s at up to 36 m/s.
  const auto road = straightRoad(occupied + 2000.0);
  std::vector<std::string> ids;
  std::vector<HighwayController> fleet;
  for (std::size_t k = 0; k < n; ++k) {
    ids.push_back("v" + std::to_string(k));
    HighwayParams params;
    params.speed_factor = 0.85 + 0.05 * double(k % 6);  // a spread of desired speeds: some overtake
    fleet.emplace_back(road, params, std::vector<CommandedChange>{});
    fleet.back().reset({spacing * double(k / 3) + 10.0, 3.5 * double(k % 3), 0.0, 0.0}, 26.0);
  }
  SpatialGrid grid(kRangeM / 2);
  std::vector<PlanePoint> points(n);
  std::vector<CurveProjection> on_road(n);
  std::vector<std::size_t> near;
  std::vector<TrafficVehicle> traffic;
  std::vector<double> controller_us;
  double total_s = 0.0;
  double t = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t k = 0; k < n; ++k) {
      const auto& q = fleet[k].state();
      points[k] = {q.x, q.y};
      on_road[k] = road->reference().project({q.x, q.y}, fleet[k].position().s - 50.0, fleet[k].position().s + 50.0);
    }
    grid.build(points);
    for (std::size_t k = 0; k < n; ++k) {
      grid.query(points[k].x, points[k].y, kRangeM, near);
      traffic.clear();
      for (std::size_t j : near)
        if (j != k) traffic.push_back({ids[j], on_road[j].s, on_road[j].lateral, fleet[j].speed(), 5.0, 1.8});
      const auto step_start = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(fleet[k].step(t, kStepS, traffic));
      controller_us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - step_start).count());
    }
    total_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    t += kStepS;
  }
  std::nth_element(controller_us.begin(), controller_us.begin() + std::ptrdiff_t(controller_us.size() / 2),
                   controller_us.end());
  state.counters["controller_median_us"] = controller_us[controller_us.size() / 2];
  state.counters["per_vehicle_us"] = 1e6 * total_s / (double(state.iterations()) * double(n));
  state.counters["vehicles"] = double(n);
}
// 300 steps (30 s of driving) a run, whatever the fleet's size.
BENCHMARK(BM_FleetStep)->Arg(10)->Arg(100)->Arg(1000)->Iterations(300)->Unit(benchmark::kMillisecond);

}  // namespace
