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
using ccpilot::testing::csvRows;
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

TEST(SweepCommand, PenetrationStudyOverTheFleetShare) {
  const ScratchDir dir;
  const auto r = runCcpilot("sweep sumo_scenarios/motorway_fleet --set ego_share=0,0.3 --end 40 --jobs 2 --out '" +
                            dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto rows = csvRows(dir.path() / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("ego_share"), "0");
  EXPECT_EQ(rows[1].at("ego_share"), "0.3");
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_EQ(row.at("collisions"), "0");
    EXPECT_NE(row.at("uncontrolled_mean_speed_mps"), "");  // SUMO's own drivers are on the road either way
  }
  EXPECT_EQ(rows[0].at("controlled"), "0");
  EXPECT_EQ(rows[0].at("controlled_peak_avg_j_lat_p95"), "");  // no vehicle to take it over
  EXPECT_GT(std::stoi(rows[1].at("controlled")), 0);
  EXPECT_GT(std::stod(rows[1].at("controlled_mean_speed_mps")), 10.0);
  EXPECT_LT(std::stod(rows[1].at("controlled_peak_avg_j_lat_max")), 1.0);  // DCC's bound, what SUMO executed
  EXPECT_TRUE(fs::exists(dir.path() / "sweep_ego_share.png"));
}

TEST(SweepCommand, SweptFleetShareAndTheSameOptionForEveryRunIsAUsageError) {
  const ScratchDir dir;
  const auto r = runCcpilot("sweep sumo_scenarios/motorway_fleet --set ego_share=0,0.3 --ego-share 0.1 --out '" +
                            dir.path().string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--set ego_share and --ego-share are both given"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "runs")) << "nothing runs before the arguments are checked";
  const auto bad = runCcpilot("sweep sumo_scenarios/motorway_fleet --set ego_share=0,1.5 --out '" +
                              dir.path().string() + "'");
  EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("--set ego_share: bad value '1.5' (expected number in [0, 1]"), std::string::npos) << bad.err;
}

TEST(SweepCommand, HelpSaysOutMustBeSharedWithTheNodes) {
  const auto r = runCcpilot("sweep --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("OUT must be on a filesystem the nodes share"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--slurm-max-running"), std::string::npos) << r.out;
  for (const char* fleet : {"ego_share", "ego_type", "--ego-share", "--ego-type"})
    EXPECT_NE(r.out.find(fleet), std::string::npos) << fleet << "\n" << r.out;
}

}  // namespace
