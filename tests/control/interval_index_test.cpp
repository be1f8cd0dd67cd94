#include "ccpilot/control/interval_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace ccpilot::control {
namespace {

std::size_t byBisection(const std::vector<double>& knots, double x) {
  const auto it = std::upper_bound(knots.begin(), knots.end(), x);
  return std::size_t(std::clamp<std::ptrdiff_t>(it - knots.begin() - 1, 0, std::ptrdiff_t(knots.size()) - 2));
}

TEST(IntervalIndex, AgreesWithBisectionOnUnevenKnotsWithRepeatsAndOutside) {
  std::mt19937 rng(11);
  std::exponential_distribution<double> gap(0.25);
  std::uniform_int_distribution<int> repeat(0, 9);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> knots{-30.0 * trial};
    const int n = 2 + trial * 7;
    for (int k = 1; k < n; ++k) knots.push_back(knots.back() + (repeat(rng) == 0 ? 0.0 : gap(rng)));
    const IntervalIndex index(knots);
    std::uniform_real_distribution<double> at(knots.front() - 10.0, knots.back() + 10.0);
    for (int q = 0; q < 400; ++q) {
      const double x = at(rng);
      ASSERT_EQ(index.find(knots, x), byBisection(knots, x)) << "trial " << trial << " x " << x;
    }
    for (double x : knots) ASSERT_EQ(index.find(knots, x), byBisection(knots, x)) << "at a knot " << x;
  }
}

TEST(IntervalIndex, EqualKnotsAndTooFewAreHandled) {
  const std::vector<double> same{2.0, 2.0, 2.0};
  const IntervalIndex index(same);
  EXPECT_EQ(index.find(same, 1.0), 0u);
  EXPECT_EQ(index.find(same, 3.0), byBisection(same, 3.0));
  EXPECT_THROW(IntervalIndex(std::vector<double>{1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace ccpilot::control
