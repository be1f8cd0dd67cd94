// Fleets (issue 12) with real SUMO, headless: which vehicles ccpilot drives,
// two of them heading for one gap, vehicles departing and arriving during
// the run, a vehicle SUMO teleports. Figures from SUMO's own outputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/sumo_run.hpp"
#include "sumo_test_support.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

fs::path scratch(const std::string& name) { return testing::scratchDirectory("fleet_" + name); }

RunResult run(const fs::path& scenario, const RunOptions& options, const fs::path& out) {
  return testing::runQuietly(scenario, options, out);
}

std::vector<std::string> controlled(const RunResult& r) {
  return r.summary["fleet"]["controlled"].get<std::vector<std::string>>();
}

// A scenario beside `net_scenario`'s net with these routes and end.
fs::path scenarioOnNet(const std::string& name, const std::string& net_scenario, const std::string& routes,
                       double end_s) {
  const fs::path dir = scratch(name);
  fs::copy_file(kScenarios / net_scenario / (net_scenario + ".net.xml"), dir / "net.xml");
  std::ofstream(dir / "routes.xml") << "<routes>\n" << routes << "</routes>\n";
  std::ofstream(dir / "run.sumocfg") << R"(<configuration>
    <input><net-file value="net.xml"/><route-files value="routes.xml"/></input>
    <time><begin value="0"/><end value=")" << end_s << R"("/><step-length value="0.1"/></time>
    <processing><default.speeddev value="0"/></processing>
    <report><xml-validation value="never"/><xml-validation.net value="never"/><xml-validation.routes value="never"/></report>
</configuration>
)";
  return dir;
}

TEST(FleetRun, ShareSelectsTheSameVehiclesForTheSameSeed) {
  RunOptions o;
  o.fleet_share = 0.3;
  o.end_time = 40.0;
  const fs::path dir = scratch("share");
  const RunResult first = run(kScenarios / "motorway_fleet", o, dir / "a");
  const RunResult again = run(kScenarios / "motorway_fleet", o, dir / "b");
  o.seed = 7;
  const RunResult other = run(kScenarios / "motorway_fleet", o, dir / "c");
  ASSERT_TRUE(first.ok) << first.message;
  ASSERT_TRUE(again.ok && other.ok);
  const auto ids = controlled(first);
  EXPECT_GE(ids.size(), 5u);
  EXPECT_EQ(ids, controlled(again));
  EXPECT_NE(ids, controlled(other));
  // Passenger cars only (the share draws among them), about 30 % of them.
  std::size_t cars = 0;
  for (const auto& id : ids) EXPECT_EQ(id.rfind("cars.", 0), 0u) << id;
  std::ifstream csv(first.out_dir / "vehicles.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) cars += line.rfind("cars.", 0) == 0;
  EXPECT_GT(double(ids.size()), 0.15 * double(cars));
  EXPECT_LT(double(ids.size()), 0.45 * double(cars));
  EXPECT_EQ(first.summary["collisions"], 0);
  EXPECT_EQ(first.summary["footprint_overlaps"], 0);
}

TEST(FleetRun, TwoControlledVehiclesHeadingForOneGapDoNotTakeItTogether) {
  // highway_overtake's road (lanes 1-3 drivable): a and b side by side on
  // lanes 1 and 3, each behind a 20 m/s truck, lane 2 free between them.
  // Both want to overtake into lane 2 at once: a, ahead, goes first.
  const fs::path dir = scenarioOnNet("gap", "highway_overtake", R"(
    <vType id="car" vClass="passenger" length="5" width="1.8" maxSpeed="36" speedFactor="1" speedDev="0" sigma="0"/>
    <vType id="truck" vClass="truck" length="12" width="2.5" maxSpeed="20" speedFactor="1" speedDev="0" sigma="0"/>
    <route id="through" edges="highway"/>
    <vehicle id="a" type="car" route="through" depart="0" departLane="1" departPos="64" departSpeed="28"/>
    <vehicle id="b" type="car" route="through" depart="0" departLane="3" departPos="60" departSpeed="28"/>
    <vehicle id="truck_a" type="truck" route="through" depart="0" departLane="1" departPos="150" departSpeed="20"/>
    <vehicle id="truck_b" type="truck" route="through" depart="0" departLane="3" departPos="146" departSpeed="20"/>
)", 120.0);
  RunOptions o;
  o.fleet_ids = {"a", "b"};
  const RunResult r = run(dir, o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.summary["collisions"], 0);
  EXPECT_EQ(r.summary["footprint_overlaps"], 0);
  // When each first reached the middle lane, from SUMO's fcd.
  const FcdData fcd = readFcd(r.out_dir / "fcd.xml");
  const auto reached_middle = [&](const std::string& id) {
    for (const auto& s : fcd.vehicle(id))
      if (s.lane == "highway_2") return s.t;
    return -1.0;
  };
  const double a_in = reached_middle("a"), b_in = reached_middle("b");
  ASSERT_GT(a_in, 0.0) << "a never overtook";
  ASSERT_GT(b_in, 0.0) << "b never overtook";
  // b waits until a is in and ahead: not within the same few seconds.
  EXPECT_GT(b_in, a_in + 2.0) << "a in at " << a_in << " s, b at " << b_in << " s";
  // Both arrive at the road's end before the run does, and vehicles.csv
  // keeps the lane changes each made on the way (out to lane 2 at least).
  EXPECT_EQ(r.summary["fleet"]["traffic"]["controlled"]["arrivals"], 2);
  std::ifstream csv(r.out_dir / "vehicles.csv");
  std::string line;
  std::getline(csv, line);
  std::map<std::string, int> lane_changes;
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string field;
    std::vector<std::string> row;
    while (std::getline(fields, field, ',')) row.push_back(field);
    lane_changes[row.at(0)] = std::stoi(row.at(3));
  }
  EXPECT_GE(lane_changes["a"], 1);
  EXPECT_GE(lane_changes["b"], 1);
}

TEST(FleetRun, ChangesBegunInDenseTrafficAreNotCalledOffTheNextStep) {
  // motorway_fleet with every car driven: a change judged safe as it begins is
  // not called off one step later by a stricter test of the same traffic (the
  // call-off once judged from the target lane over the whole plan: 150 of 304
  // changes begun in 300 s were, one step after).
  RunOptions o;
  o.fleet_share = 1.0;
  o.end_time = 120.0;
  const fs::path dir = scratch("call_offs");
  const RunResult r = run(kScenarios / "motorway_fleet", o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  std::map<std::string, std::pair<std::string, double>> last;  // id -> (manoeuvre, since)
  int begun = 0, called_off_next_step = 0;
  std::ifstream plans(r.out_dir / "plans.jsonl");
  for (std::string line; std::getline(plans, line);) {
    const auto j = nlohmann::json::parse(line);
    const std::string id = j["id"], manoeuvre = j["manoeuvre"];
    const double t = j["t"];
    auto& [previous, since] = last[id];
    if (manoeuvre != previous) {
      const bool changing = previous.rfind("change", 0) == 0;
      if (changing && t - since < 0.15) ++called_off_next_step;
      if (manoeuvre.rfind("change", 0) == 0) ++begun;
      previous = manoeuvre;
      since = t;
    }
  }
  EXPECT_GT(begun, 20);
  EXPECT_LE(called_off_next_step, 2) << "of " << begun << " changes begun";
  EXPECT_EQ(r.summary["collisions"], 0);
  EXPECT_EQ(r.summary["footprint_overlaps"], 0);
}

TEST(FleetRun, OnARandomUrbanNetFootprintsOverlapOnlyAtTheKnownLevel) {
  // README's known limit, as a user would make it: netgenerate's random
  // 60-junction net, randomTrips, half the cars driven. SUMO sees no
  // collision; footprints overlap in 58-60 vehicle-steps at junctions (104
  // when lane keeping aimed up to four targets ahead around urban corners).
  const fs::path dir = scratch("urban");
  const std::string tools = "/usr/share/sumo/tools";
  const std::string make = "cd '" + dir.string() +
                           "' && export SUMO_HOME=/usr/share/sumo && netgenerate --rand --rand.iterations 60 --seed 3 --default.lanenumber 2 -o net.xml "
                           "> /dev/null 2>&1 && python3 " + tools + "/randomTrips.py -n net.xml -e 120 -p 1.5 --seed 5 "
                           "-r routes.xml -o trips.xml > /dev/null 2>&1";
  ASSERT_EQ(std::system(make.c_str()), 0) << make;
  std::ofstream(dir / "run.sumocfg") << R"(<configuration>
    <input><net-file value="net.xml"/><route-files value="routes.xml"/></input>
    <time><begin value="0"/><end value="200"/><step-length value="0.1"/></time>
    <report><xml-validation value="never"/><xml-validation.net value="never"/><xml-validation.routes value="never"/></report>
</configuration>
)";
  RunOptions o;
  o.fleet_share = 0.5;
  const RunResult r = run(dir, o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(controlled(r).size(), 30u);
  EXPECT_EQ(r.summary["collisions"], 0);
  EXPECT_LE(r.summary["footprint_overlaps"].get<int>(), 70);
}

TEST(FleetRun, VehiclesDepartAndArriveDuringTheRun) {
  // lane_change's 2 km road: a car every 5 s for the first 40 s, all driven
  // by ccpilot; each arrives at the road's end, as SUMO's tripinfo says.
  std::ostringstream flows;
  flows << R"(    <vType id="car" vClass="passenger" length="5" width="1.8" maxSpeed="36" speedDev="0" sigma="0"/>
    <route id="through" edges="road"/>
    <flow id="f" type="car" route="through" begin="0" end="40" period="5" departLane="free" departSpeed="max"/>
)";
  const fs::path dir = scenarioOnNet("departures", "lane_change", flows.str(), 160.0);
  RunOptions o;
  o.fleet_share = 1.0;
  o.extra_sumo_args = {"--tripinfo-output", (dir / "tripinfo.xml").string()};
  const RunResult r = run(dir, o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  const auto ids = controlled(r);
  EXPECT_EQ(ids.size(), 8u);
  EXPECT_TRUE(r.summary["fleet"]["dropped"].empty()) << r.summary["fleet"]["dropped"].dump();
  EXPECT_EQ(r.summary["fleet"]["traffic"]["controlled"]["arrivals"], 8);
  // Where the wall time went: ccpilot's controllers and SUMO's moveToXY among it.
  const auto& breakdown = r.summary["wall_time_breakdown_s"];
  EXPECT_GT(breakdown["controllers"].get<double>(), 0.0);
  EXPECT_GT(breakdown["placement"].get<double>(), 0.0);
  EXPECT_GT(breakdown["sumo_step"].get<double>(), 0.0);
  EXPECT_LT(breakdown["controllers"].get<double>() + breakdown["sumo_step"].get<double>(),
            r.summary["wall_time_s"].get<double>());
  pugi::xml_document trips;
  ASSERT_TRUE(trips.load_file((dir / "tripinfo.xml").c_str()));
  int arrived = 0;
  for (auto trip : trips.child("tripinfos").children("tripinfo")) {
    ++arrived;
    EXPECT_STREQ(trip.attribute("vaporized").as_string(), "") << trip.attribute("id").as_string();
    EXPECT_GT(trip.attribute("routeLength").as_double(), 1900.0);
  }
  EXPECT_EQ(arrived, 8);
  // vehicles.csv: one line a vehicle, each driven about the road's length.
  std::ifstream csv(r.out_dir / "vehicles.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "id,controlled,distance_m,lane_changes,peak_abs_a_lat,peak_avg_abs_j_lat,min_ttc_s,collisions");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream fields(line);
    std::string id, is_controlled, distance;
    std::getline(fields, id, ',');
    std::getline(fields, is_controlled, ',');
    std::getline(fields, distance, ',');
    EXPECT_EQ(is_controlled, "1") << line;
    EXPECT_GT(std::stod(distance), 1900.0) << line;
  }
  EXPECT_EQ(rows, 8);
}

TEST(FleetRun, QueuedVehiclesStandClearOfTheirMinGap) {
  // Two controlled cars come to a stop behind a car stopped on lane 0 of
  // lane_change's road (its stop from t = 0 to 60 s): each stands more than its
  // vType's minGap (2.5 m) behind its leader, so SUMO sees no collision.
  const fs::path dir = scenarioOnNet("queue", "lane_change", R"(
    <vType id="car" vClass="passenger" length="5" width="1.8" maxSpeed="36" minGap="2.5" speedDev="0" sigma="0"/>
    <route id="through" edges="road"/>
    <vehicle id="stopped" type="car" route="through" depart="0" departLane="0" departPos="600" departSpeed="0">
        <stop lane="road_0" endPos="610" duration="60"/>
    </vehicle>
    <vehicle id="a" type="car" route="through" depart="0" departLane="0" departPos="300" departSpeed="15"/>
    <vehicle id="b" type="car" route="through" depart="0" departLane="0" departPos="250" departSpeed="15"/>
)", 50.0);
  RunOptions o;
  o.fleet_ids = {"a", "b"};
  o.params.overtaking = false;
  const RunResult r = run(dir, o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.summary["collisions"], 0);
  const FcdData fcd = readFcd(r.out_dir / "fcd.xml");
  const auto last = [&](const std::string& id) { return *fcd.vehicle(id).back().pos_m; };
  ASSERT_LT(fcd.vehicle("a").back().speed_mps, 0.05);
  EXPECT_GT(last("stopped") - 5.0 - last("a"), 2.5);
  EXPECT_GT(last("a") - 5.0 - last("b"), 2.5);
}

TEST(FleetRun, TeleportedVehicleIsDroppedWithANoteAndTheRunGoesOn) {
  // ramp_meter's ego stands at the red signal for over 10 s: with
  // time-to-teleport 5 s SUMO teleports it.
  RunOptions o;
  o.fleet_ids = {"ego", "car_lane0_000"};
  o.extra_sumo_args = {"--time-to-teleport", "5"};
  const fs::path dir = scratch("teleport");
  const RunResult r = run(kScenarios / "ramp_meter", o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& dropped = r.summary["fleet"]["dropped"];
  ASSERT_EQ(dropped.size(), 1u) << dropped.dump();
  EXPECT_EQ(dropped[0]["id"], "ego");
  EXPECT_EQ(dropped[0]["why"], "teleported by SUMO");
  // The run went on to the .sumocfg's end, the other vehicle driven throughout.
  EXPECT_GT(r.summary["steps"].get<int>() * r.summary["step_length_s"].get<double>(), 100.0);
  EXPECT_EQ(r.summary["collisions"], 0);
}

}  // namespace
}  // namespace ccpilot::sumo
