// `ccpilot test`: parse the options, run the scenarios' expectations, one line each.
#include <filesystem>
#include <iostream>
#include <thread>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/sumo/run_processes.hpp"
#include "ccpilot/sumo/scenario_expectations.hpp"
#include "child_run_options.hpp"

namespace ccpilot::app {
namespace fs = std::filesystem;

void addTestCommand(CLI::App& parent, CommandAction& run) {
  struct Args {
    std::vector<std::string> scenarios;
    std::string junit;
    std::string out = "out/test";
    std::string ego;
    int jobs = int(std::max(1u, std::thread::hardware_concurrency()));
    bool keys = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = parent.add_subcommand("test", "Run scenarios and check each against its expect.json");
  cmd->add_option("scenarios", a->scenarios,
                  "scenario directories holding expect.json, or shipped scenarios' names (default: every scenario "
                  "in ./sumo_scenarios/, else every shipped one)");
  cmd->add_option("--junit", a->junit, "also write the results as JUnit XML to this file");
  cmd->add_option("--out", a->out, "runs go to OUT/<scenario>/")->capture_default_str();
  cmd->add_option("--jobs", a->jobs, "runs at a time (each its own process)")->check(CLI::PositiveNumber)->capture_default_str();
  addEgoOption(*cmd, a->ego, "each expect.json's 'ego', else the scenario's ccpilot.json, else 'ego'");
  cmd->add_flag("--keys", a->keys, "list the keys expect.json may hold and exit");
  cmd->callback([a, &run] {
    run = [a] {
      if (a->keys) {
        for (const auto& k : sumo::expectationKeys())
          std::cout << k.key << "  (" << k.value << ")\n    " << k.meaning << "\n";
        return kExitOk;
      }
      sumo::TestOptions o;
      o.out_dir = a->out;
      o.jobs = a->jobs;
      o.ego_id = a->ego;
      o.executable = sumo::currentExecutable();
      try {
        if (a->scenarios.empty()) {
          const fs::path here = "sumo_scenarios";
          o.scenarios = sumo::scenarioDirectories(fs::is_directory(here) ? here : shippedScenariosDir());
        }
        for (const auto& s : a->scenarios) {
          const fs::path dir = resolveScenario(s);
          if (!fs::is_directory(dir)) throw std::invalid_argument("scenario '" + s + "' is not a directory");
          o.scenarios.push_back(dir);
        }
        const auto verdicts = sumo::testScenarios(o);
        int failed = 0;
        for (const auto& v : verdicts) {
          std::cout << sumo::verdictLine(v) << "\n";
          failed += v.passed() ? 0 : 1;
        }
        std::cout << verdicts.size() - failed << " passed, " << failed << " failed (runs in " << o.out_dir.string()
                  << "/)\n";
        if (!a->junit.empty()) {
          sumo::writeJUnit(a->junit, verdicts);
          std::cout << "JUnit XML: " << a->junit << "\n";
        }
        return failed == 0 ? kExitOk : kExitFailure;
      } catch (const std::invalid_argument& e) {  // ExpectationError among them
        std::cerr << "ccpilot test: " << e.what() << "\n";
        return kExitUsage;
      }
    };
  });
}

}  // namespace ccpilot::app
