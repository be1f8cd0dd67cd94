#include "ccpilot/sumo/run_analysis.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "ccpilot/control/manoeuvre_metrics.hpp"

namespace ccpilot::sumo {
namespace {

using nlohmann::json;

control::RoadTrack roadTrack(const std::vector<FcdSample>& samples, const control::RoadModel& road, double length,
                             double width) {
  control::RoadTrack track;
  track.length = length;
  track.width = width;
  for (const auto& sample : samples) {
    const auto projection = road.reference().project({sample.x, sample.y});
    track.t.push_back(sample.t);
    track.s.push_back(projection.s);
    track.d.push_back(projection.lateral);
    track.speed.push_back(sample.speed_mps);
  }
  return track;
}

json optionalJson(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

}  // namespace

json executedManoeuvres(const FcdData& fcd, const std::string& ego, const control::RoadModel& road,
                        const std::vector<double>& ego_road_jerk, const VehicleSizes& sizes, double ego_length_m,
                        double ego_width_m) {
  std::vector<control::RoadLane> lanes;
  for (const auto& lane : road.lanes) lanes.push_back({lane.offset, lane.width});
  const control::RoadTrack ego_track = roadTrack(fcd.vehicle(ego), road, ego_length_m, ego_width_m);
  std::map<std::string, control::RoadTrack> others;
  for (const auto& [id, samples] : fcd.vehicles) {
    if (id == ego) continue;
    const auto size = sizes.count(id) ? sizes.at(id) : std::make_pair(5.0, 1.8);
    others.emplace(id, roadTrack(samples, road, size.first, size.second));
  }

  const auto changes = control::detectLaneChanges(ego_track.t, ego_track.d, ego_road_jerk, lanes);
  json lane_changes = json::array();
  for (const auto& c : changes)
    lane_changes.push_back({{"start_t", c.start_t}, {"end_t", c.end_t}, {"duration_s", c.duration_s},
                            {"lateral_m", c.lateral_m}, {"from_lane", road.lanes[c.from_lane].sumo_index},
                            {"to_lane", road.lanes[c.to_lane].sumo_index}, {"peak_abs_j_lat", c.peak_abs_jerk},
                            {"motion_s", c.motion_s}, {"jerk_floor", c.jerk_floor}, {"peak_over_floor", c.peakOverFloor()}});
  json overtakes = json::array();
  for (const auto& o : control::detectOvertakes(ego_track, changes, others, lanes))
    overtakes.push_back({{"vehicles", o.vehicles}, {"start_t", o.start_t}, {"end_t", o.end_t},
                         {"duration_s", o.duration_s()}});
  const control::NearestApproach near = control::nearestApproach(ego_track, others);
  const auto end_lane = ego_track.d.empty() ? std::nullopt : control::laneOf(ego_track.d.back(), lanes);
  return {{"lane_changes", lane_changes},
          {"fcd",
           {{"overtakes", overtakes},
            {"overtakes_completed", overtakes.size()},
            {"min_gap_m", optionalJson(near.min_gap_m)},
            {"min_ttc_s", optionalJson(near.min_ttc_s)},
            {"end_lane", end_lane ? json(road.lanes[*end_lane].sumo_index) : json(nullptr)}}}};
}

void writeComfortSeries(const std::filesystem::path& file, const std::vector<control::TimedPose>& poses,
                        const std::vector<double>& road_offset, const control::ComfortSeries& series) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << "t,x,y,speed,road_offset,road_a_lat,road_j_lat,a_lat,j_lat,j_lat_avg_0_5s,a_long\n" << std::setprecision(10);
  for (std::size_t i = 0; i < poses.size(); ++i)
    out << poses[i].t << ',' << poses[i].x << ',' << poses[i].y << ',' << series.speed[i] << ',' << road_offset[i]
        << ',' << series.road_lateral_acceleration[i] << ',' << series.road_lateral_jerk[i] << ','
        << series.lateral_acceleration[i] << ',' << series.lateral_jerk[i] << ',' << series.lateral_jerk_average[i]
        << ',' << series.longitudinal_acceleration[i] << '\n';
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace ccpilot::sumo
