// Is planDcc's path really the shortest of its family? An oracle written apart
// from planner.cpp (only Path/advance and the public types): a dense scan of θC
// with golden-section refinement of every minimum, for both ends at κ = 0 and
// one sharpness for all four clothoids (α = 0.5).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/path.hpp"
#include "ccpilot/geometry/planner.hpp"
#include "path_checks.hpp"

namespace ccpilot::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Plan and oracle may differ by this, relative to 1 + length: the oracle's
// golden sections stop at 1e-12 rad of θC and the planner drops pieces of
// 1e-9 m, so the two agree to ~1e-11 (measured: 4e-12); a feasible interval of
// θC the planner's scan misses, or a shorter two-line path between its samples,
// costs more than 1e-7 (the planner regressions tried cost 7e-4 and up).
constexpr double kLengthTolerance = 1e-7;
// An oracle candidate is trusted only if its Path lands this close to the goal.
constexpr double kClosureTolerance = 1e-6;  // [m] and [rad]
// Lines this close to parallel leave the 2×2 closure (eq. 15–17) singular: only
// a residual along them is solvable, by one line.
constexpr double kParallel = 1e-12;
// ... and a residual this close to along them counts as along them.
constexpr double kAlong = 1e-9;  // [m]
// θC samples of the oracle: uniform over a full turn, plus ±π/2^k about the
// chord direction and where either turn vanishes (k = 1 … kGeometricLevels),
// so that the small turns of lane changes are bracketed at every scale.
constexpr int kUniformSamples = 4000;
constexpr int kGeometricLevels = 40;
// The golden section stops when θC is bracketed this closely [rad].
constexpr double kGoldenWidth = 1e-12;

struct Vec {
  double x = 0.0, y = 0.0;
};
Vec unit(double theta) { return {std::cos(theta), std::sin(theta)}; }
double cross(Vec a, Vec b) { return a.x * b.y - a.y * b.x; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
Vec rotate(Vec v, double theta) {
  const Vec u = unit(theta);
  return {u.x * v.x - u.y * v.y, u.y * v.x + u.x * v.y};
}

// One SCC turn of signed deflection δ: clothoid 0 → ±k, arc ±k, clothoid
// ±k → 0, with k = min(√(σ|δ|), κmax) (eq. 6–7); displaced in the frame of
// its start heading, by the closed form of Path.
struct Turn {
  std::vector<Segment> segments;
  double length = 0.0;
  Vec displacement;
};

Turn makeTurn(double deflection, double sigma, double kappa_max) {
  Turn t;
  if (deflection == 0.0) return t;
  const double sign = deflection > 0.0 ? 1.0 : -1.0;
  const double magnitude = std::abs(deflection);
  const double peak = std::min(std::sqrt(sigma * magnitude), kappa_max);
  const double clothoid = peak / sigma;  // each clothoid turns k²/(2σ)
  const double arc = std::max(0.0, (magnitude - peak * peak / sigma) / peak);
  t.segments = {{clothoid, 0.0, sign * sigma}, {arc, sign * peak, 0.0}, {clothoid, sign * peak, -sign * sigma}};
  t.length = 2.0 * clothoid + arc;
  const Configuration end = Path({0.0, 0.0, 0.0, 0.0}, t.segments).end();
  t.displacement = {end.x, end.y};
  return t;
}

// Which line of lA, lC, lB is forced to zero (the others solve eq. 15–17).
enum ZeroLine { kZeroB, kZeroA, kZeroC, kZeroLines };

struct Lines {
  double a = 0.0, c = 0.0, b = 0.0;
};

// r = l1 u1 + l2 u2 with l1, l2 ≥ 0, if it has a solution.
std::optional<std::array<double, 2>> solveTwoLines(Vec r, Vec u1, Vec u2) {
  const double det = cross(u1, u2);
  if (std::abs(det) < kParallel) {
    if (std::abs(cross(u1, r)) <= kAlong && dot(u1, r) >= 0.0) return std::array<double, 2>{dot(u1, r), 0.0};
    if (std::abs(cross(u2, r)) <= kAlong && dot(u2, r) >= 0.0) return std::array<double, 2>{0.0, dot(u2, r)};
    return std::nullopt;
  }
  const double l1 = cross(r, u2) / det, l2 = cross(u1, r) / det;
  if (!(l1 >= 0.0 && l2 >= 0.0)) return std::nullopt;
  return std::array<double, 2>{l1, l2};
}

// A member of the family: turn deflections and line lengths.
struct Candidate {
  double length = kInf;
  double deflection_a = 0.0, deflection_b = 0.0;
  Lines lines;
};

class BruteForceDcc {
 public:
  BruteForceDcc(const Configuration& start, const Configuration& goal, const CurvatureBounds& bounds)
      : start_(start), goal_(goal), sigma_(0.5 * (bounds.sigma_min + bounds.sigma_max)),
        kappa_max_(bounds.kappa_max), turning_(wrapAngle(goal.theta - start.theta)),
        // planner.hpp: longer solutions are near-singular and reported as no_solution.
        max_length_(10.0 * (std::hypot(goal.x - start.x, goal.y - start.y) + 4.0 * 2.0 * kPi / bounds.kappa_max +
                            4.0 * bounds.kappa_max / bounds.sigma_min)) {}

  // The shortest member that closes on the goal, if any.
  std::optional<Candidate> shortest() const {
    const std::vector<Sample> samples = scan();
    std::vector<Candidate> candidates;
    for (int zero = 0; zero < kZeroLines; ++zero) {
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const Candidate& here = samples[i].best[zero];
        if (!std::isfinite(here.length)) continue;
        const double left = i > 0 ? samples[i - 1].best[zero].length : kInf;
        const double right = i + 1 < samples.size() ? samples[i + 1].best[zero].length : kInf;
        if (here.length > left || here.length > right) continue;
        candidates.push_back(here);
        const double lo = i > 0 ? samples[i - 1].deflection_a : here.deflection_a;
        const double hi = i + 1 < samples.size() ? samples[i + 1].deflection_a : here.deflection_a;
        candidates.push_back(refine(ZeroLine(zero), lo, here, hi));
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.length < y.length; });
    for (const Candidate& c : candidates)
      if (closes(c)) return c;
    return std::nullopt;
  }

  // The candidate as a path from the start.
  Path path(const Candidate& c) const {
    std::vector<Segment> segments;
    auto line = [&](double length) {
      if (length > 0.0) segments.push_back({length, 0.0, 0.0});
    };
    auto turn = [&](double deflection) {
      for (const Segment& s : makeTurn(deflection, sigma_, kappa_max_).segments)
        if (s.length > 0.0) segments.push_back(s);
    };
    line(c.lines.a);
    turn(c.deflection_a);
    line(c.lines.c);
    turn(c.deflection_b);
    line(c.lines.b);
    return Path(start_, std::move(segments));
  }

  double sigma() const { return sigma_; }

 private:
  struct Sample {
    double deflection_a = 0.0;
    double deflection_b = 0.0;
    std::array<Candidate, kZeroLines> best;  // per zero line; length ∞ if none
  };

  // The family at θC = θA + δA, δB: per zero line, the solution of the closure
  // R(θC) = qB − qA − D_A − D_B = lA u(θA) + lC u(θC) + lB u(θB) (eq. 15–17).
  Sample evaluate(double deflection_a, double deflection_b) const {
    Sample s{deflection_a, deflection_b, {}};
    const double theta_c = start_.theta + deflection_a;
    const Turn a = makeTurn(deflection_a, sigma_, kappa_max_);
    const Turn b = makeTurn(deflection_b, sigma_, kappa_max_);
    const Vec da = rotate(a.displacement, start_.theta), db = rotate(b.displacement, theta_c);
    const Vec r{goal_.x - start_.x - da.x - db.x, goal_.y - start_.y - da.y - db.y};
    const Vec u_a = unit(start_.theta), u_c = unit(theta_c), u_b = unit(goal_.theta);
    for (int zero = 0; zero < kZeroLines; ++zero) {
      std::optional<std::array<double, 2>> l;
      Lines lines;
      if (zero == kZeroB && (l = solveTwoLines(r, u_a, u_c))) lines = {(*l)[0], (*l)[1], 0.0};
      if (zero == kZeroA && (l = solveTwoLines(r, u_c, u_b))) lines = {0.0, (*l)[0], (*l)[1]};
      if (zero == kZeroC && (l = solveTwoLines(r, u_a, u_b))) lines = {(*l)[0], 0.0, (*l)[1]};
      if (!l) continue;
      const double length = lines.a + lines.c + lines.b + a.length + b.length;
      if (length <= max_length_) s.best[zero] = {length, deflection_a, deflection_b, lines};
    }
    return s;
  }
  // Away from the samples at the breaks, δB follows from δA (wrapped to (−π, π]).
  Sample evaluate(double deflection_a) const {
    return evaluate(deflection_a, wrapAngle(turning_ - deflection_a));
  }

  // θC samples by δA ascending: uniform, geometric about the chord and where
  // the turns vanish, and the breaks of the family with both one-sided limits
  // of a half turn (δ = ±π), where the closure jumps.
  std::vector<Sample> scan() const {
    std::vector<Sample> samples;
    samples.reserve(kUniformSamples + 6 * kGeometricLevels + 8);
    for (int i = 0; i < kUniformSamples; ++i)
      samples.push_back(evaluate(-kPi + (i + 0.5) * 2.0 * kPi / kUniformSamples));
    const auto uniform_end = samples.end();
    const double chord = std::atan2(goal_.y - start_.y, goal_.x - start_.x);
    for (double centre : {0.0, turning_, wrapAngle(chord - start_.theta)})
      for (int k = 1; k <= kGeometricLevels; ++k)
        for (double side : {-1.0, 1.0}) samples.push_back(evaluate(wrapAngle(centre + side * std::ldexp(kPi, -k))));
    samples.push_back(evaluate(0.0, turning_));  // turn A vanishes
    samples.push_back(evaluate(turning_, 0.0));  // turn B vanishes
    for (double half_turn : {-kPi, kPi}) {       // turn A a half turn
      const double deflection_b = wrapAngle(turning_ - half_turn);
      samples.push_back(evaluate(half_turn, deflection_b));
      if (std::abs(deflection_b) == kPi) samples.push_back(evaluate(half_turn, -deflection_b));
    }
    const double b_half_turn = wrapAngle(turning_ - kPi);  // turn B a half turn
    for (double deflection_b : {kPi, -kPi}) samples.push_back(evaluate(b_half_turn, deflection_b));
    // As δA grows through a half turn of B, δB goes from π down to −π.
    const auto ascending = [](const Sample& x, const Sample& y) {
      return x.deflection_a < y.deflection_a || (x.deflection_a == y.deflection_a && x.deflection_b > y.deflection_b);
    };
    std::sort(uniform_end, samples.end(), ascending);
    std::inplace_merge(samples.begin(), uniform_end, samples.end(), ascending);
    return samples;
  }

  // Golden section of the length over δA in [lo, hi] about the sample `mid`,
  // no longer than its neighbours: each probe keeps the shortest in the middle,
  // so an infeasible probe (∞) only narrows the bracket toward a vanishing line.
  Candidate refine(ZeroLine zero, double lo, const Candidate& mid, double hi) const {
    const double golden = 0.5 * (3.0 - std::sqrt(5.0));
    Candidate best = mid;
    double x_mid = mid.deflection_a;
    while (hi - lo > kGoldenWidth) {
      const double x = hi - x_mid > x_mid - lo ? x_mid + golden * (hi - x_mid) : x_mid - golden * (x_mid - lo);
      if (x == x_mid) break;
      const Candidate c = evaluate(x).best[zero];
      if (c.length < best.length) {
        (x > x_mid ? lo : hi) = x_mid;
        x_mid = x;
        best = c;
      } else {
        (x > x_mid ? hi : lo) = x;
      }
    }
    return best;
  }

  bool closes(const Candidate& c) const {
    const Configuration end = path(c).end();
    return std::hypot(end.x - goal_.x, end.y - goal_.y) <= kClosureTolerance &&
           std::abs(wrapAngle(end.theta - goal_.theta)) <= kClosureTolerance;
  }

  Configuration start_, goal_;
  double sigma_, kappa_max_;
  double turning_;     // θB − θA wrapped: δA + δB equals it up to 2π
  double max_length_;  // [m]
};

double tolerance(double length) { return kLengthTolerance * (1.0 + length); }

// Whether every clothoid of the path has sharpness ±σ: a path of the family
// the oracle searches.
bool hasSharpness(const Path& path, double sigma) {
  return std::all_of(path.segments().begin(), path.segments().end(), [&](const Segment& s) {
    return s.sigma == 0.0 || std::abs(std::abs(s.sigma) - sigma) <= 1e-12 * sigma;
  });
}

struct Query {
  Configuration start, goal;
  CurvatureBounds bounds;
};

std::string describe(const Query& q) {
  std::ostringstream out;
  out.precision(17);
  out << "start (" << q.start.x << ", " << q.start.y << ", " << q.start.theta << ", 0) goal (" << q.goal.x << ", "
      << q.goal.y << ", " << q.goal.theta << ", 0) bounds {" << q.bounds.kappa_max << ", " << q.bounds.sigma_min
      << ", " << q.bounds.sigma_max << "}";
  return out.str();
}

const CurvatureBounds kPaperBounds{1.0, 0.1, 1.0};

enum class Family { general, lane_change, short_goal, random_bounds, peer };
const char* name(Family f) {
  switch (f) {
    case Family::general: return "general poses, paper bounds";
    case Family::lane_change: return "lane changes, paper bounds";
    case Family::short_goal: return "goals within 4 m, paper bounds";
    case Family::random_bounds: return "general poses, random bounds";
    case Family::peer: return "steering_functions' workload (40 m square, kappa_max 1, sigma 1)";
  }
  return "";
}

Query drawQuery(Family family, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  auto pose = [&] { return Configuration{in(-15.0, 15.0), in(-15.0, 15.0), in(-kPi, kPi), 0.0}; };
  Query q{pose(), pose(), kPaperBounds};
  switch (family) {
    case Family::general: break;
    case Family::lane_change: {
      const double side = u(rng) < 0.5 ? -1.0 : 1.0;
      q.start = {0.0, 0.0, 0.0, 0.0};
      q.goal = {in(3.0, 20.0), side * in(0.5, 4.0), 0.0, 0.0};
      break;
    }
    case Family::short_goal: {
      const double distance = in(0.0, 4.0), direction = in(-kPi, kPi);
      q.goal = {q.start.x + distance * std::cos(direction), q.start.y + distance * std::sin(direction), in(-kPi, kPi),
                0.0};
      break;
    }
    case Family::random_bounds: {
      q.bounds.kappa_max = in(0.2, 2.0);
      q.bounds.sigma_min = in(0.01, 0.3);
      q.bounds.sigma_max = q.bounds.sigma_min * in(1.0, 10.0);
      break;
    }
    case Family::peer: {
      // Chords long against what the turns reach, turns capped from 1 rad:
      // the searches planDcc narrows to the chord's cone (LineCone).
      auto far_pose = [&] { return Configuration{in(-20.0, 20.0), in(-20.0, 20.0), in(-kPi, kPi), 0.0}; };
      q = {far_pose(), far_pose(), CurvatureBounds{1.0, 1.0, 1.0}};
      break;
    }
  }
  return q;
}

TEST(DccShortest, NoPathOfTheFamilyIsShorterThanThePlan) {
  constexpr std::uint64_t kSeed = 20250611;
  constexpr int kQueriesPerFamily = 400;
  for (Family family :
       {Family::general, Family::lane_change, Family::short_goal, Family::random_bounds, Family::peer}) {
    std::mt19937_64 rng(kSeed + std::uint64_t(family));
    int both = 0, neither = 0;
    double worst_excess = 0.0;    // max (plan − brute) / brute
    double worst_shortfall = 0.0;  // max (brute − plan) / plan
    for (int i = 0; i < kQueriesPerFamily; ++i) {
      const Query q = drawQuery(family, rng);
      SCOPED_TRACE(std::string(name(family)) + ", seed " + std::to_string(kSeed) + ", query " + std::to_string(i) +
                   ": " + describe(q));
      const BruteForceDcc oracle(q.start, q.goal, q.bounds);
      const std::optional<Candidate> brute = oracle.shortest();
      // The oracle searches turns the short way; where they have no path a
      // loop is planned, checked here by the verifier alone.
      const PlanResult plan = planDcc(q.start, q.goal, q.bounds, {}, Loops::never);
      if (!brute && !plan.ok()) {
        ++neither;
        const PlanResult loop = planDcc(q.start, q.goal, q.bounds);
        if (loop.ok()) EXPECT_EQ(testing::pathDefects(loop.path, q.start, q.goal, q.bounds), "");
        else EXPECT_NE(loop.message.find("longer"), std::string::npos) << loop.message;
        continue;
      }
      if (!plan.ok()) {
        ADD_FAILURE() << "the oracle found a path of length " << brute->length << " m; planDcc: " << plan.message;
        continue;
      }
      EXPECT_EQ(testing::pathDefects(plan.path, q.start, q.goal, q.bounds), "");
      EXPECT_TRUE(hasSharpness(plan.path, oracle.sigma())) << "a clothoid's sharpness is not " << oracle.sigma();
      if (!brute) {
        ADD_FAILURE() << "the oracle found no path; the plan is " << plan.path.length() << " m";
        continue;
      }
      ++both;
      const double planned = plan.path.length(), shortest = oracle.path(*brute).length();
      worst_excess = std::max(worst_excess, (planned - shortest) / shortest);
      worst_shortfall = std::max(worst_shortfall, (shortest - planned) / planned);
      EXPECT_LE(planned, shortest + tolerance(shortest)) << std::setprecision(17) << "plan " << planned
                                                         << " m, oracle " << shortest << " m";
      // The oracle is not trivially long: it finds the plan when the plan is right.
      EXPECT_LE(shortest, planned + tolerance(planned)) << std::setprecision(17) << "plan " << planned
                                                        << " m, oracle " << shortest << " m";
    }
    std::printf("%s: %d queries, %d with paths, %d without; max (plan - brute)/brute %.3g, "
                "max (brute - plan)/plan %.3g\n",
                name(family), kQueriesPerFamily, both, neither, worst_excess, worst_shortfall);
  }
}

// The oracle against lengths known without it: it is neither trivially long
// nor broken.
TEST(DccShortest, OracleFindsHandComputedShortestPaths) {
  constexpr double kOracleAccuracy = 1e-9;  // relative: the oracle's golden sections (see kLengthTolerance)
  const double sigma = 0.5 * (kPaperBounds.sigma_min + kPaperBounds.sigma_max);
  // Straight ahead: no path is shorter than the distance, the line is the path.
  const Configuration ahead{1 + 7 * std::cos(0.5), 2 + 7 * std::sin(0.5), 0.5, 0};
  const std::optional<Candidate> line = BruteForceDcc({1, 2, 0.5, 0}, ahead, kPaperBounds).shortest();
  ASSERT_TRUE(line);
  EXPECT_NEAR(line->length, 7.0, kOracleAccuracy * 7.0);
  // A lane change by turn δ, diagonal line lC, turn −δ, each turn two clothoids
  // of σ peaking at k = √(σδ) < κmax: 4 √(δ/σ) + lC long. To its end (X, Y),
  // the S paths of other θC = δ' with lB = 0 are 4 √(δ'/σ) + X + Y tan(δ'/2)
  // − 2 |D(δ')| / cos(δ'/2) long (|D| the chord of one turn), which grows with
  // δ' where lA, lC ≥ 0 (δ' ∈ [δ, 0.82], checked with mpmath); below δ, lA < 0.
  // So this S is the shortest S there; the oracle must find it over all θC.
  constexpr double kDeflection = 0.3, kDiagonal = 5.0;
  const double peak = std::sqrt(sigma * kDeflection), clothoid = peak / sigma;
  const Configuration start{0, 0, 0, 0};
  const Path s_path(start, {{clothoid, 0, sigma}, {clothoid, peak, -sigma}, {kDiagonal, 0, 0},
                            {clothoid, 0, -sigma}, {clothoid, -peak, sigma}});
  const Configuration goal = s_path.end();
  ASSERT_NEAR(goal.theta, 0.0, 1e-15);
  const double expected = 4.0 * std::sqrt(kDeflection / sigma) + kDiagonal;
  const std::optional<Candidate> s = BruteForceDcc(start, goal, kPaperBounds).shortest();
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->length, expected, kOracleAccuracy * expected);
  EXPECT_NEAR(s->deflection_a, kDeflection, 1e-9);
  EXPECT_NEAR(s->lines.c, kDiagonal, 1e-9);
  const PlanResult plan = planDcc(start, goal, kPaperBounds);
  ASSERT_TRUE(plan.ok()) << plan.message;
  EXPECT_NEAR(plan.path.length(), expected, kOracleAccuracy * expected);
}

TEST(DccShortest, OracleFindsThePlansOfKnownQueries) {
  const std::vector<Query> queries = {
      {{0, 0, 0, 0}, {5, 5, kPi / 2, 0}, kPaperBounds},          // a quarter turn
      {{0, 0, 0, 0}, {10, 2, 0, 0}, kPaperBounds},               // a lane change
      {{0, 0, 0, 0}, {-1, 3, kPi, 0}, kPaperBounds},             // a U-turn
      {{1, 2, 0.3, 0}, {-4, 6, -2.5, 0}, kPaperBounds},          // goal behind, heading reversed
      {{0, 0, 0, 0}, {0.5, -0.3, 2.0, 0}, kPaperBounds},         // a goal within a turn's reach
      {{3, -1, -1.0, 0}, {20, 12, 1.2, 0}, {0.25, 0.02, 0.15}},  // turns capped at κmax: arcs
  };
  for (const Query& q : queries) {
    SCOPED_TRACE(describe(q));
    const PlanResult plan = planDcc(q.start, q.goal, q.bounds);
    const std::optional<Candidate> brute = BruteForceDcc(q.start, q.goal, q.bounds).shortest();
    ASSERT_TRUE(plan.ok()) << plan.message;
    ASSERT_TRUE(brute);
    EXPECT_NEAR(brute->length, plan.path.length(), tolerance(plan.path.length()));
  }
  // A lane change too short for its lateral offset at this sharpness: no
  // path turns the short way, a loop does.
  const Query short_lane_change{{0, 0, 0, 0}, {3.19, 0.97, 0, 0}, kPaperBounds};
  EXPECT_EQ(planDcc(short_lane_change.start, short_lane_change.goal, kPaperBounds, {}, Loops::never).status,
            PlanStatus::no_solution);
  EXPECT_FALSE(BruteForceDcc(short_lane_change.start, short_lane_change.goal, kPaperBounds).shortest());
  const PlanResult loop = planDcc(short_lane_change.start, short_lane_change.goal, kPaperBounds);
  ASSERT_TRUE(loop.ok()) << loop.message;
  EXPECT_EQ(testing::pathDefects(loop.path, short_lane_change.start, short_lane_change.goal, kPaperBounds), "");
  EXPECT_GT(loop.path.totalTurning(), 2.0 * kPi - 0.1);
}

}  // namespace
}  // namespace ccpilot::geometry
