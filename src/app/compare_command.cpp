// `ccpilot compare`: parse the options, compare the controllers, print the table.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/sumo/comparison.hpp"
#include "child_run_options.hpp"

namespace ccpilot::app {

void addCompareCommand(CLI::App& parent, CommandAction& run) {
  struct Args {
    std::string scenario = "sumo_scenarios/highway_overtake";
    std::string out;
    std::string controllers;
    ChildRunArgs runs;
  };
  auto a = std::make_shared<Args>();
  for (const auto& c : sumo::knownControllers()) a->controllers += (a->controllers.empty() ? "" : ",") + c;
  CLI::App* cmd = parent.add_subcommand("compare", "Run one scenario with each controller and tabulate what SUMO executed");
  cmd->add_option("scenario", a->scenario,
                  "scenario directory (one .sumocfg) or .sumocfg file, or a shipped scenario's name")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "output directory: <controller>/ runs, comparison.csv/.md, overlay PNGs")->required();
  cmd->add_option("--controllers", a->controllers, "comma-separated: dcc, pp, sumo-instant, sumo-duration, sumo-sl2015")
      ->capture_default_str();
  addJobsOption(*cmd, a->runs.jobs);
  addEndOption(*cmd, a->runs.end_s);
  addEgoOption(*cmd, a->runs.ego);
  addFleetOptions(*cmd, a->runs);
  addLaneChangeOption(*cmd, a->runs.lane_changes);
  cmd->callback([a, &run] {
    run = [a] {
      sumo::CompareOptions o;
      o.out_dir = a->out;
      o.progress = &std::cout;  // ahead of the table on the same stream
      o.controllers.clear();
      std::stringstream list(a->controllers);
      for (std::string c; std::getline(list, c, ',');) o.controllers.push_back(c);
      setChildRuns(a->runs, o);
      sumo::Comparison c;
      try {
        o.scenario = resolveScenario(a->scenario);
        c = sumo::compareControllers(o);
      } catch (const std::invalid_argument& e) {
        std::cerr << "ccpilot compare: " << e.what() << "\n";
        return kExitUsage;
      }
      std::ifstream table(c.markdown);
      std::cout << table.rdbuf() << "\n";
      if (!c.plot_warning.empty()) std::cerr << "ccpilot compare: warning: overlay plots failed: " << c.plot_warning << "\n";
      std::cout << "outputs: " << o.out_dir.string() << "/ (comparison.csv, comparison.md";
      for (const auto& p : c.plots) std::cout << ", " << p.filename().string();
      std::cout << (c.kind == sumo::RunKind::fleet ? ", <controller>/ with each run's fcd.xml, summary.json, vehicles.csv)\n"
                                                   : ", <controller>/ with each run's fcd.xml, summary.json, series.csv, PNGs)\n");
      for (const auto& row : c.rows)
        if (!row.figures.ok)
          std::cerr << "ccpilot compare: " << row.controller << " " << row.figures.status << ": " << row.figures.message
                    << " (log: " << (o.out_dir / row.controller / "run.log").string() << ")\n";
      return c.all_ok() ? kExitOk : kExitFailure;
    };
  });
}

}  // namespace ccpilot::app
