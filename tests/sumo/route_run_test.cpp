// `ccpilot run` over whole routes (issue 11) with real SUMO, headless: lanes
// that end, signals, one-lane roads, and a ramp beside the carriageway onto
// which SUMO must never map the ego. Figures from SUMO's own outputs.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "ccpilot/sumo/sumo_run.hpp"
#include "sumo_test_support.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
using testing::HeadlessSumo;

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

RunResult run(const std::string& scenario, RunOptions options = {}) {
  options.out_dir = fs::temp_directory_path() / ("ccpilot_route_" + scenario + "_" + std::to_string(::getpid()));
  fs::remove_all(options.out_dir);
  options.progress = false;
  return runScenario(loadScenario(kScenarios / scenario), options);
}

void expectCompletedOnRoute(const nlohmann::json& s) {
  EXPECT_EQ(s["route_completed"], true);
  EXPECT_EQ(s["route"]["stays_on_route"], true) << s["route"].dump();
  EXPECT_EQ(s["route"]["off_route_steps"], 0);
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["footprint_overlaps"], 0);
}

TEST(RouteRun, LaneDropIsLeftInTimeByAMandatoryChange) {
  const RunResult r = run("lane_drop");
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
  ASSERT_EQ(r.summary["mandatory_changes"].size(), 1u) << r.summary["mandatory_changes"].dump();
  const auto& change = r.summary["mandatory_changes"][0];
  EXPECT_EQ(change["from_lane"], "three_lanes_0");
  // Begun with room to spare: the change itself takes about 150 m.
  EXPECT_GT(change["lane_left_m"].get<double>(), 200.0);
  ASSERT_EQ(r.summary["lane_changes"].size(), 1u);
  EXPECT_LE(r.summary["lane_changes"][0]["peak_over_floor"].get<double>(), 1.2);
}

TEST(RouteRun, OnRampMergesThroughItsAccelerationLane) {
  const RunResult r = run("motorway_merge");
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
  ASSERT_EQ(r.summary["mandatory_changes"].size(), 1u);
  // From the lane that ends: the acceleration lane, or the junction lane leading onto it.
  const std::string from = r.summary["mandatory_changes"][0]["from_lane"];
  EXPECT_TRUE(from == "accel_0" || from == ":merge_2_0") << from;
  EXPECT_LE(r.summary["vehicle_frame"]["peak_avg_j_lat_0_5s"].get<double>(), 0.5);
}

TEST(RouteRun, RampMeterRedIsStoppedAtAndGreenGoneOn) {
  const RunResult r = run("ramp_meter");
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
  // The meter is red for 0-30 s: the ego stands at its stop line, then goes.
  const FcdData fcd = readFcd(r.out_dir / "fcd.xml");
  double stood_s = 0.0, moved_while_red = 0.0;
  const auto& ego = fcd.vehicle("ego");
  for (std::size_t i = 1; i < ego.size(); ++i) {
    const double step = std::hypot(ego[i].x - ego[i - 1].x, ego[i].y - ego[i - 1].y);
    if (ego[i].speed_mps < 0.01) stood_s += ego[i].t - ego[i - 1].t;
    if (ego[i].t > 20.0 && ego[i].t < 30.0) moved_while_red += step;
  }
  EXPECT_GT(stood_s, 10.0);
  EXPECT_LT(moved_while_red, 0.01);
  EXPECT_GT(ego.back().t, 60.0);
}

TEST(RouteRun, OneLaneRoadIsFollowedBehindItsLeader) {
  const RunResult r = run("single_lane");
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
  EXPECT_EQ(r.summary["lane_changes_started"], 0);
  EXPECT_GT(r.summary["fcd"]["min_gap_m"].get<double>(), 5.0);
}

TEST(RouteRun, KinkedPolylinesAreDrivenSmoothlyAndNeverOffRoute) {
  const RunResult r = run("osm_kinks");
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
  // The issue's target on OSM-like nets, from SUMO's fcd, vehicle frame.
  EXPECT_LE(r.summary["vehicle_frame"]["peak_avg_j_lat_0_5s"].get<double>(), 1.0);
  for (const auto& lane : r.summary["lanes_used"]) EXPECT_NE(lane.get<std::string>().rfind("ramp", 0), 0u) << lane;
}

TEST(RouteRun, MinorRoadYieldsToThePlatoonAndGoesInTheGapAfterIt) {
  const RunResult r = run("minor_junction");
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
  // The ego enters the junction only after the platoon's last car (main_11)
  // has, and stands before it meanwhile (never on its internal lane).
  const FcdData fcd = readFcd(r.out_dir / "fcd.xml");
  const auto entered = [&](const std::string& id) {
    for (const auto& s : fcd.vehicle(id))
      if (s.lane.rfind(":j", 0) == 0) return s.t;
    return -1.0;
  };
  const double last_of_platoon = entered("main_11"), ego_in = entered("ego");
  ASSERT_GT(last_of_platoon, 0.0);
  EXPECT_GT(ego_in, last_of_platoon);
  EXPECT_LT(ego_in, entered("late_0"));
  double stood_s = 0.0;
  for (const auto& s : fcd.vehicle("ego")) {
    if (s.speed_mps < 0.01) stood_s += 0.1;
    if (s.speed_mps < 0.01) EXPECT_EQ(s.lane, "side_0") << "stood on " << s.lane << " at t = " << s.t;
  }
  EXPECT_GT(stood_s, 10.0);
}

TEST(RouteRun, LongRouteDrivenInStretchesAsOnOneCorridor) {
  // long_route (3.8 km) on corridors reaching 1.5 km ahead, built anew as it
  // goes: the same manoeuvres as on the one corridor over the whole route.
  const RunResult whole = run("long_route");
  RunOptions o;
  o.corridor_ahead_m = 1500.0;
  const RunResult stretches = run("long_route", o);
  ASSERT_TRUE(whole.ok) << whole.message;
  ASSERT_TRUE(stretches.ok) << stretches.message;
  expectCompletedOnRoute(stretches.summary);
  EXPECT_EQ(whole.summary["route"]["corridor_builds"], 1);
  EXPECT_GE(stretches.summary["route"]["corridor_builds"].get<int>(), 3);
  ASSERT_EQ(stretches.summary["lane_changes"].size(), whole.summary["lane_changes"].size());
  for (std::size_t i = 0; i < whole.summary["lane_changes"].size(); ++i)
    EXPECT_NEAR(stretches.summary["lane_changes"][i]["start_t"].get<double>(),
                whole.summary["lane_changes"][i]["start_t"].get<double>(), 0.5);
  ASSERT_EQ(stretches.summary["mandatory_changes"].size(), 1u);
  EXPECT_EQ(stretches.summary["mandatory_changes"][0]["from_lane"], whole.summary["mandatory_changes"][0]["from_lane"]);
  EXPECT_NEAR(stretches.summary["vehicle_frame"]["peak_avg_j_lat_0_5s"].get<double>(),
              whole.summary["vehicle_frame"]["peak_avg_j_lat_0_5s"].get<double>(), 0.05);
}

// A 3 x 3 grid (netgenerate, 200 m blocks) where the ego's route takes a
// detour; a rerouter on its second edge closes the detour's next edge, so
// SUMO gives it the direct route when it gets there.
fs::path reroutedGrid() {
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_reroute_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string netgenerate = "netgenerate --grid --grid.number 3 --grid.length 200 --default.lanenumber 1 "
                                  "--no-turnarounds true -o " + (dir / "grid.net.xml").string() + " > /dev/null";
  EXPECT_EQ(std::system(netgenerate.c_str()), 0);
  std::ofstream(dir / "grid.rou.xml") << R"(<routes>
    <vType id="ego_car" vClass="passenger" length="5" width="1.8" maxSpeed="36" speedDev="0" sigma="0"/>
    <route id="detour" edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2C1 C1C0"/>
    <vehicle id="ego" type="ego_car" route="detour" depart="0" departPos="5" departSpeed="10"/>
</routes>
)";
  std::ofstream(dir / "grid.add.xml") << R"(<additional>
    <rerouter id="roadworks" edges="A0A1"><interval begin="0" end="1000"><closingReroute id="A1A2"/></interval></rerouter>
</additional>
)";
  std::ofstream(dir / "grid.sumocfg") << R"(<configuration>
    <input><net-file value="grid.net.xml"/><route-files value="grid.rou.xml"/><additional-files value="grid.add.xml"/></input>
    <time><begin value="0"/><end value="200"/><step-length value="0.1"/></time>
    <report><xml-validation value="never"/><xml-validation.net value="never"/><xml-validation.routes value="never"/></report>
</configuration>
)";
  return dir;
}

TEST(RouteRun, RerouteBySumoIsFollowedOnANewCorridor) {
  const fs::path dir = reroutedGrid();
  for (const EgoDriver driver : {EgoDriver::dcc, EgoDriver::sumo}) {
    RunOptions o;
    o.driver = driver;
    o.out_dir = dir / (driver == EgoDriver::dcc ? "dcc" : "sumo");
    o.progress = false;
    const RunResult r = runScenario(loadScenario(dir), o);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.summary["route_completed"], true);
    EXPECT_EQ(r.summary["route"]["stays_on_route"], true) << r.summary["route"].dump();
    EXPECT_EQ(r.summary["collisions"], 0);
    if (driver == EgoDriver::dcc) EXPECT_EQ(r.summary["route"]["off_route_steps"], 0);
    EXPECT_EQ(r.summary["route"]["reroutes"], 1);
    // Driven: B0A0, then the direct route A0A1 A1B1 B1C1 C1C0.
    EXPECT_EQ(r.summary["route"]["edges"], 5);
    const auto& used = r.summary["lanes_used"];
    EXPECT_NE(std::find(used.begin(), used.end(), "B1C1_0"), used.end()) << used.dump();
    EXPECT_EQ(std::find(used.begin(), used.end(), "A1A2_0"), used.end()) << used.dump();
  }
}

TEST(RouteRun, EdgeLongerThanTheCorridorIsDrivenOnPastItsEnd) {
  // Two straight 3 km edges, the corridor reaching 1 km ahead, the ego
  // departing 100 m before the first edge's end: its corridor must reach
  // past that end (a window of the first edge alone held it there).
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_long_edges_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "long.nod.xml") << R"(<nodes><node id="w" x="0" y="0"/><node id="m" x="3000" y="0"/>
    <node id="e" x="6000" y="0"/></nodes>)";
  std::ofstream(dir / "long.edg.xml") << R"(<edges><edge id="a" from="w" to="m" numLanes="2" speed="30"/>
    <edge id="b" from="m" to="e" numLanes="2" speed="30"/></edges>)";
  const std::string netconvert = "cd '" + dir.string() +
                                 "' && netconvert -n long.nod.xml -e long.edg.xml -o long.net.xml > /dev/null";
  ASSERT_EQ(std::system(netconvert.c_str()), 0);
  std::ofstream(dir / "long.rou.xml") << R"(<routes>
    <vType id="car" vClass="passenger" length="5" width="1.8" maxSpeed="36" speedDev="0" sigma="0"/>
    <route id="through" edges="a b"/>
    <vehicle id="ego" type="car" route="through" depart="0" departPos="2900" departSpeed="25"/>
</routes>)";
  std::ofstream(dir / "long.sumocfg") << R"(<configuration>
    <input><net-file value="long.net.xml"/><route-files value="long.rou.xml"/></input>
    <time><begin value="0"/><end value="200"/><step-length value="0.1"/></time>
    <report><xml-validation value="never"/><xml-validation.net value="never"/><xml-validation.routes value="never"/></report>
</configuration>)";
  RunOptions o;
  o.corridor_ahead_m = 1000.0;
  o.out_dir = dir / "out";
  o.progress = false;
  const RunResult r = runScenario(loadScenario(dir), o);
  ASSERT_TRUE(r.ok) << r.message;
  expectCompletedOnRoute(r.summary);
}

TEST(RouteRun, UnreachableRouteIsAClearError) {
  // long_route's ego given a route whose edges do not connect.
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_route_broken_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kScenarios / "osm_kinks"))
    fs::copy_file(entry.path(), dir / entry.path().filename());
  std::ifstream in(dir / "osm_kinks.rou.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string routes = text.str();
  const std::string through = R"(edges="main_0 main_1 main_2)";
  ASSERT_NE(routes.find(through), std::string::npos);
  routes.replace(routes.find(through), through.size(), R"(edges="main_0 main_2)");
  std::ofstream(dir / "osm_kinks.rou.xml") << routes;
  RunOptions o;
  o.out_dir = dir / "out";
  o.progress = false;
  const RunResult r = runScenario(loadScenario(dir), o);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(fs::exists(r.out_dir / "summary.json"));
  // SUMO itself refuses a disconnected route, or the corridor names the edges.
  EXPECT_TRUE(r.message.find("main_0") != std::string::npos || r.message.find("main_2") != std::string::npos)
      << r.message;
}

// Where the ramp runs beside main lane 0: a pose 2 m from the main lane's
// centre toward the ramp (1.5 m from the ramp's).
libsumo::TraCIPosition besideTheRamp() {
  const auto ramp = libsumo::Lane::getShape("ramp_0").value;
  EXPECT_GE(ramp.size(), 2u);
  // The parallel stretch ends where the ramp does: 100 m before its end.
  const double length = libsumo::Lane::getLength("ramp_0");
  const auto p = libsumo::Simulation::convert2D("ramp", length - 100.0, 0);
  const auto q = libsumo::Simulation::convert2D("ramp", length - 99.0, 0);
  const double heading = std::atan2(q.y - p.y, q.x - p.x);
  libsumo::TraCIPosition pose;
  pose.x = p.x - 1.5 * std::sin(heading);
  pose.y = p.y + 1.5 * std::cos(heading);
  pose.z = heading;
  return pose;
}

// The edge SUMO puts the ego on after moving it beside the ramp with `keep_route`.
std::string edgeAfterMovingBesideTheRamp(int keep_route) {
  HeadlessSumo sumo("osm_kinks");
  sumo.stepUntilInserted("ego");
  HeadlessSumo::takeControl("ego");
  const auto pose = besideTheRamp();
  libsumo::Vehicle::moveToXY("ego", "", -1, pose.x, pose.y, toSumoAngleDeg(pose.z), keep_route);
  libsumo::Simulation::step();
  return libsumo::Vehicle::getRoadID("ego");
}

TEST(RouteOnRealNets, ExactPoseOnRouteIsNeverMappedOntoTheRampBeside) {
  const std::string edge = edgeAfterMovingBesideTheRamp(kMoveToXYExactPoseOnRoute);
  EXPECT_EQ(edge.rfind("main_", 0), 0u) << edge;
}

TEST(RouteOnRealNets, ExactPoseAloneWouldMapTheEgoOntoTheRamp) {
  // Why the run places with kMoveToXYExactPoseOnRoute: the same pose with
  // keepRoute 2 lands on the nearest lane, the ramp's, off the route.
  EXPECT_EQ(edgeAfterMovingBesideTheRamp(kMoveToXYKeepExactPose), "ramp");
}

}  // namespace
}  // namespace ccpilot::sumo
