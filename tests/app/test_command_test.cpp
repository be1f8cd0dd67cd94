// `ccpilot test` through the real binary, with real SUMO runs: the shipped
// scenarios that pass, a deliberately impossible expectation, bad expect.json.
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <filesystem>
#include <fstream>

#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

/// A copy of a shipped scenario under `parent`, its expect.json replaced by `expect` (none if empty).
fs::path copyScenario(const std::string& name, const fs::path& parent, const std::string& expect) {
  const fs::path dir = parent / name;
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kScenarios / name))
    if (entry.path().filename() != "expect.json") fs::copy(entry.path(), dir / entry.path().filename());
  if (!expect.empty()) std::ofstream(dir / "expect.json") << expect;
  return dir;
}

// Without a scenario argument: every scenario under sumo_scenarios/.
TEST(TestCommand, ShippedScenariosPass) {
  const ScratchDir dir;
  const fs::path junit = dir.path() / "junit.xml";
  const auto r = runCcpilot("test --jobs 2 --out '" + (dir.path() / "runs").string() + "' --junit '" +
                            junit.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* line : {"PASS curved_highway (dcc, 9 checks", "PASS dense_traffic (dcc, 8 checks",
                           "PASS highway_overtake (dcc, 12 checks", "PASS lane_change (dcc, 9 checks",
                           "4 passed, 0 failed"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(junit.c_str())) << junit;
  const auto suite = doc.child("testsuites").child("testsuite");
  EXPECT_EQ(suite.attribute("tests").as_int(), 4);
  EXPECT_EQ(suite.attribute("failures").as_int(), 0);
  for (const char* scenario : {"curved_highway", "dense_traffic", "highway_overtake", "lane_change"})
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

TEST(TestCommand, KeysListsTheKeySet) {
  const auto r = runCcpilot("test --keys");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* key : {"overtakes", "collisions", "max_a_lat", "max_avg_j_lat", "end_lane", "within_s", "commands"})
    EXPECT_NE(r.out.find(std::string(key) + "  ("), std::string::npos) << key;
}

}  // namespace
