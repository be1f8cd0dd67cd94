#include "ccpilot/control/comfort_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace ccpilot::control {
namespace {

constexpr double kStep = 0.1;          // [s], SUMO's usual control step
constexpr double kRoundingTol = 1e-9;  // for results that are exact up to rounding
constexpr double kLaneWidth = 3.5;     // [m]

/// Position of an analytic trajectory at time t; heading from its exact velocity.
struct Motion {
  std::function<double(double)> x, y, vx, vy;
};

std::vector<TimedPose> sampleMotion(const Motion& motion, double duration, double t0 = 0.0) {
  std::vector<TimedPose> poses;
  const int count = static_cast<int>(std::lround(duration / kStep)) + 1;
  for (int i = 0; i < count; ++i) {
    const double t = t0 + i * kStep;
    poses.push_back({t, motion.x(t), motion.y(t), std::atan2(motion.vy(t), motion.vx(t))});
  }
  return poses;
}

std::vector<double> ys(const std::vector<TimedPose>& poses) {
  std::vector<double> values;
  for (const auto& pose : poses) values.push_back(pose.y);
  return values;
}

/// Straight line at speed v along direction psi, plus a longitudinal profile s(t).
Motion straight(double psi, std::function<double(double)> s, std::function<double(double)> ds) {
  return {[=](double t) { return s(t) * std::cos(psi); }, [=](double t) { return s(t) * std::sin(psi); },
          [=](double t) { return ds(t) * std::cos(psi); }, [=](double t) { return ds(t) * std::sin(psi); }};
}

TEST(ComfortMetrics, StraightLineAtConstantSpeedHasNoAccelerationJerkOrCurvature) {
  constexpr double kSpeed = 15.0, kDirection = 0.7;
  const auto poses =
      sampleMotion(straight(
                       kDirection, [](double t) { return kSpeed * t; }, [](double) { return kSpeed; }),
                   5.0);
  const auto analysis = analyzeComfort(poses);
  const auto& series = analysis.series;
  ASSERT_EQ(series.t.size(), poses.size());
  EXPECT_NEAR(series.step_s, kStep, kRoundingTol);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(series.speed[i], kSpeed, kRoundingTol) << i;
    EXPECT_NEAR(series.longitudinal_acceleration[i], 0.0, kRoundingTol) << i;
    EXPECT_NEAR(series.lateral_jerk[i], 0.0, 1e-6) << i;
    EXPECT_NEAR(series.curvature[i], 0.0, kRoundingTol) << i;
    EXPECT_NEAR(series.yaw_rate[i], 0.0, kRoundingTol) << i;
  }
  const auto& summary = analysis.summary;
  EXPECT_NEAR(summary.lateral.peak_abs_acceleration, 0.0, kRoundingTol);
  EXPECT_NEAR(summary.lateral.rms_acceleration, 0.0, kRoundingTol);
  // Third differences of positions ~75 m amplify rounding by ~1e4/h³: 1e-6 m/s³ is still rounding.
  constexpr double kJerkRoundingTol = 1e-6;  // [m/s³]
  EXPECT_NEAR(summary.lateral.peak_abs_jerk, 0.0, kJerkRoundingTol);
  EXPECT_NEAR(summary.lateral.peak_average_abs_jerk, 0.0, kJerkRoundingTol);
  EXPECT_NEAR(summary.peak_abs_longitudinal_jerk, 0.0, kJerkRoundingTol);
  EXPECT_NEAR(summary.peak_acceleration, 0.0, kRoundingTol);
  EXPECT_NEAR(summary.peak_deceleration, 0.0, kRoundingTol);
  EXPECT_NEAR(summary.peak_abs_curvature, 0.0, kRoundingTol);
  EXPECT_NEAR(summary.peak_abs_sharpness, 0.0, kRoundingTol);
  EXPECT_NEAR(summary.max_curvature_step, 0.0, kRoundingTol);
  EXPECT_FALSE(summary.road_lateral.has_value());
  EXPECT_TRUE(series.road_lateral_acceleration.empty());
}

TEST(ComfortMetrics, ConstantLongitudinalJerkIsExactOnAStraightLine) {
  // s = v0 t + J t³/6: a cubic, so acceleration and jerk are exact at every sample.
  constexpr double kSpeed = 20.0, kJerk = 1.5, kDirection = -2.0;
  const auto poses =
      sampleMotion(straight(
                       kDirection, [](double t) { return kSpeed * t + kJerk * t * t * t / 6.0; },
                       [](double t) { return kSpeed + kJerk * t * t / 2.0; }),
                   3.0);
  const auto analysis = analyzeComfort(poses);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(analysis.series.longitudinal_acceleration[i], kJerk * poses[i].t, 1e-7) << i;
    EXPECT_NEAR(analysis.series.longitudinal_jerk[i], kJerk, 1e-6) << i;
    EXPECT_NEAR(analysis.series.lateral_acceleration[i], 0.0, 1e-7) << i;
  }
  EXPECT_NEAR(analysis.summary.peak_acceleration, kJerk * 3.0, 1e-7);
  EXPECT_NEAR(analysis.summary.peak_abs_longitudinal_jerk, kJerk, 1e-6);
}

TEST(ComfortMetrics, AccelerationAndDecelerationAreReportedSeparately) {
  constexpr double kAcceleration = 1.8, kDeceleration = 3.0, kSpeed = 25.0;
  // From rest: the first samples are slower than min_speed_mps, so the direction of
  // travel comes from the heading there; positions are quadratic, hence exact.
  constexpr double kDirection = 1.0;
  auto launch_poses = sampleMotion(straight(
                                       kDirection, [](double t) { return kAcceleration * t * t / 2.0; },
                                       [](double t) { return kAcceleration * t; }),
                                   4.0);
  launch_poses[0].heading = kDirection;  // at rest the velocity has no direction to take it from
  const auto launch = analyzeComfort(launch_poses);
  EXPECT_NEAR(launch.series.speed[0], 0.0, kRoundingTol);
  EXPECT_NEAR(launch.series.longitudinal_acceleration[0], kAcceleration, kRoundingTol);
  EXPECT_NEAR(launch.summary.peak_acceleration, kAcceleration, kRoundingTol);
  EXPECT_NEAR(launch.summary.peak_deceleration, 0.0, kRoundingTol);
  EXPECT_NEAR(launch.summary.lateral.peak_abs_acceleration, 0.0, kRoundingTol);
  EXPECT_EQ(launch.series.curvature[0], 0.0);  // undefined while stopped

  const auto braking =
      analyzeComfort(sampleMotion(straight(
                                      0.0, [](double t) { return kSpeed * t - kDeceleration * t * t / 2.0; },
                                      [](double t) { return kSpeed - kDeceleration * t; }),
                                  4.0));
  EXPECT_NEAR(braking.summary.peak_deceleration, kDeceleration, kRoundingTol);
  EXPECT_NEAR(braking.summary.peak_acceleration, 0.0, kRoundingTol);
}

// Uniform circular motion: central differences keep the velocity and the acceleration
// exactly tangent and normal, with magnitudes R·sin(ωh)/h and R·(2 − 2cos ωh)/h²
// (second differences of e^{iωt}); these differ from v and v²/R by O((ωh)²).
struct CircleCase {
  double radius;  // [m]
  double speed;   // [m/s]
  bool counter_clockwise;
};

class ComfortMetricsCircle : public ::testing::TestWithParam<CircleCase> {};

TEST_P(ComfortMetricsCircle, LateralAccelerationIsSpeedSquaredOverRadiusWithoutJerk) {
  const auto [radius, speed, ccw] = GetParam();
  const double sign = ccw ? 1.0 : -1.0;
  const double omega = sign * speed / radius;
  const Motion circle{[=](double t) { return radius * std::cos(omega * t); },
                      [=](double t) { return radius * std::sin(omega * t); },
                      [=](double t) { return -radius * omega * std::sin(omega * t); },
                      [=](double t) { return radius * omega * std::cos(omega * t); }};
  // 40 s at 10 m/s on R = 50 m: more than a lap, so the heading wraps past ±π.
  const auto poses = sampleMotion(circle, 40.0);
  const auto analysis = analyzeComfort(poses);
  const auto& series = analysis.series;

  const double wh = std::abs(omega) * kStep;
  const double discrete_speed = radius * std::sin(wh) / kStep;
  const double discrete_lateral = sign * radius * (2.0 - 2.0 * std::cos(wh)) / (kStep * kStep);
  const double analytic_lateral = sign * speed * speed / radius;
  // Relative O((ωh)²) truncation; the largest coefficient is the one-sided
  // 4-point second difference's 11/12 at the two end samples.
  const double truncation = wh * wh;
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) {
    EXPECT_NEAR(series.speed[i], discrete_speed, kRoundingTol) << i;
    EXPECT_NEAR(series.lateral_acceleration[i], discrete_lateral, 1e-8) << i;
    EXPECT_NEAR(series.longitudinal_acceleration[i], 0.0, 1e-8) << i;
    EXPECT_NEAR(series.yaw_rate[i], omega, 1e-8) << i;  // heading exact and linear in t
  }
  for (std::size_t i = 2; i + 2 < poses.size(); ++i) {
    EXPECT_NEAR(series.lateral_jerk[i], 0.0, 1e-6) << i;
    EXPECT_NEAR(series.sharpness[i], 0.0, 1e-8) << i;
  }
  const auto& summary = analysis.summary;
  EXPECT_NEAR(summary.lateral.peak_abs_acceleration, std::abs(analytic_lateral),
              truncation * std::abs(analytic_lateral));
  EXPECT_NEAR(summary.lateral.rms_acceleration, std::abs(analytic_lateral),
              truncation * std::abs(analytic_lateral));
  EXPECT_NEAR(summary.peak_abs_curvature, 1.0 / radius, truncation / radius);
  EXPECT_NEAR(summary.peak_abs_yaw_rate, std::abs(omega), 1e-8);
  // The one-sided ends are second-order too: jerk there stays O((ωh)²)·ω³R.
  const double jerk_scale = std::abs(omega * omega * omega) * radius;
  EXPECT_LT(summary.lateral.peak_abs_jerk, truncation * jerk_scale);
  EXPECT_LT(summary.peak_abs_longitudinal_jerk, truncation * jerk_scale);
  EXPECT_LT(summary.peak_abs_sharpness, 1e-5);
  EXPECT_LT(summary.max_curvature_step, 1e-6);
  EXPECT_GT(summary.lateral.peak_abs_acceleration, 0.0);
  EXPECT_EQ(std::signbit(series.lateral_acceleration[poses.size() / 2]), !ccw);
}

INSTANTIATE_TEST_SUITE_P(LeftAndRight, ComfortMetricsCircle,
                         ::testing::Values(CircleCase{50.0, 10.0, true}, CircleCase{50.0, 10.0, false},
                                           CircleCase{200.0, 30.0, true}));

TEST(ComfortMetrics, SpeedingUpOnACircleGivesLateralJerkTwoVAOverRadius) {
  // s = v0 t + a t²/2 on a circle: a_lat = v²/R, so j_lat = 2 v a / R, while the
  // normal component of the position jerk is 3 v a / R; the frame's rotation
  // (−ω·a_long with ω = v/R) accounts for the difference. a_long = a, j_long = 0.
  constexpr double kRadius = 50.0, kInitialSpeed = 5.0, kAcceleration = 1.0;
  const auto arc = [](double t) { return kInitialSpeed * t + kAcceleration * t * t / 2.0; };
  const auto speed = [](double t) { return kInitialSpeed + kAcceleration * t; };
  const Motion motion{[=](double t) { return kRadius * std::cos(arc(t) / kRadius); },
                      [=](double t) { return kRadius * std::sin(arc(t) / kRadius); },
                      [=](double t) { return -speed(t) * std::sin(arc(t) / kRadius); },
                      [=](double t) { return speed(t) * std::cos(arc(t) / kRadius); }};
  const auto poses = sampleMotion(motion, 10.0);
  const auto analysis = analyzeComfort(poses);
  // Truncation is O(h²) relative to each quantity's scale (ω = v/R ≤ 0.3 rad/s,
  // (ωh)² ≤ 9e-4); larger on the two one-sided samples at each end.
  constexpr double kCentredTol = 2e-3, kOneSidedTol = 1e-2;  // relative
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double tol = (i >= 2 && i + 2 < poses.size()) ? kCentredTol : kOneSidedTol;
    const double v = speed(poses[i].t);
    const double jerk_scale = 2.0 * v * kAcceleration / kRadius, lateral = v * v / kRadius;
    EXPECT_NEAR(analysis.series.lateral_jerk[i], jerk_scale, tol * jerk_scale) << i;
    EXPECT_NEAR(analysis.series.lateral_acceleration[i], lateral, tol * lateral) << i;
    EXPECT_NEAR(analysis.series.longitudinal_acceleration[i], kAcceleration, tol * lateral) << i;
    EXPECT_NEAR(analysis.series.longitudinal_jerk[i], 0.0, tol * jerk_scale) << i;
    EXPECT_NEAR(analysis.series.curvature[i], 1.0 / kRadius, tol / kRadius) << i;
    EXPECT_NEAR(analysis.series.sharpness[i], 0.0, tol / (kRadius * kRadius)) << i;
  }
}

TEST(ComfortMetrics, ConstantLateralJerkProfileIsReproduced) {
  // x = V t, y = J t³/6 for t ∈ [0, 1] s. The lateral slope stays ≤ J/(2V) = 8.3e-3
  // rad, so the vehicle-frame lateral jerk j cos φ − a_y² sin φ cos φ / |v| differs
  // from J by at most J·φ²/2 + J·φ/V ≈ 2e-5 + 1.4e-4 m/s³ (ratio 3e-4).
  constexpr double kSpeed = 30.0, kJerk = 0.5, kDuration = 1.0;
  constexpr double kSmallAngleTol = 2e-4;  // [m/s³], bound above with margin
  const Motion motion{[](double t) { return kSpeed * t; }, [](double t) { return kJerk * t * t * t / 6.0; },
                      [](double) { return kSpeed; }, [](double t) { return kJerk * t * t / 2.0; }};
  const auto poses = sampleMotion(motion, kDuration);
  const auto analysis = analyzeComfort(poses, {}, ys(poses));
  const auto& series = analysis.series;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double t = poses[i].t;
    EXPECT_NEAR(series.lateral_jerk[i], kJerk, kSmallAngleTol) << "t = " << t;
    EXPECT_NEAR(series.lateral_acceleration[i], kJerk * t, kSmallAngleTol) << "t = " << t;
    // The road frame sees the offset itself: exact up to rounding at every sample.
    EXPECT_NEAR(series.road_lateral_acceleration[i], kJerk * t, kRoundingTol) << "t = " << t;
    EXPECT_NEAR(series.road_lateral_jerk[i], kJerk, 1e-7) << "t = " << t;
    EXPECT_NEAR(series.lateral_jerk_average[i], kJerk, kSmallAngleTol) << "t = " << t;
  }
  const auto& summary = analysis.summary;
  EXPECT_NEAR(summary.lateral.peak_abs_jerk, kJerk, kSmallAngleTol);
  EXPECT_NEAR(summary.lateral.peak_average_abs_jerk, kJerk, kSmallAngleTol);
  EXPECT_NEAR(summary.lateral.rms_jerk, kJerk, kSmallAngleTol);
  EXPECT_NEAR(summary.lateral.peak_abs_acceleration, kJerk * kDuration, kSmallAngleTol);
  ASSERT_TRUE(summary.road_lateral.has_value());
  EXPECT_NEAR(summary.road_lateral->peak_abs_jerk, kJerk, 1e-7);
  EXPECT_NEAR(summary.road_lateral->peak_abs_acceleration, kJerk * kDuration, kRoundingTol);
  // κ ≈ a_y / V², dκ/ds ≈ J / V³ for a small slope.
  EXPECT_NEAR(summary.peak_abs_curvature, kJerk * kDuration / (kSpeed * kSpeed), 1e-6);
  EXPECT_NEAR(summary.peak_abs_sharpness, kJerk / (kSpeed * kSpeed * kSpeed), 1e-7);
}

/// Straight at kSpeed along +x with lateral offset `offset(t)` and heading along the lane.
std::vector<TimedPose> laneChange(const std::function<double(double)>& offset, double duration) {
  constexpr double kSpeed = 20.0;
  std::vector<TimedPose> poses;
  for (int i = 0; i <= static_cast<int>(std::lround(duration / kStep)); ++i) {
    const double t = i * kStep;
    poses.push_back({t, kSpeed * t, offset(t), 0.0});
  }
  return poses;
}

TEST(ComfortMetrics, InstantaneousLaneChangeGivesHugeAccelerationAndJerk) {
  // SUMO's default lane change: 3.5 m between two consecutive 0.1 s samples.
  constexpr int kJumpAfter = 20;
  const auto poses =
      laneChange([](double t) { return t > kJumpAfter * kStep + 0.05 ? kLaneWidth : 0.0; }, 4.0);
  const auto analysis = analyzeComfort(poses, {}, ys(poses));
  const auto& summary = analysis.summary;
  // Second difference ±w/h² at the samples either side of the jump, where the
  // central velocity (20, w/2h) tilts the vehicle frame.
  const double second_difference = kLaneWidth / (kStep * kStep);
  const double tilt_cos = 20.0 / std::hypot(20.0, kLaneWidth / (2.0 * kStep));
  EXPECT_NEAR(summary.lateral.peak_abs_acceleration, second_difference * tilt_cos, 1e-9 * second_difference);
  EXPECT_NEAR(analysis.series.lateral_acceleration[kJumpAfter], second_difference * tilt_cos,
              1e-9 * second_difference);
  EXPECT_GT(summary.lateral.peak_abs_jerk, 1000.0);
  EXPECT_GT(summary.lateral.peak_average_abs_jerk, 100.0);
  // Road frame: the 5-point third difference gives ±w/(2h³) at the four samples
  // around the jump, so the 5-sample (0.5 s) average peaks at 4/5 of that.
  const double third_difference = kLaneWidth / (2.0 * kStep * kStep * kStep);
  ASSERT_TRUE(summary.road_lateral.has_value());
  EXPECT_NEAR(summary.road_lateral->peak_abs_acceleration, second_difference, 1e-9 * second_difference);
  EXPECT_NEAR(summary.road_lateral->peak_abs_jerk, third_difference, 1e-9 * third_difference);
  EXPECT_NEAR(summary.road_lateral->peak_average_abs_jerk, 0.8 * third_difference, 1e-9 * third_difference);

  // A 0.2 s window holds two of the four samples: the average peaks at the full value.
  ComfortOptions short_window;
  short_window.jerk_average_window_s = 0.2;
  const auto short_analysis = analyzeComfort(poses, short_window, ys(poses));
  EXPECT_NEAR(short_analysis.summary.road_lateral->peak_average_abs_jerk, third_difference,
              1e-9 * third_difference);
}

TEST(ComfortMetrics, ConstantLateralSpeedRampSpikesAtTheCorners) {
  // SUMO's --lanechange.duration 3: lateral speed w/3 for 3 s, starting at t = 1 s.
  constexpr double kStart = 1.0, kDuration = 3.0;
  constexpr double kLateralSpeed = kLaneWidth / kDuration;
  const auto offset = [](double t) { return std::clamp((t - kStart) * kLateralSpeed, 0.0, kLaneWidth); };
  const auto poses = laneChange(offset, 6.0);
  const auto analysis = analyzeComfort(poses, {}, ys(poses));
  const auto& series = analysis.series;
  const std::size_t start = 10, end = 40;  // samples at the two corners
  // The second difference at a corner on a sample is Δv/h = 11.67 m/s² (docs: ≈ 12).
  const double corner = kLateralSpeed / kStep;
  EXPECT_NEAR(series.road_lateral_acceleration[start], corner, 1e-9 * corner);
  EXPECT_NEAR(series.road_lateral_acceleration[end], -corner, 1e-9 * corner);
  const double tilt_cos = 20.0 / std::hypot(20.0, kLateralSpeed / 2.0);
  EXPECT_NEAR(series.lateral_acceleration[start], corner * tilt_cos, 1e-9 * corner);
  EXPECT_NEAR(series.lateral_acceleration[end], -corner * tilt_cos, 1e-9 * corner);
  EXPECT_NEAR(analysis.summary.lateral.peak_abs_acceleration, corner * tilt_cos, 1e-9 * corner);
  // Flat in between: no lateral acceleration or jerk two samples away from a corner.
  for (std::size_t i = start + 3; i + 3 <= end; ++i) {
    EXPECT_NEAR(series.lateral_acceleration[i], 0.0, 1e-9) << i;
    EXPECT_NEAR(series.lateral_jerk[i], 0.0, 1e-6) << i;
  }
  EXPECT_GT(analysis.summary.lateral.peak_average_abs_jerk, 5.0);  // far over ISO 11270's limit
  EXPECT_GT(analysis.summary.max_curvature_step, 0.01);
}

TEST(ComfortMetrics, WindowLongerThanTheTrajectoryAveragesEverything) {
  const auto poses = laneChange([](double t) { return 0.1 * t * t * t; }, 1.0);
  ComfortOptions long_window;
  long_window.jerk_average_window_s = 10.0;
  const auto analysis = analyzeComfort(poses, long_window, ys(poses));
  double mean_abs_jerk = 0.0;
  for (double jerk : analysis.series.lateral_jerk) mean_abs_jerk += std::abs(jerk);
  mean_abs_jerk /= static_cast<double>(poses.size());
  EXPECT_NEAR(analysis.summary.lateral.peak_average_abs_jerk, mean_abs_jerk, kRoundingTol);
}

TEST(ComfortMetrics, FourSamplesAreEnough) {
  const auto poses = laneChange([](double t) { return 0.2 * t * t * t; }, 0.3);
  ASSERT_EQ(poses.size(), 4u);
  const auto analysis = analyzeComfort(poses, {}, ys(poses));
  for (double jerk : analysis.series.road_lateral_jerk) EXPECT_NEAR(jerk, 1.2, 1e-7);
}

void expectRejected(const std::vector<TimedPose>& poses, const std::string& fragment,
                    const ComfortOptions& options = {}, const std::vector<double>& offset = {}) {
  try {
    analyzeComfort(poses, options, offset);
    ADD_FAILURE() << "accepted; expected an error containing '" << fragment << "'";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(ComfortMetrics, RejectsBadTrajectories) {
  const auto good = laneChange([](double) { return 0.0; }, 1.0);
  expectRejected({good.begin(), good.begin() + 3}, "at least 4 samples, got 3");

  auto nan_x = good;
  nan_x[1].x = std::nan("");
  expectRejected(nan_x, "trajectory[1].x is not finite");
  auto infinite_heading = good;
  infinite_heading[4].heading = INFINITY;
  expectRejected(infinite_heading, "trajectory[4].heading is not finite");

  auto repeated_time = good;
  repeated_time[2].t = repeated_time[1].t;
  expectRejected(repeated_time, "trajectory[2].t = 0.1 does not exceed trajectory[1].t");

  auto missing_sample = good;
  missing_sample.erase(missing_sample.begin() + 5);
  expectRejected(missing_sample, "trajectory[5]: step 0.2 s");
}

TEST(ComfortMetrics, RejectsBadOptionsAndOffsets) {
  const auto good = laneChange([](double) { return 0.0; }, 1.0);
  ComfortOptions zero_window;
  zero_window.jerk_average_window_s = 0.0;
  expectRejected(good, "options.jerk_average_window_s must be positive and finite, got 0", zero_window);
  ComfortOptions negative_speed;
  negative_speed.min_speed_mps = -1.0;
  expectRejected(good, "options.min_speed_mps must be non-negative and finite, got -1", negative_speed);

  expectRejected(good, "road_lateral_offset has 3 entries, trajectory has 11", {}, {0.0, 0.0, 0.0});
  std::vector<double> nan_offset(good.size(), 0.0);
  nan_offset[7] = std::nan("");
  expectRejected(good, "road_lateral_offset[7] is not finite", {}, nan_offset);
}

}  // namespace
}  // namespace ccpilot::control
