// `ccpilot replay OUTDIR`: a recorded run shown again in sumo-gui.
#include <iostream>
#include <limits>

#include "ccpilot/app/cli.hpp"
#include "ccpilot/app/commands.hpp"
#include "ccpilot/sumo/replay.hpp"

namespace ccpilot::app {
namespace {

struct ReplayArgs {
  std::string out_dir;
  double speed = 0.0;  // 0: not given
  std::string screenshots;
  int every = 10;
  double begin = -std::numeric_limits<double>::infinity(), end = std::numeric_limits<double>::infinity();
};

}  // namespace

void addReplayCommand(CLI::App& parent, CommandAction& run) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = parent.add_subcommand("replay", "Show a recorded `ccpilot run` in sumo-gui");
  cmd->add_option("outdir", a->out_dir, "output directory of `ccpilot run` (fcd.xml, summary.json, plans.jsonl)")
      ->required();
  cmd->add_option("--speed", a->speed,
                  "real-time factor (default: 1, or as fast as sumo-gui draws with --screenshots)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--screenshots", a->screenshots, "save PNGs in this directory and quit at the end");
  cmd->add_option("--every", a->every, "with --screenshots: one PNG every N steps (and the last)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--begin", a->begin, "first recorded time to show [s]");
  cmd->add_option("--end", a->end, "last recorded time to show [s]");
  cmd->callback([a, &run] {
    if (a->begin > a->end) throw CLI::ValidationError("--begin", "must not be after --end");
    run = [a] {
      sumo::ReplayOptions o;
      o.screenshot_dir = a->screenshots;
      if (a->speed > 0) o.speed = a->speed;
      else if (o.screenshot_dir.empty()) o.speed = 1.0;
      o.every = a->every;
      o.begin = a->begin;
      o.end = a->end;
      if (o.screenshot_dir.empty() && sumo::displayAvailable())
        std::cerr << "ccpilot replay: sumo-gui stays open at the end until you close it\n";
      sumo::ReplayResult r;
      try {
        r = sumo::replayRun(a->out_dir, o);
      } catch (const sumo::ReplayInputError& e) {
        std::cerr << "ccpilot replay: " << e.what() << "\n";
        return kExitUsage;
      } catch (const sumo::NoDisplayError& e) {
        std::cerr << "ccpilot replay: " << e.what() << ". Without a screen, use\n"
                  << "  xvfb-run -a -s \"-screen 0 1280x800x24\" ccpilot replay " << a->out_dir
                  << " --screenshots DIR\n";
        return kExitUsage;
      }
      std::cout << "ccpilot replay " << a->out_dir << ": " << r.steps << " steps, " << r.vehicles << " vehicles, "
                << r.samples_compared << " poses read back from sumo-gui, max deviation from fcd.xml "
                << r.max_deviation_m << " m";
      if (!r.worst_vehicle.empty()) std::cout << " (" << r.worst_vehicle << " at t = " << r.worst_time << " s)";
      std::cout << "\n";
      if (r.closed_at) std::cout << "the window was closed at t = " << *r.closed_at << " s, before the end\n";
      if (!r.screenshots.empty())
        std::cout << "screenshots: " << r.screenshots.size() << " PNGs in " << o.screenshot_dir.string() << "/\n";
      return kExitOk;
    };
  });
}

}  // namespace ccpilot::app
