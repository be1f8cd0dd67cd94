// `ccpilot replay OUTDIR`: a recorded run shown again in sumo-gui.
#include <iostream>
#include <limits>
#include <regex>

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
  std::string video;
  int fps = 25;
  double view_width = sumo::ViewOptions{}.width_m;
  std::string window;  // WxH; empty: the screen's size
  bool quiet = false;
  double begin = -std::numeric_limits<double>::infinity(), end = std::numeric_limits<double>::infinity();
};

/// "1280x800" → {1280, 800}; CLI::ValidationError otherwise.
sumo::WindowSize parseWindow(const std::string& text) {
  static const std::regex pattern(R"(([1-9][0-9]{0,4})[xX]([1-9][0-9]{0,4}))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern))
    throw CLI::ValidationError("--window", "expected WIDTHxHEIGHT in pixels, such as 1280x800, got '" + text + "'");
  return {std::stoi(m[1]), std::stoi(m[2])};
}

}  // namespace

void addReplayCommand(CLI::App& parent, CommandAction& run) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = parent.add_subcommand("replay", "Show a recorded `ccpilot run` in sumo-gui, or save it as PNGs or a video");
  cmd->add_option("outdir", a->out_dir, "output directory of `ccpilot run` (fcd.xml, summary.json, plans.jsonl)")
      ->required();
  cmd->add_option("--speed", a->speed,
                  "real-time factor: of the window (default 1), of --video (default 1); --screenshots alone render "
                  "as fast as sumo-gui draws")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--screenshots", a->screenshots, "save PNGs in this directory and quit at the end");
  cmd->add_option("--every", a->every, "with --screenshots: one PNG every N steps (and the last)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--video", a->video,
                  "write FILE.mp4 (H.264) or FILE.gif (640 px wide, for a README) with ffmpeg and quit at the end");
  cmd->add_option("--fps", a->fps, "video frames a second")->check(CLI::Range(1, 120))->capture_default_str();
  cmd->add_option("--view-width", a->view_width,
                  "metres of road across the view, centred on the ego in every frame (lane markings need 10 px a "
                  "metre: at most the window's width in px / 10)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--window", a->window, "sumo-gui window WIDTHxHEIGHT in pixels (default: the screen's size)");
  cmd->add_option("--begin", a->begin, "first recorded time to show [s]");
  cmd->add_option("--end", a->end, "last recorded time to show [s]");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->callback([a, &run] {
    if (a->begin > a->end) throw CLI::ValidationError("--begin", "must not be after --end");
    sumo::ReplayOptions o;
    if (!a->window.empty()) o.view.window = parseWindow(a->window);
    run = [a, o]() mutable {
      o.screenshot_dir = a->screenshots;
      o.video = a->video;
      o.fps = a->fps;
      o.view.width_m = a->view_width;
      if (a->speed > 0) o.speed = a->speed;
      else if (o.screenshot_dir.empty() && o.video.empty()) o.speed = 1.0;
      o.every = a->every;
      o.begin = a->begin;
      o.end = a->end;
      o.progress = !a->quiet;
      const bool interactive = o.screenshot_dir.empty() && o.video.empty();
      if (interactive && sumo::displayAvailable())
        std::cerr << "ccpilot replay: sumo-gui stays open at the end until you close it\n";
      sumo::ReplayResult r;
      try {
        r = sumo::replayRun(a->out_dir, o);
      } catch (const sumo::ReplayInputError& e) {
        std::cerr << "ccpilot replay: " << e.what() << "\n";
        return kExitUsage;
      } catch (const sumo::MissingToolError& e) {
        std::cerr << "ccpilot replay: " << e.what() << "\n";
        return kExitUsage;
      } catch (const sumo::NoDisplayError& e) {
        std::cerr << "ccpilot replay: " << e.what() << ". Without a screen, use\n"
                  << "  xvfb-run -a -s \"-screen 0 1280x800x24\" ccpilot replay " << a->out_dir
                  << " --screenshots DIR (or --video FILE.mp4)\n";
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
      if (!o.video.empty())
        std::cout << "video: " << o.video.string() << ", " << r.video_frames << " frames at " << o.fps << " fps, "
                  << r.video_duration_s << " s\n";
      if (r.pixels_per_metre > 0 && r.pixels_per_metre < sumo::kMinMarkingScale)
        std::cerr << "ccpilot replay: note: the view has " << r.pixels_per_metre << " px a metre; SUMO's 0.1 m lane "
                  << "markings need " << sumo::kMinMarkingScale << " (narrower --view-width or larger --window)\n";
      return kExitOk;
    };
  });
}

}  // namespace ccpilot::app
