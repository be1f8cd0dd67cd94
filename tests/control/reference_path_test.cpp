#include "ccpilot/control/reference_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace ccpilot::control {
namespace {

using geometry::kPi;

constexpr double kExact = 1e-12;        // [m], [rad]: closed-form lines, rounding only
constexpr double kCurvedTol = 1e-9;     // [m]: projection onto clothoids (Newton to ~1e-13)

const std::vector<Point2> kSquare{{0, 0}, {6, 0}, {6, 6}, {0, 6}, {0, 0}};

std::vector<Point2> twoLaps() {
  std::vector<Point2> points(kSquare.begin(), kSquare.end() - 1);
  points.insert(points.end(), kSquare.begin(), kSquare.end());
  return points;
}

TEST(ReferencePath, PolylineIsParametrisedByArcLength) {
  const ReferencePath square = ReferencePath::polyline(kSquare);
  EXPECT_NEAR(square.length(), 24.0, kExact);
  const geometry::Configuration q = square.at(7.5);  // 1.5 m up the second edge
  EXPECT_NEAR(q.x, 6.0, kExact);
  EXPECT_NEAR(q.y, 1.5, kExact);
  EXPECT_NEAR(q.theta, kPi / 2, kExact);
  EXPECT_EQ(q.kappa, 0.0);
  EXPECT_NEAR(square.at(12.0).theta, kPi, kExact);  // a vertex belongs to the edge after it
  ASSERT_EQ(square.corners().size(), 3u);           // the start and end are not corners
  EXPECT_NEAR(square.corners()[0], 6.0, kExact);
  EXPECT_NEAR(square.corners()[2], 18.0, kExact);
}

TEST(ReferencePath, ContinuesStraightPastBothEnds) {
  const ReferencePath square = ReferencePath::polyline(kSquare);
  const geometry::Configuration after = square.at(26.0);  // last edge heads −y
  EXPECT_NEAR(after.x, 0.0, kExact);
  EXPECT_NEAR(after.y, -2.0, kExact);
  EXPECT_NEAR(after.theta, -kPi / 2, kExact);
  const geometry::Configuration before = square.at(-1.0);
  EXPECT_NEAR(before.x, -1.0, kExact);
  EXPECT_NEAR(before.y, 0.0, kExact);
}

TEST(ReferencePath, CrossTrackIsPositiveLeftOfTheReference) {
  const ReferencePath square = ReferencePath::polyline(kSquare);
  const ReferenceProjection inside = square.project(3.0, 0.4);
  EXPECT_NEAR(inside.s, 3.0, kExact);
  EXPECT_NEAR(inside.cross_track, 0.4, kExact);
  EXPECT_NEAR(inside.heading, 0.0, kExact);
  const ReferenceProjection outside = square.project(3.0, -0.2);
  EXPECT_NEAR(outside.cross_track, -0.2, kExact);
  EXPECT_NEAR(square.project(6.3, 3.0).cross_track, -0.3, kExact);  // right of the edge heading +y
}

TEST(ReferencePath, PointOutsideACornerIsRightOfBothEdges) {
  const ReferencePath square = ReferencePath::polyline(kSquare);
  // Straight past the corner, on the first edge's own line: outside the square.
  const ReferenceProjection ahead = square.project(6.05, 0.0);
  EXPECT_NEAR(ahead.s, 6.0, kExact);
  EXPECT_NEAR(ahead.cross_track, -0.05, kExact);
  const ReferenceProjection diagonal = square.project(6.3, -0.4);
  EXPECT_NEAR(diagonal.s, 6.0, kExact);
  EXPECT_NEAR(diagonal.cross_track, -0.5, kExact);
  // Inside a corner the nearest point is on an edge, on the left.
  EXPECT_NEAR(square.project(5.9, 0.3).cross_track, 0.1, kExact);
}

TEST(ReferencePath, WindowKeepsToOneLap) {
  const ReferencePath laps = ReferencePath::polyline(twoLaps());
  EXPECT_NEAR(laps.length(), 48.0, kExact);
  EXPECT_NEAR(laps.project(3.0, 0.1).s, 3.0, kExact);  // the whole reference: the first lap wins the tie
  const ReferenceProjection second = laps.project(3.0, 0.1, 20.0, 30.0);
  EXPECT_NEAR(second.s, 27.0, kExact);
  EXPECT_NEAR(second.cross_track, 0.1, kExact);
  // Past the end the window reaches the straight continuation of the last edge.
  const ReferenceProjection beyond = laps.project(0.2, -1.0, 47.0, 50.0);
  EXPECT_NEAR(beyond.s, 49.0, kExact);
  EXPECT_NEAR(beyond.cross_track, 0.2, kExact);  // heading −y: +x is to the left
  EXPECT_THROW(laps.project(0.0, 0.0, 5.0, 4.0), std::invalid_argument);
}

TEST(ReferencePath, ProjectsOntoAPlannedPathExactly) {
  // Line, clothoid 0 → 0.4, arc, clothoid back to 0: every kind of piece.
  const geometry::Path path({1.0, 2.0, 0.3, 0.0}, {{2.0, 0.0, 0.0}, {2.0, 0.0, 0.2}, {1.5, 0.4, 0.0}, {2.0, 0.4, -0.2}});
  const ReferencePath ref = ReferencePath::fromPath(path);
  EXPECT_NEAR(ref.length(), 7.5, kExact);
  EXPECT_TRUE(ref.corners().empty());
  std::mt19937_64 rng(20110828);
  std::uniform_real_distribution<double> along(0.05, 7.45), offset(-0.8, 0.8);  // |offset| < 1/κmax = 2.5 m
  for (int i = 0; i < 200; ++i) {
    const double s = along(rng), d = offset(rng);
    const geometry::Configuration c = path.at(s);
    const double x = c.x - d * std::sin(c.theta), y = c.y + d * std::cos(c.theta);
    const ReferenceProjection p = ref.project(x, y);
    EXPECT_NEAR(p.s, s, kCurvedTol) << "seed 20110828, sample " << i;
    EXPECT_NEAR(p.cross_track, d, kCurvedTol) << "sample " << i;
    EXPECT_NEAR(p.curvature, c.kappa, kCurvedTol) << "sample " << i;
    EXPECT_NEAR(geometry::wrapAngle(p.heading - c.theta), 0.0, kCurvedTol) << "sample " << i;
  }
}

TEST(ReferencePath, RejectsDegeneratePolylines) {
  EXPECT_THROW(ReferencePath::polyline({{0, 0}}), std::invalid_argument);
  try {
    ReferencePath::polyline({{0, 0}, {1, 1}, {1, 1}});
    FAIL() << "a repeated point was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("points 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReferencePath::fromPath(geometry::Path()), std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
