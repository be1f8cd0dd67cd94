#include "ccpilot/geometry/unit_vector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ccpilot/geometry/configuration.hpp"

namespace {

using ccpilot::geometry::kPi;
using ccpilot::geometry::unitVector;

// Against long double sin and cos (64-bit significands): a few ulp of 1.
constexpr double kAllowedError = 3e-16;

void expectNearExact(double theta) {
  const auto u = unitVector(theta);
  const long double t = theta;
  EXPECT_NEAR(u.cos, double(std::cos(t)), kAllowedError) << "theta = " << theta;
  EXPECT_NEAR(u.sin, double(std::sin(t)), kAllowedError) << "theta = " << theta;
}

TEST(UnitVector, MatchesLongDoubleOnSeveralTurns) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-4.0 * kPi, 4.0 * kPi);
  for (int i = 0; i < 200000; ++i) expectNearExact(angle(rng));
}

TEST(UnitVector, MatchesLongDoubleAtQuadrantEdgesAndFarOut) {
  for (int q = -8; q <= 8; ++q)
    for (double nudge : {-1e-9, -1e-15, 0.0, 1e-15, 1e-9}) {
      expectNearExact(q * 0.25 * kPi + nudge);
      expectNearExact(q * 0.5 * kPi + nudge);
    }
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> far(-1e5, 1e5);
  for (int i = 0; i < 20000; ++i) expectNearExact(far(rng));
  for (double theta : {1e5, -1e5, 1e5 + 1.0, 3e7, -1e12}) expectNearExact(theta);
}

TEST(UnitVector, TinyAnglesKeepTheirDigitsAndSpecialValuesPassThrough) {
  for (double theta : {1e-300, -1e-20, 1e-8}) {
    EXPECT_EQ(unitVector(theta).sin, theta);
    EXPECT_EQ(unitVector(theta).cos, 1.0);
  }
  EXPECT_TRUE(std::isnan(unitVector(std::numeric_limits<double>::quiet_NaN()).sin));
  EXPECT_TRUE(std::isnan(unitVector(std::numeric_limits<double>::infinity()).cos));
}

}  // namespace
