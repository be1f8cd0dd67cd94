// `ccpilot paper`: reproduce the paper's experiments (control layer) into a directory.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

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
  std::string target = "shortest";
  control::PaperSetup setup;
  control::BoundsGrid grid;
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

bool takes(const std::string& which, std::initializer_list<const char*> cases) {
  for (const char* c : cases)
    if (which == c) return true;
  return false;
}

// Options given for a case that does not take them are refused, naming them.
void refuse(const std::string& options, const std::string& which, const std::string& takers) {
  throw CLI::ValidationError(options, "takes " + takers + ", not " + which);
}

}  // namespace

void addPaperCommand(CLI::App& parent, CommandAction& run) {
  auto options = std::make_shared<PaperOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "paper",
      "Reproduce the paper's experiments (line, waypoints, square, lookahead, the bounds study, or all with "
      "REPORT.md)");
  cmd->add_option("case", options->which, "experiment: line, waypoints, square, lookahead, bounds or all")
      ->required()
      ->check(CLI::IsMember({"line", "waypoints", "square", "lookahead", "bounds", "all"}));
  cmd->add_option("--out", options->out, "output directory (created)")->required();
  auto* controller = cmd->add_option("--controller", options->controller, "one run only: dcc or pp")
                         ->check(CLI::IsMember({"dcc", "pp"}));
  auto* speed = cmd->add_option("--speed", options->speed_mps, "one run only: speed [m/s] (default: the case's, 1)")
                    ->check(kPositive);
  auto* lookahead = cmd->add_option("--lookahead", options->lookahead_m, "one run only: look-ahead LA [m] (default: the case's; square 1.5)")
                        ->check(kPositive);
  auto* kappa_max = cmd->add_option("--kappa-max", options->setup.bounds.kappa_max,
                                    "square, lookahead, all: DCC's and pure pursuit's curvature bound [1/m]")
                        ->check(kPositive)
                        ->capture_default_str();
  auto* sigma_min = cmd->add_option("--sigma-min", options->setup.bounds.sigma_min,
                                    "square, lookahead, bounds, all: DCC's lower sharpness bound [1/m^2]")
                        ->check(kPositive)
                        ->capture_default_str();
  auto* sigma_max = cmd->add_option("--sigma-max", options->setup.bounds.sigma_max,
                                    "square, lookahead, all: DCC's upper sharpness bound [1/m^2] (every clothoid's)")
                        ->check(kPositive)
                        ->capture_default_str();
  auto* target = cmd->add_option("--target", options->target,
                                 "square, lookahead, bounds, all: which DCC the controller drives: shortest (to "
                                 "the reference at s + LA) or loop-free (the target moved on until the shortest "
                                 "DCC to it turns no full loop)")
                     ->check(CLI::IsMember({"shortest", "loop-free"}))
                     ->capture_default_str();
  auto* kappa_grid = cmd->add_option("--kappa-grid", options->grid.kappa_max,
                                     "bounds, all: the study's kappa_max values [1/m], increasing, comma-separated")
                         ->delimiter(',')
                         ->check(kPositive)
                         ->capture_default_str();
  auto* sigma_grid = cmd->add_option("--sigma-grid", options->grid.sigma_max,
                                     "bounds, all: the study's sigma_max values [1/m^2], increasing, comma-separated")
                         ->delimiter(',')
                         ->check(kPositive)
                         ->capture_default_str();
  cmd->callback([options, controller, speed, lookahead, kappa_max, sigma_min, sigma_max, target, kappa_grid,
                 sigma_grid, &run] {
    PaperOptions& o = *options;
    const bool single = controller->count() + speed->count() + lookahead->count() > 0;
    if (single && !takes(o.which, {"line", "waypoints", "square"}))
      throw CLI::ValidationError("--controller/--speed/--lookahead",
                                 "a single run takes line, waypoints or square, not " + o.which);
    if (kappa_max->count() + sigma_max->count() > 0 && !takes(o.which, {"square", "lookahead", "all"}))
      refuse("--kappa-max/--sigma-max", o.which, "square, lookahead or all (bounds: --kappa-grid, --sigma-grid)");
    if (sigma_min->count() + target->count() > 0 && !takes(o.which, {"square", "lookahead", "bounds", "all"}))
      refuse("--sigma-min/--target", o.which, "square, lookahead, bounds or all");
    if (kappa_grid->count() + sigma_grid->count() > 0 && !takes(o.which, {"bounds", "all"}))
      refuse("--kappa-grid/--sigma-grid", o.which, "bounds or all");
    o.setup.target = *control::dccTargetFromString(o.target);
    o.grid.target = o.setup.target;
    o.grid.sigma_min = o.setup.bounds.sigma_min;
    try {
      control::validate(control::paperSettings(control::ControllerKind::dcc, 1.0, 1.0, o.setup));
      if (takes(o.which, {"bounds", "all"})) control::validate(o.grid);
    } catch (const std::invalid_argument& e) {
      throw CLI::ValidationError("--kappa-max/--sigma-min/--sigma-max/--kappa-grid/--sigma-grid", e.what());
    }
    run = [options, single] {
      const PaperOptions& o = *options;
      if (o.which == "all") {
        control::runAllPaperCases(o.out, plotTool(), std::cout, o.setup, o.grid);
        return kExitOk;
      }
      if (o.which == "bounds") {
        control::runBoundsStudy(o.grid, o.out, plotTool(), std::cout);
        return kExitOk;
      }
      const control::PaperCase which = *control::paperCaseFromString(o.which);
      const control::PaperSetup setup = which == control::PaperCase::line || which == control::PaperCase::waypoints
                                            ? control::PaperSetup{}
                                            : o.setup;
      if (!single) {
        control::runPaperCase(which, setup, o.out, plotTool(), std::cout);
        return kExitOk;
      }
      const auto kind = control::controllerKindFromString(o.controller.empty() ? "dcc" : o.controller);
      const control::PaperRun one = control::paperRun(which, *kind, o.speed_mps, o.lookahead_m, setup);
      control::runSinglePaperRun(one, o.out, plotTool(), std::cout);
      return kExitOk;
    };
  });
}

}  // namespace ccpilot::app
