#include "ccpilot/control/smooth_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace ccpilot::control {
namespace {

constexpr double kRadiusM = 600.0;
constexpr double kSpacingM = 5.0;

/// Points every kSpacingM along a left arc of kRadiusM from the origin, heading +x.
std::vector<Eigen::Vector2d> arcPoints(double length) {
  std::vector<Eigen::Vector2d> points;
  for (double s = 0.0; s <= length + 1e-9; s += kSpacingM)
    points.emplace_back(kRadiusM * std::sin(s / kRadiusM), kRadiusM * (1.0 - std::cos(s / kRadiusM)));
  return points;
}

TEST(SmoothCurve, ThroughAnArcItHasTheArcsHeadingAndCurvature) {
  const SmoothCurve curve(arcPoints(900.0));
  // Away from the natural spline's ends (κ'' = 0 there), within 1e-6 1/m.
  for (double s = 100.0; s <= 800.0; s += 7.3) {
    const geometry::Configuration q = curve.at(s);
    EXPECT_NEAR(q.kappa, 1.0 / kRadiusM, 1e-6) << s;
    EXPECT_NEAR(std::hypot(q.x, q.y - kRadiusM), kRadiusM, 1e-4) << s;
    EXPECT_NEAR(q.theta, std::atan2(q.x, kRadiusM - q.y), 1e-6) << s;
  }
}

TEST(SmoothCurve, ProjectionFindsTheClosestPointAsABruteForceSearchDoes) {
  const SmoothCurve curve(arcPoints(900.0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> along(-20.0, 920.0), across(-8.0, 8.0);
  constexpr double kSampleM = 0.02;
  for (int i = 0; i < 100; ++i) {
    // A point off the arc by `across`, anywhere along it (and beyond its ends).
    const double s_true = along(rng), phi = s_true / kRadiusM, r = kRadiusM - across(rng);
    const Eigen::Vector2d p(r * std::sin(phi), kRadiusM - r * std::cos(phi));
    const CurveProjection got = curve.project(p);
    double best = std::numeric_limits<double>::infinity();
    for (double s = 0.0; s < curve.length() + kSampleM; s += kSampleM) {
      const geometry::Configuration q = curve.at(s);  // clamped: the last sample is the end
      best = std::min(best, std::hypot(q.x - p.x(), q.y - p.y()));
    }
    // At least as close as every sampled point (the global minimum, not a
    // local one), and no closer than half the sampling step can miss by.
    const geometry::Configuration q = curve.at(got.s);
    const double distance = std::hypot(q.x - p.x(), q.y - p.y());
    EXPECT_LE(distance, best + 1e-9) << i;
    EXPECT_GE(distance, best - 0.5 * kSampleM) << i;
    if (got.s > 0.0 && got.s < curve.length()) {
      EXPECT_NEAR(std::abs(got.lateral), distance, 1e-9) << i;
    }
  }
}

TEST(SmoothCurve, TwoPointsMakeALine) {
  const SmoothCurve line({{0.0, 0.0}, {100.0, 0.0}});
  EXPECT_DOUBLE_EQ(line.length(), 100.0);
  const CurveProjection p = line.project({30.0, -2.5});
  EXPECT_NEAR(p.s, 30.0, 1e-12);
  EXPECT_NEAR(p.lateral, -2.5, 1e-12);
  EXPECT_EQ(line.at(50.0).kappa, 0.0);
}

TEST(SmoothCurve, FewerThanTwoDistinctOrNonFinitePointsAreRejected) {
  EXPECT_THROW(SmoothCurve({{1.0, 1.0}, {1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(SmoothCurve({{0.0, 0.0}, {std::nan(""), 1.0}}), std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
