// Per-vehicle, per-step cost of the fleet figures (issue #12): one
// StreamingComfort::push of a lane change at 30 m/s, and TrafficFigures::addStep
// with N vehicles on a three-lane road (counter per_vehicle: time per vehicle and
// step), N = 10, 100, 1000.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "ccpilot/control/fleet_statistics.hpp"
#include "ccpilot/control/streaming_comfort.hpp"

namespace {

using namespace ccpilot::control;

void BM_StreamingComfortPush(benchmark::State& state) {
  constexpr double step = 0.1, speed = 30.0;
  StreamingComfort accumulator(step);
  long i = 0;
  for (auto _ : state) {
    // A 3.5 m cosine lane change every 10 s, forever: the accumulator's state stays bounded.
    const double t = static_cast<double>(i) * step, phase = std::fmod(t, 10.0) / 10.0;
    accumulator.push(t, speed * t, 1.75 * (1.0 - std::cos(2.0 * std::numbers::pi * phase)), 0.0);
    ++i;
  }
  benchmark::DoNotOptimize(accumulator.finish());
  state.SetItemsProcessed(state.iterations());
}

void BM_TrafficFiguresStep(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<std::string> ids;
  for (std::size_t k = 0; k < n; ++k) ids.push_back("cars." + std::to_string(k));
  std::vector<TrafficSample> samples(n);
  TrafficFigures traffic(5000.0, 0.1);
  long step = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < n; ++k)  // every vehicle changes lane once every 200 steps
      samples[k] = {ids[k], k % 3 == 0, 30.0, "motorway_west", static_cast<int>(((step + k) / 200) % 3)};
    traffic.addStep(samples);
    ++step;
  }
  state.counters["per_vehicle"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                                                 benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_StreamingComfortPush);
BENCHMARK(BM_TrafficFiguresStep)->Arg(10)->Arg(100)->Arg(1000);
