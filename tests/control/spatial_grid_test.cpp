// SpatialGrid against the all-pairs query: identical index sets on random sets,
// on points at cell borders and exactly at the radius, and the errors.
#include "ccpilot/control/spatial_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace ccpilot::control {
namespace {

std::vector<std::size_t> sorted(std::vector<std::size_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

void expectSameAsBruteForce(const std::vector<PlanePoint>& points, double cell, double radius, double x,
                            double y) {
  SpatialGrid grid(cell);
  grid.build(points);
  std::vector<std::size_t> found, expected;
  grid.query(x, y, radius, found);
  bruteForceQuery(points, x, y, radius, expected);
  EXPECT_EQ(sorted(found), expected) << "at (" << x << ", " << y << ") radius " << radius << " cell " << cell;
}

TEST(SpatialGrid, MatchesBruteForceOnRandomSets) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 40; ++trial) {
    const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 600)(rng);
    // A motorway-like strip (long in x, narrow in y) or a square, negative coordinates included.
    const bool strip = trial % 2 == 0;
    std::uniform_real_distribution<double> xs(-2500.0, 2500.0), ys(strip ? -10.0 : -2500.0, strip ? 10.0 : 2500.0);
    std::vector<PlanePoint> points(n);
    for (auto& p : points) p = {xs(rng), ys(rng)};
    const double cell = std::uniform_real_distribution<double>(5.0, 300.0)(rng);
    SpatialGrid grid(cell);
    grid.build(points);
    std::vector<std::size_t> found, expected;
    for (int q = 0; q < 50; ++q) {
      const double radius = std::uniform_real_distribution<double>(0.0, 400.0)(rng);
      // Half the queries at a point of the set (the use: a vehicle's neighbours).
      const PlanePoint at = (q % 2 == 0 && n > 0) ? points[q % n] : PlanePoint{xs(rng), ys(rng)};
      grid.query(at.x, at.y, radius, found);
      bruteForceQuery(points, at.x, at.y, radius, expected);
      ASSERT_EQ(sorted(found), expected) << "trial " << trial << " query " << q;
    }
  }
}

TEST(SpatialGrid, RebuildReplacesThePoints) {
  SpatialGrid grid(50.0);
  grid.build(std::vector<PlanePoint>{{0, 0}, {10, 0}, {1000, 0}});
  std::vector<std::size_t> found;
  grid.query(0, 0, 20, found);
  EXPECT_EQ(sorted(found), (std::vector<std::size_t>{0, 1}));
  grid.build(std::vector<PlanePoint>{{1000, 0}, {5, 5}});
  grid.query(0, 0, 20, found);
  EXPECT_EQ(found, (std::vector<std::size_t>{1}));
  EXPECT_EQ(grid.size(), 2u);
}

TEST(SpatialGrid, BordersAndTheRadiusItself) {
  // Points on cell borders, on the circle (distance == radius, included) and just outside.
  std::vector<PlanePoint> points{{0, 0}, {50, 0}, {-50, 0}, {100, 0}, {0, 100}, {100.000001, 0}, {-0.0, -50}};
  expectSameAsBruteForce(points, 50.0, 100.0, 0.0, 0.0);
  expectSameAsBruteForce(points, 50.0, 50.0, 50.0, 0.0);
  expectSameAsBruteForce(points, 50.0, 0.0, 50.0, 0.0);  // radius 0: the point itself
  SpatialGrid grid(50.0);
  grid.build(points);
  std::vector<std::size_t> found;
  grid.query(0.0, 0.0, 100.0, found);
  EXPECT_EQ(sorted(found), (std::vector<std::size_t>{0, 1, 2, 3, 4, 6}));
}

TEST(SpatialGrid, ManyPointsInOneCell) {
  std::vector<PlanePoint> points(300, PlanePoint{12.5, 3.0});
  points.push_back({500.0, 3.0});
  expectSameAsBruteForce(points, 100.0, 1.0, 12.5, 3.0);
}

TEST(SpatialGrid, BadInputIsRejected) {
  EXPECT_THROW(SpatialGrid(0.0), std::invalid_argument);
  EXPECT_THROW(SpatialGrid(-1.0), std::invalid_argument);
  EXPECT_THROW(SpatialGrid(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  SpatialGrid grid(10.0);
  EXPECT_THROW(grid.build(std::vector<PlanePoint>{{0, 0}, {std::numeric_limits<double>::infinity(), 0}}),
               std::invalid_argument);
  grid.build(std::vector<PlanePoint>{{0, 0}});
  std::vector<std::size_t> found;
  EXPECT_THROW(grid.query(0, 0, -1.0, found), std::invalid_argument);
  EXPECT_THROW(grid.query(0, 0, std::numeric_limits<double>::quiet_NaN(), found), std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
