#pragma once
// Reader for SUMO's floating-car-data output (--fcd-output), the trajectory SUMO
// actually executed:
//   <fcd-export><timestep time="..."><vehicle id=".." x=".." y=".." angle=".."
//   speed=".." pos=".." lane=".." posLat=".." acceleration=".."/>...</timestep>...
// Write it with --precision 6 when derivatives are taken: the default 2 decimals
// (±0.005 m) become up to ±15 m/s³ of jerk at 0.1 s steps.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ccpilot/control/comfort_metrics.hpp"

namespace ccpilot::sumo {

/// One vehicle at one time step, in SUMO's units and frame. x, y, angle and speed
/// are required; the rest appear only when --fcd-output.attributes asks for them.
struct FcdSample {
  double t = 0.0;          ///< [s]
  double x = 0.0;          ///< front-bumper centre, net frame [m]
  double y = 0.0;          ///< [m]
  double angle_deg = 0.0;  ///< SUMO navigational angle: 0 = north, clockwise [deg]
  double speed_mps = 0.0;
  std::string lane;                         ///< lane id; empty when not written
  std::optional<double> pos_m;              ///< distance along the lane [m]
  std::optional<double> pos_lat_m;          ///< from the lane centre, positive = left [m]
  std::optional<double> acceleration_mps2;  ///< longitudinal, as SUMO computed it
};

/// Every vehicle's samples in time order. Persons and containers are ignored.
struct FcdData {
  std::filesystem::path file;
  std::map<std::string, std::vector<FcdSample>> vehicles;

  /// The samples of vehicle `id`; std::runtime_error naming the id and file if absent.
  const std::vector<FcdSample>& vehicle(const std::string& id) const;
};

/// Reads an fcd-output file. Throws std::runtime_error naming the file (and line)
/// when it cannot be opened, is not well-formed XML, is not <fcd-export>, or has a
/// missing or non-numeric required attribute, a non-numeric optional one, or a
/// vehicle whose time does not increase.
FcdData readFcd(const std::filesystem::path& file);

/// A vehicle's samples as comfort-metrics input: the same x, y (the front bumper is
/// ccpilot's reference point, see sumo_frame.hpp) and heading from SUMO's angle.
std::vector<control::TimedPose> toTimedPoses(const std::vector<FcdSample>& samples);

}  // namespace ccpilot::sumo
