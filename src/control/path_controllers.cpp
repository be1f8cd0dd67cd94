#include "ccpilot/control/path_controllers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ccpilot/control/kinematic_simulator.hpp"
#include "ccpilot/control/speed_bounds.hpp"

namespace ccpilot::control {
namespace {

using geometry::Configuration;
using geometry::Path;
using geometry::PlanStatus;

void requirePositive(const char* field, double value) {
  if (value > 0.0 && std::isfinite(value)) return;
  std::ostringstream msg;
  msg << "controller setting " << field << " must be finite and > 0 (got " << value << ")";
  throw std::invalid_argument(msg.str());
}

double commandLength(const ControllerSettings& settings) { return settings.speed_mps * settings.period_s; }

// What is left of `plan` after `driven` metres, re-based on the vehicle's state
// (equal up to rounding), so following it keeps κ exactly continuous.
Path restFrom(const Path& plan, double driven, const Configuration& state) {
  if (plan.length() <= driven) return Path();
  std::vector<geometry::Segment> segments = plan.tail(driven).segments();
  segments.front().kappa = state.kappa;
  return Path(state, std::move(segments));
}

}  // namespace

std::string_view toString(ControllerKind kind) { return kind == ControllerKind::dcc ? "dcc" : "pp"; }

std::optional<ControllerKind> controllerKindFromString(std::string_view name) {
  if (name == "dcc") return ControllerKind::dcc;
  if (name == "pp") return ControllerKind::pure_pursuit;
  return std::nullopt;
}

std::string_view toString(DccTarget target) { return target == DccTarget::shortest ? "shortest" : "loop-free"; }

std::optional<DccTarget> dccTargetFromString(std::string_view name) {
  if (name == "shortest") return DccTarget::shortest;
  if (name == "loop-free") return DccTarget::loop_free;
  return std::nullopt;
}

bool isLoopFree(const Path& path) {
  double net = 0.0;  // ∫κ ds, each piece κ·L + σ·L²/2 (eq. 1)
  for (const geometry::Segment& seg : path.segments()) net += seg.length * (seg.kappa + 0.5 * seg.sigma * seg.length);
  // net − wrapped is a whole number of turns (up to rounding): zero when it does not loop.
  return std::abs(net - geometry::wrapAngle(path.end().theta - path.start().theta)) < geometry::kPi;
}

std::string_view toString(CommandSource source) {
  switch (source) {
    case CommandSource::planned: return "planned";
    case CommandSource::previous_plan: return "previous_plan";
    case CommandSource::farther_target: return "farther_target";
    case CommandSource::unwind: return "unwind";
    case CommandSource::pure_pursuit: return "pure_pursuit";
  }
  return "planned";
}

void validate(const ControllerSettings& settings) {
  requirePositive("speed_mps", settings.speed_mps);
  requirePositive("lookahead_m", settings.lookahead_m);
  requirePositive("period_s", settings.period_s);
  requirePositive("kappa_max", settings.bounds.kappa_max);
  requirePositive("sigma_min", settings.bounds.sigma_min);
  if (!(settings.bounds.sigma_max >= settings.bounds.sigma_min) || !std::isfinite(settings.bounds.sigma_max)) {
    std::ostringstream msg;
    msg << "controller setting sigma_max must be finite and >= sigma_min = " << settings.bounds.sigma_min
        << " (got " << settings.bounds.sigma_max << ")";
    throw std::invalid_argument(msg.str());
  }
}

Configuration lookaheadTarget(const ReferencePath& reference, double s, double distance, double kappa_max) {
  Configuration target = reference.at(s + distance);
  target.kappa = std::clamp(target.kappa, -kappa_max, kappa_max);
  return target;
}

namespace {

// planDcc to the target `distance` ahead of s; on no_solution, nullopt and the reason appended to `why`.
std::optional<Path> planTo(const Configuration& q, const ReferencePath& reference, double s, double distance,
                           const ControllerSettings& settings, std::string& why) {
  const Configuration target = lookaheadTarget(reference, s, distance, settings.bounds.kappa_max);
  // Turns the short way only: where none reaches the target the controller's
  // fallbacks (previous plan, farther target, unwind) drive, as the paper's
  // DCC controller does; a loop the long way round is a planner answer.
  geometry::PlanResult plan =
      geometry::planDcc(q, target, settings.bounds, settings.alphas, geometry::Loops::never);
  if (plan.status == PlanStatus::error) throw std::runtime_error("DCC controller: " + plan.message);
  if (plan.ok()) return std::move(plan.path);
  std::ostringstream note;
  note << (why.empty() ? "" : "; ") << "no DCC path to the target at " << distance << " m: " << plan.message;
  why += note.str();
  return std::nullopt;
}

// DccTarget::loop_free: the first target from s + LA on, kStretchStep apart, up
// to kMaxStretch beyond LA and the reference's end, whose shortest DCC is
// loop-free; nullopt if there is none (the planner's failures are not reasons).
std::optional<Command> loopFreeCommand(const Configuration& q, const ReferencePath& reference, double s,
                                       const ControllerSettings& settings) {
  const double last = std::min(settings.lookahead_m + kMaxStretch, reference.length() - s);
  for (int k = 1;; ++k) {
    const double distance = settings.lookahead_m + k * kStretchStep;
    if (distance > last) return std::nullopt;
    std::string ignored;
    if (auto plan = planTo(q, reference, s, distance, settings, ignored); plan && isLoopFree(*plan))
      return Command{std::move(*plan), CommandSource::planned, "", distance};
  }
}

}  // namespace

Command dccCommand(const Configuration& q, const ReferencePath& reference, double s,
                   const ControllerSettings& settings, const Path& previous_rest) {
  std::string why;
  const double la = settings.lookahead_m;
  std::optional<Path> plan = planTo(q, reference, s, la, settings, why);
  if (settings.target == DccTarget::loop_free && !(plan && isLoopFree(*plan)))
    if (std::optional<Command> stretched = loopFreeCommand(q, reference, s, settings)) return std::move(*stretched);
  if (plan) return {std::move(*plan), CommandSource::planned, why, la};
  if (!previous_rest.empty()) return {previous_rest, CommandSource::previous_plan, why, 0.0};
  if (auto farther = planTo(q, reference, s, 2.0 * la, settings, why))
    return {std::move(*farther), CommandSource::farther_target, why, 2.0 * la};
  return {unwindPath(q, settings), CommandSource::unwind, why, 0.0};
}

Path unwindPath(const Configuration& q, const ControllerSettings& settings) {
  const double length = commandLength(settings);
  const double sigma_max = settings.bounds.sigma_max;
  const double unwind = std::min(std::abs(q.kappa) / sigma_max, length);
  std::vector<geometry::Segment> segments;
  if (unwind > 0.0) segments.push_back({unwind, q.kappa, -std::copysign(sigma_max, q.kappa)});
  if (length > unwind) segments.push_back({length - unwind, 0.0, 0.0});
  return Path(q, std::move(segments));
}

Command purePursuitCommand(const Configuration& q, const ReferencePath& reference, double s,
                           const ControllerSettings& settings) {
  const Configuration target = reference.at(s + settings.lookahead_m);
  const double kappa = purePursuitCurvature(q, target.x, target.y, settings.bounds.kappa_max);
  return {Path({q.x, q.y, q.theta, kappa}, {{commandLength(settings), kappa, 0.0}}), CommandSource::pure_pursuit,
          "", settings.lookahead_m};
}

Command controllerCommand(const Configuration& q, const ReferencePath& reference, double s,
                          const ControllerSettings& settings, const Path& previous_rest) {
  return settings.kind == ControllerKind::dcc ? dccCommand(q, reference, s, settings, previous_rest)
                                              : purePursuitCommand(q, reference, s, settings);
}

double trackingWindow(const ControllerSettings& settings) { return settings.lookahead_m + 1.0; }

ClosedLoopRun runClosedLoop(const ReferencePath& reference, const Configuration& start,
                            const ControllerSettings& settings, double max_duration_s) {
  validate(settings);
  if (!(max_duration_s > 0.0) || !std::isfinite(max_duration_s)) {
    std::ostringstream msg;
    msg << "max_duration_s must be finite and > 0 (got " << max_duration_s << ")";
    throw std::invalid_argument(msg.str());
  }
  KinematicSimulator vehicle(start, settings.speed_mps);
  const double window = trackingWindow(settings);
  ClosedLoopRun run;
  ReferenceProjection nearest = reference.project(start.x, start.y);
  double progress = nearest.s;
  // Period count, not accumulated time, decides the end: no drift in t.
  const auto periods = std::size_t(std::ceil(max_duration_s / settings.period_s - 1e-9));
  Path rest;  // of the last DCC plan, from the vehicle's state
  for (std::size_t k = 0; k < periods && progress < reference.length(); ++k) {
    const Configuration q = vehicle.state();
    Command command = controllerCommand(q, reference, progress, settings, rest);
    geometry::Path driven = vehicle.drive(command.path, settings.period_s);
    rest = command.source == CommandSource::unwind || command.source == CommandSource::pure_pursuit
               ? Path()
               : restFrom(command.path, commandLength(settings), vehicle.state());
    run.steps.push_back({double(k) * settings.period_s, q, progress, nearest, std::move(driven), command.source,
                         std::move(command.note), command.target_distance_m});
    const Configuration& now = vehicle.state();
    progress = reference.project(now.x, now.y, progress, progress + window).s;
    nearest = reference.project(now.x, now.y, progress - window, progress + window);
  }
  run.final_t_s = double(run.steps.size()) * settings.period_s;
  run.final_state = vehicle.state();
  run.final_progress_s = progress;
  run.final_nearest = nearest;
  run.reached_end = progress >= reference.length();
  return run;
}

}  // namespace ccpilot::control
