#include "ccpilot/geometry/path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "path_checks.hpp"

namespace ccpilot::geometry {
namespace {

constexpr double kExactTolerance = 1e-9;  // [m], closed form vs quadrature

// advance(q, sigma, s) against quadrature of the same piece.
::testing::AssertionResult matchesQuadrature(const Configuration& q, double sigma, double s) {
  const Configuration exact = advance(q, sigma, s);
  const Configuration reference = testing::integrateSegment(q, sigma, s);
  if (std::abs(exact.x - reference.x) <= kExactTolerance && std::abs(exact.y - reference.y) <= kExactTolerance &&
      std::abs(wrapAngle(exact.theta - reference.theta)) <= 1e-12 && std::abs(exact.kappa - reference.kappa) <= 1e-15)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "advance (" << exact.x << ", " << exact.y << ", " << exact.theta << ", "
                                       << exact.kappa << ") vs quadrature (" << reference.x << ", " << reference.y
                                       << ", " << reference.theta << ", " << reference.kappa << ")";
}

// A pose in a 10 m square, any heading, κ = 0.
Configuration randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  return {10 * unit(rng) - 5, 10 * unit(rng) - 5, 2 * kPi * unit(rng) - kPi, 0.0};
}

TEST(Advance, MatchesQuadratureOnRandomPieces) {
  const unsigned seed = 20261214;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    Configuration q = randomPose(rng);
    // Curvature and sharpness over many decades, both signs; lengths to 300 m.
    const double kappa_scale = std::pow(10.0, -4.0 + 4.0 * unit(rng));
    const double sigma_scale = std::pow(10.0, -8.0 + 8.5 * unit(rng));
    q.kappa = kappa_scale * (2 * unit(rng) - 1);
    const double sigma = i % 7 == 0 ? 0.0 : sigma_scale * (2 * unit(rng) - 1);
    // Lengths up to 300 m, with at most ~30 rad of heading change.
    const double s_max = std::min(300.0, 30.0 / (kappa_scale + std::sqrt(sigma_scale)));
    double s = 0.01 + s_max * unit(rng);
    if (i % 5 == 0) s = -s;  // walking back along the piece
    ASSERT_TRUE(matchesQuadrature(q, sigma, s)) << "seed " << seed << " i " << i;
  }
}

// A turn's last clothoid and an end's transition unwind to κ = 0 exactly
// (advance walks them back from their end): both directions, both signs.
TEST(Advance, ClothoidUnwindingToZeroMatchesQuadrature) {
  const unsigned seed = 20261218;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    Configuration q = randomPose(rng);
    q.kappa = std::pow(10.0, -4.0 + 4.5 * unit(rng)) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    const double sharpness = std::pow(10.0, -6.0 + 6.5 * unit(rng));
    const double s = std::abs(q.kappa) / sharpness * (i % 2 == 0 ? 1.0 : -1.0);
    if (std::abs(q.kappa * s) > 30.0) continue;  // at most ~30 rad of heading change, as above
    ASSERT_TRUE(matchesQuadrature(q, -q.kappa / s, s)) << "seed " << seed << " i " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// A clothoid leaving κ = 0 (a turn's first, the walk back of one unwinding to
// it) is the Fresnel series alone: in one piece up to |σ|s² = 1 rad, several
// beyond; both signs of σ and s, and turns down to 1e-12 rad, where the
// Fresnel form of the unit displacement lost its digits.
TEST(Advance, ClothoidFromZeroMatchesQuadrature) {
  const unsigned seed = 20261219;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const Configuration q = randomPose(rng);
    const double turn = std::pow(10.0, -12.0 + 13.5 * unit(rng));  // |σ|s², to 30 rad
    const double s = std::pow(10.0, -2.0 + 4.0 * unit(rng)) * (i % 2 == 0 ? 1.0 : -1.0);
    const double sigma = turn / (s * s) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    ASSERT_TRUE(matchesQuadrature(q, sigma, s)) << "seed " << seed << " i " << i;
    // Far below kExactTolerance: a piece's displacement to a few ulp of its length.
    const Configuration exact = advance(q, sigma, s), reference = testing::integrateSegment(q, sigma, s);
    ASSERT_LE(std::hypot(exact.x - reference.x, exact.y - reference.y), 1e-14 * (std::abs(s) + 10.0))
        << "seed " << seed << " i " << i << " turn " << turn << " s " << s;
  }
}

TEST(Advance, ClothoidFromZeroLandsOnFresnelClosedForm) {
  // Annex A: from κ = 0 with sharpness σ, after ℓ: (√(π/σ) C(γ), √(π/σ) S(γ)), γ = ℓ√(σ/π).
  const double sigma = 0.5, length = 3.0;
  const Configuration q = advance({0, 0, 0, 0}, sigma, length);
  const Configuration reference = testing::integrateSegment({0, 0, 0, 0}, sigma, length);
  EXPECT_NEAR(q.x, reference.x, 1e-12);
  EXPECT_NEAR(q.y, reference.y, 1e-12);
  EXPECT_NEAR(q.theta, sigma * length * length / 2, 1e-15);
  EXPECT_NEAR(q.kappa, sigma * length, 1e-15);
}

// I(a, 0) = ∫₀¹ exp(i a τ²/2) dτ by its power series Σₙ (ia/2)ⁿ / (n! (2n+1))
// in long double (64-bit significands on x86-64, 113 on aarch64): some 2000
// times finer than the double rounding under test.
std::pair<long double, long double> fromZeroReference(long double a) {
  long double power_x = 1, power_y = 0, sum_x = 0, sum_y = 0;  // power = (ia/2)ⁿ / n!
  for (int n = 0; n < 40; ++n) {
    sum_x += power_x / (2 * n + 1);
    sum_y += power_y / (2 * n + 1);
    const long double c = a / (2 * (n + 1));
    const long double next_x = -power_y * c;
    power_y = power_x * c;
    power_x = next_x;
  }
  return {sum_x, sum_y};
}

// A clothoid piece from κ = 0 is s·I(σs², 0), summed as two polynomials in
// (σs²)²: each part to a few rounding units of itself, also as σs² → 0 and
// for both signs of σ and s (the Fresnel form reached 4.5 and 10.5 units
// here). A clothoid unwinding to κ = 0, walked back from its end, moves by
// that piece turned to its end heading: a few units of its length.
TEST(Advance, ClothoidFromZeroIsRoundedToUlps) {
  static_assert(std::numeric_limits<long double>::digits >= 64, "the reference needs extended long double");
  constexpr double kUnit = 0x1p-53;          // a rounding unit, relative
  constexpr double kCosineTolerance = 3.0;   // polynomial ~1.5 units, the product by s 0.5
  constexpr double kSineTolerance = 6.0;     // and the roundings of σs² and of the factor a
  constexpr double kWalkBackTolerance = 6.0; // of |s|: the end heading's unit vector adds its few
  const unsigned seed = 20261221;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double turn = i % 2 == 0 ? unit(rng) : std::pow(10.0, -12.0 + 12.0 * unit(rng));  // |σ|s² ≤ 1 rad
    const double s = (i % 4 < 2 ? 1.0 : 0.1 + 10.0 * unit(rng)) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    const double sigma = turn / (s * s) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    const Configuration q = advance({0, 0, 0, 0}, sigma, s);
    const auto [ix, iy] = fromZeroReference(static_cast<long double>(sigma) * s * s);
    ASSERT_LE(double(std::abs(q.x - s * ix) / std::abs(s * ix)), kCosineTolerance * kUnit)
        << "seed " << seed << " i " << i << " sigma " << sigma << " s " << s;
    ASSERT_LE(double(std::abs(q.y - s * iy) / std::abs(s * iy)), kSineTolerance * kUnit)
        << "seed " << seed << " i " << i << " sigma " << sigma << " s " << s;
    // Unwinding from κ over s at heading 0: the end heading is κs/2, and the
    // piece walked back from there is −s e^{iκs/2} I(−κs, 0).
    const double kappa = 2.0 * turn / std::abs(s) * (unit(rng) < 0.5 ? -1.0 : 1.0);
    const Configuration w = advance({0, 0, 0, kappa}, -kappa / s, s);
    const auto [bx, by] = fromZeroReference(-static_cast<long double>(kappa) * s);
    const long double end_heading = 0.5L * kappa * s;
    const long double x = s * (std::cos(end_heading) * bx - std::sin(end_heading) * by);
    const long double y = s * (std::sin(end_heading) * bx + std::cos(end_heading) * by);
    ASSERT_LE(double(std::max(std::abs(w.x - x), std::abs(w.y - y)) / std::abs(s)), kWalkBackTolerance * kUnit)
        << "seed " << seed << " i " << i << " kappa " << kappa << " s " << s;
  }
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * kPi, 1e-15);
}

Path examplePath() {
  return Path({1, 2, 0.3, 0.0}, {{2.0, 0.0, 0.0}, {1.5, 0.0, 0.4}, {1.0, 0.6, 0.0}, {1.5, 0.6, -0.4}});
}

TEST(Path, LengthEndAndAtAgree) {
  const Path p = examplePath();
  EXPECT_DOUBLE_EQ(p.length(), 6.0);
  const Configuration end = p.end();
  const Configuration at_end = p.at(p.length());
  EXPECT_NEAR(end.x, at_end.x, 1e-12);
  EXPECT_NEAR(end.y, at_end.y, 1e-12);
  EXPECT_NEAR(end.kappa, 0.0, 1e-15);
  EXPECT_EQ(p.at(-1.0).x, p.start().x);  // clamped
  EXPECT_DOUBLE_EQ(p.sigmaAt(2.5), 0.4);
  EXPECT_DOUBLE_EQ(p.sigmaAt(4.0), 0.0);
  EXPECT_DOUBLE_EQ(p.sigmaAt(5.0), -0.4);
  EXPECT_DOUBLE_EQ(p.sigmaAt(6.5), 0.0);
}

// Path lays its segments out as advance does, each from the one before, to
// the bit, also where the start's heading is outside (−π, π]: a faster
// layout (one that hands the heading's unit vector on from segment to
// segment, tried in issue 16) must still give the very poses advance does.
TEST(Path, LaysSegmentsOutAsAdvanceDoes) {
  const unsigned seed = 20261220;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    Configuration start = randomPose(rng);
    if (i % 3 == 0) start.theta += 2 * kPi * (unit(rng) < 0.5 ? -1.0 : 1.0);
    // Turns of line, clothoid up, arc, clothoid down to 0, in random order of kind.
    std::vector<Segment> segments;
    double kappa = 0.0;
    for (int k = 0; k < 9; ++k) {
      const double length = 0.1 + 5.0 * unit(rng);
      const int kind = int(4 * unit(rng));
      if (kappa == 0.0 && kind < 2) {
        segments.push_back({length, 0.0, 0.0});  // line
      } else if (kappa == 0.0) {
        const double sigma = (0.01 + unit(rng)) * (unit(rng) < 0.5 ? -1.0 : 1.0);
        segments.push_back({length, 0.0, sigma});  // from κ = 0
        kappa = sigma * length;
      } else if (kind < 2) {
        segments.push_back({length, kappa, 0.0});  // arc
      } else {
        segments.push_back({length, kappa, -kappa / length});  // back to κ = 0
        kappa = 0.0;
      }
    }
    const Path path(start, segments);
    Configuration q = start;
    for (const Segment& seg : segments) {
      q.kappa = seg.kappa;
      q = advance(q, seg.sigma, seg.length);
    }
    ASSERT_EQ(path.end().x, q.x) << "seed " << seed << " i " << i;
    ASSERT_EQ(path.end().y, q.y) << "seed " << seed << " i " << i;
    ASSERT_EQ(path.end().theta, q.theta) << "seed " << seed << " i " << i;
  }
}

TEST(Path, SampleCoversPathAndEndsAtEnd) {
  const Path p = examplePath();
  const auto samples = p.sample(0.25);
  ASSERT_EQ(samples.size(), 25u);  // 0, 0.25, … 5.75 and the end at 6
  EXPECT_DOUBLE_EQ(samples.front().s, 0.0);
  EXPECT_DOUBLE_EQ(samples.back().s, 6.0);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double chord = std::hypot(samples[i].q.x - samples[i - 1].q.x, samples[i].q.y - samples[i - 1].q.y);
    EXPECT_LE(chord, samples[i].s - samples[i - 1].s + 1e-12);
  }
  EXPECT_TRUE(p.sample(0.0).empty());
}

TEST(Path, TotalTurningCountsBothDirections) {
  // Left arc 1 rad, then a clothoid from κ 0.5 to −0.5 over 2 m (0.25 + 0.25 rad).
  const Path p({0, 0, 0, 0}, {{2.0, 0.5, 0.0}, {2.0, 0.5, -0.5}});
  EXPECT_NEAR(p.totalTurning(), 1.5, 1e-15);
  EXPECT_NEAR(examplePath().totalTurning(), 0.45 + 0.6 + 0.45, 1e-12);  // clothoid, arc, clothoid
}

TEST(Path, HeadAndTailSplitThePath) {
  const Path p = examplePath();
  for (double s : {0.0, 1.0, 2.0, 2.7, 5.9, 6.0}) {
    const Path head = p.head(s), tail = p.tail(s);
    EXPECT_NEAR(head.length() + tail.length(), p.length(), 1e-12) << s;
    const Configuration joint = head.end();
    EXPECT_NEAR(joint.x, tail.start().x, 1e-12) << s;
    EXPECT_NEAR(joint.y, tail.start().y, 1e-12) << s;
    EXPECT_NEAR(joint.kappa, tail.start().kappa, 1e-15) << s;
    const Configuration end = tail.end(), whole = p.end();
    EXPECT_NEAR(end.x, whole.x, 1e-12) << s;
    EXPECT_NEAR(end.y, whole.y, 1e-12) << s;
  }
}

}  // namespace
}  // namespace ccpilot::geometry
