// `ccpilot test` through the real binary, with real SUMO runs: the shipped
// scenarios that pass, a deliberately impossible expectation, bad expect.json.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <filesystem>
#include <string>
#include <vector>
#include <fstream>

#include "../support/scenario_copy.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::copyScenario;
using ccpilot::testing::readFile;
using ccpilot::testing::renamedEgoScenario;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;

// Without a scenario argument: every scenario under sumo_scenarios/.
TEST(TestCommand, ShippedScenariosPass) {
  const ScratchDir dir;
  const fs::path junit = dir.path() / "junit.xml";
  const auto r = runCcpilot("test --jobs 2 --out '" + (dir.path() / "runs").string() + "' --junit '" +
                            junit.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::vector<std::string> scenarios{"curved_highway", "dense_traffic", "highway_overtake", "lane_change",
                                           "lane_drop",      "long_route",    "minor_junction",   "motorway_exit",
                                           "motorway_fleet", "motorway_merge", "osm_kinks",    "ramp_meter",
                                           "single_lane"};
  for (const auto& scenario : scenarios)
    EXPECT_NE(r.out.find("PASS " + scenario + " (dcc, "), std::string::npos) << scenario << "\n" << r.out;
  EXPECT_NE(r.out.find(std::to_string(scenarios.size()) + " passed, 0 failed"), std::string::npos) << r.out;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(junit.c_str())) << junit;
  const auto suite = doc.child("testsuites").child("testsuite");
  EXPECT_EQ(suite.attribute("tests").as_int(), int(scenarios.size()));
  EXPECT_EQ(suite.attribute("failures").as_int(), 0);
  for (const auto& scenario : scenarios)
    EXPECT_TRUE(fs::exists(dir.path() / "runs" / scenario / "summary.json")) << scenario;
}

TEST(TestCommand, ImpossibleExpectationFailsWithTheMeasuredValue) {
  const ScratchDir dir;
  const fs::path scenario = copyScenario("lane_change", dir.path(),
                                         R"({"commands": [{"t": 2, "to": "left"}], "end": 12, "keep_right": false,
                                             "lane_changes": 1, "max_avg_j_lat": 0.001})");
  const auto r = runCcpilot("test '" + scenario.string() + "' --out '" + (dir.path() / "runs").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  // Only the failed check is on the line, with what was measured.
  EXPECT_NE(r.out.find("FAIL lane_change (dcc): max_avg_j_lat 0."), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" m/s^3 > 0.00100 m/s^3\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("lane_changes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 passed, 1 failed"), std::string::npos) << r.out;
}

TEST(TestCommand, UnknownKeyIsAUsageErrorNamingItBeforeAnyRun) {
  const ScratchDir dir;
  const fs::path scenario = copyScenario("lane_change", dir.path(), R"({"overtakes": 0, "max_jerk": 1})");
  const auto r = runCcpilot("test '" + scenario.string() + "' --out '" + (dir.path() / "runs").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expect.json: unknown key 'max_jerk' (known: description, controller"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "runs"));
}

TEST(TestCommand, BadValueAndMissingExpectationsAreUsageErrors) {
  const ScratchDir dir;
  const fs::path bad = copyScenario("lane_change", dir.path() / "bad", R"({"max_a_lat": "one"})");
  const auto r = runCcpilot("test '" + bad.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'max_a_lat' must be a number > 0, got \"one\""), std::string::npos) << r.err;
  const fs::path none = copyScenario("lane_change", dir.path() / "none", "");
  const auto missing = runCcpilot("test '" + none.string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("expect.json: cannot be read"), std::string::npos) << missing.err;
}

// One left change by 8 s; short, so three runs stay quick.
constexpr const char* kShortExpect = R"({"commands": [{"t": 1, "to": "left"}], "end": 8, "keep_right": false,
                                         "lane_changes": 1, "end_lane": 1)";

TEST(TestCommand, EgoFromExpectJsonOrTheCommandLine) {
  const ScratchDir dir;
  const std::string runs = " --out '" + (dir.path() / "runs").string() + "'";
  // Not told the id: the run looks for 'ego' and says which vehicles there are.
  const fs::path unnamed = renamedEgoScenario(dir.path() / "unnamed", "car7", std::string(kShortExpect) + "}");
  const auto unknown = runCcpilot("test '" + unnamed.string() + "'" + runs);
  EXPECT_EQ(unknown.exit_code, 1) << unknown.out << unknown.err;
  EXPECT_NE(unknown.out.find("FAIL lane_change (dcc): did not finish: unknown ego id 'ego' (vehicles loaded by t = "),
            std::string::npos)
      << unknown.out;
  EXPECT_NE(unknown.out.find(" s: car7)"), std::string::npos) << unknown.out;
  // --ego names it for every scenario.
  const auto told = runCcpilot("test '" + unnamed.string() + "' --ego car7" + runs);
  EXPECT_EQ(told.exit_code, 0) << told.out << told.err;
  EXPECT_NE(told.out.find("PASS lane_change (dcc, 2 checks"), std::string::npos) << told.out;
  EXPECT_EQ(nlohmann::json::parse(readFile(dir.path() / "runs" / "lane_change" / "summary.json")).at("ego"), "car7");
  // expect.json names it.
  const fs::path named =
      renamedEgoScenario(dir.path() / "named", "car7", std::string(kShortExpect) + R"(, "ego": "car7"})");
  const auto from_expect = runCcpilot("test '" + named.string() + "'" + runs);
  EXPECT_EQ(from_expect.exit_code, 0) << from_expect.out << from_expect.err;
  EXPECT_NE(from_expect.out.find("PASS lane_change (dcc, 2 checks"), std::string::npos) << from_expect.out;
}

TEST(TestCommand, KeysListsTheKeySet) {
  const auto r = runCcpilot("test --keys");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* key : {"overtakes", "collisions", "max_a_lat", "max_avg_j_lat", "end_lane", "within_s", "commands",
                          "ego"})
    EXPECT_NE(r.out.find(std::string(key) + "  ("), std::string::npos) << key;
}

}  // namespace
