#include "line_free_dcc.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "dcc_core.hpp"

namespace ccpilot::geometry::planning {

namespace {

// Which turn of a line-free path is pinned to vanish: the rest of an earlier
// line-free plan, from a point past its first turn's peak, has one turn (or
// none) left, and there R(θC) has a cusp Newton cannot converge on.
enum class Vanished { none, a, b, both };

// θ of an end's κ = 0 configuration is the configuration's θ + shift/σ when
// its clothoid has sharpness σ (makeStartEnd, makeGoalEnd).
double headingShift(EndKind kind, double kappa, bool at_goal) {
  const double half_square = 0.5 * std::copysign(kappa * kappa, kappa);
  if (kind == EndKind::plain) return 0.0;
  return (kind == EndKind::sitting) == at_goal ? half_square : -half_square;
}

// The ends' unwinding clothoids are at most this many times the start-goal distance long.
constexpr double kMaxEndUnwindOverDistance = 8.0;

// The line-free DCC for one choice of end treatments: four clothoids of one
// sharpness σ and no lines, R(σ, θC) = 0 (eq. 17 with lA = lC = lB = 0).
class LineFree {
 public:
  struct Candidate {
    double sigma = kInf;
    End s, g;
    CoreSolution sol;  // length ∞ where a sitting end is not met
  };

  LineFree(EndKind sk, EndKind gk, const Configuration& start, const Configuration& goal,
           const CurvatureBounds& bounds)
      : sk_(sk), gk_(gk), start_(start), goal_(goal), bounds_(bounds),
        // Newton stays above a quarter of σmin, and where the clothoids that
        // unwind the ends' curvature (κ/σ long) stay within a few times the
        // distance: far below, they grow without limit and evaluating them
        // costs as much. Above σmax it may go on, so that the message can say
        // which sharpness the goal needs.
        log_sigma_low_(std::log(std::max(
            bounds.sigma_min / 4.0, (std::abs(start.kappa) + std::abs(goal.kappa)) /
                                        (kMaxEndUnwindOverDistance * std::hypot(goal.x - start.x, goal.y - start.y))))),
        tolerance_(kLineFreeTolerance * (1.0 + std::hypot(goal.x - start.x, goal.y - start.y))) {}

  // R at (ln σ, θC), with turn A, B or both pinned to vanish (θC then unused);
  // `c` is the path it describes.
  Vec residual(double log_sigma, double theta_c, Vanished vanished, Candidate& c) const {
    if (!(log_sigma >= log_sigma_low_)) return Vec(kInf, kInf);
    const double sigma = std::exp(log_sigma);
    c.sigma = sigma;
    c.s = makeStartEnd(sk_, start_, sigma, sigma, bounds_.kappa_max);
    c.g = makeGoalEnd(gk_, goal_, sigma, sigma, bounds_.kappa_max);
    const Core core{c.s, c.g, {sigma, sigma, sigma, sigma}, bounds_.kappa_max, kInf};
    Core::Eval e;
    switch (vanished) {
      case Vanished::none: e = core.evaluate(wrapNear(theta_c - c.s.core.theta)); break;
      case Vanished::a: e = core.evaluate(0.0); break;
      case Vanished::b: e = core.evaluate(core.turning); break;
      case Vanished::both: e = core.evaluate(0.0, 0.0, Vec(1.0, 0.0), core.u_a); break;
    }
    LineLengths none;
    c.sol = {none, e.a, e.b, e.valid && endsMet(core, e, none) ? totalLength(core, e, none) : kInf};
    return e.residual;
  }

  // Damped Newton in (ln σ, θC) from (σ0, θC0).
  std::optional<Candidate> solve(double sigma0, double theta_c0) const {
    Candidate c;
    Eigen::Vector2d x(std::log(sigma0), theta_c0);
    Vec f = residual(x[0], x[1], Vanished::none, c);
    for (int iteration = 0; iteration < kIterations && f.norm() > tolerance_; ++iteration) {
      Eigen::Matrix2d jacobian;
      Candidate probe;
      const Vec slope_sigma = (residual(x[0] + kStep, x[1], Vanished::none, probe) - f) / kStep;
      const Vec slope_theta = (residual(x[0], x[1] + kStep, Vanished::none, probe) - f) / kStep;
      jacobian << slope_sigma.x(), slope_theta.x(), slope_sigma.y(), slope_theta.y();
      if (!(std::abs(jacobian.determinant()) > 1e-300)) break;
      Eigen::Vector2d delta = -jacobian.partialPivLu().solve(Eigen::Vector2d(f.x(), f.y()));
      const double limit = std::max(std::abs(delta[0]) / 2.0, std::abs(delta[1]) / 0.3);
      if (limit > 1.0) delta /= limit;  // keep each Newton step local
      if (!descend(x, delta, f, c, Vanished::none)) break;
    }
    return converged(f, c, tolerance_);
  }

  // The path at σ with a turn vanished, if it closes (as in solveSharpness):
  // the rest of a plan from a point past its first turn's peak, at once.
  std::optional<Candidate> closesVanished(double sigma, Vanished vanished) const {
    Candidate c;
    return converged(residual(std::log(sigma), 0.0, vanished, c), c, tolerance_ + kDegenerateMiss);
  }

  // Gauss–Newton in ln σ alone from σ0, with a turn pinned to vanish: R is
  // then two equations in one unknown, met only by the rest of a plan of that
  // shape (which the hint of its sharpness starts at), and only as closely as
  // that plan met its goal: up to kDegenerateMiss.
  std::optional<Candidate> solveSharpness(double sigma0, Vanished vanished) const {
    double x = std::log(sigma0);
    Candidate c;
    Vec f = residual(x, 0.0, vanished, c);
    auto at = [&](double log_sigma, Candidate& trial) { return residual(log_sigma, 0.0, vanished, trial); };
    gaussNewton(x, f, c, at);
    return converged(f, c, tolerance_ + kDegenerateMiss);
  }

  // Gauss–Newton in θC alone at σ from θC0, for the rest of a plan at that
  // sharpness (as closely as in solveSharpness). The unknown is w = ±√|δ| of
  // the smaller turn at θC0, δ = w|w|: R has a cusp where a turn vanishes,
  // and the small turn of a lane change's rest lies next to it.
  std::optional<Candidate> solveTurn(double sigma, double theta_c0) const {
    Candidate c;
    residual(std::log(sigma), theta_c0, Vanished::none, c);
    const double deflection_a = wrapNear(theta_c0 - c.s.core.theta);
    const double deflection_b = wrapNear(wrapNear(c.g.core.theta - c.s.core.theta) - deflection_a);
    const bool of_a = std::abs(deflection_a) <= std::abs(deflection_b);
    const double deflection0 = of_a ? deflection_a : deflection_b;
    return solveTurn(sigma, of_a, std::copysign(std::sqrt(std::abs(deflection0)), deflection0));
  }
  // The same from w0 of turn A (`of_a`) or B; from w0 = 0, where that turn
  // vanishes, Gauss–Newton goes down the side where it bends the right way.
  std::optional<Candidate> solveTurn(double sigma, bool of_a, double w0) const {
    const double log_sigma = std::log(sigma);
    Candidate c;
    residual(log_sigma, 0.0, Vanished::none, c);
    const double theta_a = c.s.core.theta;
    const double turning = wrapNear(c.g.core.theta - theta_a);
    double x = w0;
    auto at = [&](double w, Candidate& trial) {
      const double deflection = w * std::abs(w);
      return residual(log_sigma, theta_a + (of_a ? deflection : turning - deflection), Vanished::none, trial);
    };
    Vec f = at(x, c);
    gaussNewton(x, f, c, at);
    return converged(f, c, tolerance_ + kDegenerateMiss);
  }

  // Both turns vanished: the path is the ends' clothoids alone, so θA(σ) = θB(σ)
  // fixes σ in closed form (θ + shift/σ at either end) and the core's chord
  // must vanish too.
  std::optional<Candidate> solveEmptyCore() const {
    const double turning = wrapAngle(goal_.theta - start_.theta);
    const double sigma = (headingShift(sk_, start_.kappa, false) - headingShift(gk_, goal_.kappa, true)) / turning;
    if (!(sigma > 0.0) || !std::isfinite(sigma)) return std::nullopt;
    Candidate c;
    const Vec f = residual(std::log(sigma), 0.0, Vanished::both, c);
    if (!(f.norm() <= kDegenerateMiss) || !std::isfinite(c.sol.length)) return std::nullopt;
    return c;
  }

  // Starting points: the small-angle symmetric lane change σ ≈ 32 d / L³
  // (dcc-method.md) for the chord at σ0, and θC from the chord or at the goal heading.
  double laneChangeSharpness(double sigma0) const {
    Candidate c;
    residual(std::log(sigma0), 0.0, Vanished::none, c);
    const Vec chord = rotate(position(c.g.core) - position(c.s.core), -c.s.core.theta);
    return chord.x() > 0.0 && chord.y() != 0.0 ? 32.0 * std::abs(chord.y()) / std::pow(chord.x(), 3) : 0.0;
  }
  // θC where |R| has its deepest local minima over θC at σ0, the deepest
  // first: at the hint, one of them is the rest of the plan. Sampled as the
  // DCC scan does (scanCore) and evenly in √|δ| of either turn, for R has a
  // cusp where a turn vanishes and road turns are small (1e-3 rad and less).
  std::vector<double> scannedThetaGuesses(double sigma0, int count) const {
    constexpr int kSamples = 24;  // per turn
    Candidate c;
    residual(std::log(sigma0), 0.0, Vanished::none, c);
    const Core core{c.s, c.g, {sigma0, sigma0, sigma0, sigma0}, bounds_.kappa_max, kInf};
    const Scan scan = scanCore(core);
    std::vector<std::pair<double, double>> samples;  // (δA, |R|)
    for (int i = 0; i < scan.size; ++i) samples.push_back({scan.deflection[i], scan.eval[i].residual.norm()});
    for (int i = 0; i < kSamples; ++i) {
      const double u = std::sqrt(kPi) * (2.0 * (i + 0.5) / kSamples - 1.0);
      for (double deflection : {u * std::abs(u), wrapNear(core.turning - u * std::abs(u))})
        samples.push_back({deflection, core.evaluate(deflection).residual.norm()});
    }
    std::sort(samples.begin(), samples.end());
    std::vector<std::pair<double, double>> minima;  // (|R|, θC)
    for (int i = 0; i < int(samples.size()); ++i) {
      const double r = samples[i].second;
      if ((i == 0 || r <= samples[i - 1].second) && (i + 1 == int(samples.size()) || r <= samples[i + 1].second))
        minima.push_back({r, c.s.core.theta + samples[i].first});
    }
    std::sort(minima.begin(), minima.end());
    std::vector<double> theta;
    for (int i = 0; i < int(minima.size()) && i < count; ++i) theta.push_back(minima[i].second);
    return theta;
  }
  std::array<double, 2> thetaGuesses(double sigma0) const {
    Candidate c;
    residual(std::log(sigma0), 0.0, Vanished::none, c);
    const double theta_a = c.s.core.theta, theta_b = c.g.core.theta;
    const Vec chord = position(c.g.core) - position(c.s.core);
    const double theta_chord = std::atan2(chord.y(), chord.x());
    return {theta_a + 2.0 * wrapAngle(theta_chord - theta_a) - 0.5 * wrapAngle(theta_b - theta_a), theta_b};
  }

 private:
  static constexpr int kIterations = 25;
  static constexpr double kStep = 1e-7;  // finite-difference step in ln σ and θC
  // Closure of a line-free solution, per metre of start–goal distance: ten
  // times the rounding of R over a few hundred metres, and far inside
  // kDegenerateMiss, so that replans of the plan's rest find it closed.
  static constexpr double kLineFreeTolerance = 1e-13;

  // Minimises |R(x)| from x by Gauss–Newton steps (at most 2 in x), each
  // halved until |R| decreases; `at` evaluates R and the candidate at x.
  template <typename Residual>
  void gaussNewton(double& x, Vec& f, Candidate& c, Residual&& at) const {
    for (int iteration = 0; iteration < kIterations && f.norm() > tolerance_; ++iteration) {
      Candidate trial;
      const Vec slope = (at(x + kStep, trial) - f) / kStep;
      if (!(slope.squaredNorm() > 0.0)) return;
      const double step = std::clamp(-slope.dot(f) / slope.squaredNorm(), -2.0, 2.0);
      double lambda = 1.0;
      Vec f_trial = at(x + step, trial);
      while (!(f_trial.norm() < f.norm()) && lambda > 1e-4) {
        lambda *= 0.5;
        f_trial = at(x + lambda * step, trial);
      }
      if (!(f_trial.norm() < f.norm())) return;
      x += lambda * step;
      f = f_trial;
      c = trial;
    }
  }

  // A step from x along delta, halved until |R| decreases; false if it does not.
  bool descend(Eigen::Vector2d& x, const Eigen::Vector2d& delta, Vec& f, Candidate& c, Vanished vanished) const {
    double lambda = 1.0;
    Candidate trial;
    Vec f_trial = residual(x[0] + delta[0], x[1] + delta[1], vanished, trial);
    while (!(f_trial.norm() < f.norm()) && lambda > 1e-4) {
      lambda *= 0.5;
      f_trial = residual(x[0] + lambda * delta[0], x[1] + lambda * delta[1], vanished, trial);
    }
    if (!(f_trial.norm() < f.norm())) return false;
    x += lambda * delta;
    f = f_trial;
    c = trial;
    return true;
  }

  std::optional<Candidate> converged(const Vec& f, const Candidate& c, double tolerance) const {
    if (!(f.norm() <= tolerance) || !std::isfinite(c.sol.length)) return std::nullopt;
    return c;
  }

  EndKind sk_, gk_;
  const Configuration& start_;
  const Configuration& goal_;
  const CurvatureBounds& bounds_;
  double log_sigma_low_;
  double tolerance_;
};

}  // namespace

Draft smoothDccFromOrigin(const Configuration& start, const Configuration& goal,
                          const CurvatureBounds& bounds, double sigma_hint) {
  const double slack = kRoundingSlack * bounds.sigma_max;
  auto in_bounds = [&](double sigma) {
    return sigma <= bounds.sigma_max + slack && sigma >= bounds.sigma_min - slack;
  };
  // A hint outside the bounds (the plan of another speed) is no rest to keep.
  const bool hinted = sigma_hint > 0.0 && std::isfinite(sigma_hint) && in_bounds(sigma_hint);
  // A path at the hint's sharpness is the rest of the plan the hint came from:
  // it comes first, so that replanning a manoeuvre keeps its sharpness
  // profile; otherwise the smallest sharpness within the bounds, and outside
  // them the one nearest, for the message.
  auto at_hint = [&](double sigma) { return hinted && std::abs(sigma - sigma_hint) <= 1e-9 * sigma_hint; };
  auto better = [&](const LineFree::Candidate& c, const LineFree::Candidate& than) {
    if (!std::isfinite(than.sigma)) return true;
    if (at_hint(c.sigma) != at_hint(than.sigma)) return at_hint(c.sigma);
    if (at_hint(c.sigma)) return c.sol.length < than.sol.length;
    if (in_bounds(c.sigma) != in_bounds(than.sigma)) return in_bounds(c.sigma);
    if (in_bounds(c.sigma)) return c.sigma < than.sigma;
    return std::abs(std::log(c.sigma / bounds.sigma_max)) < std::abs(std::log(than.sigma / bounds.sigma_max));
  };
  LineFree::Candidate best;
  auto consider = [&](const std::optional<LineFree::Candidate>& c) {
    if (c && better(*c, best)) best = *c;
  };
  std::vector<LineFree> problems;
  for (EndKind sk : endKinds(start.kappa))
    for (EndKind gk : endKinds(goal.kappa)) problems.emplace_back(sk, gk, start, goal, bounds);
  // The rest of a plan at the hint: with one turn or none left, it closes at
  // once; with both, θC at σ = hint; then σ with a turn pinned.
  if (hinted) {
    auto done = [&] { return at_hint(best.sigma); };
    for (const LineFree& p : problems) {
      if (!done()) consider(p.closesVanished(sigma_hint, Vanished::a));
      if (!done()) consider(p.closesVanished(sigma_hint, Vanished::b));
      if (!done()) consider(p.solveEmptyCore());
    }
    for (const LineFree& p : problems)
      for (double theta_c0 : p.thetaGuesses(sigma_hint))
        if (!done()) consider(p.solveTurn(sigma_hint, theta_c0));
    for (const LineFree& p : problems) {
      for (bool of_a : {true, false})
        if (!done()) consider(p.solveTurn(sigma_hint, of_a, 0.0));
      if (!done()) consider(p.solveSharpness(sigma_hint, Vanished::a));
      if (!done()) consider(p.solveSharpness(sigma_hint, Vanished::b));
    }
    // From the chord's guesses θC may settle elsewhere: then from the deepest
    // minima of |R| over θC.
    for (const LineFree& p : problems)
      for (double theta_c0 : done() ? std::vector<double>{} : p.scannedThetaGuesses(sigma_hint, 3))
        if (!done()) consider(p.solveTurn(sigma_hint, theta_c0));
    if (done()) return {PlanStatus::ok, "", assemble(start, best.s, best.g, best.sol)};
  }
  // Newton from the small-angle lane change's sharpness, then σmax: as the
  // plan the hint came from was found, if it was planned afresh.
  for (const LineFree& p : problems) {
    std::vector<double> sigma_guesses;
    if (const double sigma = p.laneChangeSharpness(bounds.sigma_max); sigma > 0.0)
      sigma_guesses.push_back(sigma);
    sigma_guesses.push_back(bounds.sigma_max);
    std::optional<LineFree::Candidate> found;
    for (double sigma0 : sigma_guesses) {
      for (double theta_c0 : p.thetaGuesses(sigma0))
        if ((found = p.solve(sigma0, theta_c0))) break;
      if (found) break;
    }
    consider(found);
    if (!hinted) consider(p.solveEmptyCore());
  }
  if (!std::isfinite(best.sigma)) return noSolution("no line-free DCC path reaches the goal");
  if (!in_bounds(best.sigma)) {
    std::ostringstream msg;
    msg << "the line-free path needs sharpness " << best.sigma << " 1/m^2, outside ["
        << bounds.sigma_min << ", " << bounds.sigma_max << "]";
    return noSolution(msg.str());
  }
  return {PlanStatus::ok, "", assemble(start, best.s, best.g, best.sol)};
}

}  // namespace ccpilot::geometry::planning
