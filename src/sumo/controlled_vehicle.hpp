#pragma once
// A vehicle ccpilot drives in a SUMO run: its corridor along its route, its
// controller, and its rows in ego.csv and plans.jsonl. A template over the
// SUMO API like the run loops (run_support.hpp).
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ccpilot/control/highway_controller.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "gui_api.hpp"
#include "route_corridor.hpp"
#include "run_support.hpp"

namespace ccpilot::sumo {

/// A vehicle ccpilot drives: its route corridor, its controller and its logs.
/// Each step: drive() plans and places it, SUMO steps, record() reads back
/// where SUMO put it and logs the row.
// SUMO's route of a controlled vehicle is looked at this often for a
// reroute (a rerouter, a routing device) [steps].
constexpr long kRouteCheckEverySteps = 10;
// A controlled vehicle stands this much farther from its leader than its minGap [m].
constexpr double kMinGapMarginM = 0.5;
// A signal beyond the horizon is asked about again this much before it can
// have come within it (the odometer sums the speed after each step) [m].
constexpr double kSignalRecheckMarginM = 10.0;

template <class Api>
class ControlledVehicle {
 public:
  /// Where it writes: ego.csv rows (none without a stream), a plans.jsonl
  /// line every `plan_every` steps (and whenever a manoeuvre starts), and
  /// its controller's time each step into `latency`.
  struct Logs {
    std::ostream* ego_csv = nullptr;
    std::ostream* plans = nullptr;
    int plan_every = 1;
    LatencyHistogram* latency = nullptr;
    CorridorCache* corridors = nullptr;  ///< shared corridors (a fleet's)
    double traffic_range_m = kTrafficRangeM;  ///< the vehicles it is given are within this
    PhaseClock* clock = nullptr;  ///< its corridors, controller, signals and placement timed
  };

  /// `route`: its route, on which it is at edge `index`.
  ControlledVehicle(const std::string& id, const std::vector<std::string>& route, std::size_t index,
                    const std::string& vclass, const RunOptions& options, Logs logs)
      : id_(id), logs_(logs), route_id_(Api::Vehicle::getRouteID(id)),
        window_(route, index, vclass, options.corridor_ahead_m, logs.corridors) {
    params_ = options.params;
    params_.ego_length = Api::Vehicle::getLength(id);
    params_.ego_width = Api::Vehicle::getWidth(id);
    params_.max_speed = Api::Vehicle::getMaxSpeed(id);
    params_.speed_factor = Api::Vehicle::getSpeedFactor(id);
    // Standing clear of its vType's minGap: SUMO's collision check counts a
    // gap below it as a collision (a queue crept up to exactly 2.5 m did).
    params_.standstill_gap = std::max(params_.standstill_gap, Api::Vehicle::getMinGap(id) + kMinGapMarginM);
    params_.lateral = options.driver == EgoDriver::dcc ? control::LateralController::dcc
                                                       : control::LateralController::pure_pursuit;
    controller_.emplace(window_.corridor(), params_, options.commands);
    const auto p = Api::Vehicle::getPosition(id);
    controller_->reset({p.x, p.y, fromSumoAngleDeg(Api::Vehicle::getAngle(id)), 0.0}, Api::Vehicle::getSpeed(id));
    Api::Vehicle::setLaneChangeMode(id, 0);
    Api::Vehicle::setSpeedMode(id, 0);
  }

  /// Plans and places it among the vehicles `nearby` (indices into `world`:
  /// those within the traffic range, itself among them or not), projected
  /// onto its corridor through `projections`. A ccpilot-driven vehicle
  /// changing lanes is seen in its target lane as well, from now on: no one
  /// else takes the gap it is heading for.
  void drive(double t, double dt, const std::vector<SeenVehicle>& world, const std::vector<std::size_t>& nearby,
             TrafficProjections& projections, GuiView* view) {
    {
      PhaseClock::Scope timed(logs_.clock, PhaseClock::corridors);
      followRoute();
    }
    std::optional<PhaseClock::Scope> timed;
    timed.emplace(logs_.clock, PhaseClock::controllers);
    const std::shared_ptr<const control::Corridor>& corridor = window_.corridor();
    const control::CurveProjection here = controller_->position();
    const double window = logs_.traffic_range_m + 50.0;  // a vehicle's s differs from its distance on curves
    traffic_.clear();
    for (std::size_t i : nearby) {
      const SeenVehicle& v = world[i];
      if (v.id == id_) continue;
      const auto& p = projections.of(corridor, i, 0, {v.x, v.y}, here.s - window, here.s + window);
      traffic_.push_back({v.id, p.s, p.lateral, v.speed, v.length, v.width});
      if (v.changing_to)
        traffic_.push_back({v.id, p.s,
                            projections.of(corridor, i, 1, *v.changing_to, here.s - window, here.s + window).lateral,
                            v.speed, v.length, v.width});
    }
    timed.emplace(logs_.clock, PhaseClock::signals);
    controller_->setStopLine(stopLine(here));
    timed.emplace(logs_.clock, PhaseClock::controllers);
    const std::string before = step_.manoeuvre;
    step_ = controller_->step(t, dt, traffic_);
    if (logs_.latency) logs_.latency->add(step_.plan_time_us);
    // The edge the corridor puts it on is SUMO's hint (it halves the mapping
    // onto the route); on a junction's lane, none.
    const bool on_edge = !step_.lane_id.empty() && step_.lane_id.front() != ':';
    timed.emplace(logs_.clock, PhaseClock::placement);
    Api::Vehicle::moveToXY(id_, on_edge ? step_.lane_id.substr(0, step_.lane_id.rfind('_')) : "",
                           on_edge ? step_.lane : -1, step_.q.x, step_.q.y, toSumoAngleDeg(step_.q.theta),
                           kMoveToXYExactPoseOnRoute);
    timed.emplace(logs_.clock, PhaseClock::bookkeeping);
    if (view) view->showPlan(step_.plan, step_.manoeuvre);
    if (logs_.plans && (steps_ % logs_.plan_every == 0 || step_.manoeuvre != before))
      writePlanLine(*logs_.plans, id_, t, step_.plan, step_.manoeuvre);
    ++steps_;
    travelled_ += step_.speed * dt;
    min_gap_ = std::min(min_gap_, step_.min_gap);
    min_ttc_ = std::min(min_ttc_, step_.min_ttc);
  }

  /// Where its lane change ends (the plan's fixed end point), while it makes one.
  std::optional<Eigen::Vector2d> changingTo() const {
    if (step_.manoeuvre != "change_left" && step_.manoeuvre != "change_right") return std::nullopt;
    const geometry::Configuration end = step_.plan.end();
    return Eigen::Vector2d(end.x, end.y);
  }

  /// After SUMO's step to time t: the lane SUMO put it on, and its row.
  void record(double t) {
    const std::string lane = Api::Vehicle::getLaneID(id_);
    if (lane != last_lane_) {  // most steps it is on the lane it was on
      last_lane_on_route_ = lane.empty() || route_lanes_.classify(lane) != RouteLanes::Kind::off_route;
      last_lane_ = lane;
    }
    if (!last_lane_on_route_) {
      ++off_route_steps_;
      lanes_off_route_.insert(lane);
    }
    if (!logs_.ego_csv) return;
    const double v = step_.speed;
    writeEgoRow(*logs_.ego_csv, {t, step_.q.x, step_.q.y, step_.q.theta, step_.q.kappa, step_.sigma, v, step_.acceleration,
                           v * v * step_.q.kappa,
                           v * v * v * step_.sigma + 2.0 * v * step_.acceleration * step_.q.kappa, step_.lane,
                           step_.lateral_offset, step_.manoeuvre, step_.planner_status, step_.plan_time_us,
                           step_.min_gap, step_.min_ttc});
  }

  /// At its route's end: within two steps' travel of it, so the run ends
  /// before the lane centres' end would hold it back (SUMO's fcd would read
  /// that as a deceleration).
  bool arrived(double dt) const {
    return window_.reachesRouteEnd() && controller_->position().s + 2.0 * controller_->speed() * dt >=
                                            window_.corridor()->length() - kRouteEndMarginM;
  }

  const control::HighwayController& controller() const { return *controller_; }
  control::HighwayController& controller() { return *controller_; }
  const CorridorWindow<Api>& corridorWindow() const { return window_; }
  int reroutes() const { return reroutes_; }
  double minGap() const { return min_gap_; }
  double minTtc() const { return min_ttc_; }
  std::size_t offRouteSteps() const { return off_route_steps_; }
  const std::set<std::string>& lanesOffRoute() const { return lanes_off_route_; }

 private:
  /// The next stretch of its route, or its new route when SUMO rerouted it.
  void followRoute() {
    if (steps_ % kRouteCheckEverySteps == 0 && followReroute(id_, route_id_, window_)) {
      ++reroutes_;
      next_signal_check_m_ = 0.0;  // signals of the new route
    } else if (window_.wantsNextStretch(controller_->position().s)) {
      window_.nextStretch(std::size_t(std::max(Api::Vehicle::getRouteIndex(id_), 0)));
    } else {
      return;
    }
    controller_->setCorridor(window_.corridor());
    route_lanes_ = RouteLanes(*window_.corridor());
    last_lane_.clear();
  }

  /// Where it must stop, in road coordinates: the stop line of a signal
  /// ahead showing red (or yellow, where it can be stopped for at the
  /// comfortable deceleration), or the entry of a junction ahead where its
  /// connection has no priority and a foe is there or coming.
  std::optional<double> stopLine(const control::CurveProjection& here) {
    std::optional<double> stop = signalStopLine(here.s);
    const control::Corridor& corridor = *window_.corridor();
    const control::CorridorLane& lane = corridor.lanes()[corridor.nearestLane(here.s, here.lateral)];
    const control::CorridorLane::Junction* junction = lane.nextJunction(here.s);
    if (junction && !junction->priority && junction->entry_s - here.s < kSignalHorizonM && !junctionClear(*junction))
      stop = std::min(stop.value_or(kInf), junction->entry_s);
    return stop;
  }

  /// Whether the foes SUMO's junction model names for the connection leave
  /// it free: nobody on a crossing internal lane, and nobody on an incoming
  /// lane with right of way who reaches the junction within the critical gap.
  bool junctionClear(const control::CorridorLane::Junction& junction) const {
    for (const auto& lane : Api::Lane::getInternalFoes(junction.via))
      if (!Api::Lane::getLastStepVehicleIDs(lane).empty()) return false;
    if (junction.from_lane.empty()) return true;
    for (const auto& lane : Api::Lane::getFoes(junction.from_lane, junction.to_lane)) {
      const double length = Api::Lane::getLength(lane);
      for (const auto& v : Api::Lane::getLastStepVehicleIDs(lane))
        if (length - Api::Vehicle::getLanePosition(v) < Api::Vehicle::getSpeed(v) * kCriticalGapS) return false;
    }
    return true;
  }

  std::optional<double> signalStopLine(double s) {
    // SUMO's getNextTLS walks the whole route (a fleet's steps on a motorway
    // without signals spent 4 % of their time there): asked again only once
    // the nearest signal it named can have come within the horizon.
    if (travelled_ < next_signal_check_m_) return std::nullopt;
    const auto signals = Api::Vehicle::getNextTLS(id_);
    if (signals.empty() || signals.front().dist > kSignalHorizonM) {
      next_signal_check_m_ =
          travelled_ + (signals.empty() ? kInf : signals.front().dist - kSignalHorizonM - kSignalRecheckMarginM);
      return std::nullopt;
    }
    for (const auto& tls : signals) {
      if (tls.dist > kSignalHorizonM) break;
      const bool red = tls.state == 'r' || tls.state == 'R' || tls.state == 'u';
      const bool yellow = tls.state == 'y' || tls.state == 'Y';
      const double v = controller_->speed();
      if (red || (yellow && v * v <= 2.0 * params_.comfortable_deceleration * std::max(tls.dist - 1.0, 0.0)))
        return s + tls.dist;
      break;  // the next signal is green: the ones after it are for later
    }
    return std::nullopt;
  }

  std::string id_;
  Logs logs_;
  std::string route_id_;
  CorridorWindow<Api> window_;
  int reroutes_ = 0;
  control::HighwayParams params_;
  RouteLanes route_lanes_{*window_.corridor()};
  std::set<std::string> lanes_off_route_;
  std::optional<control::HighwayController> controller_;
  control::ControlStep step_;
  std::vector<control::TrafficVehicle> traffic_;  // this step's, kept for its capacity
  long steps_ = 0;
  double min_gap_ = kInf, min_ttc_ = kInf;
  std::size_t off_route_steps_ = 0;
  std::string last_lane_;  // the lane SUMO reported last, and whether it is on the route
  bool last_lane_on_route_ = true;
  double travelled_ = 0.0;            // [m]
  double next_signal_check_m_ = 0.0;  // getNextTLS once travelled_ reaches this [m]
};

}  // namespace ccpilot::sumo
