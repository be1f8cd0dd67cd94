// The frame bridge: pure conversions, then the same conversions against real
// SUMO (libsumo in-process), where the sent pose must come back unchanged.

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/path.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "sumo_test_support.hpp"

namespace ccpilot::sumo {
namespace {

using geometry::Configuration;
using geometry::kPi;
using geometry::wrapAngle;
using testing::HeadlessSumo;

constexpr double kExactDegTolerance = 1e-12;       // [deg] pure conversions
constexpr double kExactRadTolerance = 1e-12;       // [rad] pure conversions
constexpr double kCornerToleranceM = 1e-12;        // [m] footprint corners
constexpr double kSumoPositionToleranceM = 1e-6;   // [m] SUMO read-back
constexpr double kSumoHeadingToleranceRad = 1e-6;  // [rad] SUMO read-back
constexpr unsigned kRoundTripSeed = 20110828;
const std::string kEgo = "ego";

void expectRejected(const std::function<void()>& call, const std::string& field) {
  try {
    call();
    ADD_FAILURE() << "no std::invalid_argument for " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(SumoFrame, CardinalHeadingsMapToNavigationalDegrees) {
  EXPECT_NEAR(toSumoAngleDeg(0.0), 90.0, kExactDegTolerance);         // east
  EXPECT_NEAR(toSumoAngleDeg(kPi / 2), 0.0, kExactDegTolerance);      // north
  EXPECT_NEAR(toSumoAngleDeg(kPi), 270.0, kExactDegTolerance);        // west
  EXPECT_NEAR(toSumoAngleDeg(-kPi / 2), 180.0, kExactDegTolerance);   // south
  EXPECT_NEAR(toSumoAngleDeg(kPi / 4), 45.0, kExactDegTolerance);     // north-east
  EXPECT_NEAR(toSumoAngleDeg(5 * kPi / 2), 0.0, kExactDegTolerance);  // north, one turn on
}

TEST(SumoFrame, SumoAngleStaysBelow360JustLeftOfNorth) {
  // 90 − θ·180/π is a tiny negative number here; adding 360 rounds to 360.
  const double just_left_of_north = std::nextafter(kPi / 2, 4.0);
  const double angle = toSumoAngleDeg(just_left_of_north);
  EXPECT_GE(angle, 0.0);
  EXPECT_LT(angle, 360.0);
}

TEST(SumoFrame, NavigationalDegreesMapToHeadingInHalfOpenPi) {
  EXPECT_NEAR(fromSumoAngleDeg(90.0), 0.0, kExactRadTolerance);
  EXPECT_NEAR(fromSumoAngleDeg(0.0), kPi / 2, kExactRadTolerance);
  EXPECT_NEAR(fromSumoAngleDeg(180.0), -kPi / 2, kExactRadTolerance);
  EXPECT_DOUBLE_EQ(fromSumoAngleDeg(270.0), kPi);  // west is +π, never −π
  EXPECT_NEAR(fromSumoAngleDeg(450.0), 0.0, kExactRadTolerance);
  EXPECT_NEAR(fromSumoAngleDeg(-90.0), kPi, kExactRadTolerance);
}

TEST(SumoFrame, RoundTripReturnsTheHeading) {
  std::mt19937 generator(kRoundTripSeed);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  SCOPED_TRACE("seed " + std::to_string(kRoundTripSeed));
  for (int i = 0; i < 10000; ++i) {
    const double heading_rad = heading(generator);
    const double angle_deg = toSumoAngleDeg(heading_rad);
    ASSERT_GE(angle_deg, 0.0);
    ASSERT_LT(angle_deg, 360.0);
    ASSERT_NEAR(wrapAngle(fromSumoAngleDeg(angle_deg) - heading_rad), 0.0, kExactRadTolerance) << heading_rad;
  }
}

TEST(SumoFrame, RejectsNonFiniteAngles) {
  expectRejected([] { toSumoAngleDeg(std::nan("")); }, "heading_rad");
  expectRejected([] { fromSumoAngleDeg(INFINITY); }, "sumo_angle_deg");
}

TEST(SumoFrame, FootprintExtendsBackwardsFromTheFrontBumper) {
  const Footprint east = vehicleFootprint({10.0, 2.0}, 0.0, 5.0, 2.0);
  const std::vector<Eigen::Vector2d> expected_east{{10.0, 1.0}, {10.0, 3.0}, {5.0, 3.0}, {5.0, 1.0}};
  const Footprint north = vehicleFootprint({0.0, 0.0}, kPi / 2, 4.0, 1.0);
  const std::vector<Eigen::Vector2d> expected_north{{0.5, 0.0}, {-0.5, 0.0}, {-0.5, -4.0}, {0.5, -4.0}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((east.corners[i] - expected_east[i]).norm(), 0.0, kCornerToleranceM) << "east corner " << i;
    EXPECT_NEAR((north.corners[i] - expected_north[i]).norm(), 0.0, kCornerToleranceM) << "north corner " << i;
  }
}

TEST(SumoFrame, FootprintRejectsBadDimensions) {
  expectRejected([] { vehicleFootprint({0.0, 0.0}, 0.0, 0.0, 1.8); }, "length_m");
  expectRejected([] { vehicleFootprint({0.0, 0.0}, 0.0, 5.0, -1.0); }, "width_m");
  expectRejected([] { vehicleFootprint({0.0, std::nan("")}, 0.0, 5.0, 1.8); }, "front_bumper.y");
}

TEST(SumoFrame, VehicleMiddleIsHalfALengthBehindTheFrontBumper) {
  // The footprint's corners average to the middle, whatever the heading.
  for (const double heading : {0.0, 0.7, -2.5, M_PI}) {
    const Footprint f = vehicleFootprint({3.0, -4.0}, heading, 5.0, 1.8);
    const Eigen::Vector2d corners_mean = 0.25 * (f.corners[0] + f.corners[1] + f.corners[2] + f.corners[3]);
    const Eigen::Vector2d middle = vehicleMiddle({3.0, -4.0}, heading, 5.0);
    EXPECT_NEAR((middle - corners_mean).norm(), 0.0, 1e-12) << heading;
    EXPECT_NEAR((middle - Eigen::Vector2d(3.0, -4.0)).norm(), 2.5, 1e-12) << heading;
  }
}

TEST(SumoFrame, CarsInLineOverlapOnlyWhenCloserThanALength) {
  const Footprint leader = vehicleFootprint({20.0, 0.0}, 0.0, 5.0, 1.8);
  EXPECT_TRUE(footprintsOverlap(leader, leader));
  EXPECT_TRUE(footprintsOverlap(leader, vehicleFootprint({15.1, 0.0}, 0.0, 5.0, 1.8)));
  EXPECT_FALSE(footprintsOverlap(leader, vehicleFootprint({14.9, 0.0}, 0.0, 5.0, 1.8)));
  EXPECT_FALSE(footprintsOverlap(leader, vehicleFootprint({15.0, 0.0}, 0.0, 5.0, 1.8)));  // touching
  // Side by side on neighbouring 3.5 m lanes, and half a lane apart.
  EXPECT_FALSE(footprintsOverlap(leader, vehicleFootprint({20.0, 3.5}, 0.0, 5.0, 1.8)));
  EXPECT_TRUE(footprintsOverlap(leader, vehicleFootprint({20.0, 1.75}, 0.0, 5.0, 1.8)));
}

TEST(SumoFrame, RotatedRectangleIsSeparatedByItsOwnAxis) {
  // Axis-aligned car on x ∈ [0, 5], y ∈ [0, 1.8]; a 2 m square turned 45° off
  // its front-left corner. Their projections overlap on the car's axes, so only
  // the square's diagonal axes can tell them apart.
  const Footprint car = vehicleFootprint({5.0, 0.9}, 0.0, 5.0, 1.8);
  const Eigen::Vector2d diagonal = Eigen::Vector2d(1.0, 1.0).normalized();
  const auto square_centred_at = [&](const Eigen::Vector2d& centre) {
    return vehicleFootprint(centre + diagonal, kPi / 4, 2.0, 2.0);
  };
  const Footprint apart = square_centred_at({6.2, 3.0});     // 1.70 m along the diagonal > 1 m
  const Footprint touching = square_centred_at({5.5, 2.3});  // 0.71 m along the diagonal < 1 m
  EXPECT_FALSE(footprintsOverlap(car, apart));
  EXPECT_FALSE(footprintsOverlap(apart, car));
  EXPECT_TRUE(footprintsOverlap(car, touching));
  EXPECT_TRUE(footprintsOverlap(touching, car));
}

// --- Against real SUMO -------------------------------------------------------

/// Sends `sent` through the bridge, lets SUMO apply it (moves take effect at
/// the next step) and converts SUMO's pose back.
Configuration sendAndReadBack(const Configuration& sent) {
  libsumo::Vehicle::moveToXY(kEgo, "", -1, sent.x, sent.y, toSumoAngleDeg(sent.theta), kMoveToXYKeepExactPose);
  libsumo::Simulation::step();
  const libsumo::TraCIPosition position = libsumo::Vehicle::getPosition(kEgo);
  return {position.x, position.y, fromSumoAngleDeg(libsumo::Vehicle::getAngle(kEgo)), 0.0};
}

void expectSamePose(const Configuration& sent, const Configuration& read) {
  EXPECT_NEAR(read.x, sent.x, kSumoPositionToleranceM);
  EXPECT_NEAR(read.y, sent.y, kSumoPositionToleranceM);
  EXPECT_NEAR(wrapAngle(read.theta - sent.theta), 0.0, kSumoHeadingToleranceRad);
}

/// Lateral offset [m, + = left of the middle lane] along a drive: piecewise
/// linear through (arc length, offset) knots, so the ego crosses lane boundaries.
double offsetAt(const std::vector<std::pair<double, double>>& knots, double s) {
  const auto after = std::find_if(knots.begin(), knots.end(), [s](const auto& knot) { return knot.first > s; });
  if (after == knots.begin()) return knots.front().second;
  if (after == knots.end()) return knots.back().second;
  const auto before = std::prev(after);
  const double fraction = (s - before->first) / (after->first - before->first);
  return before->second + fraction * (after->second - before->second);
}

// lane_change: three 3.5 m lanes along y = 0, centres at y = −3.5, 0, 3.5.
TEST(SumoFrameBridge, StraightRoadPosesComeBackExactly) {
  HeadlessSumo sumo("lane_change");
  sumo.stepUntilInserted(kEgo);
  HeadlessSumo::takeControl(kEgo);
  const std::vector<std::pair<double, double>> lateral{{0.0, -3.5}, {60.0, -3.5}, {160.0, 3.5}, {200.0, 0.4}};
  const double start_x = libsumo::Vehicle::getPosition(kEgo).x;
  constexpr double kStepM = 2.5;  // 25 m/s at 0.1 s
  for (double x = start_x + kStepM; x < 260.0; x += kStepM) {
    const double slope = (offsetAt(lateral, x + kStepM) - offsetAt(lateral, x)) / kStepM;
    const Configuration sent{x, offsetAt(lateral, x), std::atan(slope), 0.0};
    SCOPED_TRACE("x = " + std::to_string(x) + ", y = " + std::to_string(sent.y));
    expectSamePose(sent, sendAndReadBack(sent));
  }
}

// curved_highway as built by sumo_scenarios/generate.py: middle-lane centre line
// 300 m east from the origin, a 150 m clothoid, a left arc of radius 600 m, a
// 150 m clothoid (90° in all), then north; lanes 3.5 m wide.
constexpr double kStraightM = 300.0;
constexpr double kTransitionM = 150.0;
constexpr double kCurveRadiusM = 600.0;

/// Pose on the curved highway's middle-lane centre line at arc length s.
Configuration curvedCentreLine(double s) {
  const double kappa = 1.0 / kCurveRadiusM, sigma = kappa / kTransitionM;
  const double arc_m = kCurveRadiusM * kPi / 2 - kTransitionM;
  static const geometry::Path centre({0.0, 0.0, 0.0, 0.0}, {{kStraightM, 0.0, 0.0},
                                                            {kTransitionM, 0.0, sigma},
                                                            {arc_m, kappa, 0.0},
                                                            {kTransitionM, kappa, -sigma},
                                                            {kStraightM, 0.0, 0.0}});
  return centre.at(s);
}

TEST(SumoFrameBridge, CurvedRoadPosesComeBackExactly) {
  HeadlessSumo sumo("curved_highway");
  sumo.stepUntilInserted(kEgo);
  HeadlessSumo::takeControl(kEgo);
  // From lane 0 across to lane 2 on the arc, back to the middle, then drifting
  // left on the northbound straight (SUMO angle just below 360°).
  const std::vector<std::pair<double, double>> lateral{
      {0.0, -3.5}, {400.0, -3.5}, {700.0, 3.5}, {900.0, 3.5}, {1100.0, 0.0}, {1400.0, 0.0}, {1450.0, 1.5}};
  constexpr double kStepM = 3.0;  // 30 m/s at 0.1 s
  for (double s = libsumo::Vehicle::getLanePosition(kEgo) + kStepM; s < 1470.0; s += kStepM) {
    const Configuration centre = curvedCentreLine(s);
    const double offset = offsetAt(lateral, s);
    const double slope = (offsetAt(lateral, s + kStepM) - offset) / kStepM;
    const Configuration sent{centre.x - offset * std::sin(centre.theta), centre.y + offset * std::cos(centre.theta),
                             wrapAngle(centre.theta + std::atan(slope)), 0.0};
    SCOPED_TRACE("s = " + std::to_string(s) + ", offset = " + std::to_string(offset));
    expectSamePose(sent, sendAndReadBack(sent));
  }
}

// highway_overtake: lane 0 is a 3 m shoulder closed to all traffic (centre
// y = −5.25); drivable 3.5 m lanes 1..3 have centres at y = −2, 1.5, 5.
TEST(SumoFrameBridge, StraddlingEgoIsOnTheDrivableLaneUnderItsFrontBumper) {
  HeadlessSumo sumo("highway_overtake");
  sumo.stepUntilInserted(kEgo);
  HeadlessSumo::takeControl(kEgo);
  struct Expected {
    double y;
    int lane_index;
    double lateral_m;  // from that lane's centre, + = left
  };
  // Lane boundaries at y = −0.25 and 3.25; the shoulder starts at y = −3.75.
  const std::vector<Expected> cases{{-2.0, 1, 0.0},  {-0.4, 1, 1.6},   {-0.1, 2, -1.6}, {1.5, 2, 0.0},
                                    {3.1, 2, 1.6},   {3.4, 3, -1.6},   {5.0, 3, 0.0},   {-3.0, 1, -1.0},
                                    {-4.5, 1, -2.5}};  // over the shoulder: still lane 1
  double x = libsumo::Vehicle::getPosition(kEgo).x;
  for (const Expected& expected : cases) {
    x += 3.0;
    SCOPED_TRACE("y = " + std::to_string(expected.y));
    const Configuration sent{x, expected.y, 0.0, 0.0};
    expectSamePose(sent, sendAndReadBack(sent));
    EXPECT_EQ(libsumo::Vehicle::getLaneIndex(kEgo), expected.lane_index);
    EXPECT_EQ(libsumo::Vehicle::getLaneID(kEgo), "highway_" + std::to_string(expected.lane_index));
    EXPECT_NEAR(libsumo::Vehicle::getLateralLanePosition(kEgo), expected.lateral_m, kSumoPositionToleranceM);
  }
}

}  // namespace
}  // namespace ccpilot::sumo
