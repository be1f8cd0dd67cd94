// `ccpilot sweep`: parse the options, run (one or all of) the cross product, say where it went.
#include <filesystem>
#include <iostream>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/sumo/slurm.hpp"
#include "ccpilot/sumo/sweep.hpp"
#include "child_run_options.hpp"
#include "sweep_slurm.hpp"

namespace ccpilot::app {

void addSweepCommand(CLI::App& parent, CommandAction& run) {
  struct Args {
    std::string scenario;
    std::vector<std::string> sets;
    std::string out;
    ChildRunArgs runs;
    long long index = -1;
    bool collect = false, list = false;
    SweepSlurmArgs slurm;
  };
  auto a = std::make_shared<Args>();
  std::string names;
  for (const auto& p : sumo::sweepParameters()) names += (names.empty() ? "" : ", ") + p.name;
  CLI::App* cmd = parent.add_subcommand("sweep", "Run a scenario over the cross product of parameter values");
  cmd->add_option("scenario", a->scenario, "scenario directory (one .sumocfg) or .sumocfg file")->required();
  cmd->add_option("--set", a->sets, "NAME=V1,V2,... (repeatable; the first varies slowest); NAME one of " + names)
      ->required();
  cmd->add_option("--out", a->out,
                  "output directory: runs/<index>/, sweep.csv, sweep_<NAME>.png (required but with --list; with "
                  "--slurm on a filesystem every node shares)");
  addJobsOption(*cmd, a->runs.jobs);
  cmd->add_option("--index", a->index, "run only combination INDEX (0-based; e.g. $SLURM_ARRAY_TASK_ID)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--collect", a->collect, "run nothing: write sweep.csv and the plots from OUT/runs/");
  cmd->add_flag("--list", a->list, "print each combination's index and values and exit");
  addEndOption(*cmd, a->runs.end_s);
  addSweepSlurmOptions(*cmd, a->slurm);
  cmd->callback([a, cmd, &run] {
    run = [a, cmd] {
      sumo::SweepOptions o;
      o.scenario = a->scenario;
      o.out_dir = a->out;
      setChildRuns(a->runs, o);
      o.collect_only = a->collect;
      if (a->index >= 0) o.index = std::size_t(a->index);
      sumo::SweepResult r;
      try {
        for (const auto& text : a->sets) o.parameters.push_back(sumo::parseSweepSet(text));
        const std::size_t count = sumo::combinationCount(o.parameters);
        if (a->list) {
          for (std::size_t i = 0; i < count; ++i) {
            std::cout << i;
            const auto values = sumo::combinationValues(o.parameters, i);
            for (std::size_t k = 0; k < values.size(); ++k) std::cout << " " << o.parameters[k].name << "=" << values[k];
            std::cout << "\n";
          }
          std::cout << count << " combinations\n";
          return kExitOk;
        }
        if (a->out.empty()) throw std::invalid_argument("--out is required");
        if (!std::filesystem::exists(o.scenario)) throw std::invalid_argument("scenario '" + a->scenario + "' does not exist");
        if (a->slurm.slurm) return submitSweepToSlurm(*cmd, a->slurm, o);
        r = sumo::runSweep(o);
      } catch (const std::logic_error& e) {  // bad --set, --index out of range
        std::cerr << "ccpilot sweep: " << e.what() << "\n";
        return kExitUsage;
      }
      if (o.index) {
        std::cout << "ccpilot sweep: combination " << *o.index << " of " << r.combinations << " "
                  << (r.failed ? "failed" : "done") << ": " << sumo::sweepRunDir(o.out_dir, *o.index).string() << "/\n";
        return r.failed ? kExitFailure : kExitOk;
      }
      if (!r.plot_warning.empty()) std::cerr << "ccpilot sweep: warning: plots failed: " << r.plot_warning << "\n";
      std::cout << "ccpilot sweep: " << r.runs_started << " runs of " << r.combinations << " combinations, " << r.failed
                << " not ok\noutputs: " << r.csv.string();
      for (const auto& p : r.plots) std::cout << ", " << p.string();
      std::cout << "\n";
      if (!r.not_ok.empty())
        std::cout << "no result or a failed run: " << sumo::indexRanges(r.not_ok)
                  << " (resubmit just these with --slurm --only-missing)\n";
      return r.failed ? kExitFailure : kExitOk;
    };
  });
}

}  // namespace ccpilot::app
