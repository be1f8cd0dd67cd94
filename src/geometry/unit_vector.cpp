#include "ccpilot/geometry/unit_vector.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "polynomial.hpp"

namespace ccpilot::geometry {
namespace {

// π/2 = kHalfPiHigh + kHalfPiMiddle + kHalfPiLow (Cody–Waite reduction): the
// high part keeps 32 significant bits, so q·kHalfPiHigh is exact for
// |q| < 2²¹; the middle part is the rest of the double nearest π/2 (21 bits,
// exact times any such q); the low part is π/2 minus that double.
constexpr double kHalfPiDouble = 1.5707963267948966;
constexpr double kHalfPiHigh =
    std::bit_cast<double>(std::bit_cast<std::uint64_t>(kHalfPiDouble) & ~((std::uint64_t{1} << 21) - 1));
constexpr double kHalfPiMiddle = kHalfPiDouble - kHalfPiHigh;
constexpr double kHalfPiLow = 6.123233995736766e-17;
// Up to here q = round(θ/(π/2)) stays far below 2²¹.
constexpr double kReducedRange = 1e5;

// Taylor coefficients (−1)ᵏ/(first + 2k)!: at |r| ≤ π/4 the first terms left
// out (r¹⁹/19!, r²⁰/20!) are below 1e-19.
template <std::size_t N>
constexpr std::array<double, N> taylorCoefficients(int first) {
  std::array<double, N> c{};
  double factorial = 1.0;
  for (int n = 2; n <= first; ++n) factorial *= n;
  for (std::size_t k = 0; k < N; ++k) {
    c[k] = (k % 2 == 0 ? 1.0 : -1.0) / factorial;
    const double n = first + 2.0 * double(k);
    factorial *= (n + 1.0) * (n + 2.0);
  }
  return c;
}
constexpr auto kSinTaylor = taylorCoefficients<9>(1);   // sin r = r Σ kSinTaylor[k] r²ᵏ
constexpr auto kCosTaylor = taylorCoefficients<10>(0);  // cos r = Σ kCosTaylor[k] r²ᵏ

}  // namespace

UnitVector unitVector(double theta) {
  if (!(std::abs(theta) <= kReducedRange)) return {std::cos(theta), std::sin(theta)};
  const double q = std::rint(theta * (1.0 / kHalfPiDouble));
  const double r = ((theta - q * kHalfPiHigh) - q * kHalfPiMiddle) - q * kHalfPiLow;  // |r| ≤ π/4
  const double r2 = r * r;
  const double s = r * detail::estrin(kSinTaylor, r2);
  const double c = detail::estrin(kCosTaylor, r2);
  switch (static_cast<std::int64_t>(q) & 3) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

}  // namespace ccpilot::geometry
