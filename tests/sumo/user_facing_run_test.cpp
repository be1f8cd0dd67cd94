// What a SUMO user relies on in `ccpilot run` (issue 17): the comfort bounds
// hold in what SUMO executed, SUMO's fcd speed agrees with the motion, every
// commanded change is accounted for, and each figure says where it comes from.
// Real SUMO, headless; every figure read back from SUMO's own outputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/scenario_expectations.hpp"
#include "ccpilot/sumo/sumo_run.hpp"
#include "sumo_test_support.hpp"
#include "ccpilot/sumo/sweep.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";
// A bound holds in the executed motion to within what finite differences of
// SUMO's 1e-6 m positions add (the issue's +1 %).
constexpr double kBoundTolerance = 0.01;
// fcd speed against the distance travelled per step [m/s].
constexpr double kSpeedAgreement = 0.01;

fs::path scratch(const std::string& name) { return testing::scratchDirectory("user_" + name); }

RunResult run(const fs::path& scenario, const RunOptions& options, const fs::path& out) {
  return testing::runQuietly(scenario, options, out);
}

std::vector<std::vector<std::string>> csvRows(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(UserBounds, LateralAccelerationBoundHoldsAcrossASweep) {
  SweepOptions o;
  o.scenario = kScenarios / "highway_overtake";
  o.out_dir = scratch("a_lat_sweep");
  o.parameters = {parseSweepSet("a_lat_max=0.3,0.5,1")};
  o.executable = CCPILOT_BINARY;
  o.scripts_dir = fs::path(CCPILOT_SOURCE_DIR) / "scripts";
  o.jobs = 2;
  o.progress = false;
  const SweepResult r = runSweep(o);
  ASSERT_EQ(r.failed, 0u);
  const auto rows = csvRows(r.csv);
  ASSERT_EQ(rows.size(), 4u);
  const auto& header = rows.front();
  const auto column = std::find(header.begin(), header.end(), "peak_abs_a_lat") - header.begin();
  ASSERT_LT(std::size_t(column), header.size());
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double bound = std::stod(rows[i][1]), peak = std::stod(rows[i][std::size_t(column)]);
    EXPECT_LE(peak, bound * (1 + kBoundTolerance)) << "a_lat_max " << bound;
    // The bound is what limits the change, not something far below it.
    if (bound < 0.5) {
      EXPECT_GT(peak, 0.7 * bound) << "a_lat_max " << bound;
    }
  }
  fs::remove_all(o.out_dir);
}

// lane_change with the ego's vType at speedFactor 0.9: desired speed 0.9 × the lane limit.
fs::path scenarioWithSpeedFactor(const fs::path& dir) {
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kScenarios / "lane_change"))
    fs::copy_file(entry.path(), dir / entry.path().filename(), fs::copy_options::overwrite_existing);
  std::ifstream in(dir / "lane_change.rou.xml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string routes =
      std::regex_replace(text.str(), std::regex(R"(id="ego_car"([^>]*)speedFactor="1")"), R"(id="ego_car"$1speedFactor="0.9")");
  EXPECT_NE(routes, text.str()) << "the ego's vType has no speedFactor to change";
  std::ofstream(dir / "lane_change.rou.xml") << routes;
  return dir;
}

TEST(UserBounds, SpeedFactorSetsTheDesiredSpeedAndFcdSpeedAgrees) {
  const fs::path dir = scratch("speed_factor");
  const fs::path scenario = scenarioWithSpeedFactor(dir / "scenario");
  RunOptions o;
  o.end_time = 30.0;
  const RunResult r = run(scenario, o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  const FcdData fcd = readFcd(r.out_dir / "fcd.xml");
  const auto& ego = fcd.vehicle("ego");
  ASSERT_GT(ego.size(), 200u);
  double worst = 0.0;
  for (std::size_t i = 1; i < ego.size(); ++i) {
    const double dt = ego[i].t - ego[i - 1].t;
    const double moved = std::hypot(ego[i].x - ego[i - 1].x, ego[i].y - ego[i - 1].y) / dt;
    worst = std::max(worst, std::abs(ego[i].speed_mps - moved));
  }
  EXPECT_LE(worst, kSpeedAgreement);
  // The lane limit is 33.33 m/s: the ego settles at 0.9 of it (30 m/s).
  EXPECT_NEAR(ego.back().speed_mps, 0.9 * 33.33, 0.05);
  fs::remove_all(dir);
}

TEST(UserCommands, RefusedAndUnfinishedCommandsAreRecorded) {
  const fs::path dir = scratch("commands");
  RunOptions o;
  o.end_time = 15.0;
  o.params.keep_right = false;
  // From the rightmost lane: no lane to the right; then left (done); the last
  // one's time is after the run's end.
  o.commands = {{2.0, -1}, {4.0, +1}, {20.0, +1}};
  const RunResult r = run(kScenarios / "lane_change", o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& commands = r.summary["commands"];
  ASSERT_EQ(commands.size(), 3u) << commands.dump();
  EXPECT_EQ(commands[0]["status"], "refused");
  EXPECT_NE(commands[0]["why"].get<std::string>().find("no drivable lane to the right"), std::string::npos);
  EXPECT_EQ(commands[1]["status"], "done");
  EXPECT_EQ(commands[2]["status"], "timed_out");
  EXPECT_EQ(r.summary["lane_changes_completed"], 1);
  // expect.json checks the outcomes.
  const auto pass = parseExpectations({{"command_outcomes", {"refused", "done", "timed_out"}}}, "e");
  const auto fail = parseExpectations({{"command_outcomes", {"done", "done", "timed_out"}}}, "e");
  EXPECT_TRUE(checkExpectations(pass, r.summary).front().passed);
  EXPECT_FALSE(checkExpectations(fail, r.summary).front().passed);
  EXPECT_THROW(parseExpectations({{"command_outcomes", {"maybe"}}}, "e"), ExpectationError);
  fs::remove_all(dir);
}

TEST(UserCommands, SumoDriverRecordsRefusedCommandsToo) {
  const fs::path dir = scratch("sumo_commands");
  RunOptions o;
  o.driver = EgoDriver::sumo;
  o.end_time = 10.0;
  o.commands = {{2.0, -1}};
  const RunResult r = run(kScenarios / "lane_change", o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.summary["commands"].size(), 1u);
  EXPECT_EQ(r.summary["commands"][0]["status"], "refused");
  fs::remove_all(dir);
}

TEST(UserOutputs, FiguresNameTheirSourceAndLogsCoverTheSameTimes) {
  const fs::path dir = scratch("sources");
  RunOptions o;
  o.end_time = 20.0;
  const RunResult r = run(kScenarios / "highway_overtake", o, dir / "out");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& s = r.summary;
  EXPECT_FALSE(s.contains("min_gap_m"));
  EXPECT_FALSE(s.contains("min_ttc_s"));
  ASSERT_TRUE(s.contains("controller_view"));
  EXPECT_TRUE(s["controller_view"].contains("min_gap_m"));
  EXPECT_TRUE(s["controller_view"].contains("min_ttc_s"));
  EXPECT_TRUE(s["fcd"].contains("min_gap_m"));
  // ego.csv and the ego's fcd samples start and end at the same times.
  const auto rows = csvRows(r.out_dir / "ego.csv");
  const FcdData fcd = readFcd(r.out_dir / "fcd.xml");
  const auto& ego = fcd.vehicle("ego");
  ASSERT_GE(rows.size(), 3u);
  ASSERT_FALSE(ego.empty());
  EXPECT_NEAR(std::stod(rows[1][0]), ego.front().t, 1e-9);
  EXPECT_NEAR(std::stod(rows.back()[0]), ego.back().t, 1e-9);
  EXPECT_EQ(rows.size() - 1, ego.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ccpilot::sumo
