// `ccpilot run`: parse the options, run the scenario, say where the outputs went.
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/sumo/comparison.hpp"
#include "ccpilot/sumo/replay.hpp"
#include "ccpilot/sumo/sumo_run.hpp"
#include "child_run_options.hpp"
#include "shipped_files.hpp"

namespace ccpilot::app {
namespace {

struct RunArgs {
  std::string scenario = "sumo_scenarios/highway_overtake";
  std::string controller = "dcc";
  std::string sumo_lc = "instant";
  std::string ego;
  std::string out;
  double end = -1.0;
  int seed = 42;
  bool gui = false;
  bool no_overtaking = false, no_keep_right = false, quiet = false;
  std::vector<std::string> lane_changes;
  std::vector<std::string> sumo_options;
  double j_lat = 0.5, a_lat = 1.0;
  double pp_lookahead = control::HighwayParams{}.pure_pursuit_lookahead_time;
  bool no_plots = false;
  double corridor_ahead = sumo::RunOptions{}.corridor_ahead_m;
  std::string ego_type;
  std::optional<double> ego_share;
};

/// "a,b,c" -> {"a", "b", "c"}; an empty id is an error.
std::vector<std::string> idList(const std::string& text) {
  std::vector<std::string> ids;
  std::stringstream in(text);
  for (std::string id; std::getline(in, id, ',');) {
    if (id.empty()) throw CLI::ValidationError("--ego", "empty vehicle id in '" + text + "'");
    ids.push_back(id);
  }
  return ids;
}

// What a fleet run printed: who drove, the fleet's figures from what SUMO executed.
// summary.json's wall_time_breakdown_s as one line: what SUMO's calls took, then ccpilot's own work.
std::string wallTimeBreakdown(const nlohmann::json& s) {
  const auto& b = s["wall_time_breakdown_s"];
  std::ostringstream text;
  text << std::setprecision(3) << "  wall time " << s["wall_time_s"].get<double>() << " s: SUMO start "
       << b["sumo_start"].get<double>() << ", steps " << b["sumo_step"].get<double>() << ", moveToXY "
       << b["placement"].get<double>() << ", reading poses " << b["world"].get<double>() << ", signals "
       << b["signals"].get<double>() << "; ccpilot corridors " << b["corridors"].get<double>() << ", controllers "
       << b["controllers"].get<double>() << ", bookkeeping " << b["bookkeeping"].get<double>() << ", analysis "
       << b["analysis"].get<double>() << " s\n";
  return text.str();
}

void printFleet(const std::string& scenario, const sumo::RunResult& r) {
  const auto& s = r.summary;
  const auto& fleet = s["fleet"];
  const auto& controlled = fleet["statistics"]["controlled"];
  const auto stat = [&](const char* figure, const char* which) {
    const auto& v = controlled[figure][which];
    std::ostringstream text;
    text << std::setprecision(3);
    if (v.is_null()) text << "-";
    else text << v.get<double>();
    return text.str();
  };
  std::cout << std::setprecision(3) << "ccpilot run " << scenario << " (" << s["controller"].get<std::string>()
            << ", fleet): " << r.message << "\n"
            << "  controlled " << fleet["controlled"].size() << " (at most " << fleet["max_controlled_at_once"]
            << " at once, of " << fleet["max_vehicles_at_once"] << " vehicles), dropped " << fleet["dropped"].size()
            << ", collisions " << s["collisions"] << ", footprint overlaps " << s["footprint_overlaps"] << "\n"
            << "  controlled, from the poses SUMO executed: peak 0.5 s avg |j_lat| mean " << stat("peak_avg_abs_j_lat", "mean")
            << " / p95 " << stat("peak_avg_abs_j_lat", "p95") << " / max " << stat("peak_avg_abs_j_lat", "max")
            << " m/s^3, peak |a_lat| max " << stat("peak_abs_a_lat", "max") << " m/s^2\n"
            << "  controller " << fleet["controller_us_per_step_median"].get<double>()
            << " us per vehicle and step (median), real-time factor " << s["real_time_factor"].get<double>() << "\n"
            << wallTimeBreakdown(s) << "outputs: " << r.out_dir.string()
            << "/ (fcd.xml, collisions.xml, vehicles.csv, summary.json, plans.jsonl; see the README's Outputs)\n";
}

}  // namespace

void addRunCommand(CLI::App& parent, CommandAction& run) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = parent.add_subcommand("run", "Run a SUMO scenario headless with the ego driven by ccpilot or SUMO");
  cmd->add_option("scenario", a->scenario,
                  "scenario directory (one .sumocfg) or .sumocfg file; a relative one not found here names a shipped "
                  "scenario (e.g. lane_change)")
      ->capture_default_str();
  cmd->add_option("--ego", a->ego,
                  "ego vehicle id (default: the scenario's ccpilot.json, else 'ego'); several, comma-separated: "
                  "a fleet, each driven by its own controller");
  cmd->add_option("--ego-type", a->ego_type, "fleet: ccpilot drives every vehicle of this vType as it departs");
  cmd->add_option("--ego-share", a->ego_share,
                  "fleet: ccpilot drives each departing passenger vehicle with this probability, drawn from --seed "
                  "(the same vehicles every run)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--controller", a->controller, "who drives the ego: dcc, pp (pure pursuit) or sumo")
      ->check(CLI::IsMember({"dcc", "pp", "sumo"}))->capture_default_str();
  cmd->add_option("--sumo-lc", a->sumo_lc,
                  "with --controller sumo: instant (LC2013), duration (--lanechange.duration 3) or sl2015 "
                  "(--lateral-resolution 0.8)")
      ->check(CLI::IsMember({"instant", "duration", "sl2015"}))->capture_default_str();
  cmd->add_option("--out", a->out, "output directory (default: out/<scenario>)");
  cmd->add_option("--end", a->end, "simulation end time [s] (default: the scenario's)")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "SUMO random seed")->capture_default_str();
  cmd->add_option("--lane-change", a->lane_changes, "commanded lane change TIME:left|right (repeatable)");
  cmd->add_option("--sumo-opt", a->sumo_options,
                  "NAME=VALUE: pass --NAME VALUE to SUMO (repeatable; any option SUMO takes, e.g. step-length=0.2; "
                  "not one ccpilot sets itself: seed, end, fcd-output, ...)");
  cmd->add_option("--j-lat-max", a->j_lat, "lateral jerk bound [m/s^3] (sigma_max = j/v^3)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--a-lat-max", a->a_lat,
                  "lateral acceleration a manoeuvre may add to the lane's own [m/s^2] (kappa_max = a/v^2 + lane "
                  "curvature; the speed law keeps the lane's own v^2 kappa <= 0.95 a)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_flag("--no-overtaking", a->no_overtaking, "never overtake on the controller's own initiative");
  cmd->add_flag("--no-keep-right", a->no_keep_right, "do not return to the right after overtaking");
  cmd->add_option("--pp-lookahead", a->pp_lookahead, "pure pursuit look-ahead [s of travel]")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--corridor-ahead", a->corridor_ahead,
                  "how far beyond the end of its current edge the controller's corridor reaches along the route [m]; built anew for the next "
                  "stretch when half of it is left")
      ->check(CLI::Range(500.0, 1e7))->capture_default_str();
  cmd->add_flag("--no-plots", a->no_plots, "do not draw the PNG plots (scripts/plot_run.py)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_flag("--gui", a->gui, "run in a sumo-gui window in real time (quits at the end; see `ccpilot replay`)");
  cmd->footer(
      "ccpilot.json (optional, in the scenario directory beside its .sumocfg): a JSON object with\n"
      "  \"sumocfg\"      the .sumocfg to run, relative to the directory (needed when it holds several)\n"
      "  \"ego\"          the ego vehicle's id (default \"ego\"; --ego overrides it)\n"
      "  \"end\"          simulation end time [s] (default: the .sumocfg's <end>, else until the ego\n"
      "                 arrives; --end overrides it)\n"
      "  \"description\"  free text, ignored\n"
      "e.g. {\"sumocfg\": \"my.sumocfg\", \"ego\": \"car7\", \"end\": 90, \"description\": \"merge\"}");
  cmd->callback([a, &run] {
    std::vector<control::CommandedChange> commands;
    for (const auto& text : a->lane_changes) commands.push_back(parseLaneChange(text));
    std::vector<std::string> sumo_args;
    for (const auto& text : a->sumo_options) {
      try {
        const auto more = sumo::sumoOptionArgs(text);
        sumo_args.insert(sumo_args.end(), more.begin(), more.end());
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--sumo-opt", e.what());
      }
    }
    const std::vector<std::string> egos = a->ego.empty() ? std::vector<std::string>{} : idList(a->ego);
    run = [a, commands, sumo_args, egos] {
      if (a->gui) {
        try {
          sumo::screenSize();
        } catch (const sumo::NoDisplayError& e) {
          std::cerr << "ccpilot run: --gui: " << e.what() << "; run headless and replay with\n"
                       "  xvfb-run -a -s \"-screen 0 1280x800x24\" ccpilot replay OUTDIR --video FILE.mp4\n";
          return kExitUsage;
        }
      }
      sumo::Scenario scenario;
      try {
        scenario = sumo::loadScenario(resolveScenario(a->scenario));
      } catch (const std::exception& e) {
        std::cerr << "ccpilot run: " << e.what() << "\n";
        return kExitUsage;
      }
      sumo::RunOptions o;
      o.driver = a->controller == "dcc" ? sumo::EgoDriver::dcc
                 : a->controller == "pp" ? sumo::EgoDriver::pure_pursuit
                                         : sumo::EgoDriver::sumo;
      o.sumo_lane_change = a->sumo_lc == "instant" ? sumo::SumoLaneChange::instant
                           : a->sumo_lc == "duration" ? sumo::SumoLaneChange::duration
                                                      : sumo::SumoLaneChange::sl2015;
      if (egos.size() > 1) o.fleet_ids = egos;
      else o.ego_id = a->ego;
      o.fleet_vtype = a->ego_type;
      o.fleet_share = a->ego_share;
      o.end_time = a->end;
      o.out_dir = a->out;
      o.seed = a->seed;
      o.progress = !a->quiet;
      o.gui = a->gui;
      o.commands = commands;
      o.extra_sumo_args = sumo_args;
      o.corridor_ahead_m = a->corridor_ahead;
      o.params.overtaking = !a->no_overtaking;
      o.params.keep_right = !a->no_keep_right;
      o.params.comfort.lateral_jerk_max = a->j_lat;
      o.params.comfort.lateral_acceleration_max = a->a_lat;
      o.params.pure_pursuit_lookahead_time = a->pp_lookahead;
      const sumo::RunResult r = sumo::runScenario(scenario, o);
      if (!r.ok) {
        std::cerr << "ccpilot run: error: " << r.message << "\n  partial outputs in " << r.out_dir.string() << "/\n";
        return kExitFailure;
      }
      if (o.fleet()) {
        printFleet(scenario.name, r);
        return kExitOk;
      }
      const auto& s = r.summary;
      const auto figure = [&](const char* frame, const char* key) { return s[frame][key].get<double>(); };
      // The controller's own count where it drove, then what SUMO's fcd shows
      // (on urban nets the fcd can show changes where a turn's lanes cross the reference).
      std::ostringstream changes;
      changes << std::setprecision(3) << "  lane changes ";
      if (s.contains("lane_changes_started"))
        changes << s["lane_changes_completed"].get<int>() << "/" << s["lane_changes_started"].get<int>()
                << " completed by the controller, ";
      changes << s["lane_changes"].size() << " in SUMO's fcd";
      const char* separator = " (";
      for (const auto& lc : s["lane_changes"]) changes << std::exchange(separator, ", ") << lc["duration_s"].get<double>() << " s";
      if (!s["lane_changes"].empty()) changes << ")";
      std::cout << std::setprecision(3) << "ccpilot run " << scenario.name << " ("
                << s["controller"].get<std::string>() << "): " << r.message << "\n"
                << changes.str() << ", overtakes " << s["fcd"].value("overtakes_completed", 0)
                << ", collisions " << s["collisions"] << ", footprint overlaps " << s["footprint_overlaps"] << "\n"
                << "  from SUMO's fcd: peak |a_lat| " << figure("road_frame", "peak_abs_a_lat")
                << " m/s^2 (road frame), peak 0.5 s avg |j_lat| " << figure("vehicle_frame", "peak_avg_j_lat_0_5s")
                << " m/s^3, peak |j_lat| " << figure("vehicle_frame", "peak_abs_j_lat") << " m/s^3 (vehicle frame)\n"
                << "  real-time factor " << std::lround(s["real_time_factor"].get<double>()) << "\n"
                << wallTimeBreakdown(s) << "outputs: " << r.out_dir.string()
                << "/ (fcd.xml, collisions.xml, ego.csv, summary.json, lanes.json, plans.jsonl, series.csv; see the README's Outputs)\n";
      if (!a->no_plots) {
        try {  // a plot that fails is a warning: the run itself succeeded
          for (const auto& png : sumo::plotRun(r.out_dir, shippedScriptsDir()))
            std::cout << "plot: " << png.string() << "\n";
        } catch (const std::exception& e) {
          std::cerr << "ccpilot run: warning: no plots: " << e.what() << "\n";
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace ccpilot::app
