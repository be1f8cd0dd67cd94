#include "ccpilot/control/kinematic_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../geometry/path_checks.hpp"
#include "ccpilot/geometry/fresnel.hpp"

namespace ccpilot::control {
namespace {

using geometry::Configuration;
using geometry::kPi;

constexpr double kLandingTol = 1e-9;  // [m], [rad]: the exactness requirement
constexpr double kPeriod = 0.1;       // [s]

TEST(KinematicSimulator, CommandedClothoidLandsOnTheFresnelClosedForm) {
  constexpr double kSigma = 0.3, kSpeed = 2.0, kDuration = 3.0;  // s = 6 m, κ 0 → 1.8
  KinematicSimulator vehicle({0, 0, 0, 0}, kSpeed);
  vehicle.drive(std::vector<SharpnessCommand>{{kDuration, kSigma}});
  const double s = kSpeed * kDuration;
  // Clothoid from κ = 0 (dcc-method.md, annex A): (√(π/σ) C(γ), √(π/σ) S(γ)), γ = s √(σ/π).
  const geometry::FresnelCS f = geometry::fresnel(s * std::sqrt(kSigma / kPi));
  const Configuration& q = vehicle.state();
  EXPECT_NEAR(q.x, std::sqrt(kPi / kSigma) * f.c, kLandingTol);
  EXPECT_NEAR(q.y, std::sqrt(kPi / kSigma) * f.s, kLandingTol);
  EXPECT_NEAR(q.theta, geometry::wrapAngle(0.5 * kSigma * s * s), kLandingTol);
  EXPECT_NEAR(q.kappa, kSigma * s, kLandingTol);
  EXPECT_NEAR(vehicle.time(), kDuration, 1e-15);
}

TEST(KinematicSimulator, SharpnessProfileMatchesQuadratureOfEquationOne) {
  // Start curving, wind up, hold, unwind past zero: each piece checked by quadrature.
  const Configuration start{1.0, -2.0, 0.4, 0.15};
  const std::vector<SharpnessCommand> profile{{1.2, 0.5}, {0.7, 0.0}, {2.5, -0.45}, {0.4, 0.2}};
  constexpr double kSpeed = 1.5;
  KinematicSimulator vehicle(start, kSpeed);
  vehicle.drive(profile);
  Configuration expected = start;
  for (const SharpnessCommand& piece : profile)
    expected = geometry::testing::integrateSegment(expected, piece.sigma, kSpeed * piece.duration_s);
  EXPECT_NEAR(vehicle.state().x, expected.x, kLandingTol);
  EXPECT_NEAR(vehicle.state().y, expected.y, kLandingTol);
  EXPECT_NEAR(geometry::wrapAngle(vehicle.state().theta - expected.theta), 0.0, kLandingTol);
  EXPECT_NEAR(vehicle.state().kappa, expected.kappa, kLandingTol);
}

TEST(KinematicSimulator, PeriodByPeriodEqualsOneGo) {
  // 200 control periods of a long clothoid land where one 20 s clothoid does: no drift.
  constexpr double kSigma = -0.02, kSpeed = 1.0;
  KinematicSimulator stepped({0, 0, 0.2, 0.3}, kSpeed), whole({0, 0, 0.2, 0.3}, kSpeed);
  for (int k = 0; k < 200; ++k) stepped.drive(std::vector<SharpnessCommand>{{kPeriod, kSigma}});
  whole.drive(std::vector<SharpnessCommand>{{20.0, kSigma}});
  EXPECT_NEAR(stepped.state().x, whole.state().x, kLandingTol);
  EXPECT_NEAR(stepped.state().y, whole.state().y, kLandingTol);
  EXPECT_NEAR(stepped.state().kappa, whole.state().kappa, kLandingTol);
  EXPECT_NEAR(stepped.time(), 20.0, 1e-12);
}

TEST(KinematicSimulator, DrivesTheHeadOfAPathAndRecordsACurvatureJump) {
  KinematicSimulator vehicle({0, 0, 0, 0.1}, 2.0);
  // A path from the vehicle's pose that starts at κ = 0.5: a jump of 0.4 (pure pursuit's kind).
  const geometry::Path command({0, 0, 0, 0.5}, {{0.05, 0.5, 0.0}, {1.0, 0.5, -0.3}});
  const geometry::Path driven = vehicle.drive(command, kPeriod);
  EXPECT_NEAR(driven.length(), 0.2, 1e-15);
  EXPECT_EQ(driven.start().kappa, 0.5);
  const Configuration expected = command.at(0.2);
  EXPECT_NEAR(vehicle.state().x, expected.x, kLandingTol);
  EXPECT_NEAR(vehicle.state().kappa, 0.5 - 0.3 * 0.15, kLandingTol);
}

TEST(KinematicSimulator, KeepsTheEndCurvaturePastTheCommand) {
  KinematicSimulator vehicle({0, 0, 0, 0}, 1.0);
  const geometry::Path command({0, 0, 0, 0}, {{0.04, 0.0, 0.5}});  // ends at κ = 0.02
  vehicle.drive(command, kPeriod);
  EXPECT_NEAR(vehicle.state().kappa, 0.02, kLandingTol);
  const Configuration expected = geometry::advance(command.end(), 0.0, 0.06);
  EXPECT_NEAR(vehicle.state().x, expected.x, kLandingTol);
  EXPECT_NEAR(vehicle.state().y, expected.y, kLandingTol);
}

TEST(KinematicSimulator, RejectsBadSpeedAndCommandsThatStartElsewhere) {
  EXPECT_THROW(KinematicSimulator({0, 0, 0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(KinematicSimulator({0, 0, 0, 0}, -1.0), std::invalid_argument);
  EXPECT_THROW(KinematicSimulator({0, NAN, 0, 0}, 1.0), std::invalid_argument);
  KinematicSimulator vehicle({0, 0, 0, 0}, 1.0);
  EXPECT_THROW(vehicle.drive(geometry::Path({0.1, 0, 0, 0}, {{1.0, 0.0, 0.0}}), kPeriod), std::invalid_argument);
  EXPECT_THROW(vehicle.drive(geometry::Path({0, 0, 0.1, 0}, {{1.0, 0.0, 0.0}}), kPeriod), std::invalid_argument);
  EXPECT_THROW(vehicle.drive(geometry::Path({0, 0, 0, 0}, {{1.0, 0.0, 0.0}}), -kPeriod), std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
