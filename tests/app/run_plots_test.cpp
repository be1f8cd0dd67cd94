// scripts/plot_run.py on a real `ccpilot run`: path.png draws the vehicles the
// ego interacted with.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::readFile;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;

TEST(RunPlots, PathPlotDrawsTheOvertakenTruckAndNoFarVehicle) {
  ScratchDir scratch;
  const fs::path run = scratch.path() / "run";
  // highway_overtake: the ego overtakes the truck in 1–18 s; car_middle (900 m)
  // and car_left (1500 m) stay hundreds of metres ahead of it.
  const auto r = runCcpilot("run sumo_scenarios/highway_overtake --end 20 --quiet --no-plots --out '" +
                            run.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path log = scratch.path() / "plot.log";
  const std::string command = "/usr/bin/python3 '" CCPILOT_SOURCE_DIR "/scripts/plot_run.py' '" + run.string() +
                              "' > '" + log.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << readFile(log);
  EXPECT_NE(readFile(log).find("other vehicles on path.png: truck\n"), std::string::npos) << readFile(log);
  EXPECT_GT(fs::file_size(run / "path.png"), 0u);
}

}  // namespace
