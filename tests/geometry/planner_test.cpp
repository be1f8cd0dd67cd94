#include "ccpilot/geometry/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <thread>

#include "path_checks.hpp"

namespace ccpilot::geometry {
namespace {

using testing::pathDefects;

const CurvatureBounds kPaperBounds{1.0, 0.1, 1.0};

TEST(Scc, SymmetricQuarterTurn) {
  const Configuration start{0, 0, 0, 0}, goal{5, 5, kPi / 2, 0};
  const PlanResult r = planScc(start, goal, kPaperBounds);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, kPaperBounds), "");
  const auto& seg = r.path.segments();
  ASSERT_EQ(seg.size(), 4u);  // line, A1, A2, line: √(0.55·π/2) < κmax, no arc
  EXPECT_NEAR(seg.front().length, seg.back().length, 1e-12);
  EXPECT_NEAR(seg[1].sigma, 0.55, 1e-15);  // α = 0.5 (eq. 2)
}

TEST(Scc, RejectsCurvedEndsAndReportsInfeasible) {
  EXPECT_EQ(planScc({0, 0, 0, 0.1}, {5, 5, 1, 0}, kPaperBounds).status, PlanStatus::error);
  // A quarter turn whose goal is too close to the start for the turn.
  EXPECT_EQ(planScc({0, 0, 0, 0}, {0.5, 0.5, kPi / 2, 0}, kPaperBounds).status, PlanStatus::no_solution);
  // Same heading: a straight line if ahead, nothing otherwise.
  const PlanResult line = planScc({0, 0, 0.2, 0}, {std::cos(0.2) * 3, std::sin(0.2) * 3, 0.2, 0}, kPaperBounds);
  ASSERT_TRUE(line.ok()) << line.message;
  EXPECT_NEAR(line.path.length(), 3.0, 1e-12);
  EXPECT_EQ(planScc({0, 0, 0, 0}, {3, 1, 0, 0}, kPaperBounds).status, PlanStatus::no_solution);
}

TEST(Dcc, LaneChangeIsTwoOppositeTurns) {
  const Configuration start{0, 0, 0, 0}, goal{10, 2, 0, 0};
  const PlanResult r = planDcc(start, goal, kPaperBounds);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, kPaperBounds), "");
  double min_kappa = 0, max_kappa = 0;
  for (const auto& s : r.path.segments()) {
    min_kappa = std::min(min_kappa, s.kappa + s.sigma * s.length);
    max_kappa = std::max(max_kappa, s.kappa + s.sigma * s.length);
  }
  EXPECT_GT(max_kappa, 0.1);   // the curvature changes sign: SCC alone cannot do this
  EXPECT_LT(min_kappa, -0.1);
}

TEST(Dcc, StartsAndEndsAtTheGivenCurvature) {
  for (double kr : {-0.9, -0.3, 0.0, 0.4, 1.0}) {
    for (double kt : {-0.5, 0.0, 0.2, 0.8}) {
      const Configuration start{0, 0, 0.1, kr}, goal{8, -3, -0.6, kt};
      const PlanResult r = planDcc(start, goal, kPaperBounds);
      ASSERT_TRUE(r.ok()) << kr << " " << kt << ": " << r.message;
      EXPECT_EQ(r.path.segments().front().kappa, kr);
      EXPECT_EQ(pathDefects(r.path, start, goal, kPaperBounds), "") << kr << " " << kt;
    }
  }
}

TEST(Dcc, FindsTheShortPathWhoseFeasibleThetaCEndsAtAHalfTurn) {
  // The short path (16.41 m: a 2.96 rad left turn, a line, a slight right turn)
  // exists only for θC within 0.18 rad of turn A's half turn; a scan that
  // stops short of the wrap returned a 49.6 m path instead.
  const Configuration start{-0.0940065, -0.332032, -2.37703, 0}, goal{11.1352, 4.16141, 0.516308, 0};
  const PlanResult r = planDcc(start, goal, kPaperBounds);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, kPaperBounds), "");
  EXPECT_LE(r.path.length(), 16.5);
}

TEST(Dcc, WithoutLoopsAGoalTheShortWaysCannotReachIsNoSolutionNotError) {
  // A goal right behind with the opposite heading needs a loop.
  const PlanResult r = planDcc({0, 0, 0, 0}, {-5, 0, kPi, 0}, kPaperBounds, {}, Loops::never);
  EXPECT_EQ(r.status, PlanStatus::no_solution);
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(r.path.empty());
}

TEST(Dcc, GoalsTheShortWaysCannotReachGetALoop) {
  // The antiparallel goal on the start's own line, behind and ahead (README's
  // old limit), and goals of steering_functions' workload that no short-way
  // DCC reaches: nearly parallel behind, nearly antiparallel beside the start.
  const CurvatureBounds peer{1.0, 1.0, 1.0};  // steering_functions' workload: kappa_max 1, sigma 1
  struct Goal { Configuration start, goal; CurvatureBounds bounds; };
  const Goal goals[] = {
      {{0, 0, 0, 0}, {-5, 0, kPi, 0}, kPaperBounds},
      {{0, 0, 0, 0}, {-5, 0, kPi, 0}, peer},
      {{0, 0, 0, 0}, {5, 0, kPi, 0}, peer},
      // three of the 13 + 13 peer queries (printed by dcc_same_queries.cpp with FAILS=1)
      {{-2.1493724025629923, -1.0818402006354546, 2.2451665921137609, 0},
       {-1.5119447508072099, -5.927145153872015, 2.2304896576942399, 0}, peer},
      {{7.9527483548387536, 3.9255586198593626, -2.9715651407540173, 0},
       {11.959570472443644, 8.2186692134840911, -2.9812051275415081, 0}, peer},
      {{0.7285149773687003, -2.0373567746472752, -0.61714533895178914, 0.98827807312525207},
       {-3.1827109828357933, -0.70149924630529981, -0.30972513598899187, -0.59615540514545584}, peer}};
  for (const Goal& g : goals) {
      SCOPED_TRACE(::testing::Message() << g.goal.x << ", " << g.goal.y << ", " << g.goal.theta << " sigma "
                                        << g.bounds.sigma_min);
      const CurvatureBounds& b = g.bounds;
      ASSERT_EQ(planDcc(g.start, g.goal, b, {}, Loops::never).status, PlanStatus::no_solution);
      const PlanResult r = planDcc(g.start, g.goal, b);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_EQ(pathDefects(r.path, g.start, g.goal, b), "");
      EXPECT_GT(r.path.totalTurning(), kPi);  // a turn the long way round
  }
}

// ---- randomized property test (≥ 1e5 queries) --------------------------
struct Family {
  const char* name;
  int queries;
  double min_ok_fraction;  // measured rates sit well above these floors
};

struct Query {
  Configuration start, goal;
  CurvatureBounds bounds;
  ClothoidAlphas alphas;
};

Query drawQuery(int family, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto between = [&](double a, double b) { return a + (b - a) * u(rng); };
  auto sign = [&] { return u(rng) < 0.5 ? -1.0 : 1.0; };
  Query q;
  q.alphas = {u(rng), u(rng), u(rng), u(rng)};
  q.bounds = kPaperBounds;
  switch (family) {
    case 0:  // robot-scale lane changes (paper fig. 5b)
      q.goal = {between(3, 20), sign() * between(0.5, 4), 0, 0};
      break;
    case 1:  // general poses
      q.start = {between(-5, 5), between(-5, 5), between(-kPi, kPi), 0};
      q.goal = {between(-15, 15), between(-15, 15), between(-kPi, kPi), 0};
      break;
    case 2:  // curved start and goal
      q.start = {0, 0, between(-kPi, kPi), between(-1, 1)};
      q.goal = {between(-15, 15), between(-15, 15), between(-kPi, kPi), between(-1, 1)};
      break;
    case 3: {  // road scale: tiny sharpness and curvature bounds, curved ends
      const double kappa_max = std::pow(10.0, between(-4, -2));
      q.bounds = {kappa_max, 1e-6, std::pow(10.0, between(-5, -3))};
      q.start = {0, 0, between(-0.05, 0.05), kappa_max * between(-0.5, 0.5)};
      q.goal = {between(150, 500), sign() * between(2.5, 4.5), between(-0.05, 0.05),
                kappa_max * between(-0.5, 0.5)};
      break;
    }
    default:  // large sharpness: near-instant curvature changes
      q.bounds = {between(0.5, 2), between(1, 10), between(10, 100)};
      q.start = {0, 0, between(-kPi, kPi), 0};
      q.goal = {between(-10, 10), between(-10, 10), between(-kPi, kPi), 0};
      break;
  }
  return q;
}

TEST(DccProperty, EveryOkPathIsVerifiedByIndependentIntegration) {
  const unsigned seed = 7071;
  const std::array<Family, 5> families{{{"lane change", 25000, 0.85},
                                        {"general", 25000, 0.95},
                                        {"curved ends", 25000, 0.95},
                                        {"road scale", 15000, 0.55},
                                        {"large sharpness", 10000, 0.95}}};
  int total = 0;
  for (int f = 0; f < int(families.size()); ++f) {
    std::mt19937_64 rng(seed + f);
    int ok = 0;
    for (int i = 0; i < families[f].queries; ++i, ++total) {
      const Query q = drawQuery(f, rng);
      const PlanResult r = planDcc(q.start, q.goal, q.bounds, q.alphas);
      ASSERT_NE(r.status, PlanStatus::error)
          << families[f].name << " seed " << seed + f << " query " << i << ": " << r.message;
      if (!r.ok()) continue;
      ++ok;
      const std::string defects = pathDefects(r.path, q.start, q.goal, q.bounds);
      ASSERT_EQ(defects, "") << families[f].name << " seed " << seed + f << " query " << i;
    }
    const double fraction = double(ok) / families[f].queries;
    std::cout << families[f].name << ": " << ok << "/" << families[f].queries << " ok\n";
    EXPECT_GE(fraction, families[f].min_ok_fraction) << families[f].name;
  }
  EXPECT_GE(total, 100000);
}

// ---- line-free DCC for lane changes ---------------------------------------
const CurvatureBounds kRoadBounds{1.0 / (30.0 * 30.0), 1e-6, 0.5 / (30.0 * 30.0 * 30.0)};

TEST(SmoothDcc, LaneChangeIsFourEqualClothoidsAtTheBangBangSharpness) {
  // σ ≈ 32 d / L³ (dcc-method.md), here slightly below σmax.
  const double d = 3.5, length = 1.02 * std::cbrt(32 * d / kRoadBounds.sigma_max);
  const Configuration start{0, 0, 0, 0}, goal{length, d, 0, 0};
  const PlanResult r = planSmoothDcc(start, goal, kRoadBounds);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(pathDefects(r.path, start, goal, kRoadBounds), "");
  const auto& seg = r.path.segments();
  ASSERT_EQ(seg.size(), 4u);
  for (const auto& s : seg) EXPECT_NEAR(std::abs(s.sigma), std::abs(seg[0].sigma), 1e-18);
  EXPECT_NEAR(std::abs(seg[0].sigma), 32 * d / std::pow(r.path.length(), 3), 0.01 * seg[0].sigma);
}

TEST(SmoothDcc, ReplanningFromAnyPointOfThePlanGivesItsRest) {
  // The controller's premise: replanned from where the plan put the ego, to the
  // same end point, with the plan's sharpness as the hint, the plan is the
  // rest of the old one (same σ, same length), up to its last clothoid, where
  // one turn or none is left (replan_test.cpp checks this on seeded families).
  const Configuration start{0, 0, 0.01, 2e-4}, goal{270, 3.5, 0.0, 1.0 / 1200};
  const PlanResult whole = planSmoothDcc(start, goal, kRoadBounds);
  ASSERT_TRUE(whole.ok()) << whole.message;
  EXPECT_EQ(pathDefects(whole.path, start, goal, kRoadBounds), "");
  const double sigma = std::abs(whole.path.segments()[1].sigma);
  for (double fraction : {0.1, 0.3, 0.45, 0.5, 0.62, 0.8, 0.95}) {
    const double s = fraction * whole.path.length();
    const Configuration here = whole.path.at(s);
    const PlanResult rest = planSmoothDcc(here, goal, kRoadBounds, sigma);
    ASSERT_TRUE(rest.ok()) << fraction << ": " << rest.message;
    EXPECT_NEAR(rest.path.length(), whole.path.length() - s, 1e-6) << fraction;
    EXPECT_NEAR(std::abs(rest.path.segments().front().sigma), sigma, 1e-6 * sigma) << fraction;
    EXPECT_NEAR(rest.path.sigmaAt(0.0), whole.path.sigmaAt(s), 1e-6 * sigma) << fraction;
  }
}

TEST(SmoothDcc, TooShortForTheBoundsIsNoSolution) {
  // At κmax = 1/900 no S-curve covers 3.5 m in 60 m (two arcs alone need ~112 m).
  const PlanResult curvature_limited = planSmoothDcc({0, 0, 0, 0}, {60, 3.5, 0, 0}, kRoadBounds);
  EXPECT_EQ(curvature_limited.status, PlanStatus::no_solution);
  // With room for the curvature, the line-free path exists but is too sharp.
  CurvatureBounds loose_curvature = kRoadBounds;
  loose_curvature.kappa_max = 0.05;
  const PlanResult sharpness_limited = planSmoothDcc({0, 0, 0, 0}, {60, 3.5, 0, 0}, loose_curvature);
  EXPECT_EQ(sharpness_limited.status, PlanStatus::no_solution);
  EXPECT_NE(sharpness_limited.message.find("sharpness"), std::string::npos) << sharpness_limited.message;
}

TEST(Planner, FarFromTheOriginPlansTheSamePath) {
  // Up to 1e9 m out (where a double resolves 1.2e-7 m) a query plans as at the
  // origin. The offset and the goals are exact in binary, so the relative
  // query, and hence the segments, are the same to the bit.
  const double offset = 9e8;  // [m]
  struct Case {
    const char* planner;
    Configuration start, goal;
  };
  const std::vector<Case> cases{{"scc", {0, 0, 0.25, 0}, {6.5, 5.25, 1.75, 0}},
                                {"dcc", {0, 0, 0.25, 0.5}, {10.25, -3.5, -0.75, -0.25}},
                                {"smooth", {0, 0, 0, 0}, {200.5, 3.5, 0, 0}}};
  auto plan = [](const std::string& planner, const Configuration& start, const Configuration& goal) {
    if (planner == "scc") return planScc(start, goal, kPaperBounds);
    if (planner == "dcc") return planDcc(start, goal, kPaperBounds);
    return planSmoothDcc(start, goal, kRoadBounds);
  };
  auto shifted = [&](Configuration q) {
    q.x += offset;
    q.y -= offset;
    return q;
  };
  for (const Case& c : cases) {
    const PlanResult near = plan(c.planner, c.start, c.goal);
    const PlanResult far = plan(c.planner, shifted(c.start), shifted(c.goal));
    ASSERT_TRUE(near.ok()) << c.planner << ": " << near.message;
    ASSERT_TRUE(far.ok()) << c.planner << ": " << far.message;
    EXPECT_EQ(far.path.start().x, offset) << c.planner;
    ASSERT_EQ(far.path.segments().size(), near.path.segments().size()) << c.planner;
    for (std::size_t i = 0; i < near.path.segments().size(); ++i) {
      EXPECT_EQ(far.path.segments()[i].length, near.path.segments()[i].length) << c.planner << " " << i;
      EXPECT_EQ(far.path.segments()[i].kappa, near.path.segments()[i].kappa) << c.planner << " " << i;
      EXPECT_EQ(far.path.segments()[i].sigma, near.path.segments()[i].sigma) << c.planner << " " << i;
    }
  }
}

TEST(Dcc, APlanDoesNotDependOnTheShapesOfEarlierPlans) {
  // The scan keeps turn A at its uniform samples per thread for the last
  // shape planned: a plan after one of another shape must be the plan a fresh
  // thread makes, to the bit. The softest and the sharpest clothoids, whose
  // turns differ by metres, over goals in every direction.
  const std::array<ClothoidAlphas, 2> shapes{{{0.0, 0.0, 0.0, 0.0}, {1.0, 1.0, 1.0, 1.0}}};
  std::vector<Configuration> goals;
  std::mt19937_64 rng(1616);
  std::uniform_real_distribution<double> xy(-12.0, 12.0), heading(-kPi, kPi);
  for (int i = 0; i < 100; ++i) goals.push_back({xy(rng), xy(rng), heading(rng), 0.0});
  const Configuration start{0, 0, 0, 0};
  std::array<std::vector<PlanResult>, 2> fresh;
  for (int k = 0; k < 2; ++k)
    std::thread([&, k] {
      for (const Configuration& goal : goals) fresh[k].push_back(planDcc(start, goal, kPaperBounds, shapes[k]));
    }).join();
  int differ = 0;
  for (std::size_t q = 0; q < goals.size(); ++q) {
    if (fresh[0][q].ok() != fresh[1][q].ok() || fresh[0][q].path.length() != fresh[1][q].path.length()) ++differ;
    for (int k = 0; k < 2; ++k) {  // alternating shapes, each after the other
      const PlanResult r = planDcc(start, goals[q], kPaperBounds, shapes[k]);
      ASSERT_EQ(r.status, fresh[k][q].status) << q << " " << k;
      ASSERT_EQ(r.path.segments().size(), fresh[k][q].path.segments().size()) << q << " " << k;
      for (std::size_t i = 0; i < r.path.segments().size(); ++i) {
        EXPECT_EQ(r.path.segments()[i].length, fresh[k][q].path.segments()[i].length) << q << " " << k << " " << i;
        EXPECT_EQ(r.path.segments()[i].kappa, fresh[k][q].path.segments()[i].kappa) << q << " " << k << " " << i;
      }
    }
  }
  EXPECT_EQ(differ, int(goals.size()));  // the two shapes plan apart everywhere
}

// ---- bad input -----------------------------------------------------------
TEST(PlannerInput, EveryBadFieldIsNamed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Configuration ok_start{0, 0, 0, 0}, ok_goal{10, 2, 0, 0};
  struct Case {
    Configuration start, goal;
    CurvatureBounds bounds;
    ClothoidAlphas alphas;
    const char* expected;
  };
  const std::vector<Case> cases{
      {{nan, 0, 0, 0}, ok_goal, kPaperBounds, {}, "start.x"},
      {{0, inf, 0, 0}, ok_goal, kPaperBounds, {}, "start.y"},
      {{0, 0, nan, 0}, ok_goal, kPaperBounds, {}, "start.theta"},
      {{0, 0, 0, -inf}, ok_goal, kPaperBounds, {}, "start.kappa"},
      {ok_start, {nan, 2, 0, 0}, kPaperBounds, {}, "goal.x"},
      {ok_start, {10, nan, 0, 0}, kPaperBounds, {}, "goal.y"},
      {ok_start, {10, 2, inf, 0}, kPaperBounds, {}, "goal.theta"},
      {ok_start, {10, 2, 0, nan}, kPaperBounds, {}, "goal.kappa"},
      {{0, 0, 0, 1.5}, ok_goal, kPaperBounds, {}, "start.kappa"},
      {ok_start, {10, 2, 0, -1.01}, kPaperBounds, {}, "goal.kappa"},
      {{1e154, 0, 0, 0}, ok_goal, kPaperBounds, {}, "start.x"},
      {{0, -2e9, 0, 0}, ok_goal, kPaperBounds, {}, "start.y"},
      {ok_start, {1.5e9, 2, 0, 0}, kPaperBounds, {}, "goal.x"},
      {ok_start, {10, -1e300, 0, 0}, kPaperBounds, {}, "goal.y"},
      {ok_start, ok_goal, {0.0, 0.1, 1.0}, {}, "kappa_max"},
      {ok_start, ok_goal, {-1.0, 0.1, 1.0}, {}, "kappa_max"},
      {ok_start, ok_goal, {nan, 0.1, 1.0}, {}, "kappa_max"},
      {ok_start, ok_goal, {1.0, 0.0, 1.0}, {}, "sigma_min"},
      {ok_start, ok_goal, {1.0, -0.1, 1.0}, {}, "sigma_min"},
      {ok_start, ok_goal, {1.0, 0.5, 0.4}, {}, "sigma_max"},
      {ok_start, ok_goal, {1.0, 0.1, inf}, {}, "sigma_max"},
      {ok_start, ok_goal, kPaperBounds, {-0.1, 0.5, 0.5, 0.5}, "a1"},
      {ok_start, ok_goal, kPaperBounds, {0.5, 1.1, 0.5, 0.5}, "a2"},
      {ok_start, ok_goal, kPaperBounds, {0.5, 0.5, nan, 0.5}, "b1"},
      {ok_start, ok_goal, kPaperBounds, {0.5, 0.5, 0.5, 2.0}, "b2"},
  };
  for (const Case& c : cases) {
    const PlanResult r = planDcc(c.start, c.goal, c.bounds, c.alphas);
    EXPECT_EQ(r.status, PlanStatus::error) << c.expected;
    EXPECT_NE(r.message.find(c.expected), std::string::npos) << c.expected << " vs " << r.message;
  }
  EXPECT_EQ(planSmoothDcc({nan, 0, 0, 0}, ok_goal, kPaperBounds).status, PlanStatus::error);
  EXPECT_EQ(planScc(ok_start, ok_goal, {1.0, 0.5, 0.4}).status, PlanStatus::error);
}

}  // namespace
}  // namespace ccpilot::geometry
