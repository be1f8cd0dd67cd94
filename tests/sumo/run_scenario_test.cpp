// `ccpilot run` on the shipped scenarios with real SUMO (libsumo, headless).
// Every figure checked here comes from SUMO's own fcd output.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "ccpilot/sumo/sumo_run.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";
// Lateral comfort bounds of the default run (j ≤ 0.5 m/s³, a ≤ 1 m/s²), plus
// what finite differences of SUMO's 1e-6 m positions add.
constexpr double kJerkLimit = 0.51;         // [m/s³], 0.5 s moving average
constexpr double kAccelerationLimit = 1.0;  // [m/s²]

fs::path outDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ccpilot_test_" + name);
  fs::remove_all(dir);
  return dir;
}

RunResult run(const std::string& scenario, RunOptions options, const std::string& name) {
  options.out_dir = outDir(name);
  options.progress = false;
  return runScenario(loadScenario(kScenarios / scenario), options);
}

void expectSafeAndComfortable(const nlohmann::json& s) {
  EXPECT_EQ(s["collisions"], 0);
  EXPECT_EQ(s["footprint_overlaps"], 0);
  EXPECT_EQ(s["entered_forbidden_lane"], false);
  EXPECT_LE(s["road_frame"]["peak_avg_j_lat_0_5s"].get<double>(), kJerkLimit);
  EXPECT_LE(s["road_frame"]["peak_abs_a_lat"].get<double>(), kAccelerationLimit);
}

// summary.json's wall-time breakdown: every phase timed within the run's
// wall time; the controllers and moveToXY only when ccpilot drives.
void expectWallTimeBreakdown(const nlohmann::json& s, bool ccpilot_drives) {
  const auto& b = s["wall_time_breakdown_s"];
  double sum = 0.0;
  for (const char* phase : {"sumo_start", "corridors", "world", "controllers", "signals", "placement", "sumo_step",
                            "bookkeeping", "analysis"}) {
    ASSERT_TRUE(b.contains(phase)) << phase;
    EXPECT_GE(b[phase].get<double>(), 0.0) << phase;
    sum += b[phase].get<double>();
  }
  EXPECT_LE(sum, s["wall_time_s"].get<double>());
  for (const char* phase : {"sumo_start", "sumo_step", "world", "analysis"}) EXPECT_GT(b[phase].get<double>(), 0.0) << phase;
  for (const char* phase : {"controllers", "placement"})
    EXPECT_EQ(b[phase].get<double>() > 0.0, ccpilot_drives) << phase;
}

TEST(RunScenario, HighwayOvertakeCompletesWithBoundedJerk) {
  const RunResult r = run("highway_overtake", {}, "overtake");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& s = r.summary;
  EXPECT_EQ(s["overtakes_completed"], 1);
  EXPECT_EQ(s["lane_changes_completed"], 2);
  EXPECT_EQ(s["lane_changes_aborted"], 0);
  expectSafeAndComfortable(s);
  // The closed shoulder (lane 0) is never used.
  for (const auto& lane : s["lanes_used"]) EXPECT_NE(lane.get<std::string>(), "highway_0");
  for (const char* file : {"fcd.xml", "ego.csv", "summary.json", "lanes.json"})
    EXPECT_TRUE(fs::exists(r.out_dir / file)) << file;
  ASSERT_EQ(s["lane_changes"].size(), 2u);
  // A change is measured from leaving one lane centre by 0.05 m to reaching the
  // next within 0.05 m, so up to 0.1 m of the 3.5 m falls outside it.
  for (const auto& lc : s["lane_changes"]) EXPECT_NEAR(std::abs(lc["lateral_m"].get<double>()), 3.5, 0.1);
}

TEST(RunScenario, CommandedLaneChangesLeftThenRight) {
  RunOptions o;
  o.commands = {{5.0, +1}, {20.0, -1}};
  o.params.keep_right = false;  // the return must be the commanded one, not keep-right's
  const RunResult r = run("lane_change", o, "commanded");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.summary["lane_changes_completed"], 2);
  expectSafeAndComfortable(r.summary);
  ASSERT_EQ(r.summary["lane_changes"].size(), 2u);
  EXPECT_GE(r.summary["lane_changes"][1]["start_t"].get<double>(), 20.0);
  // ≈ 6 s at 25–30 m/s with j ≤ 0.5 m/s³ (dcc-method.md).
  for (const auto& lc : r.summary["lane_changes"]) {
    EXPECT_GT(lc["duration_s"].get<double>(), 4.0);
    EXPECT_LT(lc["duration_s"].get<double>(), 9.0);
  }
}

TEST(RunScenario, BaselinesHaveLargerJerkThanDcc) {
  RunOptions o;
  o.commands = {{5.0, +1}};
  o.end_time = 20.0;
  const RunResult dcc = run("lane_change", o, "jerk_dcc");
  o.driver = EgoDriver::pure_pursuit;
  const RunResult pp = run("lane_change", o, "jerk_pp");
  o.driver = EgoDriver::sumo;
  const RunResult instant = run("lane_change", o, "jerk_instant");
  ASSERT_TRUE(dcc.ok && pp.ok && instant.ok) << dcc.message << pp.message << instant.message;
  const auto jerk = [](const RunResult& r) { return r.summary["road_frame"]["peak_avg_j_lat_0_5s"].get<double>(); };
  EXPECT_LE(jerk(dcc), kJerkLimit);
  EXPECT_GT(jerk(pp), 2.0 * jerk(dcc));
  EXPECT_GT(jerk(instant), 100.0 * jerk(dcc));
  expectWallTimeBreakdown(dcc.summary, true);
  expectWallTimeBreakdown(instant.summary, false);
}

TEST(RunScenario, UnknownEgoIsAnErrorWithSummary) {
  RunOptions o;
  o.ego_id = "nobody";
  const RunResult r = run("lane_change", o, "unknown_ego");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("unknown ego id 'nobody'"), std::string::npos) << r.message;
  ASSERT_TRUE(fs::exists(r.out_dir / "summary.json"));
  EXPECT_EQ(r.summary["status"], "error");
}

TEST(RunScenario, AnEgoDepartingLateAmongManyIsWaitedFor) {
  // lane_change with sixty cars every 2 s and the ego the 37th (as in a
  // randomTrips route file): SUMO reads such a file as departures draw near,
  // so at the start only the first cars are loaded.
  const fs::path dir = outDir("late_ego_scenario");
  fs::copy(kScenarios / "lane_change", dir);
  {
    std::ofstream routes(dir / "lane_change.rou.xml");
    routes << "<routes>\n  <vType id=\"car\" vClass=\"passenger\" length=\"5\" width=\"1.8\" sigma=\"0\"/>\n"
              "  <route id=\"through\" edges=\"road\"/>\n";
    for (int i = 0; i < 60; ++i)
      routes << "  <vehicle id=\"" << (i == 36 ? std::string("ego") : "car" + std::to_string(i))
             << "\" type=\"car\" route=\"through\" depart=\"" << 2 * i << "\" departLane=\"" << (i == 36 ? 0 : 1)
             << "\" departPos=\"20\" departSpeed=\"25\"/>\n";
    routes << "</routes>\n";
  }
  RunOptions o;
  o.end_time = 90.0;
  o.out_dir = outDir("late_ego");
  o.progress = false;
  const RunResult r = runScenario(loadScenario(dir), o);
  ASSERT_TRUE(r.ok) << r.message;
  std::ifstream ego_csv(r.out_dir / "ego.csv");
  std::string header, first;
  std::getline(ego_csv, header);
  std::getline(ego_csv, first);
  EXPECT_EQ(first.substr(0, first.find(',')), "72") << first;  // ego.csv starts at its departure
}

TEST(RunScenario, MissingOrMalformedScenarioIsRejected) {
  EXPECT_THROW(loadScenario("/nonexistent/scenario"), std::runtime_error);
  const fs::path dir = outDir("malformed");
  fs::create_directories(dir);
  std::ofstream(dir / "ccpilot.json") << "{ not json";
  EXPECT_THROW(loadScenario(dir), std::runtime_error);
}

}  // namespace
}  // namespace ccpilot::sumo
