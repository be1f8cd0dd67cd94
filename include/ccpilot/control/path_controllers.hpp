#pragma once
// Path-following control laws over plain structs (paper §2.3), and the closed
// loop that runs one of them on the exact kinematic simulator.
//
// Both controllers take their target the same way: the reference configuration
// at arc length s + LA, s being the vehicle's projection onto the reference.
//   DCC:  plan the whole shortest DCC path from the vehicle (with its curvature)
//         to the target (with the reference heading and curvature there) and
//         drive its first v·T metres; κ stays continuous and every clothoid
//         keeps σmin ≤ |σ| ≤ σmax. With DccTarget::loop_free the target is
//         moved farther along the reference until that path turns no full loop.
//   Pure pursuit: κ = 2 sin α / d toward the target (d its distance), clipped
//         to κmax, held for the period; κ jumps at every period boundary.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ccpilot/control/reference_path.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::control {

enum class ControllerKind { dcc, pure_pursuit };
/// "dcc" or "pp".
std::string_view toString(ControllerKind kind);
/// Inverse of toString; nullopt for any other name.
std::optional<ControllerKind> controllerKindFromString(std::string_view name);

/// Which DCC path the controller drives (the paper, §2.3, picks "a target
/// configuration ... at least separated a given LA ... satisfying specific
/// application conditions (in order to discard multiple solutions)").
enum class DccTarget {
  shortest,   ///< the shortest DCC path to the target at s + LA
  loop_free,  ///< the same, with the target moved on by kStretchStep until that path is loop-free
};
/// "shortest" or "loop-free".
std::string_view toString(DccTarget target);
/// Inverse of toString; nullopt for any other name.
std::optional<DccTarget> dccTargetFromString(std::string_view name);

/// DccTarget::loop_free moves the target along the reference this far at a time
/// and at most kMaxStretch beyond LA (then drives the shortest path to s + LA).
inline constexpr double kStretchStep = 0.1;  // [m]
inline constexpr double kMaxStretch = 10.0;  // [m]

/// A path is loop-free when its net heading change ∫κ ds equals the change from
/// its start heading to its end heading wrapped to (−π, π]: it does not wind a
/// full turn the other way round (the shortest DCC into a corner with LA < 2D
/// turns −270° for a +90° corner).
bool isLoopFree(const geometry::Path& path);

struct ControllerSettings {
  ControllerKind kind = ControllerKind::dcc;
  DccTarget target = DccTarget::shortest;  ///< DCC only
  double speed_mps = 1.0;    ///< constant, as in the paper
  double lookahead_m = 1.5;  ///< LA, measured along the reference
  double period_s = 0.1;     ///< control period T
  geometry::CurvatureBounds bounds;
  geometry::ClothoidAlphas alphas;
};

/// Throws std::invalid_argument naming the first bad field and its value.
void validate(const ControllerSettings& settings);

/// How a period's command came about.
/// DCC falls back in this order when the planner finds no path to the target.
enum class CommandSource {
  planned,         ///< DCC path to the look-ahead target
  previous_plan,   ///< the rest of the last DCC plan (a valid path toward a target at most v·T behind)
  farther_target,  ///< no previous plan left either: DCC path to the target at 2·LA
  unwind,          ///< none of these: κ driven toward 0 at σmax (continuous, within bounds)
  pure_pursuit,    ///< the pure-pursuit arc
};
std::string_view toString(CommandSource source);

/// A period's command: a path from the vehicle's pose, to be driven for one period.
struct Command {
  geometry::Path path;
  CommandSource source = CommandSource::planned;
  std::string note;  ///< why a fallback was taken (the planner's message); empty otherwise
  /// Arc length from the vehicle's progress to the target planned to (LA unless
  /// stretched or a fallback's 2·LA; 0 for the previous plan and the unwind).
  double target_distance_m = 0.0;
};

/// The target at arc length s + distance: reference configuration with its
/// curvature clipped to ±kappa_max (the vehicle cannot follow more).
geometry::Configuration lookaheadTarget(const ReferencePath& reference, double s, double distance,
                                        double kappa_max);

/// DCC controller (paper §2.3) for a vehicle at q with progress s along the
/// reference, to the target settings.target picks. `previous_rest` is what is
/// left of the last period's plan from q (empty if none), the first fallback.
/// Throws std::runtime_error if the planner reports an error (a bug, not a result).
Command dccCommand(const geometry::Configuration& q, const ReferencePath& reference, double s,
                   const ControllerSettings& settings, const geometry::Path& previous_rest = {});

/// The last DCC fallback: κ unwound toward 0 at σmax, then straight, for one
/// period's distance v·T (continuous and within the bounds).
geometry::Path unwindPath(const geometry::Configuration& q, const ControllerSettings& settings);

/// Pure-pursuit baseline for a vehicle at q projected at arc length s.
Command purePursuitCommand(const geometry::Configuration& q, const ReferencePath& reference, double s,
                           const ControllerSettings& settings);

/// The command of settings.kind (previous_rest: see dccCommand).
Command controllerCommand(const geometry::Configuration& q, const ReferencePath& reference, double s,
                          const ControllerSettings& settings, const geometry::Path& previous_rest = {});

/// Half-width of the arc-length window searched around the vehicle's progress
/// when it is re-projected each period: LA plus 1 m covers the projection
/// jumping across a corner's bisector and stays well below a lap, so a loop is
/// never confused with the next.
double trackingWindow(const ControllerSettings& settings);

/// One control period as executed.
struct ExecutedStep {
  double t_s = 0.0;               ///< period start
  geometry::Configuration state;  ///< at the period start, before the command (κ: left limit)
  /// Arc length the target is measured from: the vehicle's projection, searched
  /// only ahead of the previous one, so progress never goes back (a vehicle
  /// looping outside a corner is not sent back along the edge it came from).
  double progress_s = 0.0;
  /// Nearest point of the reference within trackingWindow of the progress, on
  /// either side: its cross_track is the vehicle's distance to the reference.
  ReferenceProjection nearest;
  geometry::Path driven;  ///< what the vehicle drove; starts with the commanded κ
  CommandSource source = CommandSource::planned;
  std::string note;
  double target_distance_m = 0.0;  ///< Command::target_distance_m
  /// |κ commanded − κ of the state|: 0 for DCC, the jump for pure pursuit [1/m].
  double kappa_jump() const { return std::abs(driven.start().kappa - state.kappa); }
};

struct ClosedLoopRun {
  std::vector<ExecutedStep> steps;
  double final_t_s = 0.0;
  geometry::Configuration final_state;
  double final_progress_s = 0.0;
  ReferenceProjection final_nearest;
  bool reached_end = false;  ///< the progress reached the reference's end before the time limit
};

/// Runs the controller from `start` until the vehicle's progress reaches the
/// end of the reference or max_duration_s has passed. The first projection is
/// over the whole reference, the later ones within trackingWindow of the progress.
ClosedLoopRun runClosedLoop(const ReferencePath& reference, const geometry::Configuration& start,
                            const ControllerSettings& settings, double max_duration_s);

}  // namespace ccpilot::control
