#include "ccpilot/geometry/lane_change.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "path_checks.hpp"

namespace ccpilot::geometry {
namespace {

using testing::pathDefects;

constexpr double kLaneWidthM = 3.5;
// Bounds of a lane change at 25 m/s with j_max 0.5 m/s³, a_max 1 m/s² added to
// a lane of curvature kappa (speed-aware bounds, as the highway controller uses).
CurvatureBounds roadBounds(double speed, double lane_kappa) {
  return {std::abs(lane_kappa) + 1.0 / (speed * speed), 1e-6, 0.5 / (speed * speed * speed)};
}

/// Pose on a circle about the origin, radius R, at angle phi (counter-clockwise
/// travel; R < 0 for a clockwise circle, i.e. a right curve).
Configuration onCircle(double radius, double phi) {
  const double r = std::abs(radius), sign = radius > 0 ? 1.0 : -1.0;
  return {r * std::sin(phi), -sign * r * std::cos(phi), sign * phi, sign / r};
}

/// Smallest |κ| along the path, with the sign κ has there if it never changes sign (else 0).
double signedMinimumCurvature(const Path& path) {
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (const Segment& s : path.segments())
    for (double k : {s.kappa, s.kappa + s.sigma * s.length}) {
      lowest = std::min(lowest, k);
      highest = std::max(highest, k);
    }
  if (lowest > 0.0) return lowest;
  if (highest < 0.0) return highest;
  return 0.0;
}

TEST(LaneChange, OnAStraightRoadItIsTheSymmetricBangBangProfile) {
  const Configuration start{0, 0, 0, 0}, goal{160, kLaneWidthM, 0, 0};
  const CurvatureBounds bounds = roadBounds(25.0, 0.0);
  const PlanResult r = planLaneChange(start, goal, bounds, 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, bounds), "");
  const auto& seg = r.path.segments();
  ASSERT_EQ(seg.size(), 4u);
  for (const Segment& s : seg) EXPECT_NEAR(s.length, seg.front().length, 1e-6);
  // Small-angle geometry (dcc-method.md): σ ≈ 32 d / L³, within the path's
  // arc length exceeding its 160 m run.
  EXPECT_NEAR(std::abs(seg.front().sigma), 32.0 * kLaneWidthM / std::pow(r.path.length(), 3), 1e-3 * seg.front().sigma);
  EXPECT_GT(seg.front().sigma, 0.0);  // to the left: first turn left
}

TEST(LaneChange, InACurveTheTurnsMeetAtTheLaneCurvatureNotAtZero) {
  for (double radius : {600.0, -600.0}) {       // left and right curves
    for (double width : {kLaneWidthM, -kLaneWidthM}) {  // to the outer and to the inner lane
      const double speed = 23.0, phi = 160.0 / std::abs(radius);
      const Configuration start = onCircle(radius, 0.0);
      const Configuration goal = onCircle(radius > 0 ? radius + width : radius - width, phi);
      const CurvatureBounds bounds = roadBounds(speed, 1.0 / radius);
      const PlanResult r = planLaneChange(start, goal, bounds, 1.0 / radius);
      SCOPED_TRACE("radius " + std::to_string(radius) + ", width " + std::to_string(width));
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(pathDefects(r.path, start, goal, bounds), "");
      // The paper's DCC must pass κ = 0 between its turns (eq. 13–14); this
      // profile keeps the curve's sign throughout.
      EXPECT_GT(signedMinimumCurvature(r.path) * radius, 0.0);
    }
  }
}

TEST(LaneChange, AcrossATransitionCurveTheEndsKeepTheirCurvature) {
  // Start on a straight, end where a clothoid transition has reached 1/1200.
  const Configuration start{0, 0, 0, 0};
  const Path road({0, -kLaneWidthM, 0, 0}, {{160.0, 0.0, 1.0 / (1200.0 * 160.0)}});
  const Configuration goal = road.end();
  const CurvatureBounds bounds = roadBounds(22.0, goal.kappa);
  const PlanResult r = planLaneChange(start, goal, bounds, 0.5 * goal.kappa);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, bounds), "");
  EXPECT_DOUBLE_EQ(r.path.segments().front().kappa, 0.0);
}

TEST(LaneChange, ReplansFromPointsOfItsOwnPlanGiveItsRest) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> speed(15.0, 35.0), radius_inverse(-1.0 / 500.0, 1.0 / 500.0),
      stretch(1.0, 1.6), side(0.0, 1.0);
  constexpr int kQueries = 200;
  int planned = 0, replans = 0;
  for (int i = 0; i < kQueries; ++i) {
    const double v = speed(rng), kappa = radius_inverse(rng);
    const CurvatureBounds bounds = roadBounds(v, kappa);
    const double width = side(rng) < 0.5 ? kLaneWidthM : -kLaneWidthM;
    // Length from the bang-bang sharpness at 0.9 σmax, stretched (as the controller does).
    const double length = stretch(rng) * std::cbrt(32.0 * kLaneWidthM / (0.9 * bounds.sigma_max));
    const Path lane({0, 0, 0.3, kappa}, {{length, kappa, 0.0}});
    const Path target_lane({-width * std::sin(0.3), width * std::cos(0.3), 0.3,
                            kappa / (1.0 - width * kappa)}, {{2.0 * length, kappa / (1.0 - width * kappa), 0.0}});
    const Configuration start = lane.start(), goal = target_lane.at(length * (1.0 - width * kappa));
    const PlanResult r = planLaneChange(start, goal, bounds, kappa);
    SCOPED_TRACE("query " + std::to_string(i));
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(pathDefects(r.path, start, goal, bounds), "");
    ++planned;
    const double sigma = std::abs(r.path.segments().front().sigma);
    for (double fraction : {0.01, 0.05, 0.2, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 0.99}) {
      const double s = fraction * r.path.length();
      // Warm from the rest of the plan, and cold with only its σ as a hint.
      const PlanResult again = planLaneChange(r.path.at(s), goal, bounds, kappa, r.path.tail(s));
      // (a clothoid then an arc: not a line-free rest, so only its σ is used)
      const Configuration q = r.path.at(s);
      const Path sharpness_only(q, {{1.0, q.kappa, r.path.sigmaAt(s)}, {1.0, q.kappa + r.path.sigmaAt(s), 0.0}});
      const PlanResult cold = planLaneChange(r.path.at(s), goal, bounds, kappa, sharpness_only);
      ASSERT_TRUE(cold.ok()) << cold.message;
      EXPECT_NEAR(cold.path.length(), r.path.length() - s, 1e-6);
      SCOPED_TRACE("fraction " + std::to_string(fraction));
      ASSERT_TRUE(again.ok()) << again.message;
      EXPECT_EQ(pathDefects(again.path, r.path.at(s), goal, bounds), "");
      EXPECT_NEAR(again.path.length(), r.path.length() - s, 1e-6);
      for (const Segment& seg : again.path.segments())
        if (seg.sigma != 0.0) {
          EXPECT_NEAR(std::abs(seg.sigma), sigma, 1e-6 * sigma);
        }
      ++replans;
    }
  }
  EXPECT_EQ(planned, kQueries);
  EXPECT_EQ(replans, 10 * kQueries);
}

TEST(LaneChange, OutsideTheBoundsIsNoSolutionSayingWhich) {
  // 120 m at 30 m/s needs σ ≈ 32 d / L³ = 6.5e-5, 3.5 σmax.
  const Configuration start{0, 0, 0, 0}, goal{120, kLaneWidthM, 0, 0};
  const PlanResult sharp = planLaneChange(start, goal, roadBounds(30.0, 0.0), 0.0);
  EXPECT_EQ(sharp.status, PlanStatus::no_solution);
  EXPECT_NE(sharp.message.find("sharpness"), std::string::npos) << sharp.message;
  CurvatureBounds tight_kappa = roadBounds(30.0, 0.0);
  tight_kappa.sigma_max = 1.0;
  tight_kappa.kappa_max = 1e-4;
  const PlanResult curved = planLaneChange(start, goal, tight_kappa, 0.0);
  EXPECT_EQ(curved.status, PlanStatus::no_solution);
  EXPECT_NE(curved.message.find("curvature"), std::string::npos) << curved.message;
  EXPECT_EQ(planLaneChange(start, {-50, kLaneWidthM, 0, 0}, roadBounds(30.0, 0.0), 0.0).status,
            PlanStatus::no_solution);
}

TEST(LaneChange, BadInputIsAnErrorNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Configuration start{0, 0, 0, 0}, goal{150, kLaneWidthM, 0, 0};
  const CurvatureBounds bounds = roadBounds(25.0, 0.0);
  struct Case {
    PlanResult result;
    const char* field;
  };
  const Case cases[] = {
      {planLaneChange({nan, 0, 0, 0}, goal, bounds, 0.0), "start.x"},
      {planLaneChange(start, {150, 3.5, nan, 0}, bounds, 0.0), "goal.theta"},
      {planLaneChange(start, goal, bounds, nan), "base_kappa"},
      {planLaneChange(start, goal, {0.0, 1e-6, 1e-5}, 0.0), "kappa_max"},
      {planLaneChange(start, goal, {1.0, 0.0, 1e-5}, 0.0), "sigma_min"},
      {planLaneChange(start, goal, {1.0, 1e-5, 1e-6}, 0.0), "sigma_max"},
      {planLaneChange({0, 0, 0, 2.0}, goal, {1.0, 1e-6, 1e-5}, 0.0), "start.kappa"},
      {planLaneChange(start, goal, {1e-3, 1e-6, 1e-5}, 0.01), "base_kappa"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(c.result.status, PlanStatus::error) << c.field;
    EXPECT_NE(c.result.message.find(c.field), std::string::npos) << c.field << ": " << c.result.message;
  }
}

}  // namespace
}  // namespace ccpilot::geometry
