#pragma once
// `ccpilot sweep … --slurm`: the options, and the submission of the sweep as
// an array job plus a collecting job (sumo/slurm.hpp).
#include <cstddef>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ccpilot/sumo/sweep.hpp"

namespace ccpilot::app {

struct SweepSlurmArgs {
  bool slurm = false;
  std::vector<std::string> sbatch_options;
  std::size_t max_running = 0;
  bool only_missing = false;
};

/// --slurm, --slurm-opt, --slurm-max-running, --only-missing on `sweep`.
void addSweepSlurmOptions(CLI::App& sweep, SweepSlurmArgs& args);

/// Submits the sweep `options` describes (parsed from `sweep`, whose other options
/// every job repeats) and prints the job ids and how to watch them. Returns the exit
/// code; throws std::invalid_argument (exit 2) when nothing could be submitted.
int submitSweepToSlurm(const CLI::App& sweep, const SweepSlurmArgs& args, const sumo::SweepOptions& options);

}  // namespace ccpilot::app
