#include "ccpilot/sumo/run_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "ccpilot/control/manoeuvre_metrics.hpp"

namespace ccpilot::sumo {
namespace {

using nlohmann::json;

// Samples farther than this from the ego at the same time play no part in
// its manoeuvres (and would project onto far parts of a long route) [m].
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNearEgoM = 300.0;
// A track is projected around its previous position, this far either way [m].
constexpr double kTrackWindowM = 100.0;

control::RoadTrack roadTrack(const std::vector<FcdSample>& samples, const control::Corridor& corridor,
                             const LaneGrid& grid, double length, double width,
                             const std::map<long, const FcdSample*>* near_ego) {
  control::RoadTrack track;
  track.length = length;
  track.width = width;
  bool tracking = false;  // the sample before was projected: search around it
  double last_s = 0.0;
  for (const auto& sample : samples) {
    if (near_ego) {
      const auto it = near_ego->find(std::lround(sample.t * 1000));
      if (it == near_ego->end() || std::hypot(it->second->x - sample.x, it->second->y - sample.y) > kNearEgoM) {
        tracking = false;
        continue;
      }
    }
    const Eigen::Vector2d p(sample.x, sample.y);
    const control::CurveProjection projection =
        tracking ? corridor.reference().project(p, last_s - kTrackWindowM, last_s + kTrackWindowM)
                 : corridor.project(p);
    tracking = true;
    last_s = projection.s;
    track.t.push_back(sample.t);
    track.s.push_back(projection.s);
    track.d.push_back(grid.offset(p, projection));
    track.speed.push_back(sample.speed_mps);
  }
  return track;
}

json optionalJson(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

}  // namespace

LaneGrid::LaneGrid(const control::Corridor& corridor) : corridor_(corridor) {
  for (const control::CorridorLane& lane : corridor.lanes()) {
    std::vector<double> d = lane.offset_samples_d;
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    lanes_.push_back({d[d.size() / 2], lane.pieces.front().width});
  }
}

double LaneGrid::offset(const Eigen::Vector2d& p, const control::CurveProjection& on_reference) const {
  // The two lanes nearest the point, each giving its grid offset plus the
  // point's distance from its centre; weighted by nearness, so passing from
  // one lane to the next is continuous even where their grid offsets differ
  // from their spacing there by a few centimetres.
  std::size_t first = corridor_.nearestLane(on_reference.s, on_reference.lateral);
  std::optional<std::size_t> second;
  double second_distance = kInf;
  for (std::size_t i = 0; i < corridor_.lanes().size(); ++i) {
    const control::CorridorLane& l = corridor_.lanes()[i];
    if (i == first || on_reference.s < l.s_begin || on_reference.s > l.s_end) continue;
    const double distance = std::abs(on_reference.lateral - l.offsetAt(on_reference.s));
    if (distance < second_distance) second_distance = distance, second = i;
  }
  const auto estimate = [&](std::size_t lane, double& lateral) {
    const control::CorridorLane& l = corridor_.lanes()[lane];
    const double u = l.centreAt(on_reference.s);
    lateral = l.centre.project(p, u - kTrackWindowM, u + kTrackWindowM).lateral;
    return lanes_[lane].offset + lateral;
  };
  double lateral_first = 0.0, lateral_second = 0.0;
  const double from_first = estimate(first, lateral_first);
  if (!second || second_distance > 1.5 * lanes_[*second].width) return from_first;
  const double from_second = estimate(*second, lateral_second);
  const double w = std::abs(lateral_second) / (std::abs(lateral_first) + std::abs(lateral_second) + 1e-12);
  return w * from_first + (1.0 - w) * from_second;
}

std::vector<double> laneGridOffsets(const std::vector<FcdSample>& samples, const control::Corridor& corridor) {
  return roadTrack(samples, corridor, LaneGrid(corridor), 0.0, 0.0, nullptr).d;
}

RouteLanes::RouteLanes(const control::Corridor& corridor) {
  for (const auto& lane : corridor.lanes())
    for (const auto& piece : lane.pieces) {
      lanes_.insert(piece.id);
      if (!piece.edge.empty()) edges_.insert(piece.edge);
    }
}

RouteLanes::Kind RouteLanes::classify(const std::string& lane) const {
  if (lanes_.count(lane)) return Kind::corridor;
  return edges_.count(lane.substr(0, lane.rfind('_'))) ? Kind::forbidden : Kind::off_route;
}

int LaneGrid::sumoIndex(std::size_t lane, double s) const {
  return corridor_.lanes()[lane].pieceAtReference(s).sumo_index;
}

json executedManoeuvres(const FcdData& fcd, const std::string& ego, const control::Corridor& corridor,
                        const std::vector<double>& ego_road_jerk, const VehicleSizes& sizes, double ego_length_m,
                        double ego_width_m) {
  const LaneGrid grid(corridor);
  const auto& ego_samples = fcd.vehicle(ego);
  std::map<long, const FcdSample*> ego_at;
  for (const auto& s : ego_samples) ego_at[std::lround(s.t * 1000)] = &s;
  const control::RoadTrack ego_track = roadTrack(ego_samples, corridor, grid, ego_length_m, ego_width_m, nullptr);
  std::map<std::string, control::RoadTrack> others;
  for (const auto& [id, samples] : fcd.vehicles) {
    if (id == ego) continue;
    const auto size = sizes.count(id) ? sizes.at(id) : std::make_pair(5.0, 1.8);
    control::RoadTrack track = roadTrack(samples, corridor, grid, size.first, size.second, &ego_at);
    if (!track.t.empty()) others.emplace(id, std::move(track));
  }
  const auto s_at = [&](double t) {
    const auto it = std::lower_bound(ego_track.t.begin(), ego_track.t.end(), t - 1e-9);
    return it == ego_track.t.end() ? ego_track.s.back() : ego_track.s[std::size_t(it - ego_track.t.begin())];
  };
  const auto changes = control::detectLaneChanges(ego_track.t, ego_track.d, ego_road_jerk, grid.lanes());
  json lane_changes = json::array();
  for (const auto& c : changes)
    lane_changes.push_back({{"start_t", c.start_t}, {"end_t", c.end_t}, {"duration_s", c.duration_s},
                            {"lateral_m", c.lateral_m}, {"from_lane", grid.sumoIndex(c.from_lane, s_at(c.start_t))},
                            {"to_lane", grid.sumoIndex(c.to_lane, s_at(c.end_t))}, {"peak_abs_j_lat", c.peak_abs_jerk},
                            {"motion_s", c.motion_s}, {"jerk_floor", c.jerk_floor}, {"peak_over_floor", c.peakOverFloor()}});
  json overtakes = json::array();
  for (const auto& o : control::detectOvertakes(ego_track, changes, others, grid.lanes()))
    overtakes.push_back({{"vehicles", o.vehicles}, {"start_t", o.start_t}, {"end_t", o.end_t},
                         {"duration_s", o.duration_s()}});
  const control::NearestApproach near = control::nearestApproach(ego_track, others);
  const auto end_lane = ego_track.d.empty() ? std::nullopt : control::laneOf(ego_track.d.back(), grid.lanes());
  return {{"lane_changes", lane_changes},
          {"fcd",
           {{"overtakes", overtakes},
            {"overtakes_completed", overtakes.size()},
            {"min_gap_m", optionalJson(near.min_gap_m)},
            {"min_ttc_s", optionalJson(near.min_ttc_s)},
            {"end_lane", end_lane ? json(grid.sumoIndex(*end_lane, ego_track.s.back())) : json(nullptr)}}}};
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
