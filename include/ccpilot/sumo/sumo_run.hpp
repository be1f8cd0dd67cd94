#pragma once
// `ccpilot run`: one SUMO scenario with the ego driven by ccpilot (DCC or pure
// pursuit) or by SUMO itself, its outputs written to a directory.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ccpilot/control/highway_controller.hpp"

namespace ccpilot::sumo {

/// Who drives the ego.
enum class EgoDriver { dcc, pure_pursuit, sumo };
/// SUMO's own lane-change model when EgoDriver::sumo: LC2013 (instantaneous),
/// LC2013 with --lanechange.duration 3, or the SL2015 sublane model.
enum class SumoLaneChange { instant, duration, sl2015 };

struct Scenario {
  std::filesystem::path directory;
  std::filesystem::path sumocfg;
  std::string name;
  std::string ego_id = "ego";
  std::optional<double> end_time;  ///< ccpilot.json's "end" [s]; none: the .sumocfg's own
};

/// SCENARIO is a directory holding one .sumocfg (or a ccpilot.json naming it)
/// or a .sumocfg path; ccpilot.json beside it may set "ego" and "end".
/// Throws std::runtime_error naming what is missing or malformed.
Scenario loadScenario(const std::filesystem::path& scenario);

struct RunOptions {
  EgoDriver driver = EgoDriver::dcc;
  SumoLaneChange sumo_lane_change = SumoLaneChange::instant;
  std::string ego_id;                 ///< empty: the scenario's
  double end_time = -1.0;             ///< < 0: the scenario's, else the .sumocfg's [s]
  std::filesystem::path out_dir;      ///< empty: out/<scenario name>
  int seed = 42;
  bool progress = true;               ///< progress line on stderr
  /// Run in a sumo-gui window (libtraci; needs a display) in real time: the ego
  /// red and followed, its planned path and manoeuvre drawn; quits at the end.
  bool gui = false;
  control::HighwayParams params;
  std::vector<control::CommandedChange> commands;
  /// Appended to SUMO's command line as given, e.g. {"--step-length", "0.2"}
  /// (`run --sumo-opt step-length=0.2`); SUMO reports a name it does not know.
  std::vector<std::string> extra_sumo_args;
  /// The controller's corridor reaches this far ahead along the route, and is
  /// built anew for the next stretch when half of it is left (`run --corridor-ahead`) [m].
  double corridor_ahead_m = 4000.0;
  /// A fleet: ccpilot drives these vehicles (two or more ids), every vehicle
  /// of this vType, and each departing passenger vehicle with this
  /// probability (drawn from `seed`: the same vehicles every run) — `run
  /// --ego A,B`, `--ego-type`, `--ego-share`. None of them: the single ego.
  std::vector<std::string> fleet_ids;
  std::string fleet_vtype;
  std::optional<double> fleet_share;
  bool fleet() const { return fleet_ids.size() > 1 || !fleet_vtype.empty() || fleet_share.has_value(); }
};

struct RunResult {
  bool ok = false;
  std::string message;
  std::filesystem::path out_dir;
  nlohmann::json summary;
};

/// Runs the scenario headless (libsumo, in-process) or, with options.gui, in
/// sumo-gui through libtraci: the same loop either way. Never throws for a
/// failed run: the result says why, and whatever was recorded is flushed
/// (ego.csv, summary.json with status "error", SUMO's outputs closed).
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace ccpilot::sumo
