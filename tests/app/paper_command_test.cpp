// `ccpilot paper` through the real binary: bad arguments are refused with exit
// code 2 and a message, and one quick run writes every file it promises.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

constexpr int kExitUsage = 2;

/// A scratch directory unique to this process and test, removed at scope exit.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("ccpilot_paper_cmd_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `ccpilot paper <args>` with stdout and stderr captured in `scratch`.
ToolRun runPaper(const std::string& args, const ScratchDir& scratch) {
  const fs::path out = scratch.path() / "stdout", err = scratch.path() / "stderr";
  const std::string command =
      "'" CCPILOT_BINARY "' paper " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), readFile(out), readFile(err)};
}

void expectUsageError(const std::string& args, const std::string& mentioned) {
  const ScratchDir scratch;
  const ToolRun run = runPaper(args + " --out '" + (scratch.path() / "out").string() + "'", scratch);
  EXPECT_EQ(run.exit_code, kExitUsage) << args << "\n" << run.err;
  EXPECT_NE(run.err.find(mentioned), std::string::npos) << args << ": stderr was\n" << run.err;
  EXPECT_FALSE(fs::exists(scratch.path() / "out" / "trajectory.csv")) << args;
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
  const ScratchDir scratch;
  const ToolRun run = runPaper("square", scratch);
  EXPECT_EQ(run.exit_code, kExitUsage);
  EXPECT_NE(run.err.find("--out"), std::string::npos) << run.err;
}

TEST(PaperCommand, OneSquareRunWritesTrajectorySummaryAndPlots) {
  const ScratchDir scratch;
  const fs::path out = scratch.path() / "run";
  const ToolRun run = runPaper("square --controller pp --speed 2 --lookahead 3 --out '" + out.string() + "'", scratch);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string csv = readFile(out / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,x,y,theta,kappa,sigma,v,cross_track");
  const nlohmann::json summary = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(summary["params"]["controller"], "pp");
  EXPECT_EQ(summary["params"]["speed_mps"], 2.0);
  EXPECT_EQ(summary["params"]["lookahead_m"], 3.0);
  EXPECT_TRUE(summary["reached_end"].get<bool>());
  EXPECT_GT(summary["max_kappa_jump"].get<double>(), 0.0);
  for (const char* plot : {"path.png", "kappa.png", "sigma.png"}) {
    const std::string png = readFile(out / plot);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << plot << " is not a PNG";
  }
  EXPECT_FALSE(fs::exists(out / "figures.json"));  // the plot manifest is a temporary
}

}  // namespace
