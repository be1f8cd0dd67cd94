// `cmake --install` into a scratch prefix: the installed binary, run from
// another directory, finds its scenarios and plot scripts in <prefix>/share/ccpilot.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::readFile;
using ccpilot::testing::runProgramIn;
using ccpilot::testing::ScratchDir;

TEST(Install, TheInstalledBinaryFindsItsScenariosAndScripts) {
  const ScratchDir prefix("_prefix"), elsewhere("_cwd");
  const fs::path log = elsewhere.path() / "install.log";
  const std::string install = "cmake --install '" CCPILOT_BUILD_DIR "' --prefix '" + prefix.path().string() + "' > '" +
                              log.string() + "' 2>&1";
  ASSERT_EQ(std::system(install.c_str()), 0) << readFile(log);
  const fs::path binary = prefix.path() / "bin" / "ccpilot";
  const fs::path shipped = prefix.path() / "share" / "ccpilot" / "sumo_scenarios";
  ASSERT_TRUE(fs::exists(binary));
  ASSERT_TRUE(fs::exists(shipped / "lane_change" / "expect.json"));
  ASSERT_TRUE(fs::exists(prefix.path() / "share" / "ccpilot" / "scripts" / "plot_run.py"));
  // Only lane_change left among the installed scenarios: what runs shows which directory was read.
  for (const auto& entry : fs::directory_iterator(shipped))
    if (entry.is_directory() && entry.path().filename() != "lane_change") fs::remove_all(entry.path());

  const auto test = runProgramIn(elsewhere.path(), binary, "test --jobs 1 --out runs");
  EXPECT_EQ(test.exit_code, 0) << test.out << test.err;
  EXPECT_NE(test.out.find("PASS lane_change"), std::string::npos) << test.out;
  EXPECT_NE(test.out.find("1 passed, 0 failed"), std::string::npos) << test.out;

  const auto run = runProgramIn(elsewhere.path(), binary, "run lane_change --end 3 --quiet --out run");
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(fs::exists(elsewhere.path() / "run" / "path.png")) << run.err;  // plot_run.py found

  const auto missing = runProgramIn(elsewhere.path(), binary, "run");  // highway_overtake was removed
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("the shipped scenarios are in " + shipped.string() + "/: lane_change)"), std::string::npos)
      << missing.err;
}

}  // namespace
