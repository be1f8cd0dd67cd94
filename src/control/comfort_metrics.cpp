#include "ccpilot/control/comfort_metrics.hpp"

#include "ccpilot/control/trajectory_derivatives.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ccpilot::control {
namespace {


template <typename... Parts>
[[noreturn]] void reject(const Parts&... parts) {
  std::ostringstream message;
  (message << ... << parts);
  throw std::invalid_argument(message.str());
}

void requireFinite(double value, const char* series, std::size_t index, const char* field) {
  if (!std::isfinite(value)) reject(series, "[", index, "].", field, " is not finite (", value, ")");
}

/// Validates the trajectory and returns its mean step.
double validatedStep(const std::vector<TimedPose>& trajectory) {
  if (trajectory.size() < kMinComfortSamples)
    reject("trajectory: need at least ", kMinComfortSamples, " samples, got ", trajectory.size());
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const TimedPose& pose = trajectory[i];
    requireFinite(pose.t, "trajectory", i, "t");
    requireFinite(pose.x, "trajectory", i, "x");
    requireFinite(pose.y, "trajectory", i, "y");
    requireFinite(pose.heading, "trajectory", i, "heading");
    if (i > 0 && !(pose.t > trajectory[i - 1].t))
      reject("trajectory[", i, "].t = ", pose.t, " does not exceed trajectory[", i - 1,
             "].t = ", trajectory[i - 1].t);
  }
  // Judge each step against the median so that one gap is blamed on its own index.
  std::vector<double> steps;
  for (std::size_t i = 1; i < trajectory.size(); ++i) steps.push_back(trajectory[i].t - trajectory[i - 1].t);
  std::vector<double> sorted_steps = steps;
  std::nth_element(sorted_steps.begin(), sorted_steps.begin() + sorted_steps.size() / 2, sorted_steps.end());
  const double median_step = sorted_steps[sorted_steps.size() / 2];
  for (std::size_t i = 1; i < trajectory.size(); ++i)
    if (std::abs(steps[i - 1] - median_step) > kStepRelativeTolerance * median_step)
      reject("trajectory[", i, "]: step ", steps[i - 1],
             " s from the previous sample differs from the median step ", median_step, " s by more than ",
             kStepRelativeTolerance * 100.0, " %");
  // The mean step is the least affected by rounding in printed times.
  return (trajectory.back().t - trajectory.front().t) / static_cast<double>(trajectory.size() - 1);
}

void validate(const std::vector<double>& road_lateral_offset, std::size_t sample_count) {
  if (road_lateral_offset.empty()) return;
  if (road_lateral_offset.size() != sample_count)
    reject("road_lateral_offset has ", road_lateral_offset.size(), " entries, trajectory has ", sample_count);
  for (std::size_t i = 0; i < road_lateral_offset.size(); ++i)
    if (!std::isfinite(road_lateral_offset[i]))
      reject("road_lateral_offset[", i, "] is not finite (", road_lateral_offset[i], ")");
}

/// `order`-th time derivative (1..3) of a uniformly sampled series, with the stencils
/// described in the header: centred where they fit, one-sided at the ends.
std::vector<double> derivative(const std::vector<double>& values, int order, double step) {
  const int count = static_cast<int>(values.size());
  const double scale = inverseStepPower(step, order);
  std::vector<double> result(values.size());
  for (int i = 0; i < count; ++i)
    result[i] = applyStencil(derivativeStencil(count, i, order), scale, [&](int k) { return values[k]; });
  return result;
}

/// Trailing mean of |values| over `window` samples (fewer at the start).
std::vector<double> trailingAverageAbs(const std::vector<double>& values, std::size_t window) {
  std::vector<double> average(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t first = i + 1 >= window ? i + 1 - window : 0;
    double sum = 0.0;
    for (std::size_t k = first; k <= i; ++k) sum += std::abs(values[k]);
    average[i] = sum / static_cast<double>(i + 1 - first);
  }
  return average;
}

double peakAbs(const std::vector<double>& values) {
  double peak = 0.0;
  for (double v : values) peak = std::max(peak, std::abs(v));
  return peak;
}

double rms(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v * v;
  return std::sqrt(sum / static_cast<double>(values.size()));
}

LateralComfort summarizeLateral(const std::vector<double>& acceleration, const std::vector<double>& jerk,
                                const std::vector<double>& jerk_average, std::size_t window) {
  LateralComfort figures;
  figures.peak_abs_acceleration = peakAbs(acceleration);
  figures.rms_acceleration = rms(acceleration);
  figures.peak_abs_jerk = peakAbs(jerk);
  figures.rms_jerk = rms(jerk);
  // Complete windows end at index window − 1 or later; a short trajectory is one window.
  const std::size_t first_complete = std::min(window, jerk_average.size()) - 1;
  figures.peak_average_abs_jerk = *std::max_element(
      jerk_average.begin() + static_cast<std::ptrdiff_t>(first_complete), jerk_average.end());
  return figures;
}

std::vector<double> unwrappedHeading(const std::vector<TimedPose>& trajectory) {
  std::vector<double> heading(trajectory.size());
  heading[0] = trajectory[0].heading;
  for (std::size_t i = 1; i < trajectory.size(); ++i)
    heading[i] = unwrappedHeadingAfter(heading[i - 1], trajectory[i - 1].heading, trajectory[i].heading);
  return heading;
}

}  // namespace

void validateComfortOptions(const ComfortOptions& options) {
  if (!(std::isfinite(options.jerk_average_window_s) && options.jerk_average_window_s > 0.0))
    reject("options.jerk_average_window_s must be positive and finite, got ", options.jerk_average_window_s);
  if (!(std::isfinite(options.min_speed_mps) && options.min_speed_mps >= 0.0))
    reject("options.min_speed_mps must be non-negative and finite, got ", options.min_speed_mps);
}

ComfortAnalysis analyzeComfort(const std::vector<TimedPose>& trajectory, const ComfortOptions& options,
                               const std::vector<double>& road_lateral_offset) {
  const double step = validatedStep(trajectory);
  validateComfortOptions(options);
  validate(road_lateral_offset, trajectory.size());
  const std::size_t n = trajectory.size();

  std::vector<double> xs(n), ys(n);
  ComfortSeries series;
  series.step_s = step;
  series.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    series.t[i] = trajectory[i].t;
    xs[i] = trajectory[i].x;
    ys[i] = trajectory[i].y;
  }
  const auto vx = derivative(xs, 1, step), vy = derivative(ys, 1, step);
  const auto ax = derivative(xs, 2, step), ay = derivative(ys, 2, step);
  const auto jx = derivative(xs, 3, step), jy = derivative(ys, 3, step);
  const auto heading = unwrappedHeading(trajectory);
  series.yaw_rate = derivative(heading, 1, step);

  for (auto* column : {&series.speed, &series.longitudinal_acceleration, &series.lateral_acceleration,
                       &series.longitudinal_jerk, &series.lateral_jerk, &series.curvature, &series.sharpness})
    column->resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const VehicleFrameKinematics k =
        vehicleFrameKinematics({vx[i], vy[i], ax[i], ay[i], jx[i], jy[i]}, heading[i], series.yaw_rate[i],
                               options.min_speed_mps);
    series.speed[i] = k.speed;
    series.longitudinal_acceleration[i] = k.longitudinal_acceleration;
    series.lateral_acceleration[i] = k.lateral_acceleration;
    series.longitudinal_jerk[i] = k.longitudinal_jerk;
    series.lateral_jerk[i] = k.lateral_jerk;
    if (k.moving) {
      // κ = a_lat/v², dκ/ds = (dκ/dt)/v with dv/dt = a_long.
      const double v = k.speed, a_lat = k.lateral_acceleration;
      series.curvature[i] = a_lat / (v * v);
      series.sharpness[i] = (k.lateral_jerk / (v * v) - 2.0 * a_lat * k.longitudinal_acceleration / (v * v * v)) / v;
    }
  }

  const auto window =
      static_cast<std::size_t>(std::max(1.0, std::round(options.jerk_average_window_s / step)));
  series.lateral_jerk_average = trailingAverageAbs(series.lateral_jerk, window);

  ComfortSummary summary;
  summary.lateral =
      summarizeLateral(series.lateral_acceleration, series.lateral_jerk, series.lateral_jerk_average, window);
  if (!road_lateral_offset.empty()) {
    series.road_lateral_acceleration = derivative(road_lateral_offset, 2, step);
    series.road_lateral_jerk = derivative(road_lateral_offset, 3, step);
    summary.road_lateral = summarizeLateral(series.road_lateral_acceleration, series.road_lateral_jerk,
                                            trailingAverageAbs(series.road_lateral_jerk, window), window);
  }
  for (std::size_t i = 0; i < n; ++i) {
    summary.peak_acceleration = std::max(summary.peak_acceleration, series.longitudinal_acceleration[i]);
    summary.peak_deceleration = std::max(summary.peak_deceleration, -series.longitudinal_acceleration[i]);
    if (series.speed[i] <= options.min_speed_mps) continue;
    summary.peak_abs_curvature = std::max(summary.peak_abs_curvature, std::abs(series.curvature[i]));
    summary.peak_abs_sharpness = std::max(summary.peak_abs_sharpness, std::abs(series.sharpness[i]));
    if (i + 1 < n && series.speed[i + 1] > options.min_speed_mps)
      summary.max_curvature_step =
          std::max(summary.max_curvature_step, std::abs(series.curvature[i + 1] - series.curvature[i]));
  }
  summary.peak_abs_longitudinal_jerk = peakAbs(series.longitudinal_jerk);
  summary.peak_abs_yaw_rate = peakAbs(series.yaw_rate);
  return {std::move(series), summary};
}

}  // namespace ccpilot::control
