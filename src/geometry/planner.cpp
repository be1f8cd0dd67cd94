#include "ccpilot/geometry/planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "dcc_core.hpp"
#include "dubins_bound.hpp"
#include "line_free_dcc.hpp"
#include "query_checks.hpp"

namespace ccpilot::geometry {

using namespace planning;

namespace {

// ------------------------------------------------------------- validation
using detail::checkAlpha;
using detail::checkBounds;
using detail::checkConfiguration;

std::optional<std::string> checkQuery(const Configuration& start, const Configuration& goal,
                                      const CurvatureBounds& bounds,
                                      std::initializer_list<std::pair<const char*, double>> alphas) {
  if (auto e = checkBounds(bounds)) return e;
  if (auto e = checkConfiguration(start, "start", bounds.kappa_max)) return e;
  if (auto e = checkConfiguration(goal, "goal", bounds.kappa_max)) return e;
  for (const auto& [name, value] : alphas)
    if (auto e = checkAlpha(value, name)) return e;
  return std::nullopt;
}

PlanResult errorResult(std::string message) { return {PlanStatus::error, std::move(message), {}}; }

// Rounding of the absolute positions along a path, per unit of their
// magnitude: a few ulp per segment (1.2e-7 m each at 1e9 m), which no plan beats.
constexpr double kPositionRounding = 32.0 * std::numeric_limits<double>::epsilon();

// Every ok path is checked against its goal: a miss is a bug, never a result.
// The distance is compared squared; its root is taken only for the message.
std::optional<std::string> goalMiss(const Path& path, const Configuration& goal) {
  const Configuration end = path.end();
  const double dx = end.x - goal.x, dy = end.y - goal.y;
  const double heading_miss = std::abs(wrapAngle(end.theta - goal.theta));
  const double magnitude = std::max({std::abs(path.start().x), std::abs(path.start().y),
                                     std::abs(goal.x), std::abs(goal.y)});
  const double allowed = kClosureTolerance * (1.0 + path.length()) + kPositionRounding * magnitude;
  if (dx * dx + dy * dy <= allowed * allowed && heading_miss <= kClosureTolerance) return std::nullopt;
  std::ostringstream msg;
  msg << "internal error: path misses the goal by " << std::hypot(dx, dy) << " m, " << heading_miss << " rad";
  return msg.str();
}

// Ten times the distance plus four full circles and four longest clothoids:
// anything longer is a near-singular line solution, reported as no solution.
double maxLength(const Configuration& start, const Configuration& goal, const CurvatureBounds& b) {
  const double distance = std::hypot(goal.x - start.x, goal.y - start.y);
  return 10.0 * (distance + 4.0 * 2.0 * kPi / b.kappa_max + 4.0 * b.kappa_max / b.sigma_min);
}

}  // namespace

double sharpnessFromAlpha(double alpha, const CurvatureBounds& bounds) {
  return alpha * (bounds.sigma_max - bounds.sigma_min) + bounds.sigma_min;
}

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok: return "ok";
    case PlanStatus::no_solution: return "no_solution";
    case PlanStatus::error: return "error";
  }
  return "error";
}

namespace {

// The planners proper, for a start at the origin (see fromStart).
Draft sccFromOrigin(const Configuration& start, const Configuration& goal,
                    const CurvatureBounds& bounds, double alpha1, double alpha2) {
  const double deflection = wrapAngle(goal.theta - start.theta);
  const Turn turn = makeTurn(deflection, sharpnessFromAlpha(alpha1, bounds),
                             sharpnessFromAlpha(alpha2, bounds), bounds.kappa_max);
  const Vec r = position(goal) - position(start) - rotate(turn.displacement, start.theta);
  std::vector<Segment> segments;
  if (deflection == 0.0) {
    const Vec u = unit(start.theta);
    if (std::abs(cross(u, r)) > kClosureTolerance || u.dot(r) < 0.0)
      return noSolution("goal has the start heading but is not straight ahead");
    appendSegment(segments, u.dot(r), 0.0, 0.0);
  } else {
    const auto lines = solveTwoLines(r, unit(start.theta), unit(goal.theta));
    if (!lines) return noSolution("the turn cannot be joined to both configurations by lines of length >= 0");
    appendSegment(segments, (*lines)[0], 0.0, 0.0);
    appendTurn(segments, turn);
    appendSegment(segments, (*lines)[1], 0.0, 0.0);
  }
  return {PlanStatus::ok, "", std::move(segments)};
}

Draft dccFromOrigin(const Configuration& start, const Configuration& goal,
                    const CurvatureBounds& bounds, const ClothoidAlphas& alphas, Loops loops) {
  const Sharpness sigma{sharpnessFromAlpha(alphas.a1, bounds), sharpnessFromAlpha(alphas.a2, bounds),
                        sharpnessFromAlpha(alphas.b1, bounds), sharpnessFromAlpha(alphas.b2, bounds)};
  // The end treatments' cores, from the lowest bound up: a core's path is at
  // least as long as its chord, and a shorter path found already rules it out
  // (or, passed on, the parts of its search that cannot beat it).
  std::array<End, 2> starts, goals;
  const EndKinds start_kinds = endKinds(start.kappa), goal_kinds = endKinds(goal.kappa);
  // A transition at the start plays the role of a previous turn's A2; at the goal, B1's.
  for (int i = 0; i < start_kinds.size; ++i)
    starts[i] = makeStartEnd(start_kinds.kinds[i], start, sigma.a1, sigma.a2, bounds.kappa_max);
  for (int i = 0; i < goal_kinds.size; ++i)
    goals[i] = makeGoalEnd(goal_kinds.kinds[i], goal, sigma.b2, sigma.b1, bounds.kappa_max);
  struct Pairing {
    const End *s, *g;
    double bound;
  };
  std::array<Pairing, 4> pairings;
  int count = 0;
  for (int i = 0; i < start_kinds.size; ++i)
    for (int j = 0; j < goal_kinds.size; ++j) {
      const Pairing p{&starts[i], &goals[j], (position(goals[j].core) - position(starts[i].core)).norm() +
                                                 fixedLength(starts[i]) + fixedLength(goals[j])};
      int k = count++;  // insertion, in order of bound
      for (; k > 0 && pairings[k - 1].bound > p.bound; --k) pairings[k] = pairings[k - 1];
      pairings[k] = p;
    }
  CoreSolution best;
  const End *best_start = nullptr, *best_goal = nullptr;
  const double length_limit = maxLength(start, goal, bounds);
  auto search = [&](Ways ways) {
    for (int i = 0; i < count && pairings[i].bound < best.length; ++i) {
      // Nor is it shorter than a Dubins path at κmax: worth computing once a
      // path is found, to skip a scan.
      const End &s = *pairings[i].s, &g = *pairings[i].g;
      if (std::isfinite(best.length) &&
          dubinsLength(s.core, g.core, bounds.kappa_max) + fixedLength(s) + fixedLength(g) >= best.length)
        continue;
      const CoreSolution sol = solveCore(Core{s, g, sigma, bounds.kappa_max, length_limit, ways}, best.length);
      if (sol.length < best.length) {
        best = sol;
        best_start = &s;
        best_goal = &g;
      }
    }
  };
  search(Ways{});
  // Only where no turn the short way joins the ends, a loop (paper §2.2: any
  // target configuration): goals nearly parallel or antiparallel behind or
  // beside the start. Where the short ways have a path, it stands.
  // One loop first, both turns the long way only where one is not enough.
  if (!std::isfinite(best.length) && loops == Loops::when_needed) {
    search(Ways{true, false});
    search(Ways{false, true});
    if (!std::isfinite(best.length)) search(Ways{true, true});
  }
  if (!std::isfinite(best.length)) return noSolution("no DCC path satisfies the bounds for this query");
  return {PlanStatus::ok, "", assemble(start, *best_start, *best_goal, best)};
}

// Plans are made with the start at the origin: a path does not depend on
// where it lies, and near the origin positions keep all their digits (1e9 m
// out a double resolves only 1.2e-7 m, coarser than the root tolerances). The
// segments are then laid out from the actual start and checked there.
template <typename Planner>
PlanResult planFromOrigin(const Configuration& start, const Configuration& goal, Planner&& plan) {
  Draft draft = plan(Configuration{0.0, 0.0, start.theta, start.kappa},
                     Configuration{goal.x - start.x, goal.y - start.y, goal.theta, goal.kappa});
  // The path is laid out in place and the one result returned (no Path moved).
  PlanResult result{draft.status, std::move(draft.message),
                    draft.status == PlanStatus::ok ? Path(start, std::move(draft.segments)) : Path()};
  if (result.ok())
    if (auto miss = goalMiss(result.path, goal)) result = errorResult(std::move(*miss));
  return result;
}

}  // namespace

PlanResult planScc(const Configuration& start, const Configuration& goal,
                   const CurvatureBounds& bounds, double alpha1, double alpha2) {
  if (auto e = checkQuery(start, goal, bounds, {{"a1", alpha1}, {"a2", alpha2}})) return errorResult(*e);
  if (start.kappa != 0.0 || goal.kappa != 0.0)
    return errorResult("an SCC path needs start.kappa = goal.kappa = 0 (use planDcc)");
  return planFromOrigin(start, goal, [&](const Configuration& s, const Configuration& g) {
    return sccFromOrigin(s, g, bounds, alpha1, alpha2);
  });
}

PlanResult planDcc(const Configuration& start, const Configuration& goal,
                   const CurvatureBounds& bounds, const ClothoidAlphas& alphas, Loops loops) {
  if (auto e = checkQuery(start, goal, bounds,
                          {{"a1", alphas.a1}, {"a2", alphas.a2}, {"b1", alphas.b1}, {"b2", alphas.b2}}))
    return errorResult(*e);
  return planFromOrigin(start, goal, [&](const Configuration& s, const Configuration& g) {
    return dccFromOrigin(s, g, bounds, alphas, loops);
  });
}

PlanResult planSmoothDcc(const Configuration& start, const Configuration& goal,
                         const CurvatureBounds& bounds, double sigma_hint) {
  if (auto e = checkQuery(start, goal, bounds, {})) return errorResult(*e);
  return planFromOrigin(start, goal, [&](const Configuration& s, const Configuration& g) {
    return smoothDccFromOrigin(s, g, bounds, sigma_hint);
  });
}

}  // namespace ccpilot::geometry
