// vehicles.csv, group statistics (mean, nearest-rank p95, max; missing figures),
// and the traffic figures: mean speed, throughput, lane-change rate per group.
#include "ccpilot/control/fleet_statistics.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace ccpilot::control {
namespace {

using nlohmann::json;

VehicleFigures vehicle(std::string id, bool controlled, double distance, std::optional<double> j_lat = 0.2,
                       std::optional<double> ttc = std::nullopt, int collisions = 0) {
  return {std::move(id), controlled, distance, 2, 0.9, j_lat, ttc, collisions};
}

TEST(VehiclesCsv, HeaderAndFields) {
  std::ostringstream out;
  writeVehiclesCsv(out, {vehicle("cars.0", true, 4999.5, 0.31, 3.25),
                         vehicle("trucks.1", false, 120.0, std::nullopt, std::numeric_limits<double>::infinity(), 1),
                         vehicle("odd,\"id\"", false, 0.1)});
  EXPECT_EQ(out.str(),
            "id,controlled,distance_m,lane_changes,peak_abs_a_lat,peak_avg_abs_j_lat,min_ttc_s,collisions\n"
            "cars.0,1,4999.5,2,0.9,0.31,3.25,0\n"
            "trucks.1,0,120,2,0.9,,,1\n"
            "\"odd,\"\"id\"\"\",0,0.1,2,0.9,0.2,,0\n");
}

TEST(GroupStatistics, MeanNearestRankP95MaxAndTotals) {
  std::vector<VehicleFigures> vehicles;
  for (int i = 1; i <= 20; ++i) vehicles.push_back(vehicle(std::to_string(i), true, i * 100.0));
  vehicles[3].collisions = 2;
  vehicles[7].collisions = 1;
  vehicles[0].min_ttc_s = 4.0;
  vehicles[1].min_ttc_s = 2.0;
  vehicles[2].min_ttc_s = std::numeric_limits<double>::infinity();  // not a finite TTC: left out
  vehicles[4].peak_avg_abs_j_lat.reset();
  const json s = groupStatistics(vehicles);
  EXPECT_EQ(s["vehicles"], 20);
  EXPECT_EQ(s["collisions"], 3);
  const json& d = s["distance_m"];
  EXPECT_EQ(d["count"], 20);
  EXPECT_DOUBLE_EQ(d["mean"].get<double>(), 1050.0);
  EXPECT_DOUBLE_EQ(d["min"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(d["p95"].get<double>(), 1900.0);  // ⌈0.95 · 20⌉ = 19th of 20
  EXPECT_DOUBLE_EQ(d["max"].get<double>(), 2000.0);
  EXPECT_EQ(s["min_ttc_s"]["count"], 2);
  EXPECT_DOUBLE_EQ(s["min_ttc_s"]["min"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(s["min_ttc_s"]["mean"].get<double>(), 3.0);
  EXPECT_EQ(s["peak_avg_abs_j_lat"]["count"], 19);
  EXPECT_DOUBLE_EQ(s["lane_changes"]["max"].get<double>(), 2.0);
}

TEST(GroupStatistics, NearestRankOnSmallGroups) {
  auto p95Of = [](int n) {
    std::vector<VehicleFigures> vehicles;
    for (int i = 1; i <= n; ++i) vehicles.push_back(vehicle("v", false, i));
    return groupStatistics(vehicles)["distance_m"]["p95"].get<double>();
  };
  EXPECT_EQ(p95Of(1), 1.0);
  EXPECT_EQ(p95Of(10), 10.0);   // ⌈9.5⌉ = 10
  EXPECT_EQ(p95Of(100), 95.0);  // ⌈95⌉ = 95 exactly, not 96
  EXPECT_EQ(p95Of(101), 96.0);  // ⌈95.95⌉ = 96
}

TEST(GroupStatistics, EmptyGroupHasNulls) {
  const json s = groupStatistics({});
  EXPECT_EQ(s["vehicles"], 0);
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["distance_m"]["count"], 0);
  EXPECT_TRUE(s["distance_m"]["mean"].is_null());
  EXPECT_TRUE(s["min_ttc_s"]["p95"].is_null());
}

TEST(FleetStatistics, ControlledAndUncontrolledApart) {
  const json s = fleetStatistics({vehicle("a", true, 100.0), vehicle("b", false, 300.0, 0.4, 2.5, 1),
                                  vehicle("c", true, 200.0)});
  EXPECT_EQ(s["all"]["vehicles"], 3);
  EXPECT_EQ(s["controlled"]["vehicles"], 2);
  EXPECT_DOUBLE_EQ(s["controlled"]["distance_m"]["mean"].get<double>(), 150.0);
  EXPECT_EQ(s["uncontrolled"]["collisions"], 1);
  EXPECT_DOUBLE_EQ(s["uncontrolled"]["min_ttc_s"]["max"].get<double>(), 2.5);
}

TEST(TrafficFigures, MeanSpeedThroughputAndLaneChangeRate) {
  // 2 km road, 0.5 s steps, 3600 steps = 30 min observed.
  TrafficFigures traffic(2000.0, 0.5);
  for (int step = 0; step < 3600; ++step) {
    const int car_lane = step < 1800 ? 0 : (step < 2000 ? 1 : 2);  // 0 -> 1 -> 2: two changes
    const TrafficSample vehicles[] = {{"car", true, 30.0, "e1", car_lane}, {"truck", false, 20.0, "e1", 0},
                                      {"van", false, 24.0, "e1", step < 100 ? 2 : 0}};  // one jump over two lanes
    traffic.addStep(vehicles);
  }
  traffic.addArrival("car", true);
  traffic.addArrival("truck", false);
  traffic.addArrival("van", false);
  EXPECT_EQ(traffic.trackedVehicles(), 0u);
  const json j = traffic.toJson();
  EXPECT_DOUBLE_EQ(j["observed_s"].get<double>(), 1800.0);
  EXPECT_DOUBLE_EQ(j["controlled"]["mean_speed_mps"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(j["uncontrolled"]["mean_speed_mps"].get<double>(), 22.0);
  EXPECT_EQ(j["controlled"]["lane_changes"], 2);
  EXPECT_EQ(j["uncontrolled"]["lane_changes"], 2);
  // 2 changes / (2 km × 0.5 h) = 2 per km and hour; 1 arrival / 0.5 h = 2 per hour.
  EXPECT_DOUBLE_EQ(j["controlled"]["lane_changes_per_km_h"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["controlled"]["throughput_veh_per_h"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["uncontrolled"]["throughput_veh_per_h"].get<double>(), 4.0);
  EXPECT_EQ(j["uncontrolled"]["vehicle_steps"], 7200);
}

TEST(TrafficFigures, EdgeChangesCountOnlyWhenNotAContinuation) {
  // e1 lane i continues on e2 lane i only; a jump from e1_0 to e2_1 is a lane change.
  TrafficFigures traffic(1000.0, 0.1, [](std::string_view from, std::string_view to) {
    return from.substr(3) == to.substr(3);
  });
  const TrafficSample before[] = {{"a", true, 30.0, "e1", 0}, {"b", true, 30.0, "e1", 0}};
  const TrafficSample after[] = {{"a", true, 30.0, "e2", 0}, {"b", true, 30.0, "e2", 1}};
  traffic.addStep(before);
  traffic.addStep(after);
  EXPECT_EQ(traffic.controlled().lane_changes, 1u);
  // Without a predicate, an edge change is a continuation.
  TrafficFigures plain(1000.0, 0.1);
  plain.addStep(before);
  plain.addStep(after);
  EXPECT_EQ(plain.controlled().lane_changes, 0u);
}

TEST(TrafficFigures, RemovedVehicleStartsAfresh) {
  TrafficFigures traffic(1000.0, 0.1);
  const TrafficSample on_lane0[] = {{"a", false, 30.0, "e1", 0}};
  const TrafficSample on_lane2[] = {{"a", false, 30.0, "e1", 2}};
  traffic.addStep(on_lane0);
  traffic.addRemoval("a");  // teleported: not an arrival, and its lane is forgotten
  traffic.addStep(on_lane2);
  EXPECT_EQ(traffic.uncontrolled().lane_changes, 0u);
  EXPECT_EQ(traffic.uncontrolled().arrivals, 0u);
  EXPECT_EQ(traffic.trackedVehicles(), 1u);
  traffic.addRemoval("never-seen");  // harmless
}

TEST(TrafficFigures, NoStepsNoRates) {
  const json j = TrafficFigures(1000.0, 0.1).toJson();
  EXPECT_TRUE(j["controlled"]["mean_speed_mps"].is_null());
  EXPECT_TRUE(j["controlled"]["throughput_veh_per_h"].is_null());
}

TEST(TrafficFigures, BadInputIsRejected) {
  EXPECT_THROW(TrafficFigures(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(TrafficFigures(1000.0, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  TrafficFigures traffic(1000.0, 0.1);
  const TrafficSample nan_speed[] = {{"a", false, std::numeric_limits<double>::quiet_NaN(), "e1", 0}};
  const TrafficSample negative_lane[] = {{"a", false, 1.0, "e1", -1}};
  EXPECT_THROW(traffic.addStep(nan_speed), std::invalid_argument);
  EXPECT_THROW(traffic.addStep(negative_lane), std::invalid_argument);
  EXPECT_EQ(traffic.observedSeconds(), 0.0);  // a rejected step is not counted
}

}  // namespace
}  // namespace ccpilot::control
