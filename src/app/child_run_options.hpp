#pragma once
// The options of the commands that start each run as its own `ccpilot run`
// process (compare, sweep): how many at a time and the end time they all get.
#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::app {

struct ChildRunArgs {
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  double end_s = -1.0;  ///< not given (≤ 0): each scenario's own end time
};

inline void addJobsOption(CLI::App& cmd, int& jobs) {
  cmd.add_option("--jobs", jobs, "runs at a time (each its own process)")->check(CLI::PositiveNumber)->capture_default_str();
}

inline void addEndOption(CLI::App& cmd, double& end_s) {
  cmd.add_option("--end", end_s, "simulation end time [s] for every run (default: the scenario's)")
      ->check(CLI::PositiveNumber);
}

/// Sets the fields sumo::CompareOptions and sumo::SweepOptions share: the runs
/// at a time, this binary to start, the plot scripts, and --end for every run.
template <class Options>
void setChildRuns(const ChildRunArgs& args, Options& options) {
  options.jobs = args.jobs;
  options.executable = sumo::currentExecutable();
  options.scripts_dir = std::filesystem::path(CCPILOT_SOURCE_DIR) / "scripts";
  if (args.end_s > 0) options.run_args = {"--end", std::to_string(args.end_s)};
}

}  // namespace ccpilot::app
