#include "ccpilot/control/streaming_comfort.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ccpilot/control/trajectory_derivatives.hpp"

namespace ccpilot::control {
namespace {

void requireFinite(double value, std::size_t index, const char* field) {
  if (!std::isfinite(value))
    throw std::invalid_argument("streaming comfort: sample " + std::to_string(index) + " " + field +
                                " is not finite");
}

}  // namespace

StreamingComfort::StreamingComfort(double step_s, const ComfortOptions& options)
    : step_(step_s), options_(options) {
  if (!(std::isfinite(step_s) && step_s > 0.0))
    throw std::invalid_argument("streaming comfort: step must be positive and finite, got " + std::to_string(step_s));
  validateComfortOptions(options);
  // As analyzeComfort: the window rounded to whole samples, at least one.
  window_ = static_cast<std::size_t>(std::max(1.0, std::round(options.jerk_average_window_s / step_s)));
  recent_abs_jerk_.assign(window_, 0.0);
}

void StreamingComfort::push(double t, double x, double y, double heading) {
  requireFinite(t, count_, "t");
  requireFinite(x, count_, "x");
  requireFinite(y, count_, "y");
  requireFinite(heading, count_, "heading");
  Sample next{t, x, y, heading};
  if (count_ == 0) {
    first_t_ = t;
  } else {
    const Sample& previous = sample(count_ - 1);
    const double gap = t - previous.t;
    if (!(std::abs(gap - step_) <= kStepRelativeTolerance * step_))
      throw std::invalid_argument("streaming comfort: sample " + std::to_string(count_) + " at t = " +
                                  std::to_string(t) + " s follows the previous by " + std::to_string(gap) +
                                  " s, not the step " + std::to_string(step_) + " s (within 0.1 %)");
    next.heading = unwrappedHeadingAfter(previous.heading, previous_raw_heading_, heading);
    distance_m_ += std::hypot(x - previous.x, y - previous.y);
  }
  previous_raw_heading_ = heading;
  recent_[count_ % recent_.size()] = next;
  ++count_;
  // With five samples every stencil of the samples up to count - 3 is the one the
  // whole series will use (centred, or the start's one-sided window).
  if (count_ >= recent_.size())
    while (evaluated_ + 2 < count_) evaluate(evaluated_, count_);
}

void StreamingComfort::evaluate(std::size_t index, std::size_t count) {
  const int n = static_cast<int>(count), i = static_cast<int>(index);
  auto derivativeOf = [&](int order, auto field) {
    return applyStencil(derivativeStencil(n, i, order), inverseStepPower(step_, order),
                        [&](int k) { return field(sample(static_cast<std::size_t>(k))); });
  };
  auto x = [](const Sample& s) { return s.x; };
  auto y = [](const Sample& s) { return s.y; };
  const PlanarDerivatives d{derivativeOf(1, x), derivativeOf(1, y), derivativeOf(2, x),
                            derivativeOf(2, y), derivativeOf(3, x), derivativeOf(3, y)};
  const double yaw_rate = derivativeOf(1, [](const Sample& s) { return s.heading; });
  const VehicleFrameKinematics k = vehicleFrameKinematics(d, sample(index).heading, yaw_rate, options_.min_speed_mps);

  peak_abs_lateral_acceleration_ = std::max(peak_abs_lateral_acceleration_, std::abs(k.lateral_acceleration));
  sum_squared_lateral_acceleration_ += k.lateral_acceleration * k.lateral_acceleration;
  peak_acceleration_ = std::max(peak_acceleration_, k.longitudinal_acceleration);
  peak_deceleration_ = std::max(peak_deceleration_, -k.longitudinal_acceleration);

  // Trailing mean of |j_lat| over the window ending here, summed oldest first as
  // analyzeComfort sums it (same rounding).
  recent_abs_jerk_[index % window_] = std::abs(k.lateral_jerk);
  const std::size_t first = index + 1 >= window_ ? index + 1 - window_ : 0;
  double sum = 0.0;
  for (std::size_t j = first; j <= index; ++j) sum += recent_abs_jerk_[j % window_];
  latest_window_jerk_ = sum / static_cast<double>(index + 1 - first);
  if (index + 1 >= window_) peak_complete_window_jerk_ = std::max(peak_complete_window_jerk_, latest_window_jerk_);
  evaluated_ = index + 1;
}

std::optional<StreamingComfortFigures> StreamingComfort::finish() const {
  if (count_ < kMinComfortSamples) return std::nullopt;
  StreamingComfort ended = *this;  // the last samples' end stencils, without touching this one
  while (ended.evaluated_ < count_) ended.evaluate(ended.evaluated_, count_);
  // analyzeComfort differentiates with the mean step: every figure is homogeneous in
  // the step (accelerations as step^-2, jerks as step^-3), so rescale.
  const double ratio = step_ / ((ended.sample(count_ - 1).t - first_t_) / static_cast<double>(count_ - 1));
  const double acceleration_scale = ratio * ratio, jerk_scale = ratio * ratio * ratio;
  StreamingComfortFigures figures;
  figures.samples = count_;
  figures.peak_abs_lateral_acceleration = ended.peak_abs_lateral_acceleration_ * acceleration_scale;
  figures.rms_lateral_acceleration =
      std::sqrt(ended.sum_squared_lateral_acceleration_ / static_cast<double>(count_)) * acceleration_scale;
  // Complete windows only, or the whole trajectory when it is shorter than one.
  figures.peak_average_abs_lateral_jerk =
      (count_ >= window_ ? ended.peak_complete_window_jerk_ : ended.latest_window_jerk_) * jerk_scale;
  figures.peak_deceleration = ended.peak_deceleration_ * acceleration_scale;
  figures.peak_acceleration = ended.peak_acceleration_ * acceleration_scale;
  figures.distance_m = distance_m_;
  return figures;
}

}  // namespace ccpilot::control
