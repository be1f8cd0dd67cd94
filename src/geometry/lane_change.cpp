#include "ccpilot/geometry/lane_change.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include <Eigen/Dense>

#include "query_checks.hpp"

namespace ccpilot::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Newton works on ln σ within this factor of the bounds: far outside them the
// clothoids grow as κ/σ and say nothing about an admissible answer.
constexpr double kSharpnessSearchFactor = 4.0;
// Lengths down to this count as zero (a replan exactly at a clothoid's end).
constexpr double kLengthRounding = 1e-9;  // [m]
constexpr double kBoundsSlack = 1e-9;     // relative
// The rest of an earlier plan comes back at its σ to about the solver's
// tolerance over the sensitivity of the end pose to σ (≈ 1e-9 relative).
constexpr double kSameSharpness = 1e-6;   // relative
// Newton converges in a handful of steps from the guesses below (quadratically
// where the residual can vanish); a solve still short of it after this many
// has no zero to find.
constexpr int kMaxIterations = 12;
constexpr double kRefinement = 1e-3;        // iterate down to this fraction of the tolerance
constexpr double kMinStepFraction = 1.0 / 64.0;  // backtracking gives up below this step
constexpr double kMaxLengthOverDistance = 2.0;   // longest profile tried, over the start-goal distance

// Where the start lies in the profile, i.e. which clothoids are still ahead:
// all four, the middle pair (one clothoid of one slope through κb) and the
// last, or only the last.
enum class Phase { first, middle, last };

// The unknowns of a phase: ln σ, then the free lengths.
using Unknowns = Eigen::VectorXd;

int unknownCount(Phase phase) { return phase == Phase::first ? 3 : phase == Phase::middle ? 2 : 1; }

struct Ends {
  double kappa_start, kappa_base, kappa_goal;
};

// The clothoids still ahead (a fixed array: the solver evaluates thousands).
struct Profile {
  std::array<Segment, 4> segments;
  int count = 0;
  std::vector<Segment> toVector() const { return {segments.begin(), segments.begin() + count}; }
  Configuration end(Configuration q) const {
    for (int i = 0; i < count; ++i) {
      q.kappa = segments[i].kappa;
      q = advance(q, segments[i].sigma, segments[i].length);
    }
    return q;
  }
};

// The profile's segments for a phase: the lengths not among the unknowns
// follow from κ reaching κb at the junction and κ1 at the goal.
Profile profile(Phase phase, int side, const Unknowns& u, const Ends& k) {
  const double slope = side * std::exp(u[0]);
  switch (phase) {
    case Phase::first: {
      const double l1 = u[1], l3 = u[2];
      const double peak1 = k.kappa_start + slope * l1;
      const double l2 = (peak1 - k.kappa_base) / slope;
      const double peak2 = k.kappa_base - slope * l3;
      const double l4 = (k.kappa_goal - peak2) / slope;
      return {{{{l1, k.kappa_start, slope}, {l2, peak1, -slope}, {l3, k.kappa_base, -slope}, {l4, peak2, slope}}}, 4};
    }
    case Phase::middle: {
      const double l23 = u[1];
      const double peak2 = k.kappa_start - slope * l23;
      return {{{{l23, k.kappa_start, -slope}, {(k.kappa_goal - peak2) / slope, peak2, slope}}}, 2};
    }
    case Phase::last:
      return {{{{(k.kappa_goal - k.kappa_start) / slope, k.kappa_start, slope}}}, 1};
  }
  return {};
}

struct Solved {
  double sigma = kInf;
  std::vector<Segment> segments;
};

// Gauss–Newton on the end pose (x, y and heading scaled to a length): square
// for the first phase, over-determined for the later ones, where only the
// rest of an earlier plan makes the residual vanish.
std::optional<Solved> solve(Phase phase, int side, Unknowns u, const Configuration& start, const Configuration& goal,
                            const Ends& k, const CurvatureBounds& bounds) {
  const double distance = std::hypot(goal.x - start.x, goal.y - start.y);
  const double heading_scale = 0.25 * distance + 1e-3;  // [m/rad]
  const double log_low = std::log(bounds.sigma_min / kSharpnessSearchFactor);
  const double log_high = std::log(bounds.sigma_max * kSharpnessSearchFactor);
  auto residual = [&](const Unknowns& x) -> Eigen::Vector3d {
    if (!(x[0] >= log_low && x[0] <= log_high)) return Eigen::Vector3d::Constant(kInf);
    const Profile p = profile(phase, side, x, k);
    // A profile much longer than the way to the goal, or turning more than a
    // full circle, winds round (a small σ between distant curvatures): no
    // lane change, and costly to evaluate (the cost grows with the turning).
    double length = 0.0, turning = 0.0;
    for (int i = 0; i < p.count; ++i) {
      const Segment& g = p.segments[i];
      length += std::abs(g.length);
      turning += std::max(std::abs(g.kappa), std::abs(g.kappa + g.sigma * g.length)) * std::abs(g.length);
    }
    if (!(length <= kMaxLengthOverDistance * distance + 1.0 && turning <= 2.0 * kPi))
      return Eigen::Vector3d::Constant(kInf);
    const Configuration end = p.end(start);
    return {end.x - goal.x, end.y - goal.y, heading_scale * wrapAngle(end.theta - goal.theta)};
  };
  const double tolerance = 1e-10 * (1.0 + distance);
  Eigen::Vector3d r = residual(u);
  const double initial = r.norm();
  const int n = int(u.size());
  // Iterate well past the acceptance tolerance: a replan from this plan's end
  // region must find a residual below its own, smaller, tolerance.
  for (int iteration = 0; iteration < kMaxIterations && r.norm() > kRefinement * tolerance; ++iteration) {
    // Over-determined phases have a zero only on an earlier plan, which
    // Gauss–Newton closes in on at once; no progress means there is none.
    if (n < 3 && iteration >= 3 && r.norm() > 0.1 * initial) break;
    Eigen::MatrixXd jacobian(3, n);
    for (int j = 0; j < n; ++j) {
      Unknowns probe = u;
      const double h = j == 0 ? 1e-7 : 1e-7 * (1.0 + std::abs(u[j]));
      probe[j] += h;
      jacobian.col(j) = (residual(probe) - r) / h;
    }
    if (!jacobian.allFinite()) return std::nullopt;
    Unknowns step = jacobian.colPivHouseholderQr().solve(-r);
    // Keep each step local: at most a factor e in σ and half the distance in length.
    double limit = std::abs(step[0]);
    for (int j = 1; j < n; ++j) limit = std::max(limit, std::abs(step[j]) / (0.5 * distance + 1e-3));
    if (limit > 1.0) step /= limit;
    double lambda = 1.0;
    Eigen::Vector3d trial = residual(u + step);
    while (!(trial.norm() < r.norm()) && lambda > kMinStepFraction) {
      lambda *= 0.5;
      trial = residual(u + lambda * step);
    }
    if (!(trial.norm() < r.norm())) break;
    u += lambda * step;
    r = trial;
  }
  if (!(r.norm() <= tolerance)) return std::nullopt;
  std::vector<Segment> segments = profile(phase, side, u, k).toVector();
  for (const Segment& s : segments)
    if (!(s.length >= -kLengthRounding)) return std::nullopt;
  return Solved{std::exp(u[0]), std::move(segments)};
}

// The unknowns at which an earlier plan's rest (its clothoids grouped into
// runs of one sharpness sign) solves its phase: a warm start that needs no
// Newton step when the vehicle is still on that plan.
struct WarmStart {
  Phase phase;
  int side;
  Unknowns u;
};

std::optional<WarmStart> warmStart(const Path& previous, const Ends& k) {
  std::vector<std::pair<int, double>> runs;  // (sign of σ, length)
  double sigma = 0.0;
  for (const Segment& segment : previous.segments()) {
    if (segment.sigma == 0.0) return std::nullopt;  // not a line-free profile
    const int sign = segment.sigma > 0.0 ? +1 : -1;
    sigma = std::abs(segment.sigma);
    if (!runs.empty() && runs.back().first == sign) runs.back().second += segment.length;
    else runs.emplace_back(sign, segment.length);
  }
  if (runs.empty() || runs.size() > 3) return std::nullopt;
  const Phase phase = runs.size() == 3 ? Phase::first : runs.size() == 2 ? Phase::middle : Phase::last;
  const int side = phase == Phase::middle ? -runs.front().first : runs.front().first;
  Unknowns u(unknownCount(phase));
  u[0] = std::log(sigma);
  if (phase == Phase::first) {
    const double slope = side * sigma;
    const double l2 = (k.kappa_start + slope * runs[0].second - k.kappa_base) / slope;
    u[1] = runs[0].second;
    u[2] = runs[1].second - l2;
  } else if (phase == Phase::middle) {
    u[1] = runs[0].second;
  }
  return WarmStart{phase, side, u};
}

std::optional<std::string> checkInput(const Configuration& start, const Configuration& goal,
                                      const CurvatureBounds& bounds, double base_kappa) {
  if (auto e = detail::checkBounds(bounds)) return e;
  if (auto e = detail::checkConfiguration(start, "start", bounds.kappa_max)) return e;
  if (auto e = detail::checkConfiguration(goal, "goal", bounds.kappa_max)) return e;
  if (std::isfinite(base_kappa) && std::abs(base_kappa) <= bounds.kappa_max) return std::nullopt;
  std::ostringstream msg;
  msg << "base_kappa must be finite with |base_kappa| <= kappa_max = " << bounds.kappa_max << " (got " << base_kappa
      << ")";
  return msg.str();
}

// Every phase and side from small-angle guesses: along the base arc the goal
// lies `ahead` and `offset` to the side. A replan (hint > 0) may start anywhere
// in the profile, a new plan starts it; the rest of an earlier plan, found
// again at the hinted σ, ends the search.
Solved searchProfiles(const Configuration& origin, const Configuration& goal, const Ends& k,
                      const CurvatureBounds& bounds, double ahead, double offset, double sigma_hint) {
  std::vector<double> sigma_guesses;
  if (sigma_hint > 0.0) sigma_guesses.push_back(sigma_hint);
  sigma_guesses.push_back(
      std::clamp(32.0 * std::abs(offset) / (ahead * ahead * ahead), bounds.sigma_min, bounds.sigma_max));
  std::vector<Phase> phases{Phase::first};
  if (sigma_hint > 0.0) phases.insert(phases.begin(), {Phase::last, Phase::middle});  // cheapest first
  const int toward = offset >= 0.0 ? +1 : -1;
  Solved best;
  for (int side : {toward, -toward}) {
    for (Phase phase : phases) {
      for (double sigma0 : sigma_guesses) {
        const double slope = side * sigma0;
        Unknowns u(unknownCount(phase));
        u[0] = std::log(sigma0);
        if (phase == Phase::first) {
          const double l = std::max(0.25 * (ahead - (k.kappa_start + k.kappa_goal - 2.0 * k.kappa_base) / slope),
                                    0.125 * ahead);
          u[1] = u[2] = l;
        } else if (phase == Phase::middle) {
          u[1] = std::max(0.5 * (ahead - (k.kappa_goal - k.kappa_start) / slope), 0.25 * ahead);
        }
        const auto solved = solve(phase, side, u, origin, goal, k, bounds);
        if (!solved) continue;
        if (std::abs(solved->sigma - sigma_hint) <= kSameSharpness * sigma_hint) return *solved;
        if (solved->sigma < best.sigma) best = *solved;
        break;  // the next guess would find the same profile
      }
    }
    if (std::isfinite(best.sigma)) break;  // away from the goal only if toward it fails
  }
  return best;
}

}  // namespace

PlanResult planLaneChange(const Configuration& start, const Configuration& goal, const CurvatureBounds& bounds,
                          double base_kappa, const Path& previous) {
  if (auto e = checkInput(start, goal, bounds, base_kappa)) return {PlanStatus::error, *e, {}};
  // Solved with the start at the origin, where positions keep all their digits.
  const Configuration origin{0.0, 0.0, start.theta, start.kappa};
  const Configuration relative_goal{goal.x - start.x, goal.y - start.y, goal.theta, goal.kappa};
  const Ends k{start.kappa, base_kappa, goal.kappa};
  // Small-angle guesses along the base arc: ahead X, offset d from that arc.
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  const double ahead = c * relative_goal.x + s * relative_goal.y;
  const double offset = -s * relative_goal.x + c * relative_goal.y - 0.5 * base_kappa * ahead * ahead;
  if (!(ahead > 0.0)) return {PlanStatus::no_solution, "the goal is not ahead of the start", {}};
  Solved best;
  if (const auto warm = warmStart(previous, k))
    if (auto solved = solve(warm->phase, warm->side, warm->u, origin, relative_goal, k, bounds)) best = *solved;
  if (!std::isfinite(best.sigma)) {
    const double sigma_hint = previous.empty() ? 0.0 : std::abs(previous.segments().front().sigma);
    best = searchProfiles(origin, relative_goal, k, bounds, ahead, offset, sigma_hint);
  }
  if (!std::isfinite(best.sigma)) {
    std::ostringstream msg;
    msg << "no line-free lane change with sharpness in [" << bounds.sigma_min / kSharpnessSearchFactor << ", "
        << bounds.sigma_max * kSharpnessSearchFactor << "] 1/m^2 reaches the goal";
    return {PlanStatus::no_solution, msg.str(), {}};
  }
  const double sigma_slack = kBoundsSlack * bounds.sigma_max;
  if (best.sigma > bounds.sigma_max + sigma_slack || best.sigma < bounds.sigma_min - sigma_slack) {
    std::ostringstream msg;
    msg << "the lane change needs sharpness " << best.sigma << " 1/m^2, outside [" << bounds.sigma_min << ", "
        << bounds.sigma_max << "]";
    return {PlanStatus::no_solution, msg.str(), {}};
  }
  for (Segment& segment : best.segments) {
    segment.length = std::max(segment.length, 0.0);
    const double kappa_end = segment.kappa + segment.sigma * segment.length;
    if (std::max(std::abs(segment.kappa), std::abs(kappa_end)) > bounds.kappa_max * (1.0 + kBoundsSlack)) {
      std::ostringstream msg;
      msg << "the lane change needs curvature " << std::max(std::abs(segment.kappa), std::abs(kappa_end))
          << " 1/m, above kappa_max " << bounds.kappa_max;
      return {PlanStatus::no_solution, msg.str(), {}};
    }
  }
  std::erase_if(best.segments, [](const Segment& segment) { return segment.length == 0.0; });
  return {PlanStatus::ok, "", Path(start, std::move(best.segments))};
}

}  // namespace ccpilot::geometry
