#pragma once
// `ccpilot compare`: one scenario driven by each controller, each run in its own
// process, and the table of what SUMO executed. Also the per-run figures and
// plots that `test` and `sweep` share.
//
// Every figure comes from the run's summary.json, i.e. from SUMO's fcd through
// the one metrics module (control/comfort_metrics.hpp for comfort,
// control/manoeuvre_metrics.hpp for lane changes, overtakes, gaps); lateral
// comfort is in the road frame (derivatives of the offset from the lane centre).
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ccpilot::sumo {

/// Controller names of compare/test/sweep and the `ccpilot run` options they stand for:
/// dcc, pp, sumo-instant (LC2013), sumo-duration (LC2013, --lanechange.duration 3),
/// sumo-sl2015 (SL2015, --lateral-resolution 0.8).
const std::vector<std::string>& knownControllers();
/// Throws std::invalid_argument naming the controller and listing the known ones.
std::vector<std::string> controllerRunArgs(const std::string& controller);

/// A SUMO option "NAME=VALUE" (`run --sumo-opt`) as SUMO's arguments {"--NAME", "VALUE"}.
/// Throws std::invalid_argument when there is no '=', NAME is empty, starts with
/// '-' or holds white space, or VALUE is empty; whether SUMO knows NAME and
/// takes VALUE, SUMO says when it starts.
std::vector<std::string> sumoOptionArgs(const std::string& name_equals_value);

/// A single-ego run's summary (road_frame, lane_changes, fcd) or a fleet run's
/// (`run --ego A,B`, `--ego-type`, `--ego-share`: summary "fleet").
enum class RunKind { single_ego, fleet };

/// A fleet run's figures, from summary "fleet" ("statistics" per vehicle, "traffic"
/// per vehicle-step). A figure over no vehicle (e.g. share 0: none controlled) is empty.
struct FleetFigures {
  int controlled = 0;  ///< vehicles selected (driven by ccpilot, or by SUMO with --controller sumo)
  int dropped = 0;     ///< controlled vehicles taken off (teleported, removed)
  /// Over the controlled vehicles' peaks of the 0.5 s average |j_lat| [m/s³].
  std::optional<double> peak_avg_j_lat_mean, peak_avg_j_lat_p95, peak_avg_j_lat_max;
  std::optional<double> peak_abs_a_lat_max;  ///< largest controlled peak |a_lat| [m/s²]
  struct Traffic {
    std::optional<double> mean_speed_mps, lane_changes_per_km_h, throughput_veh_per_h;
  };
  Traffic controlled_traffic, uncontrolled_traffic;
};

/// What one run achieved, read from its summary.json.
struct RunFigures {
  bool ok = false;
  std::string status;   ///< summary "status", or "missing" without a summary
  std::string message;
  std::optional<RunKind> kind;  ///< from the summary, failed runs too; none without a summary
  // Single-ego figures:
  double peak_abs_a_lat = 0.0;       ///< [m/s²]
  double peak_abs_j_lat = 0.0;       ///< [m/s³]
  double peak_avg_j_lat = 0.0;       ///< peak of the 0.5 s moving average of |j_lat| [m/s³]
  double rms_j_lat = 0.0;            ///< [m/s³]
  std::vector<double> lane_change_s; ///< duration of each lane change [s]
  int overtakes = 0;                 ///< completed overtakes
  std::optional<double> overtake_s;  ///< duration of the first completed overtake [s]
  std::optional<double> min_gap_m, min_ttc_s;
  FleetFigures fleet;  ///< a fleet run's figures (kind fleet and ok)
  // Both kinds:
  int collisions = 0, footprint_overlaps = 0;
};

/// Throws std::runtime_error naming the missing or mistyped summary entry.
RunFigures runFigures(const nlohmann::json& summary);
/// Reads run_dir/summary.json; a missing or unreadable one gives status "missing".
RunFigures readRunFigures(const std::filesystem::path& run_dir);

/// The kind of a table's runs (those without a summary have none; single_ego when
/// none has one). Throws std::runtime_error naming a run of each kind when they mix:
/// a table's columns are one kind's. `label(i)` names runs[i].
RunKind tableKind(const std::vector<RunFigures>& runs, const std::function<std::string(std::size_t)>& label);

/// CSV columns shared by comparison.csv and sweep.csv (after their own leading columns).
std::string figuresCsvHeader(RunKind kind);
/// A run's cells under figuresCsvHeader(kind): a failed run's status and empty cells.
std::string figuresCsvCells(const RunFigures& figures, RunKind kind);
/// A figure for tables: 3 significant digits, no exponent.
std::string formatFigure(double value);

struct ComparisonRow {
  std::string controller;
  RunFigures figures;
};

/// Markdown table, one row per controller, then the ratios of every other
/// controller's peak 0.5 s average |j_lat| to DCC's (when dcc is among them; of
/// fleet runs, the 95th percentile over the controlled vehicles). Single-ego or
/// fleet columns by tableKind (which throws on a mix).
std::string comparisonMarkdown(const std::string& scenario, const std::vector<ComparisonRow>& rows);
void writeComparisonCsv(const std::filesystem::path& file, const std::vector<ComparisonRow>& rows);

struct CompareOptions {
  std::filesystem::path scenario;
  std::filesystem::path out_dir;
  std::vector<std::string> controllers = knownControllers();
  int jobs = 2;
  std::filesystem::path executable;   ///< the ccpilot binary to start
  std::filesystem::path scripts_dir;  ///< holds plot_run.py and plot_compare.py
  std::vector<std::string> run_args;  ///< passed to every run (e.g. --end 20)
  /// Receives the progress line (`ccpilot compare`: stdout, so it stands before
  /// the table however stdout and stderr are captured); none when null.
  std::ostream* progress = nullptr;
};

struct Comparison {
  std::vector<ComparisonRow> rows;
  RunKind kind = RunKind::single_ego;  ///< the runs' (tableKind)
  std::filesystem::path csv, markdown;
  std::vector<std::filesystem::path> plots;  ///< overlay PNGs
  std::string plot_warning;                  ///< non-empty when plotting failed
  bool all_ok() const;
};

/// Runs the scenario once per controller into out_dir/<controller>/ (full `run`
/// outputs with their PNGs, run.log), then writes comparison.csv, comparison.md
/// and the overlay plots. Throws std::invalid_argument on an unknown controller,
/// a repeated one or jobs < 1; a failed run is a row with its status, not a throw.
Comparison compareControllers(const CompareOptions& options);

/// Draws a finished run's PNGs (scripts/plot_run.py: ego path over the lanes,
/// lateral offset / a_lat / j_lat against time) and returns their paths.
/// Throws std::runtime_error with the script's complaint when it fails.
std::vector<std::filesystem::path> plotRun(const std::filesystem::path& run_dir,
                                           const std::filesystem::path& scripts_dir);

}  // namespace ccpilot::sumo
