// The Dubins length planDcc uses to skip end treatments (src/geometry/
// dubins_bound.hpp): exact on paths whose shortest form is known, and never
// above a DCC path's length at the same κmax (were it, a shorter end
// treatment would be skipped and the plan come out longer).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../src/geometry/dubins_bound.hpp"
#include "ccpilot/geometry/planner.hpp"

namespace ccpilot::geometry {
namespace {

using planning::dubinsLength;

// dubinsLength's own margin against rounding is 1e-9 of the length.
constexpr double kExact = 1e-8;

TEST(DubinsBound, KnownShortestPaths) {
  // Straight ahead: the distance.
  EXPECT_NEAR(dubinsLength({0, 0, 0, 0}, {7, 0, 0, 0}, 1.0), 7.0, kExact);
  // A quarter circle of radius 2 to the left, and the mirror to the right.
  EXPECT_NEAR(dubinsLength({0, 0, 0, 0}, {2, 2, kPi / 2, 0}, 0.5), kPi, kExact);
  EXPECT_NEAR(dubinsLength({0, 0, 0, 0}, {2, -2, -kPi / 2, 0}, 0.5), kPi, kExact);
  // A half circle, then 3 m straight back: π r + 3 (LS).
  EXPECT_NEAR(dubinsLength({0, 0, 0, 0}, {-3, 2, kPi, 0}, 1.0), kPi + 3.0, kExact);
  // Turn left 90° at r = 1, 4 m, turn right 90° (LSR): an S of 2 π/2 + 4.
  EXPECT_NEAR(dubinsLength({0, 0, 0, 0}, {2, 6, 0, 0}, 1.0), kPi + 4.0, kExact);
  // 1 m straight behind, same heading: a full circle's worth of turning plus
  // the metre, 2π r + 1 (steering_functions' Dubins gives the same).
  EXPECT_NEAR(dubinsLength({0, 0, 0, 0}, {-1, 0, 0, 0}, 1.0), 2.0 * kPi + 1.0, kExact);
  // Away from the origin and rotated: the same lengths.
  EXPECT_NEAR(dubinsLength({5, -3, 1.0, 0}, {5 + 2 * std::cos(1.0) - 6 * std::sin(1.0),
                                             -3 + 2 * std::sin(1.0) + 6 * std::cos(1.0), 1.0, 0},
                           1.0),
              kPi + 4.0, kExact);
}

TEST(DubinsBound, NeverAboveADccPath) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int planned = 0;
  for (int i = 0; i < 4000; ++i) {
    const double kappa_max = 0.05 + 2.0 * unit(rng), sigma_min = 0.02 + unit(rng);
    const CurvatureBounds bounds{kappa_max, sigma_min, sigma_min + unit(rng)};
    const Configuration start{0, 0, kPi * (2 * unit(rng) - 1), 0};
    const Configuration goal{30 * unit(rng) - 15, 30 * unit(rng) - 15, kPi * (2 * unit(rng) - 1), 0};
    const PlanResult plan =
        planDcc(start, goal, bounds, {unit(rng), unit(rng), unit(rng), unit(rng)});
    if (!plan.ok()) continue;
    ++planned;
    EXPECT_LE(dubinsLength(start, goal, kappa_max), plan.path.length()) << i;
  }
  EXPECT_GT(planned, 3500);
}

}  // namespace
}  // namespace ccpilot::geometry
