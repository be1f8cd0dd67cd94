// Replanning from a point of the planner's own plan to the same goal: the
// receding-horizon controllers' premise (dcc-method.md, "the controller" and
// "lane changes at road speed"). Undisturbed, the ego sits exactly on the
// previous plan, so the replan must succeed and be no longer than the rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "ccpilot/geometry/planner.hpp"
#include "path_checks.hpp"

namespace ccpilot::geometry {
namespace {

using testing::pathDefects;

// The replan may beat the rest; it may exceed it only by rounding.
constexpr double kRelativeSlack = 1e-6;
constexpr double kAbsoluteSlack = 1e-9;  // [m]
// planSmoothDcc given the plan's sharpness as its hint keeps it.
constexpr double kSharpnessTolerance = 1e-6;  // relative

const CurvatureBounds kPaperBounds{1.0, 0.1, 1.0};
const ClothoidAlphas kSharpest{1.0, 1.0, 1.0, 1.0};  // what both controllers plan with

// Speed-aware bounds (dcc-method.md) with the comfort limits of
// control::ComfortLimits: a 1 m/s², j 0.5 m/s³, κmech 0.2 1/m, σmin 1e-6 1/m².
CurvatureBounds roadBounds(double speed) {
  CurvatureBounds b;
  b.kappa_max = std::min(0.2, 1.0 / (speed * speed));
  b.sigma_max = 0.5 / (speed * speed * speed);
  b.sigma_min = std::min(1e-6, b.sigma_max);
  return b;
}

enum class Planner { dcc, smooth };

struct Query {
  Configuration start, goal;
  CurvatureBounds bounds;
  ClothoidAlphas alphas;
  double speed = 1.0;  // [m/s], for the control-period steps
};

PlanResult plan(Planner planner, const Query& q, const Configuration& from, double sigma_hint) {
  // The receding-horizon premise is the short ways' (planner.hpp): a loop,
  // planned only where they have no path, is not replanned to its rest.
  return planner == Planner::dcc ? planDcc(from, q.goal, q.bounds, q.alphas, Loops::never)
                                 : planSmoothDcc(from, q.goal, q.bounds, sigma_hint);
}

double firstSharpness(const Path& path) {
  for (const Segment& s : path.segments())
    if (s.sigma != 0.0) return std::abs(s.sigma);
  return 0.0;
}

// What is wrong with the replans from points of `whole` (a plan for q), or "".
std::string replanDefects(Planner planner, const Query& q, const Path& whole) {
  std::ostringstream out;
  const double length = whole.length();
  const double period = 0.1;  // [s], the controllers' control period
  const double sigma = firstSharpness(whole);
  for (double s : {0.05 * length, 0.3 * length, 0.6 * length, 0.9 * length, q.speed * period,
                   2.0 * q.speed * period, 3.0 * q.speed * period}) {
    if (s >= length) continue;
    const Configuration here = whole.at(s);
    const double rest = length - s;
    const PlanResult r = plan(planner, q, here, sigma);
    if (!r.ok()) {
      out << "at s = " << s << " of " << length << ": " << r.message << "; ";
      continue;
    }
    if (r.path.length() > rest * (1.0 + kRelativeSlack) + kAbsoluteSlack)
      out << "at s = " << s << ": " << r.path.length() << " m, the rest is " << rest << " m; ";
    if (const std::string d = pathDefects(r.path, here, q.goal, q.bounds); !d.empty())
      out << "at s = " << s << ": " << d;
    if (planner == Planner::smooth && std::abs(firstSharpness(r.path) - sigma) > kSharpnessTolerance * sigma)
      out << "at s = " << s << ": sharpness " << firstSharpness(r.path) << " instead of " << sigma << "; ";
  }
  return out.str();
}

// Lane centre `offset` to the left of a road of constant curvature k through
// the origin (heading 0), at arc length s along it.
Configuration laneAt(double k, double s, double offset) {
  const Configuration c = advance({0, 0, 0, k}, 0.0, s);
  return {c.x - offset * std::sin(c.theta), c.y + offset * std::cos(c.theta), c.theta, k / (1.0 - k * offset)};
}

enum class Family { paper_lane_change, paper_general, paper_curved_ends, road_straight, road_curved };

Query drawQuery(Family family, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto between = [&](double a, double b) { return a + (b - a) * u(rng); };
  auto side = [&] { return u(rng) < 0.5 ? -1.0 : 1.0; };
  Query q;
  // One α for all four clothoids, half of the time the controllers' α = 1.
  const double alpha = u(rng) < 0.5 ? 1.0 : u(rng);
  q.alphas = {alpha, alpha, alpha, alpha};
  q.bounds = kPaperBounds;
  switch (family) {
    case Family::paper_lane_change:
      q.goal = {between(3, 20), side() * between(0.5, 4), 0, 0};
      break;
    case Family::paper_general:
      q.start = {between(-5, 5), between(-5, 5), between(-kPi, kPi), 0};
      q.goal = {between(-15, 15), between(-15, 15), between(-kPi, kPi), 0};
      break;
    case Family::paper_curved_ends:
      q.start = {0, 0, between(-kPi, kPi), between(-1, 1)};
      q.goal = {between(-15, 15), between(-15, 15), between(-kPi, kPi), between(-1, 1)};
      break;
    case Family::road_straight:
    case Family::road_curved: {
      // A lane change on a straight or curved road at 15–35 m/s, the ego a
      // little off its lane; the end point on the next lane's centre.
      q.speed = between(15, 35);
      q.bounds = roadBounds(q.speed);
      q.alphas = kSharpest;
      const double kappa_max = q.bounds.kappa_max;
      const double road = family == Family::road_curved ? side() * kappa_max * between(0, 0.8) : 0.0;
      q.start = laneAt(road, 0, between(-0.3, 0.3));
      q.start.theta += between(-0.01, 0.01);
      q.start.kappa = std::clamp(road + kappa_max * between(-0.1, 0.1), -kappa_max, kappa_max);
      q.goal = laneAt(road, between(6.5, 12) * q.speed, side() * 3.5);
      q.goal.kappa = std::clamp(q.goal.kappa, -kappa_max, kappa_max);
      break;
    }
  }
  return q;
}

void checkFamily(Family family, Planner planner, unsigned seed, int queries, int min_plans) {
  std::mt19937_64 rng(seed);
  int plans = 0;
  for (int i = 0; i < queries; ++i) {
    const Query q = drawQuery(family, rng);
    const PlanResult whole = plan(planner, q, q.start, 0.0);
    if (!whole.ok()) continue;
    ++plans;
    EXPECT_EQ(replanDefects(planner, q, whole.path), "") << "seed " << seed << " query " << i;
  }
  EXPECT_GE(plans, min_plans);  // the family must exercise the replans
}

constexpr int kQueries = 500;

TEST(Replan, DccFromItsOwnPlanGivesItsRestForPaperLaneChanges) {
  checkFamily(Family::paper_lane_change, Planner::dcc, 9001, kQueries, 450);
}

TEST(Replan, DccFromItsOwnPlanGivesItsRestForGeneralPoses) {
  checkFamily(Family::paper_general, Planner::dcc, 9002, kQueries, 490);
}

TEST(Replan, DccFromItsOwnPlanGivesItsRestForCurvedEnds) {
  checkFamily(Family::paper_curved_ends, Planner::dcc, 9003, kQueries, 490);
}

TEST(Replan, DccFromItsOwnPlanGivesItsRestForRoadLaneChanges) {
  checkFamily(Family::road_straight, Planner::dcc, 9004, kQueries, 490);
  checkFamily(Family::road_curved, Planner::dcc, 9005, kQueries, 490);
}

TEST(Replan, SmoothDccFromItsOwnPlanGivesItsRestAtTheHintedSharpness) {
  checkFamily(Family::road_straight, Planner::smooth, 9006, kQueries, 490);
  checkFamily(Family::road_curved, Planner::smooth, 9007, kQueries, 440);
}

TEST(Replan, PaperScaleStartOnAnEarlierPlanReachesTheTarget) {
  // A point of an earlier plan to (6, 1, π/2, 0), reported as no_solution by
  // an earlier version of the planner.
  const Configuration start{8.0826595604496649, -2.8189598473884856, -1.5720741441571058, -0.046737110447711089};
  const Configuration goal{6, 1, kPi / 2, 0};
  const PlanResult r = planDcc(start, goal, kPaperBounds, kSharpest);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, kPaperBounds), "");
}

TEST(Replan, HighwayTurnAtTheCurvatureAndSharpnessBoundsGivesItsRest) {
  // A plan of SUMO's curved_highway at 22.84 m/s, replanned every 0.1 s for
  // 5 s: a clothoid from the ego's curvature up to κmax at σmax, an arc at
  // κmax, a clothoid down to the lane's 4.3e-10 1/m at the end point. Replans
  // from it found no path (planSmoothDcc) or a 3.5 km loop (planDcc): the
  // rest has no lines and its second turn vanishes.
  const double sigma = 4.1862673046317856e-05, kappa = 0.0019138356242123136;
  const Configuration start{896.8693057759801, 542.064545960824, 1.4387519663862312, 0.0003313972649462958};
  const Path whole(start, {{37.80070034025707, start.kappa, sigma}, {23.963010135355397, kappa, 0.0},
                           {45.71698489348256, kappa, -sigma}});
  Query q;
  q.start = start;
  q.goal = whole.end();
  q.bounds = {kappa, 1e-6, sigma};
  q.alphas = kSharpest;
  q.speed = 22.84;
  for (Planner planner : {Planner::dcc, Planner::smooth}) {
    EXPECT_EQ(replanDefects(planner, q, whole), "");
    for (double s = 0.0; s < whole.length(); s += q.speed * 0.1) {
      // Also with κmax raised to admit the ego's curvature, as
      // HighwayController::boundsFor does: 1e-9 above the arc while on it.
      const Configuration here = whole.at(s);
      Query raised = q;
      raised.bounds.kappa_max = std::max(kappa, std::abs(here.kappa) * (1.0 + 1e-9));
      for (const Query& query : {q, raised}) {
        const PlanResult r = plan(planner, query, here, sigma);
        ASSERT_TRUE(r.ok()) << "at s = " << s << ": " << r.message;
        EXPECT_LE(r.path.length(), (whole.length() - s) * (1.0 + kRelativeSlack) + kAbsoluteSlack) << s;
        EXPECT_EQ(pathDefects(r.path, here, query.goal, query.bounds), "") << s;
      }
    }
  }
}

}  // namespace
}  // namespace ccpilot::geometry
