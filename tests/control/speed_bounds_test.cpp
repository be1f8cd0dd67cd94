// Speed-aware bounds (a = v²κ, j = v³σ) and a manoeuvre's bounds about the lane's own curvature.
#include "ccpilot/control/speed_bounds.hpp"

#include <gtest/gtest.h>

namespace ccpilot::control {
namespace {

TEST(SpeedBounds, FollowFromTheComfortLimits) {
  const ComfortLimits limits{0.8, 0.4, 0.2, 1e-6};
  const geometry::CurvatureBounds b = speedAwareBounds(20.0, limits);
  EXPECT_DOUBLE_EQ(b.kappa_max, 0.8 / 400.0);
  EXPECT_DOUBLE_EQ(b.sigma_max, 0.4 / 8000.0);
  EXPECT_DOUBLE_EQ(b.sigma_min, 1e-6);
  EXPECT_DOUBLE_EQ(speedAwareBounds(1.0, limits).kappa_max, 0.2);  // the steering limit
  EXPECT_THROW(speedAwareBounds(0.0, limits), std::invalid_argument);
}

TEST(SpeedBounds, AManoeuvreAddsToTheLanesOwnCurvature) {
  const ComfortLimits limits{0.8, 0.4, 0.2, 1e-6};
  const geometry::CurvatureBounds straight = manoeuvreBounds(20.0, limits, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(straight.kappa_max, speedAwareBounds(20.0, limits).kappa_max);
  EXPECT_DOUBLE_EQ(straight.sigma_max, speedAwareBounds(20.0, limits).sigma_max);
  // The larger |κ| of the two ends counts, on either side.
  EXPECT_DOUBLE_EQ(manoeuvreBounds(20.0, limits, 0.001, -0.003).kappa_max, 0.8 / 400.0 + 0.003);
  // Capped at the steering limit, but never below a lane the ego must follow.
  EXPECT_DOUBLE_EQ(manoeuvreBounds(20.0, limits, 0.0, 0.199).kappa_max, 0.2);
  EXPECT_GT(manoeuvreBounds(20.0, limits, 0.0, 0.25).kappa_max, 0.25);
}

}  // namespace
}  // namespace ccpilot::control
