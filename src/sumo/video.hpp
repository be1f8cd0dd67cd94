#pragma once
// `ccpilot replay --video FILE`: one sumo-gui screenshot a video frame, encoded
// by ffmpeg (H.264 MP4, or an animated GIF sized for a README).
#include <cstddef>
#include <filesystem>
#include <utility>
#include <vector>

namespace ccpilot::sumo {

/// How many frames of a video at `fps`, played at `speed` times real time,
/// show each of `steps` simulation steps of `dt` [s]: frame i shows the step
/// under video time i/fps, so a step may show in several frames, or (faster
/// than a step a frame) in none. Sums to ceil(steps·dt·fps/speed).
std::vector<int> framesPerStep(std::size_t steps, double dt, double speed, int fps);

/// Collects the frames in a scratch directory and encodes them. The
/// constructor checks everything that can be checked before rendering:
/// ReplayInputError for an extension other than .mp4/.gif or a file that
/// cannot be written, MissingToolError without ffmpeg on PATH.
class VideoWriter {
 public:
  VideoWriter(std::filesystem::path file, int fps);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// The PNG the next frame goes to (sumo-gui writes it), shown `repeats` ≥ 1 frames.
  std::filesystem::path addFrame(int repeats);
  /// The first frame's PNG (empty before addFrame).
  std::filesystem::path firstFrame() const { return frames_.empty() ? std::filesystem::path{} : frames_.front().first; }
  /// Runs ffmpeg on every frame added (all of them written by now); returns
  /// the number of frames. std::runtime_error with ffmpeg's message on failure.
  std::size_t encode() const;

 private:
  std::filesystem::path file_, ffmpeg_, frames_dir_;
  int fps_;
  bool gif_;
  std::vector<std::pair<std::filesystem::path, int>> frames_;  // file, repeats
  std::size_t frame_count_ = 0;
};

}  // namespace ccpilot::sumo
