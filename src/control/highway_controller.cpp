#include "ccpilot/control/highway_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "ccpilot/geometry/lane_change.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::control {
namespace {

using geometry::Configuration;
using geometry::Path;
using geometry::PlanStatus;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Within these the ego counts as on the lane centre and follows it exactly;
// the snap is then far below what lateral jerk figures resolve.
constexpr double kOnLaneTolerance = 1e-4;         // [m]
constexpr double kOnLaneHeadingTolerance = 1e-5;  // [rad]
constexpr double kOnLaneCurvatureTolerance = 1e-6;  // [1/m]
// Lane curvature is sampled this often for the speed law's look-ahead.
constexpr double kCurvatureSampleM = 10.0;

// Relative increase of the peak sharpness over the current plan's that counts
// as a sharper replan (the same path replanned differs by rounding only).
constexpr double kSharperPlanTolerance = 1e-6;

Eigen::Vector2d xy(const Configuration& q) { return {q.x, q.y}; }

double peakSharpness(const Path& path) {
  double peak = 0.0;
  for (const geometry::Segment& segment : path.segments()) peak = std::max(peak, std::abs(segment.sigma));
  return peak;
}

bool overlapsLaterally(double lateral_a, double width_a, double lateral_b, double width_b) {
  return std::abs(lateral_a - lateral_b) < 0.5 * (width_a + width_b);
}

}  // namespace

std::optional<std::size_t> RoadModel::laneAt(double lateral) const {
  for (std::size_t i = 0; i < lanes.size(); ++i)
    if (std::abs(lateral - lanes[i].offset) <= 0.5 * lanes[i].width) return i;
  return std::nullopt;
}

HighwayController::HighwayController(RoadModel road, HighwayParams params,
                                     std::vector<CommandedChange> commands)
    : road_(std::move(road)), params_(params), commands_(std::move(commands)) {
  if (road_.lanes.empty()) throw std::invalid_argument("the road has no drivable lane for the ego");
  std::sort(commands_.begin(), commands_.end(),
            [](const CommandedChange& a, const CommandedChange& b) { return a.time < b.time; });
  for (const LaneModel& lane : road_.lanes) {
    std::vector<double>& samples = curvature_ahead_.emplace_back();
    for (double s = 0.0; s <= lane.centre.length() + kCurvatureSampleM; s += kCurvatureSampleM)
      samples.push_back(std::abs(lane.centre.at(s).kappa));
  }
}

void HighwayController::reset(const Configuration& q, double speed) {
  q_ = q;
  speed_ = speed;
  acceleration_ = 0.0;
  const CurveProjection p = road_.reference().project(xy(q));
  manoeuvre_ = {};
  manoeuvre_.from = manoeuvre_.to = road_.laneAt(p.lateral).value_or(0);
}

geometry::CurvatureBounds HighwayController::boundsFor(double kappa_a, double kappa_b, double speed) const {
  geometry::CurvatureBounds b = speedAwareBounds(std::max(speed, 1.0), params_.comfort);
  // a_max bounds what a manoeuvre adds to the lane's own curvature (UN R79
  // counts a lane change's added lateral acceleration); the speed law keeps
  // the lane's own v²κ within a_max. A lane curving more than the steering
  // limit is still followed; the excess shows in the measured figures.
  const double lane = std::max(std::abs(kappa_a), std::abs(kappa_b));
  b.kappa_max = std::max(std::min(params_.comfort.curvature_max, b.kappa_max + lane), lane * (1 + 1e-9));
  return b;
}

double HighwayController::laneChangeLength(double lateral_distance, double speed) const {
  // Line-free four-clothoid profile (dcc-method.md): d ≈ σ L³/32 and its peak
  // curvature σ L/4 = 8 d / L². So L ≈ (32 d / σ)^(1/3), with σ a fraction of
  // σmax(v) so the exact solution stays inside the bound, and at least
  // √(8 d / κa) so the curvature it adds stays within κa = a_max / v².
  const double v = std::max(speed, 1.0);
  const double sigma =
      params_.lane_change_sharpness_fraction * speedAwareBounds(v, params_.comfort).sigma_max;
  const double added_kappa = params_.lane_change_sharpness_fraction * params_.comfort.lateral_acceleration_max / (v * v);
  const double d = std::abs(lateral_distance);
  return 1.05 * std::max(std::cbrt(32.0 * d / sigma), std::sqrt(8.0 * d / added_kappa));
}

double HighwayController::desiredSpeed(const LaneModel& lane) const {
  return lane.speed_limit > 0 ? std::min(params_.max_speed, lane.speed_limit * params_.speed_factor)
                              : params_.max_speed;
}

double HighwayController::manoeuvreSpeedCap() const {
  if (manoeuvre_.kind == Manoeuvre::Kind::keep) return kInf;
  double cap = kInf;
  // A plan made at a lower speed keeps its sharpness: j = v³σ stays ≤ j_max
  // only if the ego does not speed up past (j_max/σ)^(1/3) while following it.
  if (manoeuvre_.sigma_hint > 0.0) cap = std::cbrt(params_.comfort.lateral_jerk_max / manoeuvre_.sigma_hint);
  // Likewise the curvature it adds to the lane's: v²|κ − κb| ≤ a_max. κ is
  // linear in s on each segment, so its extremes are at segment ends.
  double added = 0.0;
  for (const geometry::Segment& seg : manoeuvre_.plan.segments())
    added = std::max({added, std::abs(seg.kappa - manoeuvre_.base_kappa),
                      std::abs(seg.kappa + seg.sigma * seg.length - manoeuvre_.base_kappa)});
  if (added > 0.0) cap = std::min(cap, std::sqrt(params_.comfort.lateral_acceleration_max / added));
  return cap;
}

std::optional<Path> HighwayController::planTo(const Configuration& target, double base_kappa, const Path& previous,
                                              double sigma_hint, double speed, std::string& status,
                                              double sharpness_factor) const {
  geometry::CurvatureBounds bounds = boundsFor(q_.kappa, target.kappa, speed);
  bounds.sigma_max *= sharpness_factor;
  // The line-free profile about the lane's curvature (bang-bang lateral jerk,
  // the smallest sharpness that reaches the end point) first; the DCC forms
  // after it, whose turns meet at κ = 0 even inside a curve: line-free, then
  // the shortest at σmax, which cuts corners at κmax.
  geometry::PlanResult r = geometry::planLaneChange(q_, target, bounds, base_kappa, previous);
  if (!r.ok()) r = geometry::planSmoothDcc(q_, target, bounds, sigma_hint);
  if (!r.ok()) r = geometry::planDcc(q_, target, bounds, {1.0, 1.0, 1.0, 1.0});
  status = std::string(geometry::toString(r.status));
  if (!r.ok()) return std::nullopt;
  // A path that turns more than 1 rad beyond the heading change it achieves
  // (an S curve's two turns) loops around to reach the target: a planner
  // answer, not a way to drive.
  constexpr double kMaxExtraTurning = 1.0;  // [rad]
  if (r.path.totalTurning() > std::abs(geometry::wrapAngle(target.theta - q_.theta)) + kMaxExtraTurning) {
    status = "looping";
    return std::nullopt;
  }
  return r.path;
}

namespace {

/// The ego's predicted longitudinal motion over a lane change: held at its
/// speed for `delay` (behind a slower leader in its own lane until it has moved
/// clear of it), then gaining at `acceleration` up to `top_speed`.
struct PredictedEgoMotion {
  double speed = 0.0, acceleration = 0.0, top_speed = 0.0, delay = 0.0;

  double speedAt(double t) const {
    return std::max(speed, std::min(top_speed, speed + acceleration * std::max(t - delay, 0.0)));
  }
  double distanceAt(double t) const {
    const double gaining = std::max(t - delay, 0.0);
    const double ramp = std::clamp((top_speed - speed) / acceleration, 0.0, gaining);
    return speed * t + acceleration * ramp * (gaining - 0.5 * ramp);
  }
  /// When the ego reaches `other_speed`, or nullopt if it never does.
  std::optional<double> timeToReach(double other_speed) const {
    if (other_speed <= speed) return 0.0;
    if (other_speed > top_speed) return std::nullopt;
    return delay + (other_speed - speed) / acceleration;
  }
};

}  // namespace

std::optional<double> HighwayController::laneChangeSpeed(std::size_t lane, double s, double duration,
                                                        const std::vector<TrafficVehicle>& traffic) const {
  const LaneModel& l = road_.lanes[lane];
  const LaneModel& own = road_.lanes[manoeuvre_.to];
  // SUMO's vehicles only react once the ego's bumper crosses, so the gaps are
  // judged on constant speeds for them and, for the ego, on what the
  // longitudinal law will do: a slower leader close ahead in its own lane
  // holds it at its speed until it has moved clear (about half the change).
  const double top_speed = std::max(speed_, desiredSpeed(l));
  bool held = false;
  for (const TrafficVehicle& v : traffic) {
    const double gap = v.s - v.length - s;
    held = held || (gap > 0 && overlapsLaterally(v.lateral, v.width, own.offset, own.width) && v.speed < top_speed &&
                    gap < 2.0 * (params_.standstill_gap + params_.time_headway * speed_));
  }
  const PredictedEgoMotion lagging{speed_, params_.max_acceleration, top_speed, held ? 0.5 * duration : 0.0};
  const PredictedEgoMotion leading{speed_, params_.max_acceleration, top_speed, 0.0};  // toward a lead: at once
  for (const TrafficVehicle& v : traffic) {
    if (!overlapsLaterally(v.lateral, v.width, l.offset, l.width)) continue;
    if (v.s - v.length >= s) {  // lead vehicle in the target lane
      const double gap = v.s - v.length - s;
      if (gap < params_.min_gap + params_.safe_time_gap * speed_) return std::nullopt;
      if (speed_ > v.speed && gap / (speed_ - v.speed) < params_.min_ttc) return std::nullopt;
      // gap(t) = gap + v t − ego(t) is concave: its minimum is at an end.
      if (gap + v.speed * duration - leading.distanceAt(duration) < params_.min_gap) return std::nullopt;
    } else if (v.s <= s - params_.ego_length) {  // lag vehicle
      const double gap = s - params_.ego_length - v.s;
      if (gap < params_.min_gap + params_.safe_time_gap * v.speed) return std::nullopt;
      // gap(t) = gap + ego(t) − v t is convex: its minimum is where the speeds
      // match, or at the manoeuvre's end if the ego is still slower then.
      const double t_match = lagging.timeToReach(v.speed).value_or(duration);
      if (gap + lagging.distanceAt(t_match) - v.speed * t_match < params_.min_gap) return std::nullopt;
      const double closing_at_end = v.speed - lagging.speedAt(duration);
      const double gap_at_end = gap + lagging.distanceAt(duration) - v.speed * duration;
      if (closing_at_end > 0 && gap_at_end / closing_at_end < params_.min_ttc) return std::nullopt;
      if (v.speed > speed_ && gap / (v.speed - speed_) < params_.min_ttc) return std::nullopt;
    } else {
      return std::nullopt;  // alongside
    }
  }
  return lagging.speedAt(duration);
}

double HighwayController::longitudinalAcceleration(double s, double lateral, double dt,
                                                   const std::vector<TrafficVehicle>& traffic) const {
  // Desired speed: lane limit, own limit, and the curvature ahead (the lane's
  // own v²κ ≤ 0.95 a_max), approached on a braking curve at half the
  // comfortable deceleration so a curve is entered slowed down, not braked for.
  double limit = params_.max_speed;
  const double braking = 0.5 * params_.comfortable_deceleration;
  const double horizon = std::max(100.0, speed_ * speed_ / (2.0 * braking) + 8.0 * speed_);
  for (const LaneModel& lane : road_.lanes) limit = std::min(limit, desiredSpeed(lane));
  // The curvature ahead on the lanes the ego is on and heading for.
  const std::size_t lanes_ahead[] = {manoeuvre_.from, manoeuvre_.to};
  for (std::size_t k = 0; k < (manoeuvre_.from == manoeuvre_.to ? 1u : 2u); ++k) {
    const std::vector<double>& samples = curvature_ahead_[lanes_ahead[k]];
    const auto first = std::size_t(std::max(s, 0.0) / kCurvatureSampleM);
    const auto last = std::min(samples.size(), std::size_t((std::max(s, 0.0) + horizon) / kCurvatureSampleM) + 2);
    for (std::size_t i = first; i < last; ++i) {
      if (samples[i] == 0.0) continue;
      const double ds = std::max(double(i) * kCurvatureSampleM - s, 0.0);
      const double curve_speed = std::sqrt(0.95 * params_.comfort.lateral_acceleration_max / samples[i]);
      limit = std::min(limit, std::sqrt(curve_speed * curve_speed + 2.0 * braking * ds));
    }
  }
  limit = std::min(limit, manoeuvreSpeedCap());
  // Leader: the nearest vehicle ahead overlapping the ego's lane(s) — its own
  // and, during a manoeuvre, the target lane; a vehicle in the lane being
  // left only until the ego's plan will have taken it clear of it.
  double gap = kInf, leader_speed = 0.0;
  const LaneModel& target = road_.lanes[manoeuvre_.to];
  const bool manoeuvring = manoeuvre_.kind != Manoeuvre::Kind::keep;
  for (const TrafficVehicle& v : traffic) {
    const bool in_target = manoeuvring && overlapsLaterally(v.lateral, v.width, target.offset, target.width);
    const bool in_path = in_target || (overlapsLaterally(v.lateral, v.width, lateral, params_.ego_width) &&
                                       !(manoeuvring && movesClearBeforeReaching(v)));
    const double g = v.s - v.length - s;
    if (in_path && g > -0.5 * v.length && g < gap) {
      gap = g;
      leader_speed = v.speed;
    }
  }
  const double a = params_.max_acceleration, b = params_.comfortable_deceleration;
  double idm = a * (1.0 - std::pow(speed_ / std::max(limit, 0.1), 4));
  if (std::isfinite(gap)) {
    const double desired_gap = params_.standstill_gap + speed_ * params_.time_headway +
                               speed_ * (speed_ - leader_speed) / (2.0 * std::sqrt(a * b));
    idm -= a * std::pow(std::max(desired_gap, 0.0) / std::max(gap, 0.1), 2);
  }
  idm = std::max(idm, -params_.emergency_deceleration);
  // Jerk-limited, except where stopping short of the leader at constant
  // deceleration takes more than the comfortable one (IDM itself brakes
  // harder than that early on, with time to spare).
  const double jerk_step = params_.longitudinal_jerk_max * dt;
  const double closing = speed_ - leader_speed;
  const bool urgent = std::isfinite(gap) && closing > 0.0 &&
                      closing * closing > 2.0 * b * std::max(gap - params_.standstill_gap, 0.0);
  if (urgent) return std::max(idm, acceleration_ - 4.0 * jerk_step);
  return std::clamp(idm, acceleration_ - jerk_step, acceleration_ + jerk_step);
}

bool HighwayController::movesClearBeforeReaching(const TrafficVehicle& v) const {
  // Along the plan: the first point laterally clear of v, and whether the ego
  // gets there with min_gap to spare at both vehicles' present speeds.
  constexpr int kSamples = 16;
  const Path& plan = manoeuvre_.plan;
  const double half_widths = 0.5 * (params_.ego_width + v.width);
  for (int i = 1; i <= kSamples; ++i) {
    const double along = plan.length() * i / kSamples;
    const CurveProjection p = road_.reference().project(xy(plan.at(along)));
    if (std::abs(p.lateral - v.lateral) < half_widths) continue;
    const double time = along / std::max(speed_, 1.0);
    return p.s + params_.min_gap < v.s - v.length + v.speed * time;
  }
  return false;
}

bool HighwayController::startChange(std::size_t to, double design_speed, bool overtake,
                                    bool return_after_overtake, const std::string& overtaken) {
  const LaneModel& lane = road_.lanes[to];
  const double lateral_distance = lane.offset - road_.reference().project(xy(q_)).lateral;
  // Designed for the highest speed it can reach: the ego's now or at its end.
  design_speed = std::max(design_speed, speed_);
  for (double stretch : {1.0, 1.2, 1.5}) {
    const double length = stretch * laneChangeLength(lateral_distance, design_speed);
    const double target_s = lane.centre.project(xy(q_)).s + length;
    if (target_s > lane.centre.length() - 1.0) return false;
    const Configuration target = lane.centre.at(target_s);
    const double base_kappa = lane.centre.at(target_s - 0.5 * length).kappa;
    std::string status;
    if (auto plan = planTo(target, base_kappa, Path(), 0.0, design_speed, status)) {
      Manoeuvre m;
      m.kind = Manoeuvre::Kind::change;
      m.from = manoeuvre_.to;
      m.to = to;
      m.target_s = target_s;
      m.target = target;
      m.base_kappa = base_kappa;
      m.design_speed = design_speed;
      m.plan = *plan;
      m.sigma_hint = plan->segments().empty() ? 0.0 : std::abs(plan->segments().front().sigma);
      m.overtake = overtake;
      m.return_after_overtake = return_after_overtake;
      m.overtaken = overtaken;
      manoeuvre_ = m;
      ++counts_.lane_changes_started;
      return true;
    }
  }
  return false;
}

void HighwayController::decide(double t, double s, double lateral,
                               const std::vector<TrafficVehicle>& traffic) {
  const double duration = laneChangeLength(3.5, speed_) / std::max(speed_, 1.0);
  const std::size_t here = manoeuvre_.to;
  if (manoeuvre_.kind == Manoeuvre::Kind::change) {
    // Abort if the target lane stops being safe while most of the change is ahead.
    const double remaining = manoeuvre_.plan.length();
    const bool early = road_.laneAt(lateral).value_or(manoeuvre_.from) == manoeuvre_.from;
    if (early && remaining > 0.3 * laneChangeLength(3.5, speed_) &&
        !laneChangeSpeed(manoeuvre_.to, s, remaining / std::max(speed_, 1.0), traffic)) {
      const std::size_t back = manoeuvre_.from;
      if (startChange(back, speed_, false, false, "")) {
        manoeuvre_.kind = Manoeuvre::Kind::abort;
        --counts_.lane_changes_started;  // an abort is not a new lane change
        ++counts_.lane_changes_aborted;
      }
    }
    return;
  }
  if (manoeuvre_.kind != Manoeuvre::Kind::keep) return;
  // Commanded changes (scenario tests) wait for a safe gap, up to the timeout.
  if (!commands_.empty() && t >= commands_.front().time) {
    const CommandedChange command = commands_.front();
    const auto to = std::ptrdiff_t(here) + command.direction;
    if (to < 0 || to >= std::ptrdiff_t(road_.lanes.size())) {
      decideCommand("refused", std::string("no drivable lane to the ") + (command.direction > 0 ? "left" : "right") +
                                   " of lane " + road_.lanes[here].id,
                    t);
    } else if (const auto speed = laneChangeSpeed(std::size_t(to), s, duration, traffic);
               speed && startChange(std::size_t(to), *speed, false, false, "")) {
      decideCommand("done", "", t);
    } else if (t - command.time >= params_.command_timeout) {
      decideCommand("timed_out", "no safe gap to lane " + road_.lanes[std::size_t(to)].id + " within " +
                                     std::to_string(int(std::lround(params_.command_timeout))) + " s",
                    t);
    }
    return;
  }
  if (!params_.overtaking) return;
  // Overtake a slower leader on the current lane through the lane to the left.
  const TrafficVehicle* leader = nullptr;
  for (const TrafficVehicle& v : traffic) {
    const double gap = v.s - v.length - s;
    if (gap > 0 && overlapsLaterally(v.lateral, v.width, road_.lanes[here].offset, road_.lanes[here].width) &&
        (!leader || v.s < leader->s))
      leader = &v;
  }
  const double desired = desiredSpeed(road_.lanes[here]);
  if (leader && leader->speed < desired - 1.0 && leader->s - leader->length - s < std::max(80.0, 5.0 * speed_) &&
      here + 1 < road_.lanes.size()) {
    if (const auto speed = laneChangeSpeed(here + 1, s, duration, traffic)) {
      startChange(here + 1, *speed, true, false, leader->id);
      return;
    }
  }
  // Keep right: return once the overtaken vehicle is safely behind and the
  // right lane has no slower leader close ahead.
  if (params_.keep_right && here > 0) {
    const LaneModel& right = road_.lanes[here - 1];
    for (const TrafficVehicle& v : traffic) {
      if (!overlapsLaterally(v.lateral, v.width, right.offset, right.width)) continue;
      const double gap = v.s - v.length - s;
      if (gap > -params_.ego_length && gap < std::max(100.0, 6.0 * speed_) && v.speed < desired - 1.0) return;
    }
    if (const auto speed = laneChangeSpeed(here - 1, s, duration, traffic)) {
      const bool was_overtake = !overtaken_.empty();
      if (startChange(here - 1, *speed, false, was_overtake, overtaken_)) overtaken_.clear();
    }
  }
}

void HighwayController::decideCommand(std::string status, std::string why, double t) {
  outcomes_.push_back({commands_.front(), std::move(status), std::move(why), t});
  commands_.erase(commands_.begin());
}

void HighwayController::expirePendingCommands(double t) {
  while (!commands_.empty())
    decideCommand("timed_out", commands_.front().time <= t ? "the run ended before a safe gap came"
                                                           : "the run ended before the command's time",
                  t);
}

ControlStep HighwayController::step(double t, double dt, const std::vector<TrafficVehicle>& traffic) {
  const auto clock_start = std::chrono::steady_clock::now();
  const CurveProjection here = road_.reference().project(xy(q_));
  ControlStep out;
  // Longitudinal.
  acceleration_ = longitudinalAcceleration(here.s, here.lateral, dt, traffic);
  const double new_speed = std::max(0.0, speed_ + acceleration_ * dt);
  const double ds = 0.5 * (speed_ + new_speed) * dt;
  // Lateral decision and plan.
  const Manoeuvre::Kind before = manoeuvre_.kind;
  decide(t, here.s, here.lateral, traffic);
  if (manoeuvre_.kind == Manoeuvre::Kind::change && manoeuvre_.overtake && before == Manoeuvre::Kind::keep)
    overtaken_ = manoeuvre_.overtaken;
  const LaneModel& target_lane = road_.lanes[manoeuvre_.to];
  std::string status;
  Configuration next;
  if (params_.lateral == LateralController::pure_pursuit) {
    // Baseline: curvature toward the target lane's point at the look-ahead
    // distance, applied as an arc for the whole step (it jumps; eq. of §2.3).
    const double lookahead = std::max(15.0, params_.pure_pursuit_lookahead_time * speed_);
    const Configuration aim = target_lane.centre.at(target_lane.centre.project(xy(q_)).s + lookahead);
    const geometry::CurvatureBounds b = boundsFor(0.0, aim.kappa, speed_);
    Configuration q = q_;
    q.kappa = purePursuitCurvature(q_, aim.x, aim.y, b.kappa_max);
    next = geometry::advance(q, 0.0, ds);
    out.plan = Path(q, {{ds, q.kappa, 0.0}});
    status = "pure_pursuit";
    if (manoeuvre_.kind != Manoeuvre::Kind::keep && std::abs(target_lane.centre.project(xy(next)).lateral) < 0.1) {
      ++counts_.lane_changes_completed;
      if (manoeuvre_.return_after_overtake) ++counts_.overtakes_completed;
      manoeuvre_.kind = Manoeuvre::Kind::keep;
      manoeuvre_.from = manoeuvre_.to;
    }
  } else {
    const double lane_s = target_lane.centre.project(xy(q_)).s;
    // Lane keeping on the centreline itself while the ego is on it: a DCC
    // cannot hold an arc (its turns start and end at κ = 0, eq. 13–14). The
    // centreline is C², so κ stays continuous; where the lane's own sharpness
    // exceeds σmax(v) (an arc joined straight to a line, as nets often are)
    // the measured jerk is the road's, and the summary shows it.
    const Configuration lane_now = target_lane.centre.at(lane_s);
    const Configuration lane_next = target_lane.centre.at(lane_s + ds);
    const bool on_lane = manoeuvre_.kind == Manoeuvre::Kind::keep &&
                         std::hypot(q_.x - lane_now.x, q_.y - lane_now.y) < kOnLaneTolerance &&
                         std::abs(geometry::wrapAngle(q_.theta - lane_now.theta)) < kOnLaneHeadingTolerance &&
                         std::abs(lane_now.kappa - q_.kappa) < kOnLaneCurvatureTolerance;
    std::optional<Path> planned;
    if (on_lane) {
      planned = Path(q_, {{ds, q_.kappa, (lane_next.kappa - q_.kappa) / ds}});
      manoeuvre_.target_s = lane_s;  // off the lane again, plan anew
      status = "lane";
    } else if (manoeuvre_.kind != Manoeuvre::Kind::keep || manoeuvre_.target_s - lane_s >= ds) {
      // A fixed end point: if nothing disturbed the ego, the replan is the rest of the plan.
      planned = planTo(manoeuvre_.target, manoeuvre_.base_kappa, manoeuvre_.plan, manoeuvre_.sigma_hint,
                       std::max(speed_, manoeuvre_.design_speed), status, manoeuvre_.sharpness_factor);
      // The ego is still on the previous plan (it moves along it); a replan
      // sharper than that one would only lower the speed j_max allows.
      if (planned && !manoeuvre_.plan.empty() &&
          peakSharpness(*planned) > peakSharpness(manoeuvre_.plan) * (1.0 + kSharperPlanTolerance))
        planned.reset();
    }
    if (!planned && manoeuvre_.kind == Manoeuvre::Kind::keep) {
      // Back onto the lane: the nearest end point on it the bounds reach. A lane
      // whose curvature steps (an arc joined to a straight, as nets often are)
      // cannot be followed within σmax(v): then the sharpness bound is relaxed,
      // and the measured jerk shows what the road demanded.
      const double base = std::max(60.0, params_.keep_lane_target_time * speed_);
      for (double sharpness_factor : {1.0, 2.0, 4.0, 8.0}) {
        for (double stretch : {1.0, 1.5, 2.0}) {
          const double target_s = lane_s + stretch * base;
          const double base_kappa = target_lane.centre.at(lane_s + 0.5 * stretch * base).kappa;
          if ((planned = planTo(target_lane.centre.at(target_s), base_kappa, Path(), 0.0, speed_, status,
                                sharpness_factor))) {
            manoeuvre_.target_s = target_s;
            manoeuvre_.target = target_lane.centre.at(target_s);
            manoeuvre_.base_kappa = base_kappa;
            manoeuvre_.sharpness_factor = sharpness_factor;
            break;
          }
        }
        if (planned) break;
      }
    }
    if (planned) {
      manoeuvre_.plan = *planned;
    } else if (!manoeuvre_.plan.empty()) {
      // The previous plan's rest still starts exactly at the ego: keep it.
      status = "kept_plan";
    } else {
      // Nothing to follow: unwind κ toward 0 at σmax, continuous by construction.
      const double sigma_max = boundsFor(q_.kappa, 0.0, speed_).sigma_max;
      const double sigma = q_.kappa > 0 ? -sigma_max : sigma_max;
      const double unwind = std::min(ds, std::abs(q_.kappa) / sigma_max);
      std::vector<geometry::Segment> segs;
      if (unwind > 0) segs.push_back({unwind, q_.kappa, sigma});
      if (ds > unwind) segs.push_back({ds - unwind, q_.kappa + sigma * unwind, 0.0});
      manoeuvre_.plan = Path(q_, segs);
      status = "fallback";
    }
    Path& plan = manoeuvre_.plan;
    if (!plan.empty() && plan.segments().front().sigma != 0.0)
      manoeuvre_.sigma_hint = std::abs(plan.segments().front().sigma);
    out.plan = plan;
    if (on_lane) {
      next = lane_next;  // within kOnLaneTolerance of the step's clothoid
    } else if (plan.length() >= ds) {
      next = plan.at(ds);
    } else if (status != "fallback") {
      // The plan ends this step at its end point, which lies on the lane
      // centre: carry on along the lane for the rest of the step.
      next = target_lane.centre.at(manoeuvre_.target_s + (ds - plan.length()));
      if (manoeuvre_.kind != Manoeuvre::Kind::keep) {
        ++counts_.lane_changes_completed;
        if (manoeuvre_.return_after_overtake) ++counts_.overtakes_completed;
        manoeuvre_.kind = Manoeuvre::Kind::keep;
        manoeuvre_.from = manoeuvre_.to;
        manoeuvre_.sigma_hint = 0.0;
        manoeuvre_.sharpness_factor = 1.0;
        manoeuvre_.design_speed = 0.0;
      }
    } else {
      next = geometry::advance(plan.end(), 0.0, ds - plan.length());
    }
    plan = plan.tail(ds);
  }
  out.sigma = ds > 0 ? (next.kappa - q_.kappa) / ds : 0.0;
  q_ = next;
  speed_ = new_speed;
  // Report.
  out.q = q_;
  out.speed = speed_;
  out.acceleration = acceleration_;
  out.planner_status = status;
  switch (manoeuvre_.kind) {
    case Manoeuvre::Kind::keep: out.manoeuvre = "keep"; break;
    case Manoeuvre::Kind::abort: out.manoeuvre = "abort"; break;
    case Manoeuvre::Kind::change: out.manoeuvre = manoeuvre_.to > manoeuvre_.from ? "change_left" : "change_right"; break;
  }
  const CurveProjection after = road_.reference().project(xy(q_));
  const auto lane = road_.laneAt(after.lateral);
  out.lane = lane ? road_.lanes[*lane].sumo_index : -1;
  out.target_lane = road_.lanes[manoeuvre_.to].sumo_index;
  out.lateral_offset = road_.lanes[manoeuvre_.to].centre.project(xy(q_)).lateral;
  out.min_gap = kInf;
  out.min_ttc = kInf;
  for (const TrafficVehicle& v : traffic) {
    if (!overlapsLaterally(v.lateral, v.width, after.lateral, params_.ego_width)) continue;
    double gap, closing;
    if (v.s > after.s) {
      gap = v.s - v.length - after.s;
      closing = speed_ - v.speed;
    } else {
      gap = after.s - params_.ego_length - v.s;
      closing = v.speed - speed_;
    }
    out.min_gap = std::min(out.min_gap, gap);
    if (closing > 0) out.min_ttc = std::min(out.min_ttc, std::max(gap, 0.0) / closing);
  }
  out.plan_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - clock_start).count();
  return out;
}

}  // namespace ccpilot::control
