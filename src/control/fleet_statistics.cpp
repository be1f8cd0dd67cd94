#include "ccpilot/control/fleet_statistics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace ccpilot::control {
namespace {

void writeNumber(std::ostream& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round trip
  out.write(buffer, result.ptr - buffer);
}

void writeOptional(std::ostream& out, const std::optional<double>& value) {
  if (value && std::isfinite(*value)) writeNumber(out, *value);
}

void writeId(std::ostream& out, const std::string& id) {
  if (id.find_first_of(",\"\r\n") == std::string::npos) {
    out << id;
    return;
  }
  out << '"';
  for (const char c : id) out << (c == '"' ? "\"\"" : std::string(1, c));
  out << '"';
}

nlohmann::json figureStatistics(std::vector<double> values) {
  nlohmann::json stats = {{"count", values.size()}, {"mean", nullptr}, {"min", nullptr}, {"p95", nullptr},
                          {"max", nullptr}};
  if (values.empty()) return stats;
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  // Nearest rank ⌈0.95 n⌉ in integers (no rounding of 0.95 n).
  const std::size_t rank = (95 * values.size() + 99) / 100;
  stats["mean"] = sum / static_cast<double>(values.size());
  stats["min"] = values.front();
  stats["p95"] = values[rank - 1];
  stats["max"] = values.back();
  return stats;
}

template <typename Figure>
nlohmann::json statisticsOf(std::span<const VehicleFigures> vehicles, Figure figure) {
  std::vector<double> values;
  values.reserve(vehicles.size());
  for (const auto& v : vehicles) {
    const std::optional<double> value = figure(v);
    if (value && std::isfinite(*value)) values.push_back(*value);
  }
  return figureStatistics(std::move(values));
}

void requirePositive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument(std::string("traffic figures: ") + what + " must be positive and finite, got " +
                                std::to_string(value));
}

}  // namespace

void writeVehiclesCsv(std::ostream& out, const std::vector<VehicleFigures>& vehicles) {
  out << "id,controlled,distance_m,lane_changes,peak_abs_a_lat,peak_avg_abs_j_lat,min_ttc_s,collisions\n";
  for (const auto& v : vehicles) {
    writeId(out, v.id);
    out << ',' << (v.controlled ? 1 : 0) << ',';
    writeNumber(out, v.distance_m);
    out << ',' << v.lane_changes << ',';
    writeOptional(out, v.peak_abs_a_lat);
    out << ',';
    writeOptional(out, v.peak_avg_abs_j_lat);
    out << ',';
    writeOptional(out, v.min_ttc_s);
    out << ',' << v.collisions << '\n';
  }
}

nlohmann::json groupStatistics(std::span<const VehicleFigures> vehicles) {
  int collisions = 0;
  for (const auto& v : vehicles) collisions += v.collisions;
  return {{"vehicles", vehicles.size()},
          {"collisions", collisions},
          {"distance_m", statisticsOf(vehicles, [](const VehicleFigures& v) { return std::optional(v.distance_m); })},
          {"lane_changes", statisticsOf(vehicles, [](const VehicleFigures& v) {
             return std::optional(static_cast<double>(v.lane_changes));
           })},
          {"peak_abs_a_lat", statisticsOf(vehicles, [](const VehicleFigures& v) { return v.peak_abs_a_lat; })},
          {"peak_avg_abs_j_lat", statisticsOf(vehicles, [](const VehicleFigures& v) { return v.peak_avg_abs_j_lat; })},
          {"min_ttc_s", statisticsOf(vehicles, [](const VehicleFigures& v) { return v.min_ttc_s; })}};
}

nlohmann::json fleetStatistics(const std::vector<VehicleFigures>& vehicles) {
  std::vector<VehicleFigures> controlled, uncontrolled;
  for (const auto& v : vehicles) (v.controlled ? controlled : uncontrolled).push_back(v);
  return {{"all", groupStatistics(vehicles)},
          {"controlled", groupStatistics(controlled)},
          {"uncontrolled", groupStatistics(uncontrolled)}};
}

TrafficFigures::TrafficFigures(double road_length_m, double step_s, ContinuationTest is_continuation)
    : road_length_m_(road_length_m), step_s_(step_s), is_continuation_(std::move(is_continuation)) {
  requirePositive(road_length_m, "road length");
  requirePositive(step_s, "step");
}

int TrafficFigures::laneChangesBetween(const LastLane& from, const TrafficSample& to) const {
  if (from.edge_id == to.edge_id) return std::abs(to.lane_index - from.lane_index);
  if (!is_continuation_) return 0;
  const std::string from_lane = from.edge_id + "_" + std::to_string(from.lane_index);
  const std::string to_lane = std::string(to.edge_id) + "_" + std::to_string(to.lane_index);
  return is_continuation_(from_lane, to_lane) ? 0 : 1;
}

int TrafficFigures::laneChangesOf(std::string_view id) const {
  const auto known = last_lane_.find(id);
  return known == last_lane_.end() ? 0 : known->second.lane_changes;
}

void TrafficFigures::addStep(std::span<const TrafficSample> vehicles) {
  for (const auto& v : vehicles) {
    if (!std::isfinite(v.speed_mps))
      throw std::invalid_argument("traffic figures: vehicle '" + std::string(v.id) + "' has a non-finite speed");
    if (v.lane_index < 0)
      throw std::invalid_argument("traffic figures: vehicle '" + std::string(v.id) + "' has lane index " +
                                  std::to_string(v.lane_index));
  }
  ++steps_;
  for (const auto& v : vehicles) {
    Group& group = groups_[v.controlled ? 1 : 0];
    ++group.vehicle_steps;
    group.speed_sum_mps += v.speed_mps;
    const auto known = last_lane_.find(v.id);
    if (known == last_lane_.end()) {
      last_lane_.emplace(std::string(v.id), LastLane{std::string(v.edge_id), v.lane_index, 0});
      continue;
    }
    LastLane& last = known->second;
    const int changes = laneChangesBetween(last, v);
    group.lane_changes += static_cast<std::size_t>(changes);
    last.lane_changes += changes;
    last.edge_id = v.edge_id;
    last.lane_index = v.lane_index;
  }
}

void TrafficFigures::addArrival(std::string_view id, bool controlled) {
  ++groups_[controlled ? 1 : 0].arrivals;
  addRemoval(id);
}

void TrafficFigures::addRemoval(std::string_view id) {
  if (const auto known = last_lane_.find(id); known != last_lane_.end()) last_lane_.erase(known);
}

nlohmann::json TrafficFigures::toJson() const {
  const double hours = observedSeconds() / 3600.0;
  const double km = road_length_m_ / 1000.0;
  auto group = [&](const Group& g) {
    nlohmann::json j = {{"vehicle_steps", g.vehicle_steps},
                        {"mean_speed_mps", nullptr},
                        {"arrivals", g.arrivals},
                        {"throughput_veh_per_h", nullptr},
                        {"lane_changes", g.lane_changes},
                        {"lane_changes_per_km_h", nullptr}};
    if (g.vehicle_steps > 0) j["mean_speed_mps"] = g.speed_sum_mps / static_cast<double>(g.vehicle_steps);
    if (steps_ > 0) {
      j["throughput_veh_per_h"] = static_cast<double>(g.arrivals) / hours;
      j["lane_changes_per_km_h"] = static_cast<double>(g.lane_changes) / (km * hours);
    }
    return j;
  };
  return {{"road_length_m", road_length_m_},
          {"observed_s", observedSeconds()},
          {"controlled", group(groups_[1])},
          {"uncontrolled", group(groups_[0])}};
}

}  // namespace ccpilot::control
