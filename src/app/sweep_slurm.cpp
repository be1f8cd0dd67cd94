// `ccpilot sweep … --slurm`: check, submit, say what was submitted and how to follow it.
#include "sweep_slurm.hpp"

#include <iostream>
#include <set>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/sumo/run_processes.hpp"
#include "ccpilot/sumo/slurm.hpp"

namespace ccpilot::app {
namespace {

// Options that choose how or which part of the sweep runs: each job gets its own.
const std::set<std::string> kNotRepeated{"slurm", "slurm-opt", "slurm-max-running", "only-missing",
                                         "jobs",  "index",     "collect",           "list",
                                         "help"};

/// The sweep's own arguments as given (scenario, --set, --out, --end, …), so every
/// job runs the same sweep whatever options `sweep` has.
std::vector<std::string> repeatedArguments(const CLI::App& sweep) {
  std::vector<std::string> positionals, options;
  for (const CLI::Option* opt : sweep.get_options()) {
    if (opt->count() == 0) continue;
    if (!opt->nonpositional()) {
      positionals.insert(positionals.end(), opt->results().begin(), opt->results().end());
      continue;
    }
    const std::string& name = opt->get_lnames().front();
    if (kNotRepeated.count(name)) continue;
    if (opt->get_type_size() == 0) {  // a flag
      for (std::size_t k = 0; k < opt->count(); ++k) options.push_back("--" + name);
      continue;
    }
    for (const auto& value : opt->results()) options.insert(options.end(), {"--" + name, value});
  }
  positionals.insert(positionals.end(), options.begin(), options.end());
  return positionals;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words)
    text += (text.empty() ? "" : " ") + (w.find_first_of(" '\"$\\") == std::string::npos ? w : "'" + w + "'");
  return text;
}

}  // namespace

void addSweepSlurmOptions(CLI::App& sweep, SweepSlurmArgs& args) {
  CLI::Option* slurm = sweep.add_flag(
      "--slurm", args.slurm,
      "submit to Slurm instead of running here: an array job, one task a combination (--array=0-(N-1)), and a "
      "collecting job after it (--dependency=afterany) that writes sweep.csv; prints both job ids and returns. "
      "OUT must be on a filesystem the nodes share; the jobs start in the current directory. --jobs does not apply "
      "(see --slurm-max-running)");
  sweep.add_option("--slurm-opt", args.sbatch_options,
                   "extra sbatch options for both jobs, split at spaces (repeatable), "
                   "e.g. \"--partition=short --time=0:30:00\"")
      ->needs(slurm);
  sweep.add_option("--slurm-max-running", args.max_running, "at most K array tasks at a time (--array=…%K)")
      ->check(CLI::PositiveNumber)
      ->needs(slurm);
  sweep.add_flag("--only-missing", args.only_missing,
                 "with --slurm: submit only the combinations with no result or a failed run (as --collect lists them)")
      ->needs(slurm);
  for (const char* other : {"--index", "--collect", "--list"}) slurm->excludes(sweep.get_option(other));
}

int submitSweepToSlurm(const CLI::App& sweep, const SweepSlurmArgs& args, const sumo::SweepOptions& options) {
  const std::size_t count = sumo::combinationCount(options.parameters);
  sumo::SlurmSweepOptions s;
  s.out_dir = options.out_dir;
  const std::vector<std::string> repeated = repeatedArguments(sweep);
  s.sweep_command = {sumo::currentExecutable().string(), "sweep"};
  s.sweep_command.insert(s.sweep_command.end(), repeated.begin(), repeated.end());
  if (args.only_missing) {
    s.indices = sumo::combinationsWithoutResult(options.out_dir, count);
    if (s.indices.empty()) {
      std::cout << "ccpilot sweep: all " << count << " combinations have a result; nothing submitted\n";
      return kExitOk;
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) s.indices.push_back(i);
  }
  s.max_running = args.max_running;
  s.sbatch_args = sumo::splitSbatchOptions(args.sbatch_options);
  sumo::SlurmSweepJobs jobs;
  try {
    jobs = sumo::submitSweepToSlurm(s);
  } catch (const sumo::SlurmError& e) {
    std::cerr << "ccpilot sweep: " << e.what() << "\n";
    return kExitFailure;
  }
  const std::string ids = jobs.array_job + "," + jobs.collect_job;
  const std::string again = "ccpilot sweep " + joined(repeated);
  std::cout << "ccpilot sweep: submitted " << s.indices.size() << " of " << count << " combinations to Slurm\n"
            << "array job " << jobs.array_job << ": --array=" << sumo::slurmArraySpec(s.indices, s.max_running)
            << ", task K runs combination K into " << sumo::sweepRunDir(options.out_dir, 0).parent_path().string()
            << "/<K>/ (stdout " << jobs.array_output.string() << ", %a = K)\n"
            << "collecting job " << jobs.collect_job << ": after every task, writes "
            << (options.out_dir / "sweep.csv").string() << " and the plots (stdout " << jobs.collect_output.string()
            << ", %j = " << jobs.collect_job << ")\n"
            << "watch:  squeue -j " << ids << "\n"
            << "        scontrol show job " << jobs.collect_job << "\n"
            << "after:  " << again << " --collect    (lists what has no result)\n"
            << "        " << again << " --slurm --only-missing    (resubmits just that)\n";
  return kExitOk;
}

}  // namespace ccpilot::app
