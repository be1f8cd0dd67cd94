// `ccpilot sweep --slurm`'s submission, against stand-in sbatch/scontrol/scancel
// (tests/support/fake_slurm.hpp): the array spec, the scripts each job runs, the
// hold-submit-release order, and that a rejection leaves nothing queued. The
// real cluster is tests/slurm/sweep_on_slurm.sh's.
#include "ccpilot/sumo/slurm.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "../support/fake_slurm.hpp"
#include "../support/tool_run.hpp"

namespace ccpilot::sumo {
namespace {

namespace fs = std::filesystem;
using ccpilot::testing::fakeSlurmCalls;
using ccpilot::testing::readFile;
using ccpilot::testing::ScratchDir;
using ccpilot::testing::writeFakeSlurm;

std::string currentPath() { return std::getenv("PATH") ? std::getenv("PATH") : ""; }

/// PATH set to `value` for the scope's lifetime.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) : old_(currentPath()) { ::setenv("PATH", value.c_str(), 1); }
  ~ScopedPath() { ::setenv("PATH", old_.c_str(), 1); }
  ScopedPath(const ScopedPath&) = delete;
  ScopedPath& operator=(const ScopedPath&) = delete;

 private:
  std::string old_;
};

/// PATH with the stand-ins first.
std::string fakeFirst(const fs::path& bin) { return bin.string() + ":" + currentPath(); }

SlurmSweepOptions sweepOf(const fs::path& out) {
  SlurmSweepOptions o;
  o.out_dir = out;
  o.sweep_command = {"/opt/ccpilot", "sweep", "scenario dir", "--set", "seed=1,2", "--out", out.string()};
  o.indices = {0, 1};
  return o;
}

TEST(SlurmArray, IndicesAsRangesWithAnOptionalCap) {
  EXPECT_EQ(indexRanges({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(indexRanges({10, 9, 0, 1, 2, 3, 7, 3}), "0-3,7,9-10");
  EXPECT_EQ(indexRanges({5}), "5");
  EXPECT_EQ(slurmArraySpec({0, 1, 2, 3}, 0), "0-3");
  EXPECT_EQ(slurmArraySpec({0, 1, 2, 3}, 2), "0-3%2");
  EXPECT_EQ(splitSbatchOptions({"-p short  --time=10", "--qos=low"}),
            (std::vector<std::string>{"-p", "short", "--time=10", "--qos=low"}));
}

TEST(SlurmSubmit, HeldArrayThenCollectorAfterItThenRelease) {
  const ScratchDir dir;
  writeFakeSlurm(dir.path() / "bin");
  const ScopedPath path(fakeFirst(dir.path() / "bin"));
  auto o = sweepOf(dir.path() / "out");
  o.indices = {0, 1, 2, 5};
  o.max_running = 2;
  o.sbatch_args = {"--partition=short"};
  const SlurmSweepJobs jobs = submitSweepToSlurm(o);
  EXPECT_EQ(jobs.array_job, "101");
  EXPECT_EQ(jobs.collect_job, "102");
  const fs::path slurm = fs::absolute(dir.path() / "out" / "slurm");
  EXPECT_EQ(fakeSlurmCalls(dir.path() / "bin"),
            "sbatch --parsable --job-name=ccpilot-sweep --output=" + (slurm / "%A_%a.out").string() +
                " --partition=short --hold --array=0-2,5%2 " + (slurm / "array.sh").string() + "\n" +
                "sbatch --parsable --job-name=ccpilot-sweep-collect --output=" + (slurm / "collect-%j.out").string() +
                " --partition=short --dependency=afterany:101 " + (slurm / "collect.sh").string() + "\n" +
                "scontrol release 101\n");
  EXPECT_EQ(jobs.array_output, slurm / "101_%a.out");
  EXPECT_EQ(jobs.collect_output, slurm / "collect-102.out");
  const std::string run = "exec '/opt/ccpilot' 'sweep' 'scenario dir' '--set' 'seed=1,2' '--out' '" +
                          (dir.path() / "out").string() + "'";
  EXPECT_NE(readFile(jobs.array_script).find(run + " --index \"$SLURM_ARRAY_TASK_ID\"\n"), std::string::npos)
      << readFile(jobs.array_script);
  EXPECT_NE(readFile(jobs.collect_script).find(run + " --collect\n"), std::string::npos) << readFile(jobs.collect_script);
  EXPECT_EQ(readFile(jobs.array_script).rfind("#!/bin/sh\n", 0), 0u);
}

TEST(SlurmSubmit, RejectedCollectorCancelsTheArrayAndShowsSbatchsMessage) {
  const ScratchDir dir;
  writeFakeSlurm(dir.path() / "bin", "--dependency");
  const ScopedPath path(fakeFirst(dir.path() / "bin"));
  try {
    submitSweepToSlurm(sweepOf(dir.path() / "out"));
    FAIL() << "no exception";
  } catch (const SlurmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sbatch rejected the collecting job (exit 1):\n"
                        "sbatch: error: Batch job submission failed: Invalid partition name specified"),
              std::string::npos) << what;
    EXPECT_NE(what.find("(cancelled job 101: nothing is queued)"), std::string::npos) << what;
  }
  const std::string calls = fakeSlurmCalls(dir.path() / "bin");
  EXPECT_NE(calls.find("scancel 101\n"), std::string::npos) << calls;
  EXPECT_EQ(calls.find("scontrol release"), std::string::npos) << calls;
}

TEST(SlurmSubmit, RejectedArraySubmitsNothingElse) {
  const ScratchDir dir;
  writeFakeSlurm(dir.path() / "bin", "--array");
  const ScopedPath path(fakeFirst(dir.path() / "bin"));
  EXPECT_THROW(submitSweepToSlurm(sweepOf(dir.path() / "out")), SlurmError);
  const std::string calls = fakeSlurmCalls(dir.path() / "bin");
  EXPECT_EQ(calls.find("--dependency"), std::string::npos) << calls;
  EXPECT_EQ(calls.find("scontrol"), std::string::npos) << calls;
}

TEST(SlurmSubmit, NoSbatchOrAnUnwritableOutSubmitsNothing) {
  const ScratchDir dir;
  {
    const ScratchDir empty("_bin");
    const ScopedPath path(empty.path().string());
    try {
      submitSweepToSlurm(sweepOf(dir.path() / "out"));
      ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("sbatch is not on PATH"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));

  writeFakeSlurm(dir.path() / "bin");
  const ScopedPath path(fakeFirst(dir.path() / "bin"));
  std::ofstream(dir.path() / "file") << "not a directory";
  try {
    submitSweepToSlurm(sweepOf(dir.path() / "file" / "out"));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--out " + (dir.path() / "file" / "out").string() + " is not writable"),
              std::string::npos) << e.what();
  }
  EXPECT_EQ(fakeSlurmCalls(dir.path() / "bin"), "");
}

}  // namespace
}  // namespace ccpilot::sumo
