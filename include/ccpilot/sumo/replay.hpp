#pragma once
// `ccpilot replay`: a recorded `ccpilot run` shown again in sumo-gui.
//
// SUMO 1.15 has no fcd replay of its own. sumo-gui is started (libtraci) on the
// run's network without its routes, with the routes' vehicle types; every
// vehicle of the run's fcd.xml is added when it first appears, put at its
// recorded pose each step (moveToXY, keepRoute 2, SUMO's own angle) and removed
// when it disappears. Every frame is centred on the ego (red, its lane
// highlighted; before it departs, on its first recorded pose), so a time looks
// the same whatever --begin and --every; the path planned at the step
// (plans.jsonl) is drawn from it, labelled with the manoeuvre. In a fleet run
// every other vehicle ccpilot drove has its own colour (kFleetPalette) and its
// current plan drawn in it.
//
// What replay reads from OUTDIR: fcd.xml, summary.json ("sumocfg", "ego",
// "fleet": {"controlled": [ids]}) and, when ccpilot drove, plans.jsonl (see
// sumo_run.cpp): a line's "id" names its vehicle (none: the ego's); a
// vehicle's current plan is its latest line at most 1 s old. Without an ego
// in the fcd the view follows the first controlled vehicle in the frame.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccpilot/sumo/gui_view.hpp"

namespace ccpilot::sumo {

/// OUTDIR is not a replayable run: a file is missing or malformed, or the fcd
/// does not belong to the network named by the run's sumocfg.
class ReplayInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// --video needs ffmpeg and it is not on PATH.
class MissingToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayOptions {
  /// Real-time factor (> 0): of the window when neither screenshots nor a video
  /// are asked for (unset: as fast as sumo-gui draws), of the video (unset: 1).
  std::optional<double> speed;
  /// PNGs go here (created), one every `every` steps and after the last one;
  /// sumo-gui then quits. Empty, and no video: the window stays open until the
  /// user closes it.
  std::filesystem::path screenshot_dir;
  int every = 10;
  /// An .mp4 (H.264) or .gif written with ffmpeg from one screenshot a video
  /// frame; sumo-gui then quits. Empty: none.
  std::filesystem::path video;
  int fps = 25;  ///< video frames a second
  double begin = -std::numeric_limits<double>::infinity();  ///< first fcd time to show [s]
  double end = std::numeric_limits<double>::infinity();     ///< last fcd time to show [s]
  ViewOptions view;
  /// A progress line on stderr while screenshots or a video are rendered.
  bool progress = false;
};

struct Screenshot {
  double t = 0.0;  ///< fcd time shown [s]
  std::filesystem::path file;
  /// sumo-gui's polygons then (read back): kEgoPlanPolygon (gui_view.hpp) for the
  /// followed ego's plan, fleetPlanPolygon(id) for each other controlled vehicle's.
  std::vector<std::string> polygons;
};

struct ReplayResult {
  std::size_t steps = 0;
  std::size_t vehicles = 0;          ///< distinct vehicles shown
  std::size_t samples_compared = 0;  ///< vehicle poses read back from sumo-gui
  /// Largest distance between a pose read back from sumo-gui after its step
  /// and the fcd sample it was moved to [m], with where it happened.
  double max_deviation_m = 0.0;
  std::string worst_vehicle;
  double worst_time = 0.0;
  std::vector<Screenshot> screenshots;
  std::size_t video_frames = 0;  ///< frames written to options.video
  double video_duration_s = 0.0;
  /// The view's scale [px/m] (canvas width over options.view.width_m).
  double pixels_per_metre = 0.0;
  /// Set when the user closed the window before the end: the fcd time then [s].
  std::optional<double> closed_at;
};

/// Checks OUTDIR and the video file (ReplayInputError), ffmpeg for a video
/// (MissingToolError), then the display (NoDisplayError), then replays;
/// std::runtime_error when sumo-gui or ffmpeg fails.
ReplayResult replayRun(const std::filesystem::path& out_dir, const ReplayOptions& options);

}  // namespace ccpilot::sumo
