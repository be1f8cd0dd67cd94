#pragma once
// The experiments of Girbés, Armesto, Tornero (IFAC 2011) §3, reproduced with the
// exact kinematic simulator: line following (fig. 6), way-points (fig. 5a), the
// 6 m square (fig. 7) and its look-ahead sweep (fig. 8). Each run writes
// trajectory.csv, reference.csv and summary.json; the plots are drawn by an
// external matplotlib script from those files; `all` also writes REPORT.md.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "ccpilot/control/path_controllers.hpp"
#include "ccpilot/control/reference_path.hpp"

namespace ccpilot::control {

enum class PaperCase { line, waypoints, square, lookahead };
std::string_view toString(PaperCase which);
/// Inverse of toString; nullopt for any other name.
std::optional<PaperCase> paperCaseFromString(std::string_view name);

/// One closed-loop run of an experiment.
struct PaperRun {
  PaperCase which = PaperCase::square;
  std::string name;   ///< directory name inside the case's directory
  std::string label;  ///< legend entry
  ControllerSettings settings;
  std::vector<Point2> reference_points;
  geometry::Configuration start;
  double max_duration_s = 0.0;
};

/// The 6 m square of fig. 7, counter-clockwise from the origin, twice round:
/// its four corners twice, then the origin again.
std::vector<Point2> paperSquareTwoLaps();
/// The paper's controller (§3) at the given speed and look-ahead: κmax = 1 1/m,
/// σ in [0.1, 1] 1/m², the sharpest clothoids (all α = 1), T = 0.1 s; the line
/// case varies σmax from there. Not validated (see validate()).
ControllerSettings paperSettings(ControllerKind kind, double speed_mps, double lookahead_m);

/// Every run of a case (the paper's grid; see REPORT.md for the parameters).
std::vector<PaperRun> paperRuns(PaperCase which);
/// One run of a case (not lookahead) with the case's reference, start and
/// bounds and the given controller; speed and look-ahead default to the case's
/// (1 m/s; LA 10 m on the line, 3 m through the way-points, 1.5 m on the square).
/// Throws std::invalid_argument naming a bad value.
PaperRun paperRun(PaperCase which, ControllerKind kind, std::optional<double> speed_mps = std::nullopt,
                  std::optional<double> lookahead_m = std::nullopt);

/// |cross-track| below this counts as settled on the reference.
inline constexpr double kSettlingTolerance = 0.05;  // [m]

/// The figures of one run.
///  - overshoot: the largest distance right of the reference (outside the
///    counter-clockwise square; past the line for the line case).
///  - settling: the vehicle's progress is cut into windows, one from the start
///    and one from each corner it passes, each ending where the look-ahead
///    target reaches the next corner (next corner − LA; the run's end for the
///    last): after that the controller is already reacting to the next edge.
///    A window's settling distance is the arc length driven from its start
///    until |cross-track| stays below kSettlingTolerance to the window's end;
///    none if it is still above at the end.
///  - half-turn distance: the arc length driven until the heading error (to the
///    reference heading at the nearest point) is first at most half its
///    initial value, the turn's rise time in distance; none if the run starts
///    aligned (error below 1e-9 rad) or never halves it (the line case's figure).
struct RunMetrics {
  double overshoot_m = 0.0;
  std::vector<std::optional<double>> settling_by_window_m;
  /// The largest over the windows; none if some window never settles.
  std::optional<double> settling_distance_m;
  std::optional<double> half_turn_distance_m;
  double max_abs_kappa = 0.0;   ///< over every driven segment [1/m]
  double max_abs_sigma = 0.0;   ///< over every driven clothoid [1/m²]; 0 for pure pursuit's arcs
  double max_kappa_jump = 0.0;  ///< largest curvature discontinuity at a period boundary [1/m]
  double path_length_m = 0.0;   ///< driven
  double final_cross_track_m = 0.0;
  bool reached_end = false;
  std::size_t planned_steps = 0, previous_plan_steps = 0, farther_target_steps = 0, unwind_steps = 0,
              pure_pursuit_steps = 0;
  /// Periods on which DCC had no path to its target (any fallback).
  std::size_t fallback_steps() const { return previous_plan_steps + farther_target_steps + unwind_steps; }
};

RunMetrics measureRun(const ClosedLoopRun& run, const ReferencePath& reference, const ControllerSettings& settings);

/// Simulates a run, writes its files into `dir` (created) and returns its figures.
/// trajectory.csv: t,x,y,theta,kappa,sigma,v,cross_track, one row per period
/// start (κ and σ as commanded from t on); reference.csv: x,y of the polyline;
/// summary.json: the figures, the fallback log and the parameters.
RunMetrics writeRun(const PaperRun& run, const std::filesystem::path& dir);

/// The external plotting tool: `python script manifest.json`.
struct PlotTool {
  std::filesystem::path python;
  std::filesystem::path script;
};

/// Runs one case into `dir`: each run in a sub-directory, a runs.csv table of
/// the figures, per-run plots and the case's overview figures. Progress goes to `log`.
void runPaperCase(PaperCase which, const std::filesystem::path& dir, const PlotTool& plot, std::ostream& log);
/// One run straight into `dir` (its files and plots).
void runSinglePaperRun(const PaperRun& run, const std::filesystem::path& dir, const PlotTool& plot,
                       std::ostream& log);
/// Every case, each in dir/<case>, and dir/REPORT.md with the claims' verdicts.
void runAllPaperCases(const std::filesystem::path& dir, const PlotTool& plot, std::ostream& log);

}  // namespace ccpilot::control
