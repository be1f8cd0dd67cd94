// `ccpilot run` through the real binary: what --help says about a scenario,
// the shipped scenarios found from any directory, SUMO options passed through.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::readFile;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;
using nlohmann::json;

json summaryOf(const fs::path& run_dir) { return json::parse(readFile(run_dir / "summary.json")); }

TEST(RunCommand, HelpDocumentsCcpilotJsonAndSumoOptions) {
  const auto r = runCcpilot("run --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* text : {"ccpilot.json", "\"sumocfg\"", "\"ego\"", "\"end\"", "\"description\"", "--sumo-opt",
                           "names a shipped", "scenario"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(RunCommand, FindsTheShippedScenariosFromAnyDirectory) {
  const ScratchDir elsewhere;
  for (const auto& [scenario, name] : {std::pair{"", "highway_overtake"}, std::pair{"lane_change", "lane_change"},
                                       std::pair{"sumo_scenarios/lane_change", "lane_change"}}) {
    const auto r = runCcpilot(std::string("run ") + scenario + " --end 2 --quiet --no-plots --out out", "",
                              elsewhere.path());
    ASSERT_EQ(r.exit_code, 0) << "'" << scenario << "': " << r.err;
    EXPECT_EQ(summaryOf(elsewhere.path() / "out").at("scenario"), name) << scenario;
  }
}

TEST(RunCommand, AMissingScenarioSaysWhereTheShippedOnesAre) {
  const ScratchDir elsewhere;
  const auto r = runCcpilot("run nowhere --quiet --no-plots", "", elsewhere.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scenario 'nowhere' does not exist (the shipped scenarios are in " CCPILOT_SOURCE_DIR
                       "/sumo_scenarios/: curved_highway, dense_traffic, highway_overtake, lane_change, lane_drop, "
                       "long_route, minor_junction, motorway_exit, motorway_fleet, motorway_merge, osm_kinks, "
                       "ramp_meter, single_lane)"),
            std::string::npos)
      << r.err;
}

TEST(RunCommand, SumoOptionsReachSumo) {
  const ScratchDir dir;
  const auto r = runCcpilot("run lane_change --end 2 --quiet --no-plots --sumo-opt step-length=0.25 --out '" +
                            dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // SUMO stepped 0.25 s, not the scenario's 0.1 s.
  const std::string fcd = readFile(dir.path() / "fcd.xml");
  EXPECT_NE(fcd.find("<timestep time=\"0.250\""), std::string::npos) << fcd.substr(0, 600);
  EXPECT_EQ(fcd.find("<timestep time=\"0.100\""), std::string::npos);
}

TEST(RunCommand, BadSumoOptionsFailWithTheReason) {
  const ScratchDir dir;
  const std::string out = " --quiet --no-plots --out '" + dir.path().string() + "'";
  const auto syntax = runCcpilot("run lane_change --sumo-opt step-length" + out);
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_NE(syntax.err.find("SUMO option 'step-length': no '=' (expected NAME=VALUE"), std::string::npos) << syntax.err;
  EXPECT_EQ(runCcpilot("run lane_change --sumo-opt --step-length=1" + out).exit_code, 2);
  // SUMO's own word on a name it does not know, and on one ccpilot sets itself.
  const auto unknown = runCcpilot("run lane_change --sumo-opt no-such-option=1" + out);
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("No option with the name 'no-such-option' exists."), std::string::npos) << unknown.err;
  EXPECT_EQ(summaryOf(dir.path()).at("status"), "error");
  const auto twice = runCcpilot("run lane_change --sumo-opt seed=3" + out);
  EXPECT_EQ(twice.exit_code, 1);
  EXPECT_NE(twice.err.find("A value for the option 'seed' was already set."), std::string::npos) << twice.err;
}

}  // namespace
