// Cost of one control period of the paper's DCC controller (re-project, replan
// the whole DCC path with planDcc, drive its first v·T metres), against one
// pure-pursuit period on the same states (BM_PurePursuitStep), same run.
// The states are every period of the paper's square at v = 1 m/s, LA = 1.5 m.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "ccpilot/control/kinematic_simulator.hpp"
#include "ccpilot/control/paper_experiments.hpp"
#include "ccpilot/control/path_controllers.hpp"

namespace {

using namespace ccpilot::control;

struct Scenario {
  ReferencePath reference;
  ControllerSettings settings;
  std::vector<ExecutedStep> steps;
};

const Scenario& square() {
  static const Scenario scenario = [] {
    const PaperRun run = paperRun(PaperCase::square, ControllerKind::dcc, 1.0, 1.5);
    ReferencePath reference = ReferencePath::polyline(run.reference_points);
    ClosedLoopRun closed = runClosedLoop(reference, run.start, run.settings, run.max_duration_s);
    return Scenario{std::move(reference), run.settings, std::move(closed.steps)};
  }();
  return scenario;
}

void runStep(benchmark::State& state, ControllerKind kind) {
  const Scenario& s = square();
  ControllerSettings settings = s.settings;
  settings.kind = kind;
  const double window = trackingWindow(settings);
  std::size_t i = 0;
  for (auto _ : state) {
    const ExecutedStep& step = s.steps[i];
    KinematicSimulator vehicle(step.state, settings.speed_mps);
    const ReferenceProjection where =
        s.reference.project(step.state.x, step.state.y, step.progress_s, step.progress_s + window);
    const Command command = controllerCommand(step.state, s.reference, where.s, settings);
    benchmark::DoNotOptimize(vehicle.drive(command.path, settings.period_s));
    i = i + 1 == s.steps.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ControllerStep(benchmark::State& state) { runStep(state, ControllerKind::dcc); }

void BM_PurePursuitStep(benchmark::State& state) { runStep(state, ControllerKind::pure_pursuit); }

}  // namespace

BENCHMARK(BM_ControllerStep);
BENCHMARK(BM_PurePursuitStep);
