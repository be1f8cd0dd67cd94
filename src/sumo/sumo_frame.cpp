#include "ccpilot/sumo/sumo_frame.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "ccpilot/geometry/configuration.hpp"

namespace ccpilot::sumo {
namespace {

constexpr double kDegreesPerRadian = 180.0 / geometry::kPi;
constexpr double kFullTurnDeg = 360.0;
constexpr double kNorthInCcpilotDeg = 90.0;

void requireFinite(const char* field, double value) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string(field) + " must be finite, got " + std::to_string(value));
  }
}

void requirePositive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(field) + " must be > 0, got " + std::to_string(value));
  }
}

/// Interval [min, max] of the rectangle's corners projected on `axis`.
std::pair<double, double> project(const Footprint& footprint, const Eigen::Vector2d& axis) {
  double low = footprint.corners[0].dot(axis);
  double high = low;
  for (const Eigen::Vector2d& corner : footprint.corners) {
    const double p = corner.dot(axis);
    low = std::min(low, p);
    high = std::max(high, p);
  }
  return {low, high};
}

/// True when one of a's two edge normals separates a from b.
bool hasSeparatingAxis(const Footprint& a, const Footprint& b) {
  // A rectangle's edges come in two parallel pairs: two normals suffice.
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d edge = a.corners[i + 1] - a.corners[i];
    const Eigen::Vector2d normal(-edge.y(), edge.x());
    const auto [a_low, a_high] = project(a, normal);
    const auto [b_low, b_high] = project(b, normal);
    if (a_high <= b_low || b_high <= a_low) return true;
  }
  return false;
}

}  // namespace

double toSumoAngleDeg(double heading_rad) {
  requireFinite("heading_rad", heading_rad);
  double angle = std::fmod(kNorthInCcpilotDeg - heading_rad * kDegreesPerRadian, kFullTurnDeg);
  if (angle < 0.0) angle += kFullTurnDeg;
  // fmod of a tiny negative value plus 360 rounds to 360, which is outside [0, 360).
  if (angle >= kFullTurnDeg) angle = 0.0;
  return angle;
}

double fromSumoAngleDeg(double sumo_angle_deg) {
  requireFinite("sumo_angle_deg", sumo_angle_deg);
  return geometry::wrapAngle((kNorthInCcpilotDeg - sumo_angle_deg) / kDegreesPerRadian);
}

Footprint vehicleFootprint(const Eigen::Vector2d& front_bumper, double heading_rad, double length_m,
                           double width_m) {
  requireFinite("front_bumper.x", front_bumper.x());
  requireFinite("front_bumper.y", front_bumper.y());
  requireFinite("heading_rad", heading_rad);
  requirePositive("length_m", length_m);
  requirePositive("width_m", width_m);
  const Eigen::Vector2d forward(std::cos(heading_rad), std::sin(heading_rad));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const Eigen::Vector2d half_width = 0.5 * width_m * left;
  const Eigen::Vector2d rear = front_bumper - length_m * forward;
  return Footprint{{front_bumper - half_width, front_bumper + half_width, rear + half_width, rear - half_width}};
}

Eigen::Vector2d vehicleMiddle(const Eigen::Vector2d& front_bumper, double heading_rad, double length_m) {
  return front_bumper - 0.5 * length_m * Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad));
}

bool footprintsOverlap(const Footprint& a, const Footprint& b) {
  return !hasSeparatingAxis(a, b) && !hasSeparatingAxis(b, a);
}

}  // namespace ccpilot::sumo
