#include "video.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "ccpilot/sumo/replay.hpp"
#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;

namespace {

// A README's column is about 800 px wide; 640 px keeps a 20 s GIF near 5 MB.
constexpr int kGifWidthPx = 640;
// Frame boundaries within this of a step's end count as inside it (floating-point times).
constexpr double kTimeSlack = 1e-9;

fs::path onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
  }
  return {};
}

std::string lowercaseExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

std::vector<int> framesPerStep(std::size_t steps, double dt, double speed, int fps) {
  // Frames shown by the end of step k: those with i/fps < (k+1)·dt/speed.
  const double frames_per_step = dt * fps / speed;
  std::vector<int> repeats(steps);
  long shown = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const long by_end = long(std::ceil(double(k + 1) * frames_per_step - kTimeSlack));
    repeats[k] = int(by_end - shown);
    shown = by_end;
  }
  return repeats;
}

VideoWriter::VideoWriter(fs::path file, int fps) : file_(std::move(file)), fps_(fps) {
  const std::string ext = lowercaseExtension(file_);
  if (ext != ".mp4" && ext != ".gif")
    throw ReplayInputError("--video '" + file_.string() + "': the extension must be .mp4 (H.264) or .gif, not '" +
                           ext + "'");
  gif_ = ext == ".gif";
  const fs::path dir = file_.parent_path().empty() ? fs::path(".") : file_.parent_path();
  if (!fs::is_directory(dir) || ::access(dir.c_str(), W_OK) != 0 || fs::is_directory(file_))
    throw ReplayInputError("--video '" + file_.string() + "' cannot be written" +
                           (fs::is_directory(file_)       ? std::string(": it is a directory")
                            : !fs::is_directory(dir) ? ": there is no directory '" + dir.string() + "'"
                                                     : ": directory '" + dir.string() + "' is not writable"));
  ffmpeg_ = onPath("ffmpeg");
  if (ffmpeg_.empty())
    throw MissingToolError("--video needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg, "
                           "as scripts/install-deps.sh does)");
  static std::atomic<int> counter{0};
  frames_dir_ = fs::temp_directory_path() /
                ("ccpilot_video_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::create_directories(frames_dir_);
}

VideoWriter::~VideoWriter() {
  std::error_code ignored;
  fs::remove_all(frames_dir_, ignored);
}

fs::path VideoWriter::addFrame(int repeats) {
  char name[32];
  std::snprintf(name, sizeof name, "frame%06zu.png", frame_count_);
  frames_.emplace_back(frames_dir_ / name, repeats);
  frame_count_ += std::size_t(repeats);
  return frames_.back().first;
}

std::size_t VideoWriter::encode() const {
  if (frame_count_ == 0) throw std::runtime_error("no video frames to encode");
  // A frame shown several times is one file linked under the following numbers.
  std::size_t index = 0;
  for (const auto& [png, repeats] : frames_) {
    if (!fs::exists(png)) throw std::runtime_error("sumo-gui did not write the video frame " + png.string());
    for (int r = 1; r < repeats; ++r) {
      char name[32];
      std::snprintf(name, sizeof name, "frame%06zu.png", index + std::size_t(r));
      fs::create_hard_link(png, frames_dir_ / name);
    }
    index += std::size_t(repeats);
  }
  std::vector<std::string> args{"-y", "-nostdin", "-loglevel", "error", "-framerate", std::to_string(fps_),
                                "-i", (frames_dir_ / "frame%06d.png").string()};
  if (gif_) {
    // One palette for the whole clip, dithered lightly; README width.
    args.insert(args.end(), {"-vf",
                             "scale='min(" + std::to_string(kGifWidthPx) + ",iw)':-2:flags=lanczos,split[a][b];"
                             "[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer:bayer_scale=4",
                             "-loop", "0"});
  } else {
    // H.264 in yuv420p (what players and browsers decode) needs even sizes.
    args.insert(args.end(), {"-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p",
                             "-crf", "20", "-movflags", "+faststart"});
  }
  args.push_back(file_.string());
  const fs::path log = frames_dir_ / "ffmpeg.log";
  const auto outcome = runProcesses(ffmpeg_, {{args, log}}, 1).front();
  if (outcome.exit_code != 0)
    throw std::runtime_error("ffmpeg failed (exit " + std::to_string(outcome.exit_code) + ") writing " +
                             file_.string() + ":" + logTail(log, 5));
  return frame_count_;
}

}  // namespace ccpilot::sumo
