// `ccpilot sweep` through the real binary, with real SUMO runs: SUMO's own
// options swept (sumo:NAME), SUMO's word on a bad one, and --ego for every run.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../support/scenario_copy.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::readFile;
using ccpilot::testing::renamedEgoScenario;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;

std::vector<std::string> lines(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> result;
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

TEST(SweepCommand, SweepsAnySumoOption) {
  const ScratchDir dir;
  const auto r = runCcpilot("sweep lane_change --set sumo:step-length=0.1,0.25 --end 3 --jobs 2 --out '" +
                            dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto csv = lines(readFile(dir.path() / "sweep.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].rfind("index,sumo:step-length,status,", 0), 0u) << csv[0];
  EXPECT_EQ(csv[1].rfind("0,0.1,ok,", 0), 0u) << csv[1];
  EXPECT_EQ(csv[2].rfind("1,0.25,ok,", 0), 0u) << csv[2];
  // Each run's SUMO stepped as its row says.
  EXPECT_NE(readFile(dir.path() / "runs" / "0000" / "fcd.xml").find("<timestep time=\"0.100\""), std::string::npos);
  const std::string coarse = readFile(dir.path() / "runs" / "0001" / "fcd.xml");
  EXPECT_NE(coarse.find("<timestep time=\"0.250\""), std::string::npos);
  EXPECT_EQ(coarse.find("<timestep time=\"0.100\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir.path() / "sweep_sumo:step-length.png"));
}

TEST(SweepCommand, AnOptionSumoRefusesFailsWithSumosMessage) {
  const ScratchDir dir;
  const auto r = runCcpilot("sweep lane_change --set sumo:no-such-option=1 --end 3 --out '" + dir.path().string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("ccpilot sweep: run 0 error, " + (dir.path() / "runs" / "0000" / "run.log").string() + ":"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("No option with the name 'no-such-option' exists"), std::string::npos) << r.err;
  // Malformed names never start a run.
  for (const char* set : {"sumo:=1", "sumo:-step-length=1", "sumo:step length=1"}) {
    const auto bad = runCcpilot(std::string("sweep lane_change --set '") + set + "' --out '" +
                                (dir.path() / "bad").string() + "'");
    EXPECT_EQ(bad.exit_code, 2) << set;
    EXPECT_NE(bad.err.find("expected NAME=VALUE"), std::string::npos) << set << ": " << bad.err;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "bad"));
}

TEST(SweepCommand, EgoOptionReachesEveryRun) {
  const ScratchDir dir;
  const fs::path scenario = renamedEgoScenario(dir.path(), "car7");
  const std::string args = "sweep '" + scenario.string() + "' --set j_lat_max=0.5,1 --end 3 --jobs 2 --out '" +
                           (dir.path() / "s").string() + "'";
  const auto unnamed = runCcpilot(args);
  EXPECT_EQ(unnamed.exit_code, 1) << unnamed.out << unnamed.err;
  EXPECT_NE(unnamed.err.find("unknown ego id 'ego'"), std::string::npos) << unnamed.err;
  const auto named = runCcpilot(args + " --ego car7");
  EXPECT_EQ(named.exit_code, 0) << named.out << named.err;
  EXPECT_NE(readFile(dir.path() / "s" / "runs" / "0001" / "summary.json").find("\"car7\""), std::string::npos);
}

}  // namespace
