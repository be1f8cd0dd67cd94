// `ccpilot compare` through the real binary, with real SUMO runs: every file it
// promises, the printed table, and what the table says about the controllers.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "../support/scenario_copy.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::csvRows;
using ccpilot::testing::readFile;
using ccpilot::testing::renamedEgoScenario;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;

// Three of the five, to keep the test short: ccpilot's and SUMO's two extremes.
const std::vector<std::string> kControllers{"dcc", "sumo-instant", "sumo-sl2015"};
// Bounds of the default DCC run (j ≤ 0.5 m/s³ plus what speed changes add).
constexpr double kDccAverageJerkLimit = 0.6;  // [m/s³]
// The issue's claim about SUMO's instantaneous LC2013 lane change.
constexpr double kInstantOverDccAtLeast = 100.0;

/// comparison.csv as controller → column → cell.
std::map<std::string, std::map<std::string, std::string>> readTable(const fs::path& file) {
  std::map<std::string, std::map<std::string, std::string>> table;
  for (auto& row : csvRows(file)) table[row.at("controller")] = std::move(row);
  return table;
}

TEST(CompareCommand, WritesEveryFileAndPrintsTheTable) {
  const ScratchDir dir;
  // 32 s is enough for every controller's overtake of the truck (SL2015's ends at 29.4 s).
  const auto r = runCcpilot("compare sumo_scenarios/highway_overtake --controllers dcc,sumo-instant,sumo-sl2015 --end 32 "
                            "--jobs 2 --out '" + dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const auto& c : kControllers) {
    EXPECT_NE(r.out.find("| " + c + " |"), std::string::npos) << c << " row missing from:\n" << r.out;
    for (const char* file : {"fcd.xml", "collisions.xml", "ego.csv", "summary.json", "lanes.json", "series.csv",
                             "path.png", "lateral.png", "run.log"})
      EXPECT_TRUE(fs::exists(dir.path() / c / file)) << c << "/" << file;
  }
  for (const char* file : {"comparison.csv", "comparison.md", "compare_lateral.png", "compare_peaks.png"})
    EXPECT_TRUE(fs::exists(dir.path() / file)) << file;
  // stdout: the progress line, the table, where the outputs are.
  const auto markdown = r.out.find("**highway_overtake**");
  ASSERT_NE(markdown, std::string::npos) << r.out;
  EXPECT_EQ(r.out.rfind("compare [", 0), 0u) << r.out;  // starts with the progress line
  EXPECT_EQ(readFile(dir.path() / "comparison.md") + "\n", r.out.substr(markdown, r.out.find("outputs:") - markdown));

  auto table = readTable(dir.path() / "comparison.csv");
  ASSERT_EQ(table.size(), kControllers.size());
  for (const auto& c : kControllers) {
    EXPECT_EQ(table[c]["status"], "ok") << c;
    EXPECT_EQ(table[c]["overtakes"], "1") << c << ": every controller overtakes the truck";
    EXPECT_EQ(table[c]["lane_changes"], "2") << c;
    EXPECT_EQ(table[c]["collisions"], "0") << c;
  }
  const double dcc = std::stod(table["dcc"]["peak_avg_j_lat_0_5s"]);
  EXPECT_LE(dcc, kDccAverageJerkLimit);
  EXPECT_GE(std::stod(table["sumo-instant"]["peak_avg_j_lat_0_5s"]), kInstantOverDccAtLeast * dcc);
  // A one-step lane change lasts one step.
  EXPECT_EQ(table["sumo-instant"]["mean_lane_change_s"], "0.1");
}

TEST(CompareCommand, EgoOptionReachesEveryRun) {
  const ScratchDir dir;
  const fs::path scenario = renamedEgoScenario(dir.path(), "car7");
  const std::string args = "compare '" + scenario.string() + "' --controllers dcc,sumo-instant --end 3 --jobs 2 --out '" +
                           (dir.path() / "cmp").string() + "'";
  const auto unnamed = runCcpilot(args);
  EXPECT_EQ(unnamed.exit_code, 1) << unnamed.out << unnamed.err;
  EXPECT_NE(unnamed.err.find("unknown ego id 'ego'"), std::string::npos) << unnamed.err;
  const auto named = runCcpilot(args + " --ego car7");
  ASSERT_EQ(named.exit_code, 0) << named.out << named.err;
  for (const char* c : {"dcc", "sumo-instant"})
    EXPECT_NE(readFile(dir.path() / "cmp" / c / "summary.json").find("\"car7\""), std::string::npos) << c;
}

TEST(CompareCommand, FleetShareReachesEveryRunAndTheTableHasTheFleetColumns) {
  const ScratchDir dir;
  const auto r = runCcpilot("compare sumo_scenarios/motorway_fleet --controllers dcc,sumo-instant --ego-share 0.3 "
                            "--end 20 --jobs 2 --out '" + dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("| controller | controlled |"), std::string::npos) << r.out;
  const auto table = readTable(dir.path() / "comparison.csv");
  ASSERT_EQ(table.size(), 2u);
  // The same vehicles selected (the share is drawn from the seed): ccpilot or SUMO drives them.
  EXPECT_GT(std::stoi(table.at("dcc").at("controlled")), 0);
  EXPECT_EQ(table.at("dcc").at("controlled"), table.at("sumo-instant").at("controlled"));
  for (const char* c : {"dcc", "sumo-instant"})
    EXPECT_NE(readFile(dir.path() / c / "summary.json").find("\"share\": 0.3"), std::string::npos) << c;
  EXPECT_LT(std::stod(table.at("dcc").at("controlled_peak_avg_j_lat_max")), 1.0);
  EXPECT_TRUE(fs::exists(dir.path() / "compare_fleet.png")) << r.err;
  EXPECT_NE(r.out.find("<controller>/ with each run's fcd.xml, summary.json, vehicles.csv)"), std::string::npos) << r.out;
}

TEST(CompareCommand, CommandedLaneChangesReachEveryRunAndBadOnesAreRefused) {
  // lane_change's ego keeps its lane unless commanded: with --lane-change
  // every controller makes the change, SUMO's through changeLane.
  const ScratchDir dir;
  const std::string args = "compare sumo_scenarios/lane_change --controllers dcc,sumo-instant --end 15 --jobs 2 --out '" +
                           dir.path().string() + "'";
  const auto r = runCcpilot(args + " --lane-change 3:left");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto table = readTable(dir.path() / "comparison.csv");
  for (const char* c : {"dcc", "sumo-instant"}) EXPECT_EQ(table.at(c).at("lane_changes"), "1") << c;
  const auto bad = runCcpilot(args + " --lane-change 3:up");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("expected TIME:left or TIME:right, got '3:up'"), std::string::npos) << bad.err;
}

TEST(CompareCommand, ProgressComesBeforeTheTable) {
  const ScratchDir dir;
  const std::string args = "compare sumo_scenarios/lane_change --controllers dcc,sumo-instant --end 3 --jobs 2 --out '" +
                           dir.path().string() + "'";
  // On one stream, and when a tool shows stdout and stderr apart: both on stdout.
  for (const char* launcher : {"", R"(sh -c 'exec "$0" "$@" 2>&1')"}) {
    const auto r = runCcpilot(args, launcher);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const auto progress = r.out.rfind("compare [##############################] 2/2");
    const auto table = r.out.find("| controller |");
    ASSERT_NE(progress, std::string::npos) << launcher << "\n" << r.out;
    ASSERT_NE(table, std::string::npos) << r.out;
    EXPECT_LT(progress, table) << r.out;
    EXPECT_EQ(r.err.find("compare ["), std::string::npos) << r.err;
  }
}

TEST(CompareCommand, UnknownControllerIsAUsageErrorNamingIt) {
  const ScratchDir dir;
  const auto r = runCcpilot("compare sumo_scenarios/lane_change --controllers dcc,lc2013 --out '" + dir.path().string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown controller 'lc2013' (known: dcc, pp, sumo-instant"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "dcc")) << "nothing runs before the arguments are checked";
}

TEST(CompareCommand, MissingScenarioOrOutIsAUsageError) {
  const ScratchDir dir;
  const auto missing = runCcpilot("compare sumo_scenarios/nowhere --out '" + dir.path().string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("scenario 'sumo_scenarios/nowhere' does not exist"), std::string::npos) << missing.err;
  EXPECT_EQ(runCcpilot("compare sumo_scenarios/lane_change").exit_code, 2);  // --out is required
}

}  // namespace
