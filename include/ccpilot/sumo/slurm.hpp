#pragma once
// `ccpilot sweep --slurm`: the sweep as two Slurm jobs, an array job whose
// task K runs combination K (`ccpilot sweep … --index K`) and a collecting job
// (`… --collect`) that starts after every task has ended (afterany).
//
// Submission is all or nothing: the array is submitted held, the collector
// after it, and the array released only once both were accepted; a rejection
// cancels what was already submitted.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ccpilot::sumo {

/// Sorted indices as ranges: {0,1,2,3,7,9,10} → "0-3,7,9-10" (also sbatch's --array syntax).
std::string indexRanges(std::vector<std::size_t> indices);

/// sbatch's --array value: indexRanges, then "%K" when max_running > 0 caps the tasks at a time.
std::string slurmArraySpec(const std::vector<std::size_t>& indices, std::size_t max_running);

/// The absolute path of `program` on PATH; std::invalid_argument naming it when there is none.
std::filesystem::path findOnPath(const std::string& program);

/// sbatch, scontrol or scancel refused or failed; what() carries the tool's own message.
struct SlurmError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct SlurmSweepOptions {
  std::filesystem::path out_dir;          ///< the sweep's DIR: the jobs' scripts and logs go to DIR/slurm/
  std::vector<std::string> sweep_command;  ///< `ccpilot sweep …` (program first) without --index / --collect
  std::vector<std::size_t> indices;        ///< the combinations to run (all, or the missing ones)
  std::size_t max_running = 0;             ///< array tasks at a time (%K); 0: as many as Slurm allows
  std::vector<std::string> sbatch_args;    ///< the user's extra sbatch options, given to both jobs
};

struct SlurmSweepJobs {
  std::string array_job, collect_job;  ///< Slurm job ids
  std::filesystem::path array_script, collect_script;
  std::filesystem::path array_output;    ///< the tasks' stdout, "%a" standing for the task (sbatch's pattern)
  std::filesystem::path collect_output;  ///< the collecting job's stdout
};

/// Writes DIR/slurm/array.sh and collect.sh and submits them with sbatch (found on PATH).
/// Throws std::invalid_argument (nothing submitted) when sbatch is not on PATH, there are
/// no indices or DIR is not writable; SlurmError with sbatch's message when a submission is
/// rejected, after cancelling the job already submitted.
SlurmSweepJobs submitSweepToSlurm(const SlurmSweepOptions& options);

/// Splits each --slurm-opt at spaces into sbatch arguments ("-p short --time=10" → 3).
std::vector<std::string> splitSbatchOptions(const std::vector<std::string>& options);

}  // namespace ccpilot::sumo
