#pragma once
// Lane keeping, lane changes and overtaking along a route corridor: decides
// the manoeuvre (mandatory changes where the ego's lane ends, overtaking,
// keeping right, commanded changes), plans DCC paths to the target lane's
// smoothed centreline and advances the ego by the exact kinematics (eq. 1).
// No SUMO here: the SUMO adapter feeds it the corridor and the traffic and
// places the ego where it says.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ccpilot/control/corridor.hpp"
#include "ccpilot/control/speed_bounds.hpp"
#include "ccpilot/geometry/path.hpp"

namespace ccpilot::control {

/// Another vehicle, or a standing obstacle (a red signal's stop line), in
/// road coordinates (front bumper).
struct TrafficVehicle {
  std::string_view id;  ///< valid for the step it is given in
  double s = 0.0, lateral = 0.0, speed = 0.0, length = 5.0, width = 1.8;
};

enum class LateralController { dcc, pure_pursuit };

struct HighwayParams {
  LateralController lateral = LateralController::dcc;
  ComfortLimits comfort;
  double ego_length = 5.0, ego_width = 1.8;  ///< [m]
  double max_speed = 36.0;                   ///< the ego's own limit (vType maxSpeed) [m/s]
  /// The vehicle's own speed factor (SUMO's speedFactor, drawn from speedDev):
  /// its desired speed is the lane limit times it, as for SUMO's drivers.
  double speed_factor = 1.0;
  // Longitudinal: IDM (Treiber et al. 2000) with a jerk limit.
  double max_acceleration = 1.5;       ///< [m/s²]
  double comfortable_deceleration = 2.0;  ///< [m/s²]
  double emergency_deceleration = 7.0;    ///< [m/s²]
  double time_headway = 1.5;           ///< [s]
  double standstill_gap = 2.0;         ///< [m]
  double longitudinal_jerk_max = 2.5;  ///< [m/s³] (ISO 15622)
  // Lane changes.
  bool overtaking = true;
  bool keep_right = true;
  double lane_change_sharpness_fraction = 0.9;  ///< planned σ as a fraction of σmax(v)
  double safe_time_gap = 1.0;                   ///< accepted gap, lead and lag [s]
  double min_gap = 5.0;                         ///< [m]
  double min_ttc = 4.0;                         ///< [s]
  double keep_lane_target_time = 3.0;           ///< lane-keeping target distance [s of travel]
  double pure_pursuit_lookahead_time = 2.0;     ///< pure pursuit look-ahead [s of travel]
  double command_timeout = 30.0;                ///< a commanded change waits this long for a gap [s]
};

/// A lane change asked for at a time (scenario tests): +1 left, −1 right.
struct CommandedChange {
  double time = 0.0;
  int direction = 0;
};

/// What became of a commanded change: "done" (the change started), "refused"
/// (no lane that way) or "timed_out" (no safe gap within the timeout, or none
/// before the run ended), with why.
struct CommandOutcome {
  CommandedChange command;
  std::string status;
  std::string why;
  double decided_at = 0.0;  ///< [s]
};

/// "left" for direction +1, "right" for −1.
std::string sideName(int direction);
/// Why a commanded change toward `direction` from `lane` (a net lane id) is refused.
std::string noLaneThatWay(int direction, const std::string& lane);

/// What the controller did in one step.
struct ControlStep {
  geometry::Configuration q;      ///< pose after the step
  double speed = 0.0;             ///< [m/s]
  double acceleration = 0.0;      ///< [m/s²]
  double sigma = 0.0;             ///< mean sharpness over the step, Δκ/Δs [1/m²]
  std::string manoeuvre;          ///< keep | change_left | change_right | abort
  std::string planner_status;     ///< ok | kept_plan | fallback | pure_pursuit
  double plan_time_us = 0.0;
  int lane = -1;                  ///< SUMO lane index holding the front bumper (−1 off lanes)
  std::string lane_id;            ///< the net lane holding it (empty off lanes)
  int target_lane = -1;           ///< SUMO lane index of the manoeuvre's target
  bool mandatory = false;         ///< the manoeuvre is a change the route requires
  double lateral_offset = 0.0;    ///< from the target lane's centre, + left [m]
  double min_gap = 0.0;           ///< smallest gap to a vehicle in the ego's path [m]
  double min_ttc = 0.0;           ///< smallest time-to-collision this step [s] (inf if none)
  geometry::Path plan;            ///< the path the step was taken on (DCC), for replay
};

/// Counters a run summary reports.
struct ManoeuvreCounts {
  int lane_changes_started = 0, lane_changes_completed = 0, lane_changes_aborted = 0;
  int overtakes_completed = 0;
  int mandatory_changes_started = 0;
};

/// A change the route required (the ego's lane ends), when it began and how
/// much of the ending lane was left then.
struct MandatoryChange {
  double t = 0.0;          ///< [s]
  std::string from_lane;   ///< net lane id
  double lane_left_m = 0.0;
};

class HighwayController {
 public:
  HighwayController(std::shared_ptr<const Corridor> corridor, HighwayParams params,
                    std::vector<CommandedChange> commands);

  /// Sets the ego's state before the first step.
  void reset(const geometry::Configuration& q, double speed);
  /// Goes on on another corridor over the same roads (the next stretch of a
  /// long route, a new route after rerouting): the ego's pose, speed, plan
  /// and manoeuvre carry over, its lanes taken to the new corridor's lanes
  /// under the same points.
  void setCorridor(std::shared_ptr<const Corridor> corridor);
  /// Where the ego must stop this step, if anywhere (a red signal's stop line,
  /// reference s [m]); a lane's end it knows itself.
  void setStopLine(std::optional<double> s) { stop_line_s_ = s; }
  /// Advances the ego by dt seconds of simulated time t → t + dt.
  ControlStep step(double t, double dt, const std::vector<TrafficVehicle>& traffic);

  const ManoeuvreCounts& counts() const { return counts_; }
  /// Commands decided so far, in the order they were decided.
  const std::vector<CommandOutcome>& commandOutcomes() const { return outcomes_; }
  /// Marks every command still waiting at time t (the run's end) as timed out.
  void expirePendingCommands(double t);
  const Corridor& corridor() const { return *corridor_; }
  const std::vector<MandatoryChange>& mandatoryChanges() const { return mandatory_; }
  /// Road coordinates of the ego now, its pose and speed.
  CurveProjection position() const { return here_; }
  const geometry::Configuration& state() const { return q_; }
  double speed() const { return speed_; }

 private:
  struct Manoeuvre {
    enum class Kind { keep, change, abort } kind = Kind::keep;
    std::size_t from = 0, to = 0;  // corridor lanes
    double target_s = 0.0;         // fixed end point along the reference [m]
    geometry::Configuration target;
    double base_kappa = 0.0;        // lane curvature the line-free profile is planned about [1/m]
    double design_speed = 0.0;      // the highest speed the manoeuvre is designed to reach [m/s]
    double sigma_hint = 0.0;
    double sharpness_factor = 1.0;  // > 1 where lane keeping had to relax σmax(v)
    geometry::Path plan;
    bool overtake = false, return_after_overtake = false, mandatory = false;
    std::string overtaken;
  };

  double longitudinalAcceleration(double s, double lateral, double dt,
                                  const std::vector<TrafficVehicle>& traffic) const;
  /// The speed that lines the ego up with the nearest gap it could merge into
  /// on `lane`, or nullopt with nobody there.
  std::optional<double> gapAlignedSpeed(std::size_t lane, double s, const std::vector<TrafficVehicle>& traffic) const;
  /// Whether the current plan takes the ego laterally clear of v before it reaches v.
  bool movesClearBeforeReaching(const TrafficVehicle& v) const;
  /// nullopt unless a change from lane `from` to `lane` starting at s is safe
  /// over `duration`; else the speed the ego is predicted to reach by its
  /// end, to design it for.
  std::optional<double> laneChangeSpeed(std::size_t from, std::size_t lane, double s, double duration,
                                        const std::vector<TrafficVehicle>& traffic) const;
  void decide(double t, double s, double lateral, const std::vector<TrafficVehicle>& traffic);
  /// A change the route requires now (the ego's lane ends soon): tries it and
  /// returns true while one is due, so nothing else is started.
  bool mandatoryChange(double t, double s, const std::vector<TrafficVehicle>& traffic);
  bool startChange(std::size_t to, double design_speed, bool overtake, bool return_after_overtake,
                   const std::string& overtaken);
  /// Plans from the ego to target, within the bounds for driving it at up to
  /// `speed`; `previous` (the rest of the plan being followed, or empty) and
  /// `sigma_hint` seed the replan of a manoeuvre.
  std::optional<geometry::Path> planTo(const geometry::Configuration& target, double base_kappa,
                                       const geometry::Path& previous, double sigma_hint, double speed,
                                       std::string& status, double sharpness_factor = 1.0) const;
  /// Bounds for a path from curvature kappa_a to kappa_b driven at up to `speed`.
  geometry::CurvatureBounds boundsFor(double kappa_a, double kappa_b, double speed) const;
  /// Length of a lane change over `lateral_distance` whose sharpness and added
  /// curvature suit `speed`.
  double laneChangeLength(double lateral_distance, double speed) const;
  /// A lane's limit at reference s times the vehicle's speed factor, capped by its own limit [m/s].
  double desiredSpeed(std::size_t lane, double s) const;
  /// Road coordinates of a point near the ego: searched within `reach` of its
  /// last projected position [m].
  CurveProjection project(const Eigen::Vector2d& p, double reach) const;
  /// The projection of a point near the ego onto `lane`'s centre (within `reach`).
  CurveProjection onLane(std::size_t lane, const Eigen::Vector2d& p, double reach) const;
  /// Where along `lane`'s centre a point near the ego lies [m] (within `reach`).
  double lanePosition(std::size_t lane, const Eigen::Vector2d& p, double reach) const;
  /// The change in progress has reached its lane: count it, keep that lane.
  void completeManoeuvre();
  /// The speed up to which the manoeuvre's plan keeps j = v³σ ≤ j_max and the
  /// lateral acceleration it adds, v²|κ − κb|, ≤ a_max [m/s].
  double manoeuvreSpeedCap() const;

  std::shared_ptr<const Corridor> corridor_;
  CurveProjection here_;                              // the ego's road coordinates
  std::optional<double> stop_line_s_;
  std::optional<std::size_t> merge_lane_;  // a required change waits for a gap on this lane
  HighwayParams params_;
  std::vector<CommandedChange> commands_;  // pending, earliest first
  std::vector<CommandOutcome> outcomes_;
  /// Takes the earliest pending command off the queue with its outcome.
  void decideCommand(std::string status, std::string why, double t);
  geometry::Configuration q_;
  double speed_ = 0.0, acceleration_ = 0.0;
  Manoeuvre manoeuvre_;
  std::string overtaken_;  // vehicle passed in the current overtake, awaiting the return
  ManoeuvreCounts counts_;
  std::vector<MandatoryChange> mandatory_;
};

}  // namespace ccpilot::control
