#pragma once
// The options of the commands that start each run as its own `ccpilot run`
// process (compare, sweep): how many at a time, the end time, the ego id and
// the fleet selection they all get.
#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "ccpilot/control/highway_controller.hpp"
#include "ccpilot/sumo/run_processes.hpp"
#include "shipped_files.hpp"

namespace ccpilot::app {

struct ChildRunArgs {
  int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
  double end_s = -1.0;  ///< not given (≤ 0): each scenario's own end time
  std::string ego;      ///< not given (empty): each scenario's own ego; "A,B": a fleet
  std::string ego_type;   ///< not given (empty): no vType selects a fleet
  std::string ego_share;  ///< not given (empty): no share selects a fleet; passed on as given
  std::vector<std::string> lane_changes;  ///< TIME:left|right, commanded in every run
};

/// A commanded lane change, TIME:left or TIME:right (--lane-change).
inline control::CommandedChange parseLaneChange(const std::string& text) {
  const auto colon = text.find(':');
  const std::string when = text.substr(0, colon), where = colon == std::string::npos ? "" : text.substr(colon + 1);
  std::size_t used = 0;
  double t = -1;
  try {
    t = std::stod(when, &used);
  } catch (const std::exception&) {
  }
  if (used != when.size() || !(t >= 0) || (where != "left" && where != "right"))
    throw CLI::ValidationError("--lane-change", "expected TIME:left or TIME:right, got '" + text + "'");
  return {t, where == "left" ? 1 : -1};
}

/// --lane-change for compare: checked here, passed on to every run (each
/// controller gets the same commands; SUMO's own lane changes for the baselines).
inline void addLaneChangeOption(CLI::App& cmd, std::vector<std::string>& lane_changes) {
  cmd.add_option("--lane-change", lane_changes,
                 "commanded lane change TIME:left|right for every run (repeatable; e.g. for lane_change, "
                 "whose ego otherwise keeps its lane)")
      ->check([](const std::string& text) {
        parseLaneChange(text);
        return std::string();
      });
}

inline void addJobsOption(CLI::App& cmd, int& jobs) {
  cmd.add_option("--jobs", jobs, "runs at a time (each its own process)")->check(CLI::PositiveNumber)->capture_default_str();
}

inline void addEndOption(CLI::App& cmd, double& end_s) {
  cmd.add_option("--end", end_s, "simulation end time [s] for every run (default: the scenario's)")
      ->check(CLI::PositiveNumber);
}

/// --ego for compare, sweep and test: passed on to every run; `defaults` says who decides without it.
inline void addEgoOption(CLI::App& cmd, std::string& ego,
                         const std::string& defaults = "the scenario's ccpilot.json, else 'ego'") {
  cmd.add_option("--ego", ego, "ego vehicle id for every run (default: " + defaults + ")");
}

/// --ego-type and --ego-share for compare and sweep, passed on to every run: each a
/// fleet run (as --ego A,B makes one).
inline void addFleetOptions(CLI::App& cmd, ChildRunArgs& args) {
  cmd.add_option("--ego-type", args.ego_type, "fleet: every run drives every vehicle of this vType (as --ego A,B drives those named)");
  cmd.add_option("--ego-share", args.ego_share,
                 "fleet: every run drives each departing passenger vehicle with this probability (the same "
                 "vehicles for every controller of one seed)")
      ->check(CLI::Range(0.0, 1.0));
}

/// Sets the fields sumo::CompareOptions and sumo::SweepOptions share: the runs
/// at a time, this binary to start, the plot scripts, and --end, --ego, --ego-type
/// --ego-share and --lane-change for every run.
template <class Options>
void setChildRuns(const ChildRunArgs& args, Options& options) {
  options.jobs = args.jobs;
  options.executable = sumo::currentExecutable();
  options.scripts_dir = shippedScriptsDir();
  options.run_args.clear();
  if (args.end_s > 0) options.run_args.insert(options.run_args.end(), {"--end", std::to_string(args.end_s)});
  if (!args.ego.empty()) options.run_args.insert(options.run_args.end(), {"--ego", args.ego});
  if (!args.ego_type.empty()) options.run_args.insert(options.run_args.end(), {"--ego-type", args.ego_type});
  if (!args.ego_share.empty()) options.run_args.insert(options.run_args.end(), {"--ego-share", args.ego_share});
  for (const auto& change : args.lane_changes) options.run_args.insert(options.run_args.end(), {"--lane-change", change});
}

}  // namespace ccpilot::app
