#include "ccpilot/control/manoeuvre_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace ccpilot::control {
namespace {

// Samples of different tracks are matched by time to the millisecond (SUMO
// steps are whole milliseconds).
long timeKey(double t) { return std::lround(t * 1000.0); }

std::unordered_map<long, std::size_t> indexByTime(const RoadTrack& track) {
  std::unordered_map<long, std::size_t> index;
  for (std::size_t i = 0; i < track.t.size(); ++i) index[timeKey(track.t[i])] = i;
  return index;
}

std::optional<std::size_t> sampleAt(const std::unordered_map<long, std::size_t>& index, double t) {
  const auto it = index.find(timeKey(t));
  if (it == index.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> settledLane(double d, const std::vector<RoadLane>& lanes, double tolerance) {
  for (std::size_t k = 0; k < lanes.size(); ++k)
    if (std::abs(d - lanes[k].offset) <= tolerance) return k;
  return std::nullopt;
}

}  // namespace

std::optional<std::size_t> laneOf(double d, const std::vector<RoadLane>& lanes) {
  std::optional<std::size_t> best;
  for (std::size_t k = 0; k < lanes.size(); ++k) {
    const double distance = std::abs(d - lanes[k].offset);
    if (distance <= 0.5 * lanes[k].width && (!best || distance < std::abs(d - lanes[*best].offset))) best = k;
  }
  return best;
}

std::vector<LaneChange> detectLaneChanges(const std::vector<double>& t, const std::vector<double>& offset,
                                          const std::vector<double>& jerk, const std::vector<RoadLane>& lanes,
                                          const LaneChangeDetection& options) {
  if (offset.size() != t.size() || jerk.size() != t.size())
    throw std::invalid_argument("detectLaneChanges: t, offset and jerk must have the same length (got " +
                                std::to_string(t.size()) + ", " + std::to_string(offset.size()) + ", " +
                                std::to_string(jerk.size()) + ")");
  if (lanes.empty()) throw std::invalid_argument("detectLaneChanges: no lanes");
  if (!(options.centre_tolerance_m >= 0.0))
    throw std::invalid_argument("detectLaneChanges: centre_tolerance_m must be >= 0, got " +
                                std::to_string(options.centre_tolerance_m));
  std::vector<LaneChange> changes;
  std::optional<std::size_t> last_settled, last_lane;
  for (std::size_t i = 0; i < offset.size(); ++i) {
    const auto lane = settledLane(offset[i], lanes, options.centre_tolerance_m);
    if (!lane) continue;
    if (last_lane && *lane != *last_lane) {
      const std::size_t begin = *last_settled;
      LaneChange c;
      c.start_t = t[begin];
      c.end_t = t[i];
      c.duration_s = c.end_t - c.start_t;
      c.lateral_m = offset[i] - offset[begin];
      c.from_lane = *last_lane;
      c.to_lane = *lane;
      for (std::size_t k = begin; k <= i; ++k) c.peak_abs_jerk = std::max(c.peak_abs_jerk, std::abs(jerk[k]));
      auto moving = [&](std::size_t k) {  // between samples k and k + 1
        return std::abs(offset[k + 1] - offset[k]) > options.rest_speed_mps * (t[k + 1] - t[k]);
      };
      std::size_t first = begin, last = i;
      while (first > 0 && moving(first - 1)) --first;
      while (last + 1 < offset.size() && moving(last)) ++last;
      c.motion_s = t[last] - t[first];
      c.jerk_floor = 32.0 * std::abs(offset[last] - offset[first]) / std::pow(c.motion_s, 3);
      changes.push_back(c);
    }
    last_settled = i;
    last_lane = lane;
  }
  return changes;
}

std::vector<Overtake> detectOvertakes(const RoadTrack& ego, const std::vector<LaneChange>& changes,
                                      const std::map<std::string, RoadTrack>& others,
                                      const std::vector<RoadLane>& lanes) {
  const auto ego_index = indexByTime(ego);
  std::map<std::string, std::unordered_map<long, std::size_t>> other_index;
  for (const auto& [id, track] : others) other_index[id] = indexByTime(track);
  std::vector<Overtake> overtakes;
  for (std::size_t out = 0; out < changes.size(); ++out) {
    const LaneChange& leaving = changes[out];
    const auto e0 = sampleAt(ego_index, leaving.start_t);
    if (!e0) continue;
    // Vehicles on the lane being left, entirely ahead of the ego.
    std::vector<std::string> ahead;
    for (const auto& [id, track] : others) {
      const auto k = sampleAt(other_index[id], leaving.start_t);
      if (k && laneOf(track.d[*k], lanes) == leaving.from_lane && track.s[*k] - track.length > ego.s[*e0])
        ahead.push_back(id);
    }
    if (ahead.empty()) continue;
    std::size_t back = out + 1;
    while (back < changes.size() && changes[back].to_lane != leaving.from_lane) ++back;
    if (back == changes.size()) continue;
    const LaneChange& returning = changes[back];
    const auto e1 = sampleAt(ego_index, returning.end_t);
    if (!e1) continue;
    Overtake overtake{{}, leaving.start_t, returning.end_t};
    for (const auto& id : ahead) {
      const RoadTrack& track = others.at(id);
      const auto k = sampleAt(other_index[id], returning.end_t);
      if (k && laneOf(track.d[*k], lanes) == leaving.from_lane && ego.s[*e1] - ego.length > track.s[*k])
        overtake.vehicles.push_back(id);
    }
    if (overtake.vehicles.empty()) continue;
    overtakes.push_back(overtake);
    out = back;  // the return is not the start of another overtake
  }
  return overtakes;
}

NearestApproach nearestApproach(const RoadTrack& ego, const std::map<std::string, RoadTrack>& others) {
  const auto ego_index = indexByTime(ego);
  double min_gap = std::numeric_limits<double>::infinity(), min_ttc = min_gap;
  for (const auto& [id, other] : others) {
    for (std::size_t k = 0; k < other.t.size(); ++k) {
      const auto e = sampleAt(ego_index, other.t[k]);
      if (!e) continue;
      if (std::abs(other.d[k] - ego.d[*e]) >= 0.5 * (ego.width + other.width)) continue;
      const bool other_ahead = other.s[k] >= ego.s[*e];
      const double gap = other_ahead ? other.s[k] - other.length - ego.s[*e] : ego.s[*e] - ego.length - other.s[k];
      const double closing = other_ahead ? ego.speed[*e] - other.speed[k] : other.speed[k] - ego.speed[*e];
      min_gap = std::min(min_gap, gap);
      if (gap <= 0.0) min_ttc = 0.0;
      else if (closing > 0.0) min_ttc = std::min(min_ttc, gap / closing);
    }
  }
  NearestApproach result;
  if (std::isfinite(min_gap)) result.min_gap_m = min_gap;
  if (std::isfinite(min_ttc)) result.min_ttc_s = min_ttc;
  return result;
}

}  // namespace ccpilot::control
