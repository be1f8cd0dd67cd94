// `ccpilot paper`: reproduce the paper's experiments (control layer) into a directory.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/control/paper_experiments.hpp"
#include "shipped_files.hpp"

namespace ccpilot::app {
namespace {

struct PaperOptions {
  std::string which;
  std::string out;
  std::string controller;
  std::optional<double> speed_mps, lookahead_m;
};

// CLI::PositiveNumber's message quotes the whole double range; this one says what is wanted.
const CLI::Validator kPositive(
    [](std::string& text) {
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != text.size() || !(value > 0.0) || !std::isfinite(value))
        return "must be a finite number > 0 (got " + text + ")";
      return std::string();
    },
    "> 0");

control::PlotTool plotTool() {
  return {"/usr/bin/python3", (shippedScriptsDir() / "plot_paper.py").string()};
}

}  // namespace

void addPaperCommand(CLI::App& parent, CommandAction& run) {
  auto options = std::make_shared<PaperOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "paper", "Reproduce the paper's experiments (line, waypoints, square, lookahead, or all with REPORT.md)");
  cmd->add_option("case", options->which, "experiment: line, waypoints, square, lookahead or all")
      ->required()
      ->check(CLI::IsMember({"line", "waypoints", "square", "lookahead", "all"}));
  cmd->add_option("--out", options->out, "output directory (created)")->required();
  auto* controller = cmd->add_option("--controller", options->controller, "one run only: dcc or pp")
                         ->check(CLI::IsMember({"dcc", "pp"}));
  auto* speed = cmd->add_option("--speed", options->speed_mps, "one run only: speed [m/s] (default: the case's, 1)")
                    ->check(kPositive);
  auto* lookahead = cmd->add_option("--lookahead", options->lookahead_m, "one run only: look-ahead LA [m] (default: the case's; square 1.5)")
                        ->check(kPositive);
  cmd->callback([options, controller, speed, lookahead, &run] {
    const bool single = controller->count() + speed->count() + lookahead->count() > 0;
    if (single && (options->which == "all" || options->which == "lookahead"))
      throw CLI::ValidationError("--controller/--speed/--lookahead",
                                 "a single run takes line, waypoints or square, not " + options->which);
    run = [options, single] {
      const PaperOptions& o = *options;
      if (o.which == "all") {
        control::runAllPaperCases(o.out, plotTool(), std::cout);
        return kExitOk;
      }
      const control::PaperCase which = *control::paperCaseFromString(o.which);
      if (!single) {
        control::runPaperCase(which, o.out, plotTool(), std::cout);
        return kExitOk;
      }
      const auto kind = control::controllerKindFromString(o.controller.empty() ? "dcc" : o.controller);
      const control::PaperRun one = control::paperRun(which, *kind, o.speed_mps, o.lookahead_m);
      control::runSinglePaperRun(one, o.out, plotTool(), std::cout);
      return kExitOk;
    };
  });
}

}  // namespace ccpilot::app
