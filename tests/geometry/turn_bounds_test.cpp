// The bounds on a turn's displacement and on how fast it moves with the
// deflection (src/geometry/scc_turn.hpp, turnBounds), on which the planner
// certifies that lC's misalignment falls across a stretch of its window and
// solves the stretch from its ends alone: checked against central
// differences of the turns themselves over random shapes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../../src/geometry/scc_turn.hpp"

namespace ccpilot::geometry {
namespace {

using planning::makeTurn;
using planning::TurnShape;
using planning::Vec;

Vec displacement(double deflection, const TurnShape& shape) {
  return makeTurn(deflection, planning::unit(deflection), shape).displacement;
}

double length(double deflection, const TurnShape& shape) {
  return makeTurn(deflection, planning::unit(deflection), shape).length();
}

TEST(TurnBounds, BoundTheDisplacementAndItsRateOverRandomShapes) {
  std::mt19937_64 rng(31);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  double worst_bend = 0.0, worst_stretch = 0.0, worst_capped = 0.0;  // largest share of a bound used
  for (int shape_index = 0; shape_index < 200; ++shape_index) {
    const double kappa_max = std::exp(uniform(std::log(0.05), std::log(5.0)));
    const TurnShape shape(std::exp(uniform(std::log(0.01), std::log(3.0))),
                          std::exp(uniform(std::log(0.01), std::log(3.0))), kappa_max);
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

}  // namespace
}  // namespace ccpilot::geometry
