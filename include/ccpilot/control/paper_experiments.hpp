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

/// The paper's bounds (from its line case; it states none for the square):
/// κmax = 1 1/m, σ in [0.1, 1] 1/m².
inline constexpr geometry::CurvatureBounds kPaperBounds{1.0, 0.1, 1.0};

/// What the square and look-ahead cases may vary: the DCC's bounds and target
/// choice (pure pursuit takes κmax only). The line and way-point cases keep the paper's.
struct PaperSetup {
  geometry::CurvatureBounds bounds = kPaperBounds;
  DccTarget target = DccTarget::shortest;
};

/// The 6 m square of fig. 7, counter-clockwise from the origin, twice round:
/// its four corners twice, then the origin again.
std::vector<Point2> paperSquareTwoLaps();
/// The paper's controller (§3) at the given speed and look-ahead: the setup's
/// bounds (default the paper's) and target choice, the sharpest clothoids (all
/// α = 1), T = 0.1 s; the line case varies σmax from the paper's. Not
/// validated (see validate()).
ControllerSettings paperSettings(ControllerKind kind, double speed_mps, double lookahead_m,
                                 const PaperSetup& setup = {});

/// Every run of a case (the paper's grid; see REPORT.md for the parameters),
/// square and lookahead with the setup's bounds and target choice.
/// Throws std::invalid_argument for a setup other than the paper's on line or way-points.
std::vector<PaperRun> paperRuns(PaperCase which, const PaperSetup& setup = {});
/// One run of a case (not lookahead) with the case's reference, start and
/// bounds (the square's from `setup`) and the given controller; speed and
/// look-ahead default to the case's (1 m/s; LA 10 m on the line, 3 m through
/// the way-points, 1.5 m on the square).
/// Throws std::invalid_argument naming a bad value.
PaperRun paperRun(PaperCase which, ControllerKind kind, std::optional<double> speed_mps = std::nullopt,
                  std::optional<double> lookahead_m = std::nullopt, const PaperSetup& setup = {});

/// Extent D of a 90° DCC turn between two lines at these bounds with σ = σmax
/// (clothoid, arc, clothoid): how far before and beside the corner it starts
/// and ends. The shortest DCC into a square's corner loops unless LA ≥ 2D.
double quarterTurnExtent(const geometry::CurvatureBounds& bounds);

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
  /// DccTarget::loop_free: periods whose target was moved beyond LA, and the farthest target [m].
  std::size_t stretched_steps = 0;
  double max_target_distance_m = 0.0;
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

/// One run straight into `dir` (its files and plots).
void runSinglePaperRun(const PaperRun& run, const std::filesystem::path& dir, const PlotTool& plot,
                       std::ostream& log);
/// Runs one case into `dir` with the setup (square and lookahead; see
/// paperRuns): each run in a sub-directory, a runs.csv table of the figures,
/// per-run plots and the case's overview figures. Progress goes to `log`.
void runPaperCase(PaperCase which, const PaperSetup& setup, const std::filesystem::path& dir, const PlotTool& plot,
                  std::ostream& log);

/// The bounds study's grid: every κmax × σmax cell (σmin fixed) is run on the
/// paper's square grid (v × LA) and look-ahead sweep with the target choice.
struct BoundsGrid {
  std::vector<double> kappa_max{0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0};              // [1/m]
  std::vector<double> sigma_max{0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0};      // [1/m²]
  double sigma_min = kPaperBounds.sigma_min;                                       // [1/m²]
  DccTarget target = DccTarget::shortest;
};
/// Throws std::invalid_argument naming the bad value (empty, not > 0, σmax < σmin, repeated).
void validate(const BoundsGrid& grid);

/// One claim about the square and its verdict on one set of runs.
struct ClaimVerdict {
  std::string statement;
  bool holds = false;
  std::string evidence;
  std::string key;  ///< short name: a column of bounds.csv
};

/// One cell of the bounds study.
struct BoundsCell {
  geometry::CurvatureBounds bounds;
  double turn_extent_m = 0.0;        ///< quarterTurnExtent
  std::vector<ClaimVerdict> claims;  ///< the square claims, in the same order in every cell
  /// Per look-ahead of the square grid: whether the per-run claims hold at every v.
  struct AtLookahead {
    double lookahead_m = 0.0;
    bool over_damped = false, overshoot_vs_pp = false, settling_vs_pp = false;
  };
  std::vector<AtLookahead> by_lookahead;
  double worst_dcc_overshoot_m = 0.0, worst_pp_overshoot_m = 0.0;
  std::size_t dcc_fallback_steps = 0;
  bool allHold() const;
};

struct BoundsStudy {
  BoundsGrid grid;
  std::vector<BoundsCell> cells;  ///< κmax-major, in the grid's order
  /// The cells where every square claim holds and no other such cell has both
  /// bounds at most its own (the smallest bounds for the claims), κmax ascending.
  std::vector<std::size_t> smallest_holding;
  /// The cell the figures are redrawn at: of smallest_holding the one with the
  /// largest turn extent (the least agile vehicle); without any, the cell with
  /// the most claims holding (ties: largest extent).
  std::size_t chosen = 0;
};

/// Runs the study (no per-run files) into `dir`: bounds.csv (one row per cell:
/// bounds, D, each claim's verdict, worst overshoots), runs.csv (every run's
/// figures), claims.png (a heat map per claim over κmax × σmax), extent.png
/// (the per-run claims at each 2D and LA of the square grid) and BOUNDS.md
/// (the tables and the smallest bounds). Throws std::invalid_argument for a bad grid.
BoundsStudy runBoundsStudy(const BoundsGrid& grid, const std::filesystem::path& dir, const PlotTool& plot,
                           std::ostream& log);

/// Every case, each in dir/<case>; the bounds study in dir/bounds (the grid's
/// target choice) and dir/bounds_<other target>; the square and sweep again
/// with the other target choice and at the study's chosen bounds; and
/// dir/REPORT.md with the claims' verdicts. `setup` applies to the square and
/// look-ahead cases (default the paper's).
void runAllPaperCases(const std::filesystem::path& dir, const PlotTool& plot, std::ostream& log,
                      const PaperSetup& setup = {}, const BoundsGrid& grid = {});

}  // namespace ccpilot::control
