// expect.json: the key set, its validation, the checks against a summary, the
// verdict line and JUnit XML. Real runs through `ccpilot test` are in
// tests/app/test_command_test.cpp.
#include "ccpilot/sumo/scenario_expectations.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <pugixml.hpp>

#include <filesystem>
#include <fstream>

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kScenarios = fs::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

/// The message of the ExpectationError that parsing `expect` throws ("" if none).
std::string parseError(const json& expect) {
  try {
    parseExpectations(expect, "expect.json");
  } catch (const ExpectationError& e) {
    return e.what();
  }
  return "";
}

json summary() {
  return {{"status", "ok"},
          {"road_frame", {{"peak_abs_a_lat", 0.66}, {"peak_abs_j_lat", 0.71}, {"peak_avg_j_lat_0_5s", 0.69}}},
          {"vehicle_frame", {{"peak_abs_a_lat", 0.96}, {"peak_abs_j_lat", 0.61}, {"peak_avg_j_lat_0_5s", 0.59}}},
          {"lane_changes", {{{"end_t", 6.7}, {"duration_s", 5.8}}, {{"end_t", 22.2}, {"duration_s", 4.8}}}},
          {"fcd",
           {{"overtakes", {{{"end_t", 22.2}, {"duration_s", 21.3}}}},
            {"min_gap_m", 60.6},
            {"min_ttc_s", nullptr},
            {"end_lane", 1}}},
          {"collisions", 0},
          {"footprint_overlaps", 0},
          {"entered_forbidden_lane", false}};
}

std::vector<CheckResult> check(const json& expect, const json& s = summary()) {
  return checkExpectations(parseExpectations(expect, "expect.json"), s);
}

TEST(Expectations, ParsesEveryKey) {
  const json expect = {{"description", "overtake the truck"},
                       {"controller", "pp"},
                       {"ego", "car7"},
                       {"commands", {{{"t", 5}, {"to", "left"}}, {{"t", 20.5}, {"to", "right"}}}},
                       {"end", 30},
                       {"seed", 7},
                       {"ego_share", 0.25},
                       {"overtaking", false},
                       {"keep_right", false},
                       {"overtakes", 1},
                       {"lane_changes", 2},
                       {"within_s", 40},
                       {"collisions", 0},
                       {"footprint_overlaps", 0},
                       {"max_a_lat", 1.0},
                       {"max_j_lat", 0.7},
                       {"max_avg_j_lat", 0.6},
                       {"end_lane", 1},
                       {"min_gap_m", 10},
                       {"min_ttc_s", 3},
                       {"min_lane_change_s", 4},
                       {"max_lane_change_s", 9},
                       {"enters_forbidden_lane", false},
                       {"route_completed", true},
                       {"stays_on_route", true},
                       {"command_outcomes", {"done", "refused"}},
                       {"fleet_min_controlled", 10},
                       {"fleet_collisions", 0},
                       {"fleet_footprint_overlaps", 0},
                       {"fleet_max_avg_j_lat", 0.5}};
  ASSERT_EQ(expect.size(), expectationKeys().size()) << "every documented key is exercised";
  const ScenarioExpectations e = parseExpectations(expect, "expect.json");
  EXPECT_EQ(e.controller, "pp");
  EXPECT_EQ(e.ego, "car7");
  ASSERT_EQ(e.commands.size(), 2u);
  EXPECT_EQ(e.commands[1].t, 20.5);
  EXPECT_FALSE(e.commands[1].left);
  EXPECT_EQ(e.end_s, 30.0);
  EXPECT_EQ(e.seed, 7);
  EXPECT_EQ(e.command_outcomes, (std::vector<std::string>{"done", "refused"}));
  EXPECT_EQ(e.overtakes, 1);
  EXPECT_EQ(e.within_s, 40.0);
  EXPECT_EQ(e.max_avg_j_lat, 0.6);
  EXPECT_EQ(e.end_lane, 1);
  EXPECT_EQ(e.enters_forbidden_lane, false);
  EXPECT_EQ(e.fleet_min_controlled, 10);
  EXPECT_EQ(e.fleet_max_avg_j_lat, 0.5);
  EXPECT_EQ(expectationRunArgs(e),
            (std::vector<std::string>{"--controller", "pp", "--ego", "car7", "--lane-change", "5:left", "--lane-change",
                                      "20.5:right", "--end", "30", "--seed", "7", "--ego-share", "0.25",
                                      "--no-overtaking", "--no-keep-right"}));
}

TEST(Expectations, UnknownKeyIsNamedWithTheKnownOnes) {
  const std::string message = parseError({{"overtakes", 1}, {"max_jerk", 0.5}});
  EXPECT_NE(message.find("unknown key 'max_jerk'"), std::string::npos) << message;
  EXPECT_NE(message.find("max_avg_j_lat"), std::string::npos) << message;
}

TEST(Expectations, BadValuesNameTheKeyAndValue) {
  const std::vector<std::pair<json, std::string>> cases{
      {{{"max_a_lat", "1.0"}}, "'max_a_lat' must be a number > 0, got \"1.0\""},
      {{{"max_a_lat", 0}}, "'max_a_lat' must be a number > 0, got 0"},
      {{{"min_gap_m", -1}}, "'min_gap_m' must be a number >= 0, got -1"},
      {{{"overtakes", 1.5}}, "'overtakes' must be an integer >= 0, got 1.5"},
      {{{"collisions", -1}}, "'collisions' must be an integer >= 0, got -1"},
      {{{"end_lane", "left"}}, "'end_lane' must be an integer >= 0, got \"left\""},
      {{{"enters_forbidden_lane", 0}}, "'enters_forbidden_lane' must be true or false, got 0"},
      {{{"overtakes", 1}, {"keep_right", "no"}}, "'keep_right' must be true or false, got \"no\""},
      {{{"overtakes", 1}, {"controller", "lc2013"}}, "'controller': unknown controller 'lc2013'"},
      {{{"overtakes", 1}, {"commands", {{{"t", 5}, {"to", "up"}}}}}, "'commands[0]' must be"},
      {{{"overtakes", 1}, {"end", "soon"}}, "'end' must be a number > 0, got \"soon\""},
      {{{"overtakes", 1}, {"ego", 7}}, "'ego' must be a vehicle id (a non-empty string), got 7"},
      {{{"overtakes", 1}, {"ego", ""}}, "'ego' must be a vehicle id (a non-empty string), got \"\""},
      {{{"max_a_lat", 1}, {"within_s", 40}}, "'within_s' needs 'overtakes' or 'lane_changes'"},
      {{{"min_lane_change_s", 9}, {"max_lane_change_s", 4}}, "'min_lane_change_s' must not exceed"},
      {{{"description", "only words"}}, "no check"},
      {json::array({1, 2}), "must be a JSON object"},
  };
  for (const auto& [expect, wanted] : cases) {
    const std::string message = parseError(expect);
    EXPECT_NE(message.find(wanted), std::string::npos) << expect.dump() << " gave: " << message;
    EXPECT_EQ(message.rfind("expect.json: ", 0), 0u) << message;
  }
}

TEST(Expectations, ChecksPassWithTheMeasuredValues) {
  const auto results = check({{"overtakes", 1},
                              {"lane_changes", 2},
                              {"collisions", 0},
                              {"max_a_lat", 1.0},
                              {"max_avg_j_lat", 0.6},
                              {"end_lane", 1},
                              {"min_gap_m", 10},
                              {"min_ttc_s", 3},
                              {"max_lane_change_s", 6},
                              {"enters_forbidden_lane", false}});
  ASSERT_EQ(results.size(), 10u);
  for (const auto& r : results) EXPECT_TRUE(r.passed) << r.key << ": " << r.detail;
  EXPECT_EQ(results[0].detail, "overtakes 1 == 1");
  EXPECT_EQ(results[4].detail, "max_avg_j_lat 0.590 m/s^3 <= 0.600 m/s^3");
  EXPECT_EQ(results[6].detail, "min_ttc_s not applicable (never measured)");
  EXPECT_EQ(results[8].detail, "longest lane change 5.80 s <= 6.00 s");
}

TEST(Expectations, FailedChecksSayWhatWasMeasured) {
  const auto results = check({{"max_avg_j_lat", 0.1}, {"end_lane", 2}, {"collisions", 0}, {"min_lane_change_s", 5}});
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[0].passed);  // collisions come before the comfort bounds
  EXPECT_FALSE(results[1].passed);
  EXPECT_EQ(results[1].detail, "max_avg_j_lat 0.590 m/s^3 > 0.100 m/s^3");
  EXPECT_EQ(results[2].detail, "end_lane 1 != 2");
  EXPECT_EQ(results[3].detail, "shortest lane change 4.80 s < 5.00 s");
  json off_road = summary();
  off_road["fcd"]["end_lane"] = nullptr;
  EXPECT_EQ(check({{"end_lane", 1}}, off_road)[0].detail, "end_lane off the lanes != 1");
}

TEST(Expectations, FleetChecksReadTheFleetsFigures) {
  const json fleet = {{"status", "ok"},
                      {"collisions", 1},
                      {"fleet",
                       {{"controlled", {"a", "b", "c"}},
                        {"footprint_overlaps", 0},
                        {"statistics", {{"controlled", {{"peak_avg_abs_j_lat", {{"max", 0.42}}}}}}}}}};
  const auto results = check({{"fleet_min_controlled", 4}, {"fleet_collisions", 0}, {"fleet_footprint_overlaps", 0},
                              {"fleet_max_avg_j_lat", 0.4}},
                             fleet);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0].detail, "fleet_min_controlled 3 < 4");
  EXPECT_EQ(results[1].detail, "fleet_collisions 1 > 0");
  EXPECT_TRUE(results[2].passed);
  EXPECT_EQ(results[3].detail, "fleet_max_avg_j_lat 0.420 m/s^3 > 0.400 m/s^3");
  // A single-ego summary has no fleet: the check fails, saying so.
  EXPECT_FALSE(check({{"fleet_min_controlled", 1}})[0].passed);
}

TEST(Expectations, WithinCountsOnlyManoeuvresEndedByThen) {
  EXPECT_TRUE(check({{"lane_changes", 1}, {"within_s", 10}})[0].passed);
  const auto late = check({{"overtakes", 1}, {"within_s", 20}});
  EXPECT_FALSE(late[0].passed);
  EXPECT_EQ(late[0].detail, "overtakes 0 != 1 by t = 20.0 s (1 in the whole run)");
}

TEST(Expectations, UnfinishedRunIsOneFailedCheck) {
  const auto results = check({{"overtakes", 1}, {"max_a_lat", 1}}, {{"status", "error"}, {"message", "SUMO crashed"}});
  ASSERT_EQ(results.size(), 1u);
  EXPECT_FALSE(results[0].passed);
  EXPECT_EQ(results[0].key, "run");
  EXPECT_EQ(results[0].detail, "did not finish: SUMO crashed");
}

TEST(Expectations, MissingSummaryEntryFailsItsCheck) {
  json s = summary();
  s["road_frame"].erase("peak_abs_a_lat");
  const auto results = check({{"max_a_lat", 1}}, s);
  EXPECT_FALSE(results[0].passed);
  EXPECT_NE(results[0].detail.find("max_a_lat"), std::string::npos);
}

TEST(Expectations, VerdictLineAndJUnit) {
  const ScenarioVerdict pass{"highway_overtake", "dcc", check({{"overtakes", 1}, {"collisions", 0}}), 0.42};
  const ScenarioVerdict fail{"curved_highway", "dcc", check({{"max_a_lat", 0.5}, {"end_lane", 0}}), 1.50049};
  EXPECT_TRUE(pass.passed());
  EXPECT_FALSE(fail.passed());
  EXPECT_EQ(verdictLine(pass), "PASS highway_overtake (dcc, 2 checks, 0.420 s)");
  EXPECT_EQ(verdictLine(fail), "FAIL curved_highway (dcc): max_a_lat 0.660 m/s^2 > 0.500 m/s^2; end_lane 1 != 0");

  const fs::path file = fs::temp_directory_path() / ("ccpilot_expectations_junit_" + std::to_string(::getpid()) + ".xml");
  writeJUnit(file, {pass, fail});
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(file.c_str()));
  const auto suite = doc.child("testsuites").child("testsuite");
  EXPECT_EQ(suite.attribute("tests").as_int(), 2);
  EXPECT_EQ(suite.attribute("failures").as_int(), 1);
  // Times to the millisecond, not a double's 17 digits (0.41999999999999998).
  EXPECT_STREQ(suite.attribute("time").value(), "1.920");
  const auto first = suite.child("testcase");
  EXPECT_STREQ(first.attribute("name").value(), "highway_overtake");
  EXPECT_STREQ(first.attribute("time").value(), "0.420");
  EXPECT_TRUE(first.child("failure").empty());
  const auto second = first.next_sibling("testcase");
  EXPECT_STREQ(second.attribute("name").value(), "curved_highway");
  EXPECT_STREQ(second.attribute("time").value(), "1.500");
  EXPECT_EQ(std::string(second.child("failure").attribute("message").value()), verdictLine(fail));
  fs::remove(file);
}

TEST(Expectations, ShippedScenariosHaveValidExpectations) {
  const auto dirs = scenarioDirectories(kScenarios);
  // The four one-edge scenarios, the eight over whole routes (issue 11) and motorway_fleet (issue 12).
  ASSERT_EQ(dirs.size(), 13u);
  EXPECT_EQ(dirs.front().filename(), "curved_highway");
  for (const auto& dir : dirs) EXPECT_NO_THROW(loadExpectations(dir)) << dir;
  EXPECT_THROW(loadExpectations(kScenarios), ExpectationError);  // no expect.json at the top
}

}  // namespace
}  // namespace ccpilot::sumo
