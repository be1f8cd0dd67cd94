// `ccpilot sweep`: parse the options, run (one or all of) the cross product, say where it went.
#include <filesystem>
#include <iostream>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/sumo/comparison.hpp"
#include "ccpilot/sumo/run_processes.hpp"
#include "ccpilot/sumo/slurm.hpp"
#include "ccpilot/sumo/sweep.hpp"
#include "child_run_options.hpp"
#include "sweep_slurm.hpp"

namespace ccpilot::app {
namespace {

/// Says why combination `index` is not ok: the end of its run.log, which holds
/// SUMO's own error when SUMO refused a sumo:NAME value (libsumo's exception only
/// says it could not parse the command line), else its summary's message. False when it is ok.
bool reportIfFailed(const std::filesystem::path& out_dir, std::size_t index) {
  const std::filesystem::path dir = sumo::sweepRunDir(out_dir, index);
  const sumo::RunFigures figures = sumo::readRunFigures(dir);
  if (figures.ok) return false;
  const std::string log = sumo::logTail(dir / "run.log", 6);
  std::cerr << "ccpilot sweep: run " << index << " " << figures.status;
  if (log.empty()) std::cerr << ": " << figures.message << "\n";
  else std::cerr << ", " << (dir / "run.log").string() << ":" << log << "\n";
  return true;
}

/// The first few runs that are not ok, with why.
void reportFailedRuns(const std::filesystem::path& out_dir, std::size_t combinations, std::size_t failed) {
  constexpr std::size_t kShown = 5;
  for (std::size_t i = 0, shown = 0; i < combinations && shown < kShown; ++i) shown += reportIfFailed(out_dir, i);
  if (failed > kShown) std::cerr << "ccpilot sweep: ... and " << failed - kShown << " more runs not ok\n";
}

}  // namespace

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
  cmd->add_option("scenario", a->scenario,
                  "scenario directory (one .sumocfg) or .sumocfg file, or a shipped scenario's name")
      ->required();
  cmd->add_option("--set", a->sets,
                  "NAME=V1,V2,... (repeatable; the first varies slowest); NAME one of " + names +
                      " (sumo:NAME: SUMO's option --NAME, e.g. sumo:step-length=0.1,0.2, passed to each run as "
                      "--sumo-opt NAME=V)")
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
  addEgoOption(*cmd, a->runs.ego);
  addFleetOptions(*cmd, a->runs);
  addSweepSlurmOptions(*cmd, a->slurm);
  cmd->callback([a, cmd, &run] {
    run = [a, cmd] {
      sumo::SweepOptions o;
      o.out_dir = a->out;
      setChildRuns(a->runs, o);
      o.collect_only = a->collect;
      if (a->index >= 0) o.index = std::size_t(a->index);
      sumo::SweepResult r;
      try {
        for (const auto& text : a->sets) o.parameters.push_back(sumo::parseSweepSet(text));
        const std::size_t count = sumo::combinationCount(o.parameters);
        sumo::checkNotAlsoGivenToEveryRun(o.parameters, o.run_args);  // before --slurm submits anything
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
        o.scenario = resolveScenario(a->scenario);
        if (a->slurm.slurm) return submitSweepToSlurm(*cmd, a->slurm, o);
        r = sumo::runSweep(o);
      } catch (const std::logic_error& e) {  // bad --set, --index out of range
        std::cerr << "ccpilot sweep: " << e.what() << "\n";
        return kExitUsage;
      }
      if (o.index) {
        if (r.failed) reportIfFailed(o.out_dir, *o.index);
        std::cout << "ccpilot sweep: combination " << *o.index << " of " << r.combinations << " "
                  << (r.failed ? "failed" : "done") << ": " << sumo::sweepRunDir(o.out_dir, *o.index).string() << "/\n";
        return r.failed ? kExitFailure : kExitOk;
      }
      if (r.failed) reportFailedRuns(o.out_dir, r.combinations, r.failed);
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
