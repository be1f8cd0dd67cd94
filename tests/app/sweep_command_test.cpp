// `ccpilot sweep` through the real binary: the local progress line, the list of
// what has no result, and --slurm's bad input against stand-in Slurm tools
// (tests/support/fake_slurm.hpp). The real cluster is tests/slurm/sweep_on_slurm.sh's.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/fake_slurm.hpp"
#include "../support/tool_run.hpp"

namespace {

namespace fs = std::filesystem;
using ccpilot::testing::fakeSlurmCalls;
using ccpilot::testing::readFile;
using ccpilot::testing::runCcpilot;
using ccpilot::testing::ScratchDir;
using ccpilot::testing::writeFakeSlurm;

const std::string kSweep = "sweep sumo_scenarios/lane_change --set j_lat_max=0.5,1 --set seed=1 --end 10 ";

std::string withFakeSlurm(const fs::path& bin) { return "env PATH='" + bin.string() + "':\"$PATH\""; }

TEST(SweepCommand, LocalSweepShowsDoneTotalFailuresElapsedAndRemaining) {
  const ScratchDir dir;
  const auto r = runCcpilot(kSweep + "--jobs 2 --out '" + dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("0/2 runs, 0 failed, 0s elapsed, ? left"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2/2 runs, 0 failed, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" elapsed, ~0s left"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("no result"), std::string::npos) << r.out;
}

TEST(SweepCommand, CollectListsTheCombinationsWithNoResult) {
  const ScratchDir dir;
  const auto r = runCcpilot(kSweep + "--collect --out '" + dir.path().string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("no result or a failed run: 0-1 (resubmit just these with --slurm --only-missing)"),
            std::string::npos) << r.out;
}

TEST(SweepCommand, SlurmSubmitsTheSameSweepToEveryJobAndSaysHowToWatch) {
  const ScratchDir dir;
  writeFakeSlurm(dir.path() / "bin");
  const fs::path out = dir.path() / "out";
  const auto r = runCcpilot(kSweep + "--jobs 3 --slurm --slurm-opt '--time=5 -p short' --slurm-max-running 1 --out '" +
                                out.string() + "'",
                            withFakeSlurm(dir.path() / "bin"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("submitted 2 of 2 combinations to Slurm\narray job 101: --array=0-1%1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("collecting job 102: after every task"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("watch:  squeue -j 101,102\n"), std::string::npos) << r.out;
  const std::string calls = fakeSlurmCalls(dir.path() / "bin");
  EXPECT_NE(calls.find(" --time=5 -p short --hold --array=0-1%1 "), std::string::npos) << calls;
  EXPECT_NE(calls.find(" --dependency=afterany:101 "), std::string::npos) << calls;
  // Every option but how the sweep runs, as given; --jobs and the Slurm ones stay behind.
  const std::string script = readFile(out / "slurm" / "array.sh");
  EXPECT_NE(script.find("' 'sweep' 'sumo_scenarios/lane_change' '--set' 'j_lat_max=0.5,1' '--set' 'seed=1' '--out' '" +
                        out.string() + "' '--end' '10' --index \"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos) << script;
  EXPECT_EQ(script.find("--jobs"), std::string::npos) << script;
  EXPECT_EQ(script.find("slurm-"), std::string::npos) << script;
}

TEST(SweepCommand, SlurmWithoutSbatchIsAUsageError) {
  const ScratchDir dir;
  const auto r = runCcpilot(kSweep + "--slurm --out '" + dir.path().string() + "/out'", "env PATH=/nonexistent");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("ccpilot sweep: sbatch is not on PATH (PATH=/nonexistent)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(SweepCommand, RejectedSubmissionShowsSbatchsMessageAndQueuesNothing) {
  const ScratchDir dir;
  writeFakeSlurm(dir.path() / "bin", "--partition=nosuch");
  const auto r = runCcpilot(kSweep + "--slurm --slurm-opt --partition=nosuch --out '" + dir.path().string() + "/out'",
                            withFakeSlurm(dir.path() / "bin"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("ccpilot sweep: sbatch rejected the array job (exit 1):\n"
                       "sbatch: error: Batch job submission failed: Invalid partition name specified"),
            std::string::npos) << r.err;
  EXPECT_EQ(fakeSlurmCalls(dir.path() / "bin").find("release"), std::string::npos);
}

TEST(SweepCommand, SlurmWithAnUnwritableOutSubmitsNothing) {
  const ScratchDir dir;
  writeFakeSlurm(dir.path() / "bin");
  std::ofstream(dir.path() / "file") << "a file, not a directory";
  const auto r = runCcpilot(kSweep + "--slurm --out '" + dir.path().string() + "/file/out'",
                            withFakeSlurm(dir.path() / "bin"));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("/file/out is not writable"), std::string::npos) << r.err;
  EXPECT_EQ(fakeSlurmCalls(dir.path() / "bin"), "");
}

TEST(SweepCommand, SlurmOptionsNeedSlurmAndExcludeIndexAndCollect) {
  const ScratchDir dir;
  const std::string out = "--out '" + dir.path().string() + "' ";
  for (const char* args : {"--only-missing", "--slurm-opt=-p", "--slurm-max-running 2"}) {
    const auto r = runCcpilot(kSweep + out + args);
    EXPECT_EQ(r.exit_code, 2) << args << r.out << r.err;
    EXPECT_NE(r.err.find("requires --slurm"), std::string::npos) << args << r.err;
  }
  for (const char* args : {"--slurm --index 0", "--slurm --collect"}) {
    const auto r = runCcpilot(kSweep + out + args);
    EXPECT_EQ(r.exit_code, 2) << args << r.out << r.err;
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << args << r.err;
  }
}

TEST(SweepCommand, HelpSaysOutMustBeSharedWithTheNodes) {
  const auto r = runCcpilot("sweep --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OUT must be on a filesystem the nodes share"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--slurm-max-running"), std::string::npos) << r.out;
}

}  // namespace
