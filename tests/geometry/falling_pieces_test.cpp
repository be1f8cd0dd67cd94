// What lets the planner solve a stretch of lC's window from its ends alone:
// the bounds on a turn's displacement and on how fast it moves with the
// deflection (src/geometry/scc_turn.hpp, turnBounds), checked against
// central differences of the turns themselves over random shapes, and the
// certificate built on them (misalignmentFallsAcross, dcc_core.hpp), checked
// against the misalignment itself on random stretches of random cores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "../../src/geometry/dcc_core.hpp"
#include "../../src/geometry/scc_turn.hpp"

namespace ccpilot::geometry {
namespace {

using planning::makeTurn;
using planning::TurnShape;
using planning::Vec;

// By the out-of-line makeTurn, which makes the shape itself.
Vec displacement(double deflection, const TurnShape& shape) {
  return makeTurn(deflection, shape.sigma1, shape.sigma2, shape.kappa_max).displacement;
}

double length(double deflection, const TurnShape& shape) {
  return makeTurn(deflection, shape.sigma1, shape.sigma2, shape.kappa_max).length();
}

TEST(TurnBounds, BoundTheDisplacementAndItsRateOverRandomShapes) {
  std::mt19937_64 rng(31);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  double worst_bend = 0.0, worst_stretch = 0.0, worst_capped = 0.0;  // largest share of a bound used
  for (int shape_index = 0; shape_index < 200; ++shape_index) {
    const double kappa_max = std::exp(uniform(std::log(0.05), std::log(5.0)));
    // On the heap: GCC 12 warns, wrongly, that a local shape's lazily made
    // geometry may be read uninitialised.
    const auto made = std::make_unique<TurnShape>(std::exp(uniform(std::log(0.01), std::log(3.0))),
                                                  std::exp(uniform(std::log(0.01), std::log(3.0))), kappa_max);
    const TurnShape& shape = *made;
    const double cap = kappa_max * kappa_max / shape.sigma_peak;  // |δ| from which the turn is capped
    for (bool capped : {false, true}) {
      const double low = capped ? cap : 0.0, high = std::min(capped ? kPi : cap, kPi);
      if (!(high > low)) continue;
      const double largest = low + uniform(0.05, 1.0) * (high - low);
      const planning::TurnBounds bounds = turnBounds(shape, capped, largest);
      for (int k = 1; k <= 200; ++k) {
        const double magnitude = low + (largest - low) * k / 200.0;
        const double h = 1e-6 * std::min(magnitude - low + 1e-3, largest - low);
        if (!(magnitude - h > low) || magnitude + h > high) continue;
        for (double sign : {-1.0, 1.0}) {
          const double deflection = sign * magnitude;
          const Vec d = displacement(deflection, shape);
          EXPECT_LE(d.norm(), bounds.displacement * (1.0 + 1e-9)) << "|D| at " << deflection;
          // dD/d|δ|, and the first term of it, u(δ) dT/d|δ|, by central differences.
          const Vec rate = (displacement(sign * (magnitude + h), shape) - displacement(sign * (magnitude - h), shape)) /
                           (2.0 * h);
          const double length_rate = (length(sign * (magnitude + h), shape) - length(sign * (magnitude - h), shape)) /
                                     (2.0 * h);
          if (capped) {
            EXPECT_LE(rate.norm(), bounds.bend_rate * (1.0 + 1e-5)) << "capped |D'| at " << deflection;
            worst_capped = std::max(worst_capped, rate.norm() / bounds.bend_rate);
            continue;
          }
          const Vec bend = rate - length_rate * planning::unit(deflection);
          EXPECT_LE(bend.norm(), bounds.bend_rate * (1.0 + 1e-5) + 1e-9) << "|D' - u T'| at " << deflection;
          const double stretch = std::abs(std::sin(deflection)) * length_rate;
          EXPECT_LE(stretch, bounds.stretch_rate * (1.0 + 1e-5) + 1e-9) << "|sin d| T' at " << deflection;
          worst_bend = std::max(worst_bend, bend.norm() / bounds.bend_rate);
          worst_stretch = std::max(worst_stretch, stretch / bounds.stretch_rate);
        }
      }
    }
  }
  std::printf("largest share of a bound reached: bend %.3f, stretch %.3f, capped %.3f\n", worst_bend, worst_stretch,
              worst_capped);
  // The capped rate is exact (a rotation about the arc's centre).
  EXPECT_GT(worst_capped, 1.0 - 1e-6);
}


// On random stretches of the window of random cores (the peer's shape and
// random ones) where each turn keeps its side of the cap and neither wraps,
// every stretch the certificate passes has g falling across 400 samples.
// The certificate is no formality: with its bounds taken as 0 this test
// fails (in a run of 316 000 such stretches, 249 do not fall).
TEST(MisalignmentFallsAcross, CertifiedStretchesFall) {
  using namespace planning;
  std::mt19937_64 rng(5);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto log_uniform = [&](double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); };
  long certified = 0, tried = 0;
  for (int query = 0; query < 40000; ++query) {
    const bool peer = query % 2 == 0;
    const double kappa_max = peer ? 1.0 : log_uniform(0.05, 5.0);
    const Sharpness sigma = peer ? Sharpness{1, 1, 1, 1}
                                 : Sharpness{log_uniform(0.01, 3.0), log_uniform(0.01, 3.0), log_uniform(0.01, 3.0),
                                             log_uniform(0.01, 3.0)};
    const End start = makeStartEnd(EndKind::plain, {0, 0, uniform(-kPi, kPi), 0}, sigma.a1, sigma.a2, kappa_max);
    const End goal =
        makeGoalEnd(EndKind::plain, {uniform(-20, 20), uniform(-20, 20), uniform(-kPi, kPi), 0}, sigma.b2, sigma.b1,
                    kappa_max);
    const Core core(start, goal, sigma, kappa_max, kInf);
    const double reach = core.shape_a.reach() + core.shape_b.reach();
    if (!(core.chord_length > reach)) continue;  // no window
    const double centre = std::atan2(cross(core.u_a, core.chord), core.u_a.dot(core.chord));
    const double half_width = std::asin(reach / core.chord_length);
    const double cap_a = kappa_max * kappa_max / core.shape_a.sigma_peak;
    const double cap_b = kappa_max * kappa_max / core.shape_b.sigma_peak;
    for (int stretch = 0; stretch < 4; ++stretch) {
      double x0 = uniform(-half_width, half_width), x1 = uniform(-half_width, half_width);
      if (x0 > x1) std::swap(x0, x1);
      // Each turn on one side of its cap, bending one way, not wrapping.
      auto side = [](double deflection, double cap) {
        return deflection > cap ? 2 : deflection > 0 ? 1 : deflection > -cap ? -1 : -2;
      };
      const double middle = wrapNear(centre + 0.5 * (x0 + x1));
      const int side_a = side(middle, cap_a), side_b = side(wrapNear(core.turning - middle), cap_b);
      bool one_piece = true;
      for (int k = 0; k <= 50 && one_piece; ++k) {
        const double offset = (centre + x0 + (x1 - x0) * k / 50.0) - (centre + 0.5 * (x0 + x1));
        const double a = middle + offset, b = wrapNear(core.turning - middle) - offset;
        one_piece = std::abs(a) < kPi && std::abs(b) < kPi && side(a, cap_a) == side_a && side(b, cap_b) == side_b;
      }
      if (!one_piece) continue;
      ++tried;
      if (!misalignmentFallsAcross(core, x0, x1, middle, std::abs(side_a) == 2, std::abs(side_b) == 2)) continue;
      ++certified;
      double previous = kInf;
      for (int k = 0; k <= 400; ++k) {
        const Core::Eval e = core.evaluate(middle + (x0 + (x1 - x0) * k / 400.0) - 0.5 * (x0 + x1));
        const double g = cross(e.u_c, e.residual);
        ASSERT_LT(g, previous) << "query " << query << ", offsets " << x0 << " .. " << x1 << ", sample " << k;
        previous = g;
      }
    }
  }
  std::printf("stretches %ld, certified %ld\n", tried, certified);
  EXPECT_GT(certified, tried / 2);  // the peer's stretches mostly pass: the planner relies on it for speed, not truth
}

}  // namespace
}  // namespace ccpilot::geometry
