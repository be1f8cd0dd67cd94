// The route corridor on small synthetic nets: lanes continue across edges and
// junctions, lanes end (drops, exits) and appear (acceleration lanes), s is
// monotone along the route and every lane's d is continuous; kinked
// polylines are smoothed within their tolerance.
#include "ccpilot/control/corridor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ccpilot::control {
namespace {

constexpr double kLaneWidth = 3.5;  // [m]

// A straight lane from x0 to x1 at y, sampled every `step` metres.
NetLane straightLane(const std::string& id, int index, double x0, double x1, double y, double step = 50.0) {
  NetLane lane{id, index, kLaneWidth, 30.0, {}};
  for (double x = x0; x < x1; x += step) lane.shape.emplace_back(x, y);
  lane.shape.emplace_back(x1, y);
  return lane;
}

// An edge from x0 to x1 with `count` lanes right to left, lane k at y = k·3.5 + y0.
RouteEdge straightEdge(const std::string& id, int count, double x0, double x1, double y0 = 0.0) {
  RouteEdge edge{id, {}, {}};
  for (int k = 0; k < count; ++k)
    edge.lanes.push_back(straightLane(id + "_" + std::to_string(k), k, x0, x1, y0 + k * kLaneWidth));
  return edge;
}

// A junction lane from the end of `from` to the start of `to` (a straight join).
NetLane junctionLane(const std::string& id, const NetLane& from, const NetLane& to) {
  return {id, 0, kLaneWidth, 30.0, {from.shape.back(), to.shape.front()}};
}

void link(RouteEdge& edge, const RouteEdge& next, std::size_t from, std::size_t to, bool with_junction_lane = true) {
  std::vector<NetLane> via;
  if (with_junction_lane)
    via.push_back(junctionLane(":j_" + edge.id + "_" + std::to_string(from), edge.lanes[from], next.lanes[to]));
  edge.links.push_back({from, to, via});
}

TEST(Corridor, LanesContinueAcrossEdgesAndJunctions) {
  // Three edges of two lanes with 10 m junctions between.
  std::vector<RouteEdge> route{straightEdge("a", 2, 0, 500), straightEdge("b", 2, 510, 1000),
                               straightEdge("c", 2, 1010, 1500)};
  for (std::size_t e = 0; e + 1 < route.size(); ++e)
    for (std::size_t k = 0; k < 2; ++k) link(route[e], route[e + 1], k, k);
  const Corridor corridor(route);
  ASSERT_EQ(corridor.lanes().size(), 2u);
  EXPECT_NEAR(corridor.length(), 1500.0, 1.0);
  for (const CorridorLane& lane : corridor.lanes()) {
    EXPECT_TRUE(lane.continues);
    EXPECT_NEAR(lane.s_begin, 0.0, 1e-6);
    EXPECT_NEAR(lane.s_end, corridor.length(), 1e-6);
    // Edge lanes and junction lanes, in driving order.
    ASSERT_EQ(lane.pieces.size(), 5u);
    EXPECT_EQ(lane.pieces[1].edge, "");
    EXPECT_EQ(lane.pieces[2].edge, "b");
    EXPECT_NEAR(lane.pieces[2].begin, 510.0, 0.5);
  }
  const auto right = corridor.laneAt(700.0, corridor.lanes()[0].offsetAt(700.0));
  ASSERT_TRUE(right);
  EXPECT_EQ(corridor.neighbour(*right, 700.0, +1), std::optional<std::size_t>(1 - *right));
  EXPECT_FALSE(corridor.neighbour(*right, 700.0, -1));
  EXPECT_FALSE(corridor.requiredChange(*right, 700.0));
}

TEST(Corridor, SIsMonotoneAndEveryLanesOffsetContinuous) {
  // 3 -> 2 -> 3 lanes, the middle edge's lanes continuing a's and c's left two.
  std::vector<RouteEdge> route{straightEdge("a", 3, 0, 400), straightEdge("b", 2, 400, 800, kLaneWidth),
                               straightEdge("c", 3, 800, 1200)};
  link(route[0], route[1], 1, 0, false);
  link(route[0], route[1], 2, 1, false);
  link(route[1], route[2], 0, 1, false);
  link(route[1], route[2], 1, 2, false);
  const Corridor corridor(route);
  double last_s = -1.0;
  for (double x = 0.0; x <= 1200.0; x += 5.0) {
    const double s = corridor.project({x, 3.5}).s;
    EXPECT_GT(s, last_s) << "x " << x;
    last_s = s;
  }
  for (const CorridorLane& lane : corridor.lanes())
    for (std::size_t i = 1; i < lane.offset_samples_d.size(); ++i)
      EXPECT_LT(std::abs(lane.offset_samples_d[i] - lane.offset_samples_d[i - 1]), 0.05)
          << lane.pieces.front().id << " at s = " << lane.offset_samples_s[i];
}

TEST(Corridor, LaneDropEndsTheRightLaneAndRequiresAChangeLeft) {
  // 3 -> 2 lanes: lane a_0 has no connection onward.
  std::vector<RouteEdge> route{straightEdge("a", 3, 0, 600), straightEdge("b", 2, 600, 1200, kLaneWidth)};
  link(route[0], route[1], 1, 0);
  link(route[0], route[1], 2, 1);
  const Corridor corridor(route);
  ASSERT_EQ(corridor.lanes().size(), 3u);
  const auto dropped = corridor.laneAt(300.0, corridor.project({300.0, 0.0}).lateral);
  ASSERT_TRUE(dropped);
  const CorridorLane& lane = corridor.lanes()[*dropped];
  EXPECT_FALSE(lane.continues);
  EXPECT_NEAR(lane.s_end, 600.0, 1.0);
  EXPECT_NEAR(corridor.remaining(*dropped, 300.0), 300.0, 1.0);
  const auto change = corridor.requiredChange(*dropped, 300.0);
  ASSERT_TRUE(change);
  EXPECT_EQ(change->side, +1);
  EXPECT_EQ(change->count, 1);
  EXPECT_TRUE(corridor.lanes()[change->toward].continues);
  // Past the drop no lane holds the dropped lane's position.
  EXPECT_FALSE(corridor.laneAt(900.0, corridor.project({900.0, 0.0}).lateral));
}

TEST(Corridor, AccelerationLaneFromARampAppearsAndEnds) {
  // The ego's route: a one-lane ramp joining the accelerating lane 0 of a
  // three-lane stretch, which ends at the next edge (two lanes).
  RouteEdge ramp{"ramp", {}, {}};
  ramp.lanes.push_back({"ramp_0", 0, kLaneWidth, 25.0, {{-400, -60}, {-200, -20}, {0, 0}}});
  std::vector<RouteEdge> route{ramp, straightEdge("accel", 3, 0, 300), straightEdge("main", 2, 300, 1500, kLaneWidth)};
  link(route[0], route[1], 0, 0);
  link(route[1], route[2], 1, 0, false);
  link(route[1], route[2], 2, 1, false);
  const Corridor corridor(route);
  const auto ego_lane = corridor.laneAt(corridor.project({-200, -20}).s, corridor.project({-200, -20}).lateral);
  ASSERT_TRUE(ego_lane);
  const CorridorLane& lane = corridor.lanes()[*ego_lane];
  EXPECT_FALSE(lane.continues);
  EXPECT_EQ(lane.pieces.front().id, "ramp_0");
  EXPECT_EQ(lane.pieces.back().id, "accel_0");
  // On the acceleration lane the main carriageway's lanes appear beside it.
  const auto on_accel = corridor.project({150, 0});
  const auto change = corridor.requiredChange(*ego_lane, on_accel.s);
  ASSERT_TRUE(change);
  EXPECT_EQ(change->side, +1);
  // The reference reaches the route's end, continuous through the blend.
  EXPECT_NEAR(corridor.project({1500, kLaneWidth}).s, corridor.length(), 1.0);
}

TEST(Corridor, RouteWithoutAConnectionIsRejectedNamingTheEdges) {
  std::vector<RouteEdge> route{straightEdge("a", 2, 0, 500), straightEdge("b", 2, 500, 1000)};
  try {
    const Corridor corridor(route);
    FAIL() << "no exception";
  } catch (const CorridorError& e) {
    EXPECT_NE(std::string(e.what()).find("no drivable connection from edge 'a' to edge 'b'"), std::string::npos)
        << e.what();
  }
  route[0].lanes[0].shape.resize(1);
  EXPECT_THROW(Corridor({route[0]}), CorridorError);
}

TEST(Corridor, OneLaneRoadIsAValidCorridor) {
  const Corridor corridor({straightEdge("single", 1, 0, 800)});
  ASSERT_EQ(corridor.lanes().size(), 1u);
  EXPECT_FALSE(corridor.neighbour(0, 400.0, +1));
  EXPECT_FALSE(corridor.neighbour(0, 400.0, -1));
  EXPECT_FALSE(corridor.requiredChange(0, 400.0));
}

TEST(CentrelineSmoother, KinkedPolylineSmoothedWithinToleranceAndBoundedSharpness) {
  // An OSM-like motorway: a 800 m radius curve drawn by vertices every
  // 10-50 m, each off the curve by up to 0.2 m (seeded): kinks of 0.5-4 degrees.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> spacing(10.0, 50.0), noise(-0.2, 0.2);
  constexpr double kRadius = 800.0;
  std::vector<Eigen::Vector2d> polyline;
  for (double arc = 0.0; arc < 1500.0; arc += spacing(random)) {
    const double r = kRadius + (polyline.empty() ? 0.0 : noise(random));
    polyline.emplace_back(r * std::sin(arc / kRadius), kRadius - r * std::cos(arc / kRadius));
  }
  const SmoothingOptions options;
  const SmoothedPolyline smooth = smoothPolyline(polyline, options);
  EXPECT_LE(smooth.max_deviation, options.max_tolerance + 1e-9);
  EXPECT_NEAR((smooth.points.front() - polyline.front()).norm(), 0.0, 1e-6);
  EXPECT_NEAR((smooth.points.back() - polyline.back()).norm(), 0.0, 1e-6);
  // The curve through it: curvature near the arc's (a 2 degree kink over
  // 4 m samples would be 0.009 1/m) and sharpness within what 1 m/s^3 of
  // lateral jerk allows at 30 m/s (sigma = j / v^3 = 3.7e-5 1/m^2), away from
  // the ends (which start straight, as the polyline's first segment does).
  const SmoothCurve curve(smooth.points);
  constexpr double kStep = 1.0;  // [m]
  double peak_kappa = 0.0, peak_sigma = 0.0;
  double last = curve.at(100.0).kappa;
  for (double s = 100.0 + kStep; s < curve.length() - 100.0; s += kStep) {
    const double kappa = curve.at(s).kappa;
    peak_kappa = std::max(peak_kappa, std::abs(kappa));
    peak_sigma = std::max(peak_sigma, std::abs(kappa - last) / kStep);
    last = kappa;
  }
  EXPECT_LT(peak_kappa, 1.5 / kRadius);
  EXPECT_LT(peak_sigma, 1.0 / (30.0 * 30.0 * 30.0));
}

TEST(CentrelineSmoother, StraightStaysStraightAndBadInputIsRejected) {
  const SmoothedPolyline line = smoothPolyline({{0, 0}, {100, 0}, {250, 0}});
  for (const auto& p : line.points) EXPECT_NEAR(p.y(), 0.0, 1e-9);
  EXPECT_NEAR(line.points[1].x() - line.points[0].x(), 250.0 / double(line.points.size() - 1), 1e-6);
  EXPECT_THROW(smoothPolyline({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(smoothPolyline({{0, 0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(smoothPolyline({{0, 0}, {NAN, 1}}), std::invalid_argument);
  SmoothingOptions bad;
  bad.tolerance = 0.0;
  EXPECT_THROW(smoothPolyline({{0, 0}, {1, 0}}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
