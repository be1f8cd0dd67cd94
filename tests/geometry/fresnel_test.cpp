#include "ccpilot/geometry/fresnel.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ccpilot/geometry/configuration.hpp"

namespace ccpilot::geometry {
namespace {

// Absolute error budgets promised in fresnel.hpp.
constexpr double kMaxAbsErrorUpToTen = 1e-14;
constexpr double kMaxAbsErrorBeyondTen = 1e-12;
// Near 0 the power series keeps relative accuracy (a few ulps).
constexpr double kMaxRelErrorNearZero = 1e-15;
constexpr double kNearZeroEnd = 0.5;
// Composite Gauss–Legendre quadrature of the definition, at this step, is far more
// accurate than this on the x used below.
constexpr double kQuadratureTolerance = 1e-14;

struct ReferencePoint {
  double x;
  double c;
  double s;
};

/// tests/data/fresnel_reference.csv: mpmath at 50 digits, written by
/// scripts/make_fresnel_table.py (x ≥ 0, 20 significant digits).
const std::vector<ReferencePoint>& referenceTable() {
  static const std::vector<ReferencePoint> table = [] {
    const std::string path = std::string(CCPILOT_SOURCE_DIR) + "/tests/data/fresnel_reference.csv";
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot open " << path;
    std::vector<ReferencePoint> rows;
    std::string line;
    std::getline(in, line);  // header x,C,S
    while (std::getline(in, line)) {
      ReferencePoint row{};
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &row.x, &row.c, &row.s) != 3) {
        ADD_FAILURE() << "malformed line in " << path << ": " << line;
        continue;
      }
      rows.push_back(row);
    }
    return rows;
  }();
  return table;
}

/// Largest error seen and where, so a failure (and the log) says how far off it is.
class MaxError {
 public:
  explicit MaxError(std::string name) : name_(std::move(name)) {}
  void update(double x, double error) {
    ++count_;
    if (!(error <= max_)) {  // also catches NaN
      max_ = error;
      at_ = x;
    }
  }
  double max() const { return max_; }
  int count() const { return count_; }
  std::string describe() const {
    std::ostringstream out;
    out.precision(17);
    out << name_ << " max " << max_ << " at x = " << at_ << " over " << count_ << " points";
    return out.str();
  }

 private:
  std::string name_;
  double max_ = 0.0;
  double at_ = 0.0;
  int count_ = 0;
};

void checkAbsoluteError(const std::string& range, double x_min, double x_max, double tolerance,
                        int min_points) {
  MaxError c_error("|C - C_ref|"), s_error("|S - S_ref|");
  for (const ReferencePoint& ref : referenceTable()) {
    if (ref.x < x_min || ref.x > x_max) continue;
    const FresnelCS got = fresnel(ref.x);
    c_error.update(ref.x, std::fabs(got.c - ref.c));
    s_error.update(ref.x, std::fabs(got.s - ref.s));
  }
  std::cout << range << ": " << c_error.describe() << "; "
            << s_error.describe() << '\n';
  ASSERT_GE(c_error.count(), min_points) << "reference table too small";
  EXPECT_LE(c_error.max(), tolerance) << c_error.describe();
  EXPECT_LE(s_error.max(), tolerance) << s_error.describe();
}

TEST(Fresnel, MatchesReferenceOnZeroToTen) {
  checkAbsoluteError("x in [0, 10]", 0.0, 10.0, kMaxAbsErrorUpToTen, 3000);
}

TEST(Fresnel, MatchesReferenceBeyondTen) {
  checkAbsoluteError("x > 10", std::nextafter(10.0, 11.0), std::numeric_limits<double>::max(),
                     kMaxAbsErrorBeyondTen, 1000);
}

TEST(Fresnel, KeepsRelativeAccuracyNearZero) {
  MaxError c_error("|C/C_ref - 1|"), s_error("|S/S_ref - 1|");
  for (const ReferencePoint& ref : referenceTable()) {
    if (ref.x <= 0.0 || ref.x > kNearZeroEnd) continue;
    const FresnelCS got = fresnel(ref.x);
    c_error.update(ref.x, std::fabs(got.c / ref.c - 1.0));
    s_error.update(ref.x, std::fabs(got.s / ref.s - 1.0));
  }
  std::cout << c_error.describe() << "; " << s_error.describe() << '\n';
  ASSERT_GE(c_error.count(), 100);
  EXPECT_LE(c_error.max(), kMaxRelErrorNearZero) << c_error.describe();
  EXPECT_LE(s_error.max(), kMaxRelErrorNearZero) << s_error.describe();
}

/// ∫₀ˣ of cos and sin of πt²/2 by composite 5-point Gauss–Legendre, independent of the
/// reference table and of the implementation.
FresnelCS quadrature(double x, int steps) {
  const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const std::array<double, 5> nodes = {-b, -a, 0.0, a, b};
  const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  const std::array<double, 5> weights = {wb, wa, 128.0 / 225.0, wa, wb};
  const double h = x / steps;
  FresnelCS sum;
  for (int i = 0; i < steps; ++i) {
    const double mid = (i + 0.5) * h;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double t = mid + 0.5 * h * nodes[k];
      const double phase = 0.5 * kPi * t * t;
      sum.c += weights[k] * std::cos(phase);
      sum.s += weights[k] * std::sin(phase);
    }
  }
  return {0.5 * h * sum.c, 0.5 * h * sum.s};
}

TEST(Fresnel, MatchesDirectQuadratureOfDefinition) {
  // One x in each method's range and on both sides of their boundaries.
  for (double x : {0.3, 0.999, 1.001, 2.6, 3.999, 4.001, 7.3, 10.0}) {
    const FresnelCS expected = quadrature(x, 2000);
    const FresnelCS got = fresnel(x);
    EXPECT_NEAR(got.c, expected.c, kQuadratureTolerance) << "x = " << x;
    EXPECT_NEAR(got.s, expected.s, kQuadratureTolerance) << "x = " << x;
  }
}

TEST(Fresnel, IsOdd) {
  for (const ReferencePoint& ref : referenceTable()) {
    const FresnelCS plus = fresnel(ref.x);
    const FresnelCS minus = fresnel(-ref.x);
    ASSERT_EQ(minus.c, -plus.c) << "x = " << ref.x;
    ASSERT_EQ(minus.s, -plus.s) << "x = " << ref.x;
  }
  EXPECT_TRUE(std::signbit(fresnel(-0.0).c));
  EXPECT_TRUE(std::signbit(fresnel(-0.0).s));
}

TEST(Fresnel, TendsToOneHalfAtInfinity) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fresnel(kInf).c, 0.5);
  EXPECT_EQ(fresnel(kInf).s, 0.5);
  EXPECT_EQ(fresnel(-kInf).c, -0.5);
  EXPECT_EQ(fresnel(-kInf).s, -0.5);
  EXPECT_EQ(fresnel(std::numeric_limits<double>::max()).c, 0.5);
}

TEST(Fresnel, NanGivesNan) {
  const FresnelCS got = fresnel(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(got.c));
  EXPECT_TRUE(std::isnan(got.s));
}

}  // namespace
}  // namespace ccpilot::geometry
