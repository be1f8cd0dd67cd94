#include "ccpilot/control/kinematic_simulator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ccpilot::control {
namespace {

using geometry::Configuration;
using geometry::Path;
using geometry::Segment;

// A command must start where the vehicle is; more than rounding apart is a caller's bug.
constexpr double kPoseMatchTolerance = 1e-9;  // [m] and [rad]

void requireDuration(double duration_s, const char* what) {
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) {
    std::ostringstream msg;
    msg << what << " must be finite and >= 0 s (got " << duration_s << ")";
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

KinematicSimulator::KinematicSimulator(const Configuration& start, double speed_mps)
    : state_(start), speed_mps_(speed_mps) {
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps)) {
    std::ostringstream msg;
    msg << "speed must be finite and > 0 m/s (got " << speed_mps << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.theta) ||
      !std::isfinite(start.kappa)) {
    std::ostringstream msg;
    msg << "start configuration must be finite (got " << start.x << ", " << start.y << ", " << start.theta
        << ", " << start.kappa << ")";
    throw std::invalid_argument(msg.str());
  }
}

Path KinematicSimulator::drive(const Path& command, double duration_s) {
  requireDuration(duration_s, "drive duration");
  const Configuration& c = command.start();
  const double miss = std::hypot(c.x - state_.x, c.y - state_.y);
  const double heading_miss = std::abs(geometry::wrapAngle(c.theta - state_.theta));
  if (!(miss <= kPoseMatchTolerance) || !(heading_miss <= kPoseMatchTolerance)) {
    std::ostringstream msg;
    msg << "command starts " << miss << " m, " << heading_miss << " rad away from the vehicle";
    throw std::invalid_argument(msg.str());
  }
  const double distance = speed_mps_ * duration_s;
  std::vector<Segment> segments = command.head(distance).segments();
  if (command.length() < distance) segments.push_back({distance - command.length(), command.end().kappa, 0.0});
  // Start exactly at the vehicle's pose, so rounding in the command never accumulates.
  Path driven({state_.x, state_.y, state_.theta, c.kappa}, std::move(segments));
  state_ = driven.end();
  time_s_ += duration_s;
  return driven;
}

Path KinematicSimulator::drive(const std::vector<SharpnessCommand>& profile) {
  std::vector<Segment> segments;
  double kappa = state_.kappa, duration_s = 0.0;
  for (const SharpnessCommand& piece : profile) {
    requireDuration(piece.duration_s, "sharpness command duration");
    const double length = speed_mps_ * piece.duration_s;
    segments.push_back({length, kappa, piece.sigma});
    kappa += piece.sigma * length;
    duration_s += piece.duration_s;
  }
  return drive(Path(state_, std::move(segments)), duration_s);
}

}  // namespace ccpilot::control
