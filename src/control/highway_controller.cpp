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
constexpr double kCurvatureSampleM = CorridorLane::kPeakCurvatureStepM;
// Points near the ego (a plan's points, its fixed end point) are projected
// onto curves within this of its position [m].
constexpr double kSearchWindowM = 500.0;
// The ego's own pose is projected within this of where it was last (plus a
// step's travel where it moved since): the window's segments are searched,
// and the fleet's steps spent 40 % of their time here with the wide one [m].
constexpr double kEgoSearchWindowM = 20.0;
// A standing obstacle (a lane's end, a red signal) is braked for once stopping
// short of it takes this fraction of the comfortable deceleration.
constexpr double kStopBrakingFraction = 0.75;
// No overtake when the ego's lane, or the one it would pass in, ends within this [m].
constexpr double kNoOvertakeBeforeLaneEndM = 2000.0;
// No return to a lane that ends within this [m] (unless the route needs it).
constexpr double kNoReturnBeforeLaneEndM = 1000.0;
// A vehicle slower than this past a junction's exit counts as standing in the
// way of whoever would leave the junction behind it [m/s].
constexpr double kQueueSpeed = 2.0;
// A lane change that has taken the ego less than this off its lane's centre
// is called off by keeping that lane [m].
constexpr double kBarelyBegunM = 0.3;

// A lane back onto which lane keeping aims farther than two targets ahead
// runs at most this curved there (R ≥ 400 m, a motorway's curves) [1/m].
constexpr double kStraightForFarTargets = 2.5e-3;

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

HighwayController::HighwayController(std::shared_ptr<const Corridor> corridor, HighwayParams params,
                                     std::vector<CommandedChange> commands)
    : corridor_(std::move(corridor)), params_(params), commands_(std::move(commands)) {
  if (!corridor_ || corridor_->lanes().empty()) throw std::invalid_argument("the corridor has no lane for the ego");
  std::sort(commands_.begin(), commands_.end(),
            [](const CommandedChange& a, const CommandedChange& b) { return a.time < b.time; });
}

void HighwayController::setCorridor(std::shared_ptr<const Corridor> corridor) {
  if (!corridor || corridor->lanes().empty()) throw std::invalid_argument("the corridor has no lane for the ego");
  const CurveProjection here = corridor->project(xy(q_));
  // A lane of the old corridor is the new one nearest its centre beside the ego.
  const auto carried = [&](std::size_t lane) {
    const CorridorLane& l = corridor_->lanes()[lane];
    const Configuration c = l.centre.at(l.centreAt(std::clamp(here_.s, l.s_begin, l.s_end)));
    const CurveProjection p = corridor->reference().project({c.x, c.y}, here.s - kSearchWindowM, here.s + kSearchWindowM);
    return corridor->nearestLane(p.s, p.lateral);
  };
  manoeuvre_.from = carried(manoeuvre_.from);
  manoeuvre_.to = carried(manoeuvre_.to);
  if (merge_lane_) merge_lane_ = carried(*merge_lane_);
  corridor_ = std::move(corridor);
  here_ = here;
  // The fixed end point stays where it is; its parameter is the new centre's.
  manoeuvre_.target_s = onLane(manoeuvre_.to, xy(manoeuvre_.target), kSearchWindowM).s;
}

void HighwayController::reset(const Configuration& q, double speed) {
  q_ = q;
  speed_ = speed;
  acceleration_ = 0.0;
  here_ = corridor_->project(xy(q));
  manoeuvre_ = {};
  manoeuvre_.from = manoeuvre_.to = corridor_->nearestLane(here_.s, here_.lateral);
}

CurveProjection HighwayController::project(const Eigen::Vector2d& p, double reach) const {
  return corridor_->reference().project(p, here_.s - reach, here_.s + reach);
}

CurveProjection HighwayController::onLane(std::size_t lane, const Eigen::Vector2d& p, double reach) const {
  const CorridorLane& l = corridor_->lanes()[lane];
  const double u = l.centreAt(here_.s);
  return l.centre.project(p, u - reach, u + reach);
}

geometry::CurvatureBounds HighwayController::boundsFor(double kappa_a, double kappa_b, double speed) const {
  return manoeuvreBounds(std::max(speed, 1.0), params_.comfort, kappa_a, kappa_b);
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

double HighwayController::desiredSpeed(std::size_t lane, double s) const {
  const double limit = corridor_->lanes()[lane].speedLimitAt(s);
  return limit > 0 ? std::min(params_.max_speed, limit * params_.speed_factor) : params_.max_speed;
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
  // No loops: a road target a DCC reaches only by going round is not one to drive to.
  if (!r.ok()) r = geometry::planDcc(q_, target, bounds, {1.0, 1.0, 1.0, 1.0}, geometry::Loops::never);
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

std::optional<double> HighwayController::laneChangeSpeed(std::size_t from, std::size_t lane, double s,
                                                        double duration,
                                                        const std::vector<TrafficVehicle>& traffic) const {
  const CorridorLane& l = corridor_->lanes()[lane];
  const CorridorLane& own = corridor_->lanes()[from];
  const double l_offset = l.offsetAt(s), l_width = l.widthAt(s);
  const double own_offset = own.offsetAt(s), own_width = own.widthAt(s);
  // SUMO's vehicles only react once the ego's bumper crosses, so the gaps are
  // judged on constant speeds for them and, for the ego, on what the
  // longitudinal law will do: a slower leader close ahead in its own lane
  // holds it at its speed until it has moved clear (about half the change).
  const double top_speed = std::max(speed_, desiredSpeed(lane, s));
  bool held = false;
  for (const TrafficVehicle& v : traffic) {
    const double gap = v.s - v.length - s;
    held = held || (gap > 0 && overlapsLaterally(v.lateral, v.width, own_offset, own_width) && v.speed < top_speed &&
                    gap < 2.0 * (params_.standstill_gap + params_.time_headway * speed_));
  }
  const PredictedEgoMotion lagging{speed_, params_.max_acceleration, top_speed, held ? 0.5 * duration : 0.0};
  const PredictedEgoMotion leading{speed_, params_.max_acceleration, top_speed, 0.0};  // toward a lead: at once
  for (const TrafficVehicle& v : traffic) {
    if (!overlapsLaterally(v.lateral, v.width, l_offset, l_width)) continue;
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
  // The lanes the ego is on and heading for: their limits and the curvature ahead.
  const std::size_t lanes_ahead[] = {manoeuvre_.from, manoeuvre_.to};
  for (std::size_t k = 0; k < (manoeuvre_.from == manoeuvre_.to ? 1u : 2u); ++k) {
    limit = std::min(limit, desiredSpeed(lanes_ahead[k], s));
    const std::vector<double>& samples = corridor_->lanes()[lanes_ahead[k]].peak_curvature;
    const double u = std::max(corridor_->lanes()[lanes_ahead[k]].centreAt(s), 0.0);
    const auto first = std::size_t(u / kCurvatureSampleM);
    const auto last = std::min(samples.size(), std::size_t((u + horizon) / kCurvatureSampleM) + 2);
    for (std::size_t i = first; i < last; ++i) {
      if (samples[i] == 0.0) continue;
      const double ds = std::max(double(i) * kCurvatureSampleM - u, 0.0);
      const double curve_speed = std::sqrt(0.95 * params_.comfort.lateral_acceleration_max / samples[i]);
      limit = std::min(limit, std::sqrt(curve_speed * curve_speed + 2.0 * braking * ds));
    }
  }
  limit = std::min(limit, manoeuvreSpeedCap());
  if (merge_lane_ && manoeuvre_.kind == Manoeuvre::Kind::keep)
    if (const auto aligned = gapAlignedSpeed(*merge_lane_, s, traffic)) limit = std::min(limit, *aligned);
  // Leader: the nearest vehicle ahead overlapping the ego's lane(s) — its own
  // and, during a manoeuvre, the target lane; a vehicle in the lane being
  // left only until the ego's plan will have taken it clear of it.
  double gap = kInf, leader_speed = 0.0;
  const CorridorLane& target = corridor_->lanes()[manoeuvre_.to];
  const double target_offset = target.offsetAt(s), target_width = target.widthAt(s);
  const bool manoeuvring = manoeuvre_.kind != Manoeuvre::Kind::keep;
  for (const TrafficVehicle& v : traffic) {
    const bool in_target = manoeuvring && overlapsLaterally(v.lateral, v.width, target_offset, target_width);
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
  // Where the ego must stop: the end of a lane it stays on (a mandatory change
  // found no gap; the end of the lane it leaves too, while the change ends
  // beyond it), a red signal's stop line. Braked for at the constant
  // deceleration that stops it there, once that takes a fair part of the
  // comfortable one, and held there.
  double stop_gap = kInf;
  const auto lane_end = [&](std::size_t lane) {
    const CorridorLane& l = corridor_->lanes()[lane];
    if (!l.continues) stop_gap = std::min(stop_gap, l.s_end - s - 1.0);
  };
  lane_end(manoeuvre_.to);
  if (manoeuvring && manoeuvre_.from != manoeuvre_.to &&
      project(xy(manoeuvre_.target), kSearchWindowM).s > corridor_->lanes()[manoeuvre_.from].s_end)
    lane_end(manoeuvre_.from);
  if (stop_line_s_) stop_gap = std::min(stop_gap, *stop_line_s_ - s - 1.0);
  // A junction is entered only with room to leave it (SUMO's drivers keep
  // junctions clear too): a queue whose last vehicle stands less than the
  // ego's length past the exit holds the ego at the entry, off the junction's
  // lanes — if it can still stop there comfortably (else it is committed).
  if (const CorridorLane::Junction* junction = target.nextJunction(s)) {
    const double to_entry = junction->entry_s - s - 1.0;
    const double room_needed = junction->exit_s + params_.ego_length + params_.standstill_gap;
    if (speed_ * speed_ <= 2.0 * b * std::max(to_entry - params_.standstill_gap, 0.0))
      for (const TrafficVehicle& v : traffic)
        if (v.speed < kQueueSpeed && v.s > junction->entry_s && v.s - v.length < room_needed &&
            overlapsLaterally(v.lateral, v.width, target.offsetAt(v.s), target.widthAt(v.s)))
          stop_gap = std::min(stop_gap, to_entry);
  }
  bool urgent_stop = false;
  if (std::isfinite(stop_gap)) {
    if (stop_gap < params_.standstill_gap) {
      idm = std::min(idm, -speed_ / std::max(dt, 1e-3));
      urgent_stop = speed_ > 0.0;
    } else {
      const double needed = speed_ * speed_ / (2.0 * (stop_gap - params_.standstill_gap + 1e-3));
      if (needed >= kStopBrakingFraction * b) idm = std::min(idm, -needed);
      urgent_stop = needed > b;
    }
  }
  idm = std::max(idm, -params_.emergency_deceleration);
  // Jerk-limited, except where stopping short of the leader (or a stop point)
  // at constant deceleration takes more than the comfortable one (IDM itself
  // brakes harder than that early on, with time to spare).
  const double jerk_step = params_.longitudinal_jerk_max * dt;
  const double closing = speed_ - leader_speed;
  const bool urgent = urgent_stop || (std::isfinite(gap) && closing > 0.0 &&
                                      closing * closing > 2.0 * b * std::max(gap - params_.standstill_gap, 0.0));
  if (urgent) return std::max(idm, acceleration_ - 4.0 * jerk_step);
  return std::clamp(idm, acceleration_ - jerk_step, acceleration_ + jerk_step);
}

std::optional<double> HighwayController::gapAlignedSpeed(std::size_t lane, double s,
                                                        const std::vector<TrafficVehicle>& traffic) const {
  // The vehicles in the lane to merge into, front to back, and the gaps
  // between them (the open road before the first and after the last).
  const CorridorLane& l = corridor_->lanes()[lane];
  const double offset = l.offsetAt(s), width = l.widthAt(s);
  std::vector<const TrafficVehicle*> in_lane;
  for (const TrafficVehicle& v : traffic)
    if (overlapsLaterally(v.lateral, v.width, offset, width)) in_lane.push_back(&v);
  if (in_lane.empty()) return std::nullopt;
  std::sort(in_lane.begin(), in_lane.end(), [](const auto* a, const auto* b) { return a->s > b->s; });
  // Of the gaps long enough for the ego with the accepted lead and lag gaps,
  // the one whose middle is nearest; the ego's speed then tracks the gap's
  // (its leader's, or its follower's at the back) and closes on its middle
  // over kGapAlignTime.
  constexpr double kGapAlignTime = 5.0;  // [s]
  std::optional<double> best_speed;
  double best_distance = kInf;
  for (std::size_t k = 0; k <= in_lane.size(); ++k) {
    const TrafficVehicle* lead = k > 0 ? in_lane[k - 1] : nullptr;
    const TrafficVehicle* lag = k < in_lane.size() ? in_lane[k] : nullptr;
    const double front_room = params_.min_gap + params_.safe_time_gap * speed_;
    const double back_room = lag ? params_.min_gap + params_.safe_time_gap * lag->speed : 0.0;
    const double lead_rear = lead ? lead->s - lead->length : kInf, lag_front = lag ? lag->s : -kInf;
    const double spare = lead_rear - lag_front - params_.ego_length - front_room - back_room;
    if (spare < 0.0) continue;
    const double aim = lead ? (lag ? lead_rear - front_room - 0.5 * spare : lead_rear - front_room)
                            : lag_front + back_room + params_.ego_length;
    const double distance = std::abs(aim - s);
    if (distance >= best_distance) continue;
    best_distance = distance;
    best_speed = std::max(0.0, (lead ? lead->speed : lag->speed) + (aim - s) / kGapAlignTime);
  }
  return best_speed;
}

bool HighwayController::movesClearBeforeReaching(const TrafficVehicle& v) const {
  // Along the plan: the first point laterally clear of v, and whether the ego
  // gets there with min_gap to spare at both vehicles' present speeds.
  constexpr int kSamples = 16;
  const Path& plan = manoeuvre_.plan;
  const double half_widths = 0.5 * (params_.ego_width + v.width);
  for (int i = 1; i <= kSamples; ++i) {
    const double along = plan.length() * i / kSamples;
    const CurveProjection p = project(xy(plan.at(along)), kSearchWindowM);
    if (std::abs(p.lateral - v.lateral) < half_widths) continue;
    const double time = along / std::max(speed_, 1.0);
    return p.s + params_.min_gap < v.s - v.length + v.speed * time;
  }
  return false;
}

bool HighwayController::startChange(std::size_t to, double design_speed, bool overtake,
                                    bool return_after_overtake, const std::string& overtaken) {
  const CorridorLane& lane = corridor_->lanes()[to];
  const CorridorLane& from = corridor_->lanes()[manoeuvre_.to];
  const double lateral_distance = lane.offsetAt(here_.s) - here_.lateral;
  // Designed for the highest speed it can reach: the ego's now or at its end.
  design_speed = std::max(design_speed, speed_);
  // Longer than the bounds need where it can; where the lane being left ends,
  // the ego must be over the line before it does, so shorter ones come last
  // (their sharpness is then above the jerk target, and the figures show it).
  const double room = from.continues ? kInf : from.s_end - here_.s;
  for (double stretch : {1.0, 1.2, 1.5, 0.8, 0.65}) {
    const double length = stretch * laneChangeLength(lateral_distance, design_speed);
    if (stretch > 1.0 && 0.6 * length > room) continue;
    if (stretch < 1.0 && 0.6 * length / stretch <= room) break;  // the full length fitted: no need
    const double target_s = lanePosition(to, xy(q_), kEgoSearchWindowM) + length;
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
  const CorridorLane& own = corridor_->lanes()[here];
  if (manoeuvre_.kind == Manoeuvre::Kind::change) {
    // Abort if the target lane stops being safe while most of the change is
    // ahead: judged as the change was begun (from the lane being left, over
    // the same horizon), so a start is not called off the next step by a
    // stricter test of the same traffic (in a fleet, half the starts were).
    const double remaining = manoeuvre_.plan.length();
    const bool early = corridor_->laneAt(s, lateral).value_or(manoeuvre_.from) == manoeuvre_.from;
    if (early && remaining > 0.3 * laneChangeLength(3.5, speed_) &&
        !laneChangeSpeed(manoeuvre_.from, manoeuvre_.to, s, std::min(remaining / std::max(speed_, 1.0), duration),
                         traffic)) {
      const std::size_t back = manoeuvre_.from;
      if (startChange(back, speed_, false, false, "")) {
        manoeuvre_.kind = Manoeuvre::Kind::abort;
        --counts_.lane_changes_started;  // an abort is not a new lane change
        ++counts_.lane_changes_aborted;
      } else if (std::abs(onLane(back, xy(q_), kEgoSearchWindowM).lateral) < kBarelyBegunM) {
        // Barely begun (no path back so short): lane keeping on the lane it
        // is still on takes it back to the centre.
        manoeuvre_ = Manoeuvre{};
        manoeuvre_.from = manoeuvre_.to = back;
        manoeuvre_.target_s = lanePosition(back, xy(q_), kEgoSearchWindowM);
        ++counts_.lane_changes_aborted;
      }
    }
    return;
  }
  if (manoeuvre_.kind != Manoeuvre::Kind::keep) return;
  // The route comes first: a lane that ends is left in time.
  if (mandatoryChange(t, s, traffic)) return;
  // Commanded changes (scenario tests) wait for a safe gap, up to the timeout.
  if (!commands_.empty() && t >= commands_.front().time) {
    const CommandedChange command = commands_.front();
    const auto to = corridor_->neighbour(here, s, command.direction);
    if (!to) {
      decideCommand("refused", noLaneThatWay(command.direction, own.pieceAtReference(s).id), t);
    } else if (const auto speed = laneChangeSpeed(here, *to, s, duration, traffic);
               speed && startChange(*to, *speed, false, false, "")) {
      decideCommand("done", "", t);
    } else if (t - command.time >= params_.command_timeout) {
      decideCommand("timed_out", "no safe gap to lane " + corridor_->lanes()[*to].pieceAtReference(s).id + " within " +
                                     std::to_string(int(std::lround(params_.command_timeout))) + " s",
                    t);
    }
    return;
  }
  if (!params_.overtaking) return;
  // Overtake a slower leader on the current lane through the lane to the
  // left, unless either lane ends before the overtake would be over.
  const TrafficVehicle* leader = nullptr;
  const double own_offset = own.offsetAt(s), own_width = own.widthAt(s);
  for (const TrafficVehicle& v : traffic) {
    const double gap = v.s - v.length - s;
    if (gap > 0 && overlapsLaterally(v.lateral, v.width, own_offset, own_width) && (!leader || v.s < leader->s))
      leader = &v;
  }
  const double desired = desiredSpeed(here, s);
  const auto left = corridor_->neighbour(here, s, +1);
  if (leader && left && leader->speed < desired - 1.0 &&
      leader->s - leader->length - s < std::max(80.0, 5.0 * speed_) &&
      corridor_->remaining(here, s) > kNoOvertakeBeforeLaneEndM &&
      corridor_->remaining(*left, s) > kNoOvertakeBeforeLaneEndM) {
    if (const auto speed = laneChangeSpeed(here, *left, s, duration, traffic)) {
      startChange(*left, *speed, true, false, std::string(leader->id));
      return;
    }
  }
  // Keep right: return once the overtaken vehicle is safely behind and the
  // right lane has no slower leader close ahead and does not end soon.
  const auto right = corridor_->neighbour(here, s, -1);
  if (params_.keep_right && right && corridor_->remaining(*right, s) > kNoReturnBeforeLaneEndM) {
    const CorridorLane& r = corridor_->lanes()[*right];
    const double right_offset = r.offsetAt(s), right_width = r.widthAt(s);
    for (const TrafficVehicle& v : traffic) {
      if (!overlapsLaterally(v.lateral, v.width, right_offset, right_width)) continue;
      const double gap = v.s - v.length - s;
      if (gap > -params_.ego_length && gap < std::max(100.0, 6.0 * speed_) && v.speed < desired - 1.0) return;
    }
    if (const auto speed = laneChangeSpeed(here, *right, s, duration, traffic)) {
      const bool was_overtake = !overtaken_.empty();
      if (startChange(*right, *speed, false, was_overtake, overtaken_)) overtaken_.clear();
    }
  }
}

bool HighwayController::mandatoryChange(double t, double s, const std::vector<TrafficVehicle>& traffic) {
  const std::size_t here = manoeuvre_.to;
  const auto need = corridor_->requiredChange(here, s);
  if (!need) return false;
  // Due once what is left of the lane is within what the changes take at this
  // speed, plus 10 s of travel each to wait for a gap, plus a margin.
  const double left = corridor_->remaining(here, s);
  const double change = laneChangeLength(3.5, std::max(speed_, 10.0));
  merge_lane_.reset();
  if (left > need->count * (change + 10.0 * speed_) + 200.0) return false;
  const double duration = laneChangeLength(3.5, speed_) / std::max(speed_, 1.0);
  merge_lane_ = need->toward;  // until a gap is taken, the speed lines the ego up with one
  if (const auto speed = laneChangeSpeed(here, need->toward, s, duration, traffic);
      speed && startChange(need->toward, *speed, false, false, "")) {
    merge_lane_.reset();
    manoeuvre_.mandatory = true;
    ++counts_.mandatory_changes_started;
    const CorridorLane& own = corridor_->lanes()[here];
    mandatory_.push_back({t, own.pieceAtReference(s).id, left});
  }
  return true;
}

std::string sideName(int direction) { return direction > 0 ? "left" : "right"; }

std::string noLaneThatWay(int direction, const std::string& lane) {
  return "no drivable lane to the " + sideName(direction) + " of lane " + lane;
}

void HighwayController::completeManoeuvre() {
  ++counts_.lane_changes_completed;
  if (manoeuvre_.return_after_overtake) ++counts_.overtakes_completed;
  manoeuvre_.kind = Manoeuvre::Kind::keep;
  manoeuvre_.from = manoeuvre_.to;
  manoeuvre_.sigma_hint = 0.0;
  manoeuvre_.sharpness_factor = 1.0;
  manoeuvre_.design_speed = 0.0;
  manoeuvre_.mandatory = false;
}

double HighwayController::lanePosition(std::size_t lane, const Eigen::Vector2d& p, double reach) const {
  return onLane(lane, p, reach).s;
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
  const CurveProjection here = here_;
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
  const CorridorLane& target_lane = corridor_->lanes()[manoeuvre_.to];
  std::string status;
  Configuration next;
  if (params_.lateral == LateralController::pure_pursuit) {
    // Baseline: curvature toward the target lane's point at the look-ahead
    // distance, applied as an arc for the whole step (it jumps; eq. of §2.3).
    const double lookahead = std::max(15.0, params_.pure_pursuit_lookahead_time * speed_);
    const Configuration aim = target_lane.centre.at(lanePosition(manoeuvre_.to, xy(q_), kEgoSearchWindowM) + lookahead);
    const geometry::CurvatureBounds b = boundsFor(0.0, aim.kappa, speed_);
    Configuration q = q_;
    q.kappa = purePursuitCurvature(q_, aim.x, aim.y, b.kappa_max);
    next = geometry::advance(q, 0.0, ds);
    out.plan = Path(q, {{ds, q.kappa, 0.0}});
    status = "pure_pursuit";
    if (manoeuvre_.kind != Manoeuvre::Kind::keep && std::abs(onLane(manoeuvre_.to, xy(next), kEgoSearchWindowM + ds).lateral) < 0.1)
      completeManoeuvre();
  } else {
    const double lane_s = lanePosition(manoeuvre_.to, xy(q_), kEgoSearchWindowM);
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
      // Back onto the lane: the nearest end point on it the bounds reach (from a
      // change called off as it began, heading off the lane and turning, that
      // is up to four targets' distance away at road speed, where the lane
      // runs straight that far: around an urban corner a far target would
      // leave the lane for as long). A lane whose curvature steps (an arc
      // joined to a straight, as nets often are) cannot be followed within
      // σmax(v): then the sharpness bound is relaxed, and the measured jerk
      // shows what the road demanded.
      const double base = std::max(60.0, params_.keep_lane_target_time * speed_);
      double farthest = 2.0;  // targets ahead, in units of base
      while (farthest < 4.0 &&
             target_lane.peakCurvature(lane_s, lane_s + (farthest + 1.0) * base) <= kStraightForFarTargets)
        farthest += 1.0;
      for (double sharpness_factor : {1.0, 2.0, 4.0, 8.0}) {
        for (double stretch : {1.0, 1.5, 2.0, 3.0, 4.0}) {
          if (stretch > farthest) break;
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
      if (manoeuvre_.kind != Manoeuvre::Kind::keep) completeManoeuvre();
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
  here_ = project(xy(q_), kEgoSearchWindowM + ds);
  const CurveProjection after = here_;
  const CorridorLane& to = corridor_->lanes()[manoeuvre_.to];
  switch (manoeuvre_.kind) {
    case Manoeuvre::Kind::keep: out.manoeuvre = "keep"; break;
    case Manoeuvre::Kind::abort: out.manoeuvre = "abort"; break;
    case Manoeuvre::Kind::change:
      out.manoeuvre =
          to.offsetAt(after.s) > corridor_->lanes()[manoeuvre_.from].offsetAt(after.s) ? "change_left" : "change_right";
      break;
  }
  out.mandatory = manoeuvre_.mandatory;
  if (const auto lane = corridor_->laneAt(after.s, after.lateral)) {
    const CorridorLane::Piece& piece = corridor_->lanes()[*lane].pieceAtReference(after.s);
    out.lane = piece.sumo_index;
    out.lane_id = piece.id;
  }
  out.target_lane = to.pieceAtReference(after.s).sumo_index;
  out.lateral_offset = onLane(manoeuvre_.to, xy(q_), kEgoSearchWindowM).lateral;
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
