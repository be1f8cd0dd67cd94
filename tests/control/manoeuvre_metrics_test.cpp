#include "ccpilot/control/manoeuvre_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace ccpilot::control {
namespace {

constexpr double kStep = 0.1;        // [s]
constexpr double kLaneWidth = 3.5;   // [m]
constexpr double kTimeTol = 1e-9;    // [s], times are sample times
constexpr double kLengthTol = 1e-9;  // [m]
const std::vector<RoadLane> kThreeLanes{{0.0, kLaneWidth}, {kLaneWidth, kLaneWidth}, {2 * kLaneWidth, kLaneWidth}};

std::vector<double> times(double duration) {
  std::vector<double> t;
  for (int i = 0; i <= std::lround(duration / kStep); ++i) t.push_back(i * kStep);
  return t;
}

std::vector<double> sampled(const std::vector<double>& t, const std::function<double(double)>& f) {
  std::vector<double> values;
  for (double ti : t) values.push_back(f(ti));
  return values;
}

/// Smooth move by `d` over [t0, t0 + T] (cosine blend), constant elsewhere.
double blend(double t, double t0, double T, double d) {
  if (t <= t0) return 0.0;
  if (t >= t0 + T) return d;
  return 0.5 * d * (1.0 - std::cos(std::numbers::pi * (t - t0) / T));
}

TEST(LaneChangeDetection, SmoothChangeRunsFromLeavingOneCentreToReachingTheNext) {
  constexpr double kStart = 2.0, kDuration = 6.0;
  const auto t = times(12.0);
  const auto offset = sampled(t, [&](double ti) { return blend(ti, kStart, kDuration, kLaneWidth); });
  const std::vector<double> jerk(t.size(), 0.0);
  const auto changes = detectLaneChanges(t, offset, jerk, kThreeLanes);
  ASSERT_EQ(changes.size(), 1u);
  const LaneChange& c = changes.front();
  // The last sample within 0.05 m of lane 0 and the first within 0.05 m of lane 1,
  // found by hand from the blend: 0.5·3.5·(1 − cos(π u/6)) ≤ 0.05 ⇔ u ≤ 0.4577 s.
  EXPECT_NEAR(c.start_t, 2.4, kTimeTol);
  EXPECT_NEAR(c.end_t, 7.6, kTimeTol);
  EXPECT_NEAR(c.duration_s, 5.2, kTimeTol);
  EXPECT_EQ(c.from_lane, 0u);
  EXPECT_EQ(c.to_lane, 1u);
  EXPECT_NEAR(c.lateral_m, offset[76] - offset[24], kLengthTol);
  // The floor is for the whole motion, rest to rest: the blend's 6 s.
  EXPECT_NEAR(c.motion_s, kDuration, kTimeTol);
  EXPECT_NEAR(c.jerk_floor, 32.0 * kLaneWidth / std::pow(kDuration, 3), 1e-12);
}

TEST(LaneChangeDetection, OneStepJumpIsAChangeOfOneStep) {
  // SUMO's instantaneous LC2013: lane 1's centre at one step, lane 2's at the next.
  const auto t = times(4.0);
  const auto offset = sampled(t, [](double ti) { return ti < 2.05 ? kLaneWidth : 2 * kLaneWidth; });
  std::vector<double> jerk(t.size(), 0.0);
  jerk[21] = 1750.0;  // where the stencil puts the spike
  jerk[25] = 9999.0;  // outside the change: not attributed to it
  const auto changes = detectLaneChanges(t, offset, jerk, kThreeLanes);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_NEAR(changes[0].start_t, 2.0, kTimeTol);
  EXPECT_NEAR(changes[0].end_t, 2.1, kTimeTol);
  EXPECT_NEAR(changes[0].duration_s, kStep, kTimeTol);
  EXPECT_NEAR(changes[0].lateral_m, kLaneWidth, kLengthTol);
  EXPECT_EQ(changes[0].from_lane, 1u);
  EXPECT_EQ(changes[0].to_lane, 2u);
  EXPECT_EQ(changes[0].peak_abs_jerk, 1750.0);
  EXPECT_NEAR(changes[0].motion_s, kStep, kTimeTol);
  EXPECT_NEAR(changes[0].jerk_floor, 32.0 * kLaneWidth / std::pow(kStep, 3), 1e-6);
}

TEST(LaneChangeDetection, LeftThenRightGivesTwoChangesOfOppositeSign) {
  const auto t = times(20.0);
  const auto offset = sampled(t, [](double ti) { return blend(ti, 1.0, 5.0, kLaneWidth) - blend(ti, 10.0, 5.0, kLaneWidth); });
  const auto changes = detectLaneChanges(t, offset, std::vector<double>(t.size(), 0.0), kThreeLanes);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_GT(changes[0].lateral_m, 0.0);
  EXPECT_LT(changes[1].lateral_m, 0.0);
  EXPECT_EQ(changes[1].from_lane, 1u);
  EXPECT_EQ(changes[1].to_lane, 0u);
  EXPECT_LT(changes[0].end_t, changes[1].start_t);
}

TEST(LaneChangeDetection, WobbleAbortAndUnfinishedDepartureAreNotChanges) {
  const auto t = times(20.0);
  // Half-way out and back (an abort), then a departure that never settles.
  const auto offset = sampled(t, [](double ti) {
    return blend(ti, 1.0, 3.0, 1.5) - blend(ti, 4.0, 3.0, 1.5) + blend(ti, 12.0, 20.0, kLaneWidth);
  });
  EXPECT_TRUE(detectLaneChanges(t, offset, std::vector<double>(t.size(), 0.0), kThreeLanes).empty());
}

TEST(LaneChangeDetection, RejectsMismatchedSeriesAndNoLanes) {
  const auto t = times(1.0);
  const std::vector<double> offset(t.size(), 0.0), short_jerk(t.size() - 1, 0.0);
  EXPECT_THROW(detectLaneChanges(t, offset, short_jerk, kThreeLanes), std::invalid_argument);
  EXPECT_THROW(detectLaneChanges(t, offset, offset, {}), std::invalid_argument);
  EXPECT_THROW(detectLaneChanges(t, offset, offset, kThreeLanes, {-1.0}), std::invalid_argument);
}

TEST(LaneOf, HalfAWidthAroundEachCentre) {
  EXPECT_EQ(laneOf(0.0, kThreeLanes), 0u);
  EXPECT_EQ(laneOf(1.7, kThreeLanes), 0u);
  EXPECT_EQ(laneOf(1.8, kThreeLanes), 1u);
  EXPECT_EQ(laneOf(7.0 + 1.7, kThreeLanes), 2u);
  EXPECT_FALSE(laneOf(7.0 + 1.8, kThreeLanes));
  EXPECT_FALSE(laneOf(-1.8, kThreeLanes));
}

RoadTrack track(const std::vector<double>& t, const std::function<double(double)>& s,
                const std::function<double(double)>& d, const std::function<double(double)>& speed,
                double length = 5.0) {
  return {t, sampled(t, s), sampled(t, d), sampled(t, speed), length, 1.8};
}

// A 30 m/s ego 60 m behind a 20 m/s, 12 m truck on lane 0: out to lane 1 at
// 2–7 s, back at `return_start` + 5 s.
struct OvertakeCase {
  std::vector<double> t = times(30.0);
  RoadTrack truck = track(t, [](double ti) { return 60.0 + 20.0 * ti; }, [](double) { return 0.0; },
                          [](double) { return 20.0; }, 12.0);
  RoadTrack ego(double return_start, double ego_speed = 30.0) const {
    return track(t, [=](double ti) { return ego_speed * ti; },
                 [=](double ti) { return blend(ti, 2.0, 5.0, kLaneWidth) - blend(ti, return_start, 5.0, kLaneWidth); },
                 [=](double) { return ego_speed; });
  }
  std::vector<LaneChange> changes(const RoadTrack& e) const {
    return detectLaneChanges(e.t, e.d, std::vector<double>(e.t.size(), 0.0), kThreeLanes);
  }
};

TEST(OvertakeDetection, OutPastAndBackInAheadIsOneOvertake) {
  const OvertakeCase c;
  // Back in at 12–17 s: the ego's rear (≈ 490 m) is far ahead of the truck's front (≈ 390 m).
  const RoadTrack ego = c.ego(12.0);
  const auto changes = c.changes(ego);
  ASSERT_EQ(changes.size(), 2u);
  // A car on lane 2 and one far behind on lane 0 are not overtaken.
  const std::map<std::string, RoadTrack> others{
      {"truck", c.truck},
      {"left_lane_car", track(c.t, [](double ti) { return 100.0 + 20.0 * ti; }, [](double) { return 7.0; }, [](double) { return 20.0; })},
      {"follower", track(c.t, [](double ti) { return -100.0 + 20.0 * ti; }, [](double) { return 0.0; }, [](double) { return 20.0; })}};
  const auto overtakes = detectOvertakes(ego, changes, others, kThreeLanes);
  ASSERT_EQ(overtakes.size(), 1u);
  EXPECT_EQ(overtakes[0].vehicles, std::vector<std::string>{"truck"});
  EXPECT_NEAR(overtakes[0].start_t, changes[0].start_t, kTimeTol);
  EXPECT_NEAR(overtakes[0].end_t, changes[1].end_t, kTimeTol);
  EXPECT_NEAR(overtakes[0].duration_s(), changes[1].end_t - changes[0].start_t, kTimeTol);
}

TEST(OvertakeDetection, ReturningBehindTheVehicleIsNoOvertake) {
  const OvertakeCase c;
  // At 22 m/s, back in at 4–9 s: the ego's front (≈ 185 m) is still behind the truck's front (≈ 228 m).
  const RoadTrack ego = c.ego(4.0, 22.0);
  const auto overtakes = detectOvertakes(ego, c.changes(ego), {{"truck", c.truck}}, kThreeLanes);
  EXPECT_TRUE(overtakes.empty());
}

TEST(OvertakeDetection, NoReturnIsNoOvertake) {
  const OvertakeCase c;
  const RoadTrack ego = c.ego(1000.0);  // stays on lane 1
  EXPECT_TRUE(detectOvertakes(ego, c.changes(ego), {{"truck", c.truck}}, kThreeLanes).empty());
}

TEST(NearestApproach, GapAndTimeToCollisionToVehiclesInThePathOnly) {
  const auto t = times(3.0);
  // Ego 30 m/s from 0; leader (5 m) from 60 m at 20 m/s: gap 55 − 10 t, closing 10 m/s,
  // smallest at 3 s: 25 m, TTC 2.5 s. A car on the next lane, 20 m ahead, is not in the path.
  const RoadTrack ego = track(t, [](double ti) { return 30.0 * ti; }, [](double) { return 0.0; }, [](double) { return 30.0; });
  const std::map<std::string, RoadTrack> others{
      {"leader", track(t, [](double ti) { return 60.0 + 20.0 * ti; }, [](double) { return 0.2; }, [](double) { return 20.0; })},
      {"neighbour", track(t, [](double ti) { return 20.0 + 20.0 * ti; }, [](double) { return kLaneWidth; }, [](double) { return 20.0; })}};
  const NearestApproach near = nearestApproach(ego, others);
  ASSERT_TRUE(near.min_gap_m && near.min_ttc_s);
  EXPECT_NEAR(*near.min_gap_m, 25.0, 1e-9);
  EXPECT_NEAR(*near.min_ttc_s, 2.5, 1e-9);
  const NearestApproach alone = nearestApproach(ego, {{"neighbour", others.at("neighbour")}});
  EXPECT_FALSE(alone.min_gap_m);
  EXPECT_FALSE(alone.min_ttc_s);
}

TEST(NearestApproach, ClosingFollowerCountsAndOverlapIsZeroTtc) {
  const auto t = times(2.0);
  const RoadTrack ego = track(t, [](double ti) { return 20.0 * ti; }, [](double) { return 0.0; }, [](double) { return 20.0; });
  // Follower's front 40 m behind the ego's front: gap 35 m − 10 t, closing at 10 m/s.
  const RoadTrack follower = track(t, [](double ti) { return -40.0 + 30.0 * ti; }, [](double) { return 0.0; }, [](double) { return 30.0; });
  const NearestApproach near = nearestApproach(ego, {{"follower", follower}});
  ASSERT_TRUE(near.min_gap_m && near.min_ttc_s);
  EXPECT_NEAR(*near.min_gap_m, 15.0, 1e-9);
  EXPECT_NEAR(*near.min_ttc_s, 1.5, 1e-9);
  const RoadTrack overlapping = track(t, [](double ti) { return 2.0 + 20.0 * ti; }, [](double) { return 0.5; }, [](double) { return 20.0; });
  const NearestApproach hit = nearestApproach(ego, {{"overlapping", overlapping}});
  EXPECT_NEAR(*hit.min_gap_m, -3.0, 1e-9);
  EXPECT_EQ(*hit.min_ttc_s, 0.0);
}

}  // namespace
}  // namespace ccpilot::control
