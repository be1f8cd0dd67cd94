#include "ccpilot/control/path_controllers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ccpilot/control/paper_experiments.hpp"

namespace ccpilot::control {
namespace {

using geometry::Configuration;
using geometry::kPi;

constexpr double kContinuityTol = 1e-9;     // [1/m], the slack on σmax·v·T
constexpr double kBoundsRelTol = 1e-12;     // planner bounds hold up to rounding
constexpr double kConvergedCrossTrack = 0.05;  // [m], the convergence test

// The paper's square (fig. 7), as the experiments drive it.
ReferencePath squareTwoLaps() { return ReferencePath::polyline(paperSquareTwoLaps()); }

// The line case: the x-axis toward +x from (0, 5, −135°).
ReferencePath lineReference() { return ReferencePath::polyline({{-20, 0}, {100, 0}}); }
const Configuration kLineStart{0, 5, -135.0 * kPi / 180.0, 0};

// κ continuous (exactly at every period boundary, and by at most σmax·v·T
// between consecutive period starts), every clothoid within [σmin, σmax], |κ| ≤ κmax.
void expectContinuousWithinBounds(const ClosedLoopRun& run, const ControllerSettings& s) {
  const double max_step = s.bounds.sigma_max * s.speed_mps * s.period_s + kContinuityTol;
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    const ExecutedStep& step = run.steps[i];
    ASSERT_LE(step.kappa_jump(), kContinuityTol) << "jump at t = " << step.t_s;
    if (i > 0) {
      ASSERT_LE(std::abs(step.driven.start().kappa - run.steps[i - 1].driven.start().kappa), max_step)
          << "t = " << step.t_s;
    }
    for (const geometry::Segment& seg : step.driven.segments()) {
      ASSERT_LE(std::abs(seg.kappa), s.bounds.kappa_max * (1 + kBoundsRelTol)) << "t = " << step.t_s;
      ASSERT_LE(std::abs(seg.kappa + seg.sigma * seg.length), s.bounds.kappa_max * (1 + kBoundsRelTol));
      if (seg.sigma == 0.0) continue;
      ASSERT_GE(std::abs(seg.sigma), s.bounds.sigma_min * (1 - kBoundsRelTol)) << "t = " << step.t_s;
      ASSERT_LE(std::abs(seg.sigma), s.bounds.sigma_max * (1 + kBoundsRelTol)) << "t = " << step.t_s;
    }
  }
}

TEST(DccController, CurvatureIsContinuousAndWithinBoundsOnTheSquare) {
  const ControllerSettings s = paperSettings(ControllerKind::dcc, 1.0, 1.5);
  const ClosedLoopRun run = runClosedLoop(squareTwoLaps(), {0, 0, 0, 0}, s, 500.0);
  ASSERT_TRUE(run.reached_end);
  expectContinuousWithinBounds(run, s);
}

TEST(DccController, CurvatureIsContinuousOnTheLineAtEverySharpness) {
  for (double sigma_max : {0.25, 0.5, 1.0}) {
    ControllerSettings s = paperSettings(ControllerKind::dcc, 1.0, 10.0);
    s.bounds.sigma_max = sigma_max;
    const ClosedLoopRun run = runClosedLoop(lineReference(), kLineStart, s, 400.0);
    SCOPED_TRACE("sigma_max " + std::to_string(sigma_max));
    expectContinuousWithinBounds(run, s);
  }
}

TEST(DccController, LineRunConverges) {
  const ClosedLoopRun run =
      runClosedLoop(lineReference(), kLineStart, paperSettings(ControllerKind::dcc, 1.0, 10.0), 400.0);
  ASSERT_TRUE(run.reached_end);
  EXPECT_LT(std::abs(run.final_nearest.cross_track), kConvergedCrossTrack);
  EXPECT_LT(std::abs(run.final_state.theta), 0.01);
}

TEST(DccController, SquareRunConverges) {
  const ClosedLoopRun run =
      runClosedLoop(squareTwoLaps(), {0, 0, 0, 0}, paperSettings(ControllerKind::dcc, 1.0, 1.5), 500.0);
  ASSERT_TRUE(run.reached_end);
  EXPECT_LT(std::abs(run.final_nearest.cross_track), kConvergedCrossTrack);
}

TEST(PurePursuit, CurvatureJumpsAndRunsConverge) {
  const ControllerSettings s = paperSettings(ControllerKind::pure_pursuit, 1.0, 1.5);
  const ClosedLoopRun square = runClosedLoop(squareTwoLaps(), {0, 0, 0, 0}, s, 500.0);
  ASSERT_TRUE(square.reached_end);
  double largest_jump = 0.0;
  for (const ExecutedStep& step : square.steps) {
    largest_jump = std::max(largest_jump, step.kappa_jump());
    EXPECT_EQ(step.source, CommandSource::pure_pursuit);
    ASSERT_EQ(step.driven.segments().size(), 1u);  // one arc per period, no sharpness
    EXPECT_EQ(step.driven.segments().front().sigma, 0.0);
  }
  // Far above what any sharpness bound would allow in one period (σmax·v·T = 0.1 1/m).
  EXPECT_GT(largest_jump, 0.2);
  EXPECT_LT(std::abs(square.final_nearest.cross_track), kConvergedCrossTrack);
  const ClosedLoopRun line =
      runClosedLoop(lineReference(), kLineStart, paperSettings(ControllerKind::pure_pursuit, 1.0, 10.0), 400.0);
  ASSERT_TRUE(line.reached_end);
  EXPECT_LT(std::abs(line.final_nearest.cross_track), kConvergedCrossTrack);
}

TEST(PurePursuit, CurvatureIsTwoSinAlphaOverDistanceClipped) {
  const ReferencePath line = ReferencePath::polyline({{0, 0}, {100, 0}});
  const ControllerSettings s = paperSettings(ControllerKind::pure_pursuit, 1.0, 4.0);
  // From (0, 1) heading +x the target is (4, 0): α = atan2(−1, 4), d = √17.
  const Command c = purePursuitCommand({0, 1, 0, 0.3}, line, 0.0, s);
  const double expected = 2.0 * std::sin(std::atan2(-1.0, 4.0)) / std::sqrt(17.0);
  EXPECT_NEAR(c.path.start().kappa, expected, 1e-15);
  EXPECT_NEAR(c.path.length(), s.speed_mps * s.period_s, 1e-15);
  // A target behind and to the left: the law asks for more than κmax and is clipped.
  const Command clipped =
      purePursuitCommand({0.5, -0.5, kPi, 0.0}, line, 0.0, paperSettings(ControllerKind::pure_pursuit, 1.0, 0.1));
  EXPECT_EQ(std::abs(clipped.path.start().kappa), s.bounds.kappa_max);
}

TEST(DccController, PlansToTheLookaheadTargetFromTheVehicle) {
  const ReferencePath line = ReferencePath::polyline({{0, 0}, {100, 0}});
  const Configuration q{2.0, 1.0, -0.2, 0.05};
  const Command c = dccCommand(q, line, 2.0, paperSettings(ControllerKind::dcc, 1.0, 5.0));
  ASSERT_EQ(c.source, CommandSource::planned) << c.note;
  EXPECT_EQ(c.path.start().x, q.x);
  EXPECT_EQ(c.path.start().kappa, q.kappa);
  const Configuration end = c.path.end();
  EXPECT_NEAR(end.x, 7.0, 1e-8);  // reference at s + LA, with its heading and curvature
  EXPECT_NEAR(end.y, 0.0, 1e-8);
  EXPECT_NEAR(end.theta, 0.0, 1e-8);
  EXPECT_NEAR(end.kappa, 0.0, 1e-9);
}

TEST(DccController, FallsBackWithoutACurvatureJumpWhenThereIsNoPath) {
  // A reference running the other way: the targets at LA and 2·LA lie on the
  // vehicle's own line, facing it. No DCC turning the short way reaches such a
  // target (checked first, so that this test says so if it ever does); a loop
  // would, which the controller leaves to its fallbacks (path_controllers.cpp).
  const ReferencePath line = ReferencePath::polyline({{20, 0}, {-20, 0}});
  const ControllerSettings s = paperSettings(ControllerKind::dcc, 1.0, 5.0);
  const Configuration q{10.0, 0.0, 0.0, 0.0};
  for (double distance : {5.0, 10.0}) {
    const Configuration target = lookaheadTarget(line, 10.0, distance, s.bounds.kappa_max);
    ASSERT_EQ(geometry::planDcc(q, target, s.bounds, s.alphas, geometry::Loops::never).status,
              geometry::PlanStatus::no_solution)
        << distance;
    ASSERT_TRUE(geometry::planDcc(q, target, s.bounds, s.alphas).ok()) << distance;
  }
  const Command unwound = dccCommand(q, line, 10.0, s);
  EXPECT_EQ(unwound.source, CommandSource::unwind);
  EXPECT_NE(unwound.note.find("no DCC path to the target at 5 m"), std::string::npos) << unwound.note;
  EXPECT_NE(unwound.note.find("at 10 m"), std::string::npos) << unwound.note;
  EXPECT_EQ(unwound.path.start().kappa, q.kappa);
  // With a plan left over from the last period, its rest is driven instead.
  const geometry::Path rest(q, {{3.0, 0.0, 0.5}});
  const Command kept = dccCommand(q, line, 10.0, s, rest);
  EXPECT_EQ(kept.source, CommandSource::previous_plan);
  EXPECT_EQ(kept.path.segments().size(), 1u);
  EXPECT_EQ(kept.path.segments().front().sigma, 0.5);
}

TEST(DccController, UnwindsCurvatureAtSigmaMaxThenGoesStraight) {
  const ControllerSettings s = paperSettings(ControllerKind::dcc, 2.0, 5.0);  // v·T = 0.2 m
  const geometry::Path partial = unwindPath({0, 0, 0, 0.5}, s);  // 0.2 m is not enough to reach 0
  ASSERT_EQ(partial.segments().size(), 1u);
  EXPECT_NEAR(partial.end().kappa, 0.5 - s.bounds.sigma_max * 0.2, 1e-15);
  const geometry::Path full = unwindPath({0, 0, 0, -0.05}, s);  // reaches 0 after 0.05 m
  ASSERT_EQ(full.segments().size(), 2u);
  EXPECT_EQ(full.segments()[0].sigma, s.bounds.sigma_max);
  EXPECT_NEAR(full.segments()[0].length, 0.05, 1e-15);
  EXPECT_NEAR(full.length(), 0.2, 1e-15);
  EXPECT_NEAR(full.end().kappa, 0.0, 1e-15);
}

TEST(ControllerSettings, RejectsBadValuesNamingTheField) {
  ControllerSettings s = paperSettings(ControllerKind::dcc, 1.0, 1.5);
  s.lookahead_m = 0.0;
  try {
    validate(s);
    FAIL() << "LA = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead_m"), std::string::npos) << e.what();
  }
  s = paperSettings(ControllerKind::dcc, -1.0, 1.5);
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = paperSettings(ControllerKind::dcc, 1.0, 1.5);
  s.bounds.sigma_max = 0.05;  // below σmin
  EXPECT_THROW(runClosedLoop(squareTwoLaps(), {0, 0, 0, 0}, s, 10.0), std::invalid_argument);
  EXPECT_EQ(controllerKindFromString("pp"), ControllerKind::pure_pursuit);
  EXPECT_EQ(controllerKindFromString("mpc"), std::nullopt);
}

TEST(LoopFree, ANetTurnOfAFullLoopTheOtherWayIsALoop) {
  // The same end heading, +90° reached by a left quarter circle or by −270° to the right.
  const geometry::Path left({0, 0, 0, 1}, {{kPi / 2, 1.0, 0.0}});
  const geometry::Path loop({0, 0, 0, -1}, {{3 * kPi / 2, -1.0, 0.0}});
  EXPECT_NEAR(geometry::wrapAngle(loop.end().theta), geometry::wrapAngle(left.end().theta), 1e-12);
  EXPECT_TRUE(isLoopFree(left));
  EXPECT_FALSE(isLoopFree(loop));
  // An S-curve (out and back to the same heading) does not loop.
  EXPECT_TRUE(isLoopFree(geometry::Path({0, 0, 0, 0}, {{1.0, 0.0, 1.0}, {2.0, 1.0, -1.0}, {1.0, -1.0, 1.0}})));
}

TEST(LoopFree, TargetChoiceNamesRoundTrip) {
  for (DccTarget t : {DccTarget::shortest, DccTarget::loop_free})
    EXPECT_EQ(dccTargetFromString(toString(t)), t);
  EXPECT_EQ(dccTargetFromString("least-turning"), std::nullopt);
}

// 1 m before the square's first corner, LA = 1.5 m < 2D = 3.07 m: the shortest
// DCC to s + LA loops outside; the loop-free choice moves the target on until it does not.
TEST(LoopFree, MovesTheTargetOnUntilTheDccDoesNotLoop) {
  ControllerSettings s = paperSettings(ControllerKind::dcc, 1.0, 1.5);
  const ReferencePath square = squareTwoLaps();
  const Configuration q{5, 0, 0, 0};
  const Command shortest = dccCommand(q, square, 5.0, s);
  ASSERT_EQ(shortest.source, CommandSource::planned);
  EXPECT_FALSE(isLoopFree(shortest.path));
  EXPECT_EQ(shortest.target_distance_m, 1.5);
  s.target = DccTarget::loop_free;
  const Command stretched = dccCommand(q, square, 5.0, s);
  ASSERT_EQ(stretched.source, CommandSource::planned);
  EXPECT_TRUE(isLoopFree(stretched.path));
  EXPECT_GT(stretched.target_distance_m, 1.5);
  EXPECT_LE(stretched.target_distance_m, 1.5 + kMaxStretch);
  // It ends on the reference at the distance it reports, with the reference's heading there.
  const Configuration target = lookaheadTarget(square, 5.0, stretched.target_distance_m, s.bounds.kappa_max);
  EXPECT_NEAR(stretched.path.end().x, target.x, 1e-6);
  EXPECT_NEAR(stretched.path.end().y, target.y, 1e-6);
  // Where the shortest path is already loop-free, both choices drive it.
  const Configuration on_edge{1, 0, 0, 0};
  const Command plain = dccCommand(on_edge, square, 1.0, s);
  EXPECT_EQ(plain.target_distance_m, 1.5);
}

TEST(LoopFree, SquareRunStaysContinuousAndLoopsNoMore) {
  ControllerSettings s = paperSettings(ControllerKind::dcc, 1.0, 1.5);
  s.target = DccTarget::loop_free;
  const ClosedLoopRun run = runClosedLoop(squareTwoLaps(), {0, 0, 0, 0}, s, 500.0);
  ASSERT_TRUE(run.reached_end);
  expectContinuousWithinBounds(run, s);
  double overshoot = 0.0;
  std::size_t stretched = 0;
  for (const ExecutedStep& step : run.steps) {
    overshoot = std::max(overshoot, -step.nearest.cross_track);
    stretched += step.target_distance_m > s.lookahead_m;
  }
  EXPECT_GT(stretched, 0u);
  // The shortest DCC's loops take it 3.28 m outside (REPORT.md); without them it stays within decimetres.
  EXPECT_LT(overshoot, 0.5);
}

}  // namespace
}  // namespace ccpilot::control
