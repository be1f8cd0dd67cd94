// `ccpilot paper` through the real binary: bad arguments are refused with exit
// code 2 and a message, and one quick run writes every file it promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::readFile;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;
using ccpilot::testing::ToolRun;

constexpr int kExitUsage = 2;

ToolRun runPaper(const std::string& args) { return runCcpilot("paper " + args); }

void expectUsageError(const std::string& args, const std::string& mentioned) {
  const ScratchDir scratch;
  const ToolRun run = runPaper(args + " --out '" + (scratch.path() / "out").string() + "'");
  EXPECT_EQ(run.exit_code, kExitUsage) << args << "\n" << run.err;
  EXPECT_NE(run.err.find(mentioned), std::string::npos) << args << ": stderr was\n" << run.err;
  EXPECT_FALSE(fs::exists(scratch.path() / "out" / "trajectory.csv")) << args;
}

void expectPngs(const fs::path& dir, std::initializer_list<const char*> files) {
  for (const char* plot : files) {
    const std::string png = readFile(dir / plot);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << plot << " is not a PNG";
  }
}

TEST(PaperCommand, RejectsANegativeSpeed) { expectUsageError("square --controller dcc --speed -1", "--speed"); }

TEST(PaperCommand, RejectsANonPositiveLookahead) {
  expectUsageError("square --controller pp --lookahead 0", "--lookahead");
  expectUsageError("square --controller pp --lookahead -2", "--lookahead");
}

TEST(PaperCommand, RejectsAnUnknownCaseOrController) {
  expectUsageError("circle", "circle");
  expectUsageError("square --controller mpc", "mpc");
}

TEST(PaperCommand, RejectsSingleRunOptionsOnASweep) { expectUsageError("all --speed 1", "single run"); }

TEST(PaperCommand, RequiresAnOutputDirectory) {
  const ToolRun run = runPaper("square");
  EXPECT_EQ(run.exit_code, kExitUsage);
  EXPECT_NE(run.err.find("--out"), std::string::npos) << run.err;
}

TEST(PaperCommand, OneSquareRunWritesTrajectorySummaryAndPlots) {
  const ScratchDir scratch;
  const fs::path out = scratch.path() / "run";
  const ToolRun run = runPaper("square --controller pp --speed 2 --lookahead 3 --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string csv = readFile(out / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,theta,kappa,sigma,v,cross_track");
  const nlohmann::json summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["params"]["controller"], "pp");
  EXPECT_EQ(summary["params"]["speed_mps"], 2.0);
  EXPECT_EQ(summary["params"]["lookahead_m"], 3.0);
  EXPECT_TRUE(summary["reached_end"].get<bool>());
  EXPECT_GT(summary["max_kappa_jump"].get<double>(), 0.0);
  expectPngs(out, {"path.png", "kappa.png", "sigma.png"});
  EXPECT_FALSE(fs::exists(out / "figures.json"));  // the plot manifest is a temporary
}

TEST(PaperCommand, RejectsBadBoundsAndOptionsForCasesThatDoNotTakeThem) {
  expectUsageError("square --sigma-min 2 --sigma-max 1", "sigma_max");
  expectUsageError("square --kappa-max 0", "--kappa-max");
  expectUsageError("line --kappa-max 2", "--kappa-max");
  expectUsageError("waypoints --target loop-free", "--target");
  expectUsageError("square --target least-turning", "least-turning");
  expectUsageError("bounds --kappa-max 2", "--kappa-grid");
  expectUsageError("bounds --kappa-grid 2,1", "increasing");
  expectUsageError("bounds --sigma-grid 0.05", "0.05");
  expectUsageError("square --kappa-grid 1,2", "--kappa-grid");
}

TEST(PaperCommand, SquareRunTakesBoundsAndTargetChoice) {
  const ScratchDir scratch;
  const fs::path out = scratch.path() / "run";
  const ToolRun run = runPaper("square --controller dcc --speed 2 --lookahead 1.5 --kappa-max 3 --sigma-min 0.2 "
                               "--sigma-max 20 --target loop-free --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["params"]["kappa_max"], 3.0);
  EXPECT_EQ(summary["params"]["sigma_min"], 0.2);
  EXPECT_EQ(summary["params"]["sigma_max"], 20.0);
  EXPECT_EQ(summary["params"]["target"], "loop-free");
  EXPECT_LE(summary["max_abs_sigma"].get<double>(), 20.0 * (1 + 1e-12));
  EXPECT_GT(summary["max_abs_sigma"].get<double>(), 1.0);  // the paper's σmax would cap it at 1
  EXPECT_TRUE(summary["reached_end"].get<bool>());
}

TEST(PaperCommand, BoundsStudyWritesItsTablesAndHeatMaps) {
  const ScratchDir scratch;
  const fs::path out = scratch.path() / "bounds";
  const ToolRun run = runPaper("bounds --kappa-grid 10 --sigma-grid 50 --out '" + out.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string csv = readFile(out / "bounds.csv");
  EXPECT_EQ(csv.substr(0, csv.find(',')), "kappa_max");
  EXPECT_NE(csv.find("\n10,0.1,50,shortest,"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2) << "the grid replaces the default one: one cell\n" << csv;
  const std::string md = readFile(out / "BOUNDS.md");
  EXPECT_NE(md.find("κmax = 10 1/m, σmax = 50 1/m²"), std::string::npos) << md;
  expectPngs(out, {"claims.png", "extent.png"});
}

}  // namespace
