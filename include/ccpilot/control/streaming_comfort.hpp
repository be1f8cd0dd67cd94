#pragma once
// Comfort figures of an executed trajectory computed online, one sample at a time,
// for fleet runs (issue #12) where keeping every vehicle's whole trajectory would
// grow memory with simulated time. Gives the figures analyzeComfort
// (comfort_metrics.hpp) gives on the same samples: the same stencils (shared,
// trajectory_derivatives.hpp), evaluated as soon as the samples a stencil needs are
// in (two samples behind the newest), the last two at finish(). Memory: the last
// five samples and the last jerk-average window of |j_lat|, fixed at construction.
//
// One accumulator per continuous presence of a vehicle. Differences from
// analyzeComfort: each step is checked against the nominal step given here (not the
// median), the jerk window is rounded from the nominal step, and the speed is compared
// with min_speed using the nominal step; the figures are rescaled to the mean step
// at finish() as analyzeComfort uses it. They agree to rounding unless a sample's
// speed lies within the step jitter (≤ 0.1 %) of min_speed.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "ccpilot/control/comfort_metrics.hpp"

namespace ccpilot::control {

struct StreamingComfortFigures {
  std::size_t samples = 0;
  double peak_abs_lateral_acceleration = 0.0;  ///< vehicle frame [m/s²]
  double rms_lateral_acceleration = 0.0;       ///< [m/s²]
  double peak_average_abs_lateral_jerk = 0.0;  ///< peak jerk-window average of |j_lat| [m/s³]
  double peak_deceleration = 0.0;              ///< max(−a_long, 0) [m/s²]
  double peak_acceleration = 0.0;              ///< max(a_long, 0) [m/s²]
  double distance_m = 0.0;                     ///< sum of the chords between samples [m]
};

class StreamingComfort {
 public:
  /// step_s: the sampling step (the simulation's step length). Throws
  /// std::invalid_argument unless it and the options are positive (window, step) /
  /// non-negative (speed) and finite.
  explicit StreamingComfort(double step_s, const ComfortOptions& options = {});

  /// Adds the next sample. Throws std::invalid_argument (with the sample's number)
  /// for a non-finite value, or a time that does not follow the previous one by the
  /// step within 0.1 %.
  void push(double t, double x, double y, double heading);

  std::size_t sampleCount() const { return count_; }
  double distance() const { return distance_m_; }

  /// The figures over the samples so far; std::nullopt while there are fewer than
  /// kMinComfortSamples (4): too short for the third derivative. Leaves the
  /// accumulator as it was (more samples may follow).
  std::optional<StreamingComfortFigures> finish() const;

 private:
  struct Sample {
    double t = 0.0, x = 0.0, y = 0.0, heading = 0.0;  ///< heading unwrapped
  };
  const Sample& sample(std::size_t index) const { return recent_[index % recent_.size()]; }
  /// Accumulates sample `index`'s figures with the stencils of a `count`-sample series.
  void evaluate(std::size_t index, std::size_t count);

  double step_;
  ComfortOptions options_;
  std::size_t window_;  ///< jerk average window [samples]
  std::array<Sample, 5> recent_{};  ///< sample k at k % 5: the widest stencil's span
  std::size_t count_ = 0;
  double first_t_ = 0.0;
  double previous_raw_heading_ = 0.0;
  double distance_m_ = 0.0;

  std::size_t evaluated_ = 0;          ///< samples 0 .. evaluated_ - 1 are accumulated
  std::vector<double> recent_abs_jerk_;  ///< |j_lat| of the last window_ evaluated samples, ring
  double peak_abs_lateral_acceleration_ = 0.0;
  double sum_squared_lateral_acceleration_ = 0.0;
  double peak_complete_window_jerk_ = 0.0;  ///< over windows ending at window_ - 1 or later
  double latest_window_jerk_ = 0.0;         ///< the average ending at the latest sample
  double peak_deceleration_ = 0.0;
  double peak_acceleration_ = 0.0;
};

}  // namespace ccpilot::control
