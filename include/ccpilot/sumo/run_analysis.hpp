#pragma once
// What a run's executed trajectory (SUMO's fcd) says about its manoeuvres,
// the same way whoever drove the ego: lane changes, overtakes, nearest approach
// and the ego's final lane (control/manoeuvre_metrics.hpp on road coordinates),
// and the per-sample comfort series that the plots draw.
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ccpilot/control/comfort_metrics.hpp"
#include "ccpilot/control/corridor.hpp"
#include "ccpilot/control/manoeuvre_metrics.hpp"
#include "ccpilot/sumo/fcd_reader.hpp"

namespace ccpilot::sumo {

/// The corridor's lanes as one lane grid for the manoeuvre metrics: each lane
/// at its median lateral offset, and a point's offset taken relative to the
/// lane nearest to it, so a reference that shifts where lanes end or appear
/// does not read as lateral motion.
class LaneGrid {
 public:
  explicit LaneGrid(const control::Corridor& corridor);
  const std::vector<control::RoadLane>& lanes() const { return lanes_; }
  /// Lateral offset in the grid [m] of point p, whose road coordinates are
  /// `on_reference`: its lane's grid offset plus its distance from that lane's centre.
  double offset(const Eigen::Vector2d& p, const control::CurveProjection& on_reference) const;
  /// SUMO lane index under corridor lane `lane` at reference s.
  int sumoIndex(std::size_t lane, double s) const;

 private:
  const control::Corridor& corridor_;
  std::vector<control::RoadLane> lanes_;
};

/// Lane-grid offsets (LaneGrid::offset) of a vehicle's samples, each
/// projected onto the reference around the one before it.
std::vector<double> laneGridOffsets(const std::vector<FcdSample>& samples, const control::Corridor& corridor);

/// The lanes of a corridor's route: the net lanes of its chains (junction
/// lanes included) and the route edges they lie on.
class RouteLanes {
 public:
  explicit RouteLanes(const control::Corridor& corridor);
  enum class Kind {
    corridor,   ///< a lane of the corridor
    forbidden,  ///< another lane of a route edge: one the vehicle's class may not use
    off_route,  ///< a lane of another edge, or a junction lane toward one
  };
  Kind classify(const std::string& lane) const;

 private:
  std::set<std::string> edges_, lanes_;
};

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
nlohmann::json executedManoeuvres(const FcdData& fcd, const std::string& ego, const control::Corridor& corridor,
                                  const std::vector<double>& ego_road_jerk, const VehicleSizes& sizes,
                                  double ego_length_m, double ego_width_m);

/// Writes the ego's comfort series as CSV: t, x, y, speed, road_offset,
/// road_a_lat, road_j_lat, a_lat, j_lat, j_lat_avg_0_5s (vehicle frame), a_long.
/// `poses` and `road_offset` are the analysed samples. Throws std::runtime_error
/// naming the file when it cannot be written.
void writeComfortSeries(const std::filesystem::path& file, const std::vector<control::TimedPose>& poses,
                        const std::vector<double>& road_offset, const control::ComfortSeries& series);

}  // namespace ccpilot::sumo
