// The controller on small synthetic corridors, closed loop (its own
// kinematics, scripted traffic): the junction rules a vehicle placed by
// moveToXY must keep itself.
#include "ccpilot/control/highway_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace ccpilot::control {
namespace {

NetLane straight(const std::string& id, double x0, double x1) {
  NetLane lane{id, 0, 3.5, 30.0, {}};
  for (double x = x0; x < x1; x += 50.0) lane.shape.emplace_back(x, 0.0);
  lane.shape.emplace_back(x1, 0.0);
  return lane;
}

// One lane: edge a (0-300 m), a 20 m junction, edge b (320-800 m).
std::shared_ptr<const Corridor> junctionCorridor(bool priority = true) {
  RouteEdge a{"a", {straight("a_0", 0, 300)}, {}}, b{"b", {straight("b_0", 320, 800)}, {}};
  a.links.push_back({0, 0, {NetLane{":j_0_0", 0, 3.5, 30.0, {{300.0, 0.0}, {320.0, 0.0}}}}, priority});
  return std::make_shared<const Corridor>(std::vector<RouteEdge>{a, b});
}

// Drives from x = 100 m at 15 m/s for 40 s behind a vehicle standing with its
// front at `leader_front`; returns where the ego's front stops.
double stoppedAt(double leader_front) {
  HighwayController controller(junctionCorridor(), HighwayParams{}, {});
  controller.reset({100.0, 0.0, 0.0, 0.0}, 15.0);
  const std::vector<TrafficVehicle> traffic{{"queue", leader_front, 0.0, 0.0, 5.0, 1.8}};
  for (double t = 0; t < 40.0; t += 0.1) controller.step(t, 0.1, traffic);
  EXPECT_LT(controller.speed(), 0.05);
  return controller.position().s;
}

TEST(CorridorJunctions, InternalLanesBecomeAJunctionInReferenceCoordinates) {
  const auto corridor = junctionCorridor(false);
  ASSERT_EQ(corridor->lanes().size(), 1u);
  const auto& junctions = corridor->lanes()[0].junctions;
  ASSERT_EQ(junctions.size(), 1u);
  EXPECT_EQ(junctions[0].via, ":j_0_0");
  EXPECT_NEAR(junctions[0].entry_s, 300.0, 0.5);
  EXPECT_NEAR(junctions[0].exit_s, 320.0, 0.5);
  EXPECT_FALSE(junctions[0].priority);
  EXPECT_EQ(corridor->lanes()[0].nextJunction(299.0), &junctions[0]);
  EXPECT_EQ(corridor->lanes()[0].nextJunction(301.0), nullptr);
}

TEST(JunctionRules, AQueueJustPastTheExitHoldsTheEgoBeforeTheJunction) {
  // The last vehicle's back 1 m past the exit: no room for the ego after it.
  const double s = stoppedAt(326.0);
  EXPECT_LE(s, 300.0);
  EXPECT_GT(s, 290.0);
}

TEST(JunctionRules, WithRoomPastTheExitTheEgoCrossesAndQueues) {
  // The back 15 m past the exit: the ego fits after the junction and follows.
  const double s = stoppedAt(340.0);
  EXPECT_GT(s, 325.0);
  EXPECT_LT(s, 335.0);
}

TEST(LaneKeeping, BackOntoTheLaneFromABarelyBegunChangeStaysWithinTheJerkBound) {
  // Where a change called off at 0.16 m left a car in a 17 km fleet: heading
  // 0.0107 rad off the lane, turning away at κ 4.9e-4 1/m, 31.3 m/s. The way
  // back at σmax(v) is longer than the usual lane-keeping targets; it must
  // still be taken within j_max (it was at 1.5 σmax: 0.77 m/s³ in SUMO's fcd).
  RouteEdge road{"road", {straight("road_0", 0, 3000)}, {}};
  road.lanes[0].speed_limit = 33.3;
  HighwayController controller(std::make_shared<const Corridor>(std::vector<RouteEdge>{road}), HighwayParams{}, {});
  controller.reset({500.0, 0.16, 0.0107, 4.9e-4}, 31.3);
  double peak_jerk = 0.0;
  for (double t = 0; t < 20.0; t += 0.1) {
    const ControlStep step = controller.step(t, 0.1, {});
    peak_jerk = std::max(peak_jerk, std::pow(step.speed, 3) * std::abs(step.sigma));
  }
  EXPECT_LE(peak_jerk, HighwayParams{}.comfort.lateral_jerk_max * 1.001);
  EXPECT_LT(std::abs(controller.position().lateral), 0.01);  // back on the centre
}

// Two 3.5 m lanes of a straight 4 km road, lane 0 at y = 0, lane 1 at y = 3.5.
std::shared_ptr<const Corridor> twoLaneRoad() {
  RouteEdge road{"road", {straight("road_0", 0, 4000), straight("road_1", 0, 4000)}, {}};
  road.lanes[1].sumo_index = 1;
  for (auto& p : road.lanes[1].shape) p.y() = 3.5;
  for (auto& lane : road.lanes) lane.speed_limit = 33.3;
  return std::make_shared<const Corridor>(std::vector<RouteEdge>{road});
}

TEST(LaneChanges, ACarThatCutsIntoTheTargetLaneGetsTheChangeCalledOff) {
  // The ego begins to overtake into an empty lane 1; 1 s later a car appears
  // there beside it (joining from nowhere the start could see): it goes back.
  HighwayController controller(twoLaneRoad(), HighwayParams{}, {});
  controller.reset({100.0, 0.0, 0.0, 0.0}, 30.0);
  double begun = -1.0;
  for (double t = 0; t < 20.0; t += 0.1) {
    std::vector<TrafficVehicle> traffic{{"truck", 190.0 + 22.0 * t, 0.0, 22.0, 12.0, 2.5}};
    if (begun >= 0 && t > begun + 1.0) {
      const double s = controller.position().s;
      traffic.push_back({"cut_in", s + 6.0, 3.5, 30.0, 4.6, 1.8});
    }
    const ControlStep step = controller.step(t, 0.1, traffic);
    if (begun < 0 && step.manoeuvre == "change_left") begun = t;
  }
  ASSERT_GE(begun, 0.0) << "never began to overtake";
  EXPECT_EQ(controller.counts().lane_changes_aborted, 1);
  EXPECT_EQ(controller.counts().lane_changes_completed, 0);
  EXPECT_LT(std::abs(controller.position().lateral), 0.05);  // back on lane 0's centre
}

}  // namespace
}  // namespace ccpilot::control
