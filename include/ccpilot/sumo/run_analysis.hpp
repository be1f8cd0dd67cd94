#pragma once
// What a run's executed trajectory (SUMO's fcd) says about its manoeuvres,
// the same way whoever drove the ego: lane changes, overtakes, nearest approach
// and the ego's final lane (control/manoeuvre_metrics.hpp on road coordinates),
// and the per-sample comfort series that the plots draw.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ccpilot/control/comfort_metrics.hpp"
#include "ccpilot/control/highway_controller.hpp"
#include "ccpilot/sumo/fcd_reader.hpp"

namespace ccpilot::sumo {

/// Vehicle id → (length, width) [m]; vehicles not listed count as 5 m × 1.8 m.
using VehicleSizes = std::map<std::string, std::pair<double, double>>;

/// Summary entries, to merge into summary.json:
///   "lane_changes": [{start_t, end_t, duration_s, lateral_m, from_lane, to_lane
///                     (SUMO lane indices), peak_abs_j_lat, motion_s, jerk_floor, peak_over_floor}],
///   "fcd": {"overtakes": [{vehicles, start_t, end_t, duration_s}], "overtakes_completed",
///           "min_gap_m", "min_ttc_s" (null when never applicable), "end_lane" (SUMO
///           index of the lane under the ego's last sample, null off the lanes)}.
/// `ego_road_jerk` is the road-frame lateral jerk of the ego's fcd samples
/// (ComfortSeries::road_lateral_jerk), one value a sample.
nlohmann::json executedManoeuvres(const FcdData& fcd, const std::string& ego, const control::RoadModel& road,
                                  const std::vector<double>& ego_road_jerk, const VehicleSizes& sizes,
                                  double ego_length_m, double ego_width_m);

/// Writes the ego's comfort series as CSV: t, x, y, speed, road_offset,
/// road_a_lat, road_j_lat, a_lat, j_lat, j_lat_avg_0_5s (vehicle frame), a_long.
/// `poses` and `road_offset` are the analysed samples. Throws std::runtime_error
/// naming the file when it cannot be written.
void writeComfortSeries(const std::filesystem::path& file, const std::vector<control::TimedPose>& poses,
                        const std::vector<double>& road_offset, const control::ComfortSeries& series);

}  // namespace ccpilot::sumo
