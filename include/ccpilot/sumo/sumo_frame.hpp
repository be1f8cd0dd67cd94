#pragma once
// The one place where ccpilot's frame meets SUMO's.
//
// ccpilot (geometry/configuration.hpp): x east, y north [m], heading θ
// counter-clockwise from +x [rad].
// SUMO (Vehicle::getPosition/getAngle/moveToXY, fcd output): the same net x, y
// [m]; angles in navigational degrees, 0 = north (+y), clockwise, in [0, 360).
//
// The controlled reference point of the ego IS SUMO's vehicle position, the
// centre of the front bumper, so positions pass through unchanged and only
// angles are converted. Pure functions: nothing here touches libsumo.

#include <array>

#include <Eigen/Core>

namespace ccpilot::sumo {

/// SUMO angle [deg, 0 = north, clockwise, in [0, 360)] of a ccpilot heading
/// [rad, CCW from +x]: angle = 90 − θ·180/π. Throws std::invalid_argument on
/// a non-finite heading.
double toSumoAngleDeg(double heading_rad);

/// ccpilot heading [rad, CCW from +x, in (−π, π]] of a SUMO angle [deg, any
/// finite value]. Throws std::invalid_argument on a non-finite angle.
double fromSumoAngleDeg(double sumo_angle_deg);

/// moveToXY keepRoute value that puts the vehicle exactly at the sent x, y and
/// angle, offsets between lanes included (bit 2); 0 and 1 snap it to a lane centre.
inline constexpr int kMoveToXYKeepExactPose = 2;
/// The same, mapped onto the vehicle's own route only (bit 1): on a net where
/// a ramp runs beside the carriageway, 2 alone maps it to whichever lane is
/// nearest and replaces its route (sumo-notes.md).
inline constexpr int kMoveToXYExactPoseOnRoute = 3;

/// A vehicle's rectangle in the ccpilot frame, corners counter-clockwise:
/// front right, front left, rear left, rear right.
struct Footprint {
  std::array<Eigen::Vector2d, 4> corners;
};

/// Rectangle of a vehicle whose front-bumper centre is `front_bumper`, facing
/// heading_rad, with the given length and width [m] (both > 0, else
/// std::invalid_argument naming the field and value).
Footprint vehicleFootprint(const Eigen::Vector2d& front_bumper, double heading_rad, double length_m,
                           double width_m);

/// The middle of a vehicle whose front-bumper centre is `front_bumper`,
/// facing heading_rad, length_m long.
Eigen::Vector2d vehicleMiddle(const Eigen::Vector2d& front_bumper, double heading_rad, double length_m);

/// True when the two rectangles share interior points (separating-axis test
/// on the four edge normals). Rectangles that only touch do not overlap.
bool footprintsOverlap(const Footprint& a, const Footprint& b);

}  // namespace ccpilot::sumo
