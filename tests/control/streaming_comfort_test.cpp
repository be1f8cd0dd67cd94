// StreamingComfort against analyzeComfort on the same samples: a lane change at
// 30 m/s, a curve past ±π, a stop, noise, short series, a step off the nominal one;
// finish() mid-run; too-short series; bad samples.
#include "ccpilot/control/streaming_comfort.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "ccpilot/control/comfort_metrics.hpp"

namespace ccpilot::control {
namespace {

constexpr double kStep = 0.1;

std::vector<TimedPose> laneChange(double speed, double step = kStep) {
  // 3.5 m to the left over 5 s (a cosine profile) after 3 s straight, 12 s in all.
  std::vector<TimedPose> poses;
  for (int i = 0; i <= 120; ++i) {
    const double t = i * step, u = std::clamp((t - 3.0) / 5.0, 0.0, 1.0);
    const double y = 1.75 * (1.0 - std::cos(std::numbers::pi * u));
    const double vy = (t > 3.0 && t < 8.0) ? 1.75 * std::numbers::pi / 5.0 * std::sin(std::numbers::pi * u) : 0.0;
    poses.push_back({t, speed * t, y, std::atan2(vy, speed)});
  }
  return poses;
}

std::vector<TimedPose> curve() {
  // R = 300 m at 25 m/s for 100 s: 8.3 rad, heading reported wrapped into (-π, π].
  std::vector<TimedPose> poses;
  const double radius = 300.0, rate = 25.0 / radius;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * kStep, theta = rate * t;
    poses.push_back({t, radius * std::sin(theta), radius * (1.0 - std::cos(theta)), std::remainder(theta, 2 * std::numbers::pi)});
  }
  return poses;
}

std::vector<TimedPose> stop() {
  // 20 m/s braking at 3 m/s² to standstill, then 3 s standing (below min_speed: heading frame).
  std::vector<TimedPose> poses;
  const double v0 = 20.0, decel = 3.0, t_stop = v0 / decel;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * kStep, tau = std::min(t, t_stop);
    const double s = v0 * tau - 0.5 * decel * tau * tau;
    poses.push_back({t, 100.0 + 0.8 * s, -50.0 + 0.6 * s, std::atan2(0.6, 0.8)});
  }
  return poses;
}

std::vector<TimedPose> noisy(std::vector<TimedPose> poses) {
  std::mt19937 rng(5);
  std::normal_distribution<double> position(0.0, 0.01), heading(0.0, 0.002);
  for (auto& p : poses) {
    p.x += position(rng);
    p.y += position(rng);
    p.heading += heading(rng);
  }
  return poses;
}

void expectClose(double streamed, double batch, const char* what) {
  // Relative 1e-9, plus 1e-12 absolute for figures that are rounding noise around 0.
  EXPECT_NEAR(streamed, batch, 1e-9 * std::abs(batch) + 1e-12) << what;
}

StreamingComfortFigures streamed(const std::vector<TimedPose>& poses, double step = kStep,
                                 const ComfortOptions& options = {}) {
  StreamingComfort accumulator(step, options);
  for (const auto& p : poses) accumulator.push(p.t, p.x, p.y, p.heading);
  const auto figures = accumulator.finish();
  EXPECT_TRUE(figures.has_value());
  return figures.value_or(StreamingComfortFigures{});
}

void expectSameFigures(const std::vector<TimedPose>& poses, double step = kStep, const ComfortOptions& options = {}) {
  const ComfortSummary batch = analyzeComfort(poses, options).summary;
  const StreamingComfortFigures online = streamed(poses, step, options);
  EXPECT_EQ(online.samples, poses.size());
  expectClose(online.peak_abs_lateral_acceleration, batch.lateral.peak_abs_acceleration, "peak |a_lat|");
  expectClose(online.rms_lateral_acceleration, batch.lateral.rms_acceleration, "rms a_lat");
  expectClose(online.peak_average_abs_lateral_jerk, batch.lateral.peak_average_abs_jerk, "peak avg |j_lat|");
  expectClose(online.peak_deceleration, batch.peak_deceleration, "peak deceleration");
  expectClose(online.peak_acceleration, batch.peak_acceleration, "peak acceleration");
  double chords = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    chords += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  expectClose(online.distance_m, chords, "distance");
}

TEST(StreamingComfort, LaneChangeAtThirtyMetresPerSecond) {
  const auto poses = laneChange(30.0);
  expectSameFigures(poses);
  // The figures are the lane change's, not zeros: peak a_lat = 1.75 (π/5)² m/s².
  EXPECT_NEAR(streamed(poses).peak_abs_lateral_acceleration, 1.75 * std::pow(std::numbers::pi / 5.0, 2), 0.01);
  EXPECT_GT(streamed(poses).peak_average_abs_lateral_jerk, 0.1);
}

TEST(StreamingComfort, CurvePastPlusMinusPi) {
  const auto poses = curve();
  expectSameFigures(poses);
  EXPECT_NEAR(streamed(poses).peak_abs_lateral_acceleration, 25.0 * 25.0 / 300.0, 1e-3);
}

TEST(StreamingComfort, StopToStandstill) {
  const auto poses = stop();
  expectSameFigures(poses);
  EXPECT_NEAR(streamed(poses).peak_deceleration, 3.0, 0.3);
}

TEST(StreamingComfort, NoisySamples) {
  expectSameFigures(noisy(laneChange(30.0)));
  expectSameFigures(noisy(stop()));
}

TEST(StreamingComfort, ShortSeriesAndOtherWindows) {
  const auto poses = noisy(laneChange(30.0));
  // 4 samples (first-order third derivative over all four), shorter than one window, just one window, more.
  for (std::size_t n : {4u, 5u, 6u, 7u, 9u, 10u})
    expectSameFigures(std::vector<TimedPose>(poses.begin() + 30, poses.begin() + 30 + static_cast<long>(n)));
  ComfortOptions one_second;
  one_second.jerk_average_window_s = 1.0;
  expectSameFigures(poses, kStep, one_second);
  ComfortOptions high_min_speed;
  high_min_speed.min_speed_mps = 10.0;  // the stop (20 m/s to 0) crosses it
  expectSameFigures(stop(), kStep, high_min_speed);
}

TEST(StreamingComfort, StepSlightlyOffTheNominalIsRescaled) {
  // Sampled every 0.10005 s (within the 0.1 % tolerance) but declared 0.1 s:
  // analyzeComfort uses the mean step, and so must the streamed figures.
  expectSameFigures(laneChange(30.0, 0.10005), kStep);
}

TEST(StreamingComfort, FinishMidRunLeavesTheAccumulatorGoingOn) {
  const auto poses = noisy(curve());
  StreamingComfort accumulator(kStep);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    accumulator.push(poses[i].t, poses[i].x, poses[i].y, poses[i].heading);
    if (i + 1 == 150 || i + 1 == 400) {
      const std::vector<TimedPose> so_far(poses.begin(), poses.begin() + static_cast<long>(i + 1));
      const auto batch = analyzeComfort(so_far).summary;
      const auto online = accumulator.finish();
      ASSERT_TRUE(online);
      expectClose(online->peak_average_abs_lateral_jerk, batch.lateral.peak_average_abs_jerk, "mid-run jerk");
      expectClose(online->rms_lateral_acceleration, batch.lateral.rms_acceleration, "mid-run rms");
    }
  }
  expectClose(accumulator.finish()->rms_lateral_acceleration, analyzeComfort(poses).summary.lateral.rms_acceleration,
              "end rms");
}

TEST(StreamingComfort, FewerThanFourSamplesAreTooShort) {
  StreamingComfort accumulator(kStep);
  EXPECT_FALSE(accumulator.finish());
  for (int i = 0; i < 3; ++i) {
    accumulator.push(i * kStep, 30.0 * i * kStep, 0.0, 0.0);
    EXPECT_FALSE(accumulator.finish()) << i + 1 << " samples";
  }
  EXPECT_NEAR(accumulator.distance(), 6.0, 1e-12);
  accumulator.push(3 * kStep, 9.0, 0.0, 0.0);
  ASSERT_TRUE(accumulator.finish());
  EXPECT_EQ(accumulator.finish()->samples, 4u);
}

TEST(StreamingComfort, BadInputIsRejected) {
  EXPECT_THROW(StreamingComfort(0.0), std::invalid_argument);
  EXPECT_THROW(StreamingComfort(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  ComfortOptions bad;
  bad.jerk_average_window_s = 0.0;
  EXPECT_THROW(StreamingComfort(kStep, bad), std::invalid_argument);
  StreamingComfort accumulator(kStep);
  accumulator.push(0.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(accumulator.push(0.2, 1.0, 0.0, 0.0), std::invalid_argument);  // a step missing
  EXPECT_THROW(accumulator.push(0.0, 1.0, 0.0, 0.0), std::invalid_argument);  // not after
  EXPECT_THROW(accumulator.push(0.1, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0), std::invalid_argument);
  accumulator.push(0.1, 3.0, 0.0, 0.0);  // a rejected sample left nothing behind
  EXPECT_EQ(accumulator.sampleCount(), 2u);
}

}  // namespace
}  // namespace ccpilot::control
