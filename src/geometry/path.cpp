#include "ccpilot/geometry/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "ccpilot/geometry/fresnel.hpp"
#include "ccpilot/geometry/unit_vector.hpp"

#include "planning_basics.hpp"
#include "polynomial.hpp"
#include "sinc.hpp"

namespace ccpilot::geometry {
namespace {

using detail::sinc;

// Below this |a| = |σ|ℓ² the Fresnel form loses digits (it divides by √a) and
// the power series in a converges in a handful of terms instead.
constexpr double kSeriesSharpnessLimit = 1e-2;
// Longest heading change integrated in one piece: keeps the series in b and
// the Fresnel arguments small, so every piece is accurate to rounding.
constexpr double kMaxPieceTurn = 1.0;  // [rad]
// A clothoid whose end curvature is this small against its start's ends at
// κ = 0 but for the rounding of κ0 + σs (a few ulp): walked back from there
// it moves by below 1e-15 ℓ²|κ0| from the piece taken exactly.
constexpr double kZeroCurvatureEnd = 1e-15;

// A point or displacement of the plane, x + iy. Products are std::complex's
// written out, rounded alike, without its test of every product for NaN
// (a compare and branch each, and the __muldc3 rescue behind them).
struct Planar {
  double x = 0.0;
  double y = 0.0;
};

Planar times(const Planar& u, const Planar& v) { return {u.x * v.x - u.y * v.y, u.x * v.y + u.y * v.x}; }

// r·e^{iθ}, by unitVector.
Planar polar(double r, double theta) {
  const UnitVector u = unitVector(theta);
  return {r * u.cos, r * u.sin};
}

// I(a, b) = ∫₀¹ exp(i (a τ²/2 + b τ)) dτ for |a| < kSeriesSharpnessLimit,
// |b| ≤ 1: Σₙ Σₘ (ia/2)ⁿ (ib)ᵐ / (n! m! (2n+m+1)). Both series converge fast
// there and have no cancellation. A power of i only turns a term by a
// quarter: times i·c is (x, y) → (−c y, c x).
Planar seriesDisplacement(double a, double b) {
  Planar sum;
  Planar a_power{1.0, 0.0};  // (ia/2)ⁿ / n!
  for (int n = 0; n < 12; ++n) {
    Planar b_power{1.0, 0.0};  // (ib)ᵐ / m!
    Planar inner;
    for (int m = 0; m < 40; ++m) {
      const double divisor = double(2 * n + m + 1);
      const Planar term{b_power.x / divisor, b_power.y / divisor};
      inner.x += term.x;
      inner.y += term.y;
      if (term.x * term.x + term.y * term.y < 1e-36) break;  // |term| < 1e-18, without a square root
      const double c = b / double(m + 1);
      b_power = {-c * b_power.y, c * b_power.x};
    }
    const Planar contribution = times(a_power, inner);
    sum.x += contribution.x;
    sum.y += contribution.y;
    if (contribution.x * contribution.x + contribution.y * contribution.y < 1e-36) break;
    const double c = 0.5 * a / double(n + 1);
    a_power = {-c * a_power.y, c * a_power.x};
  }
  return sum;
}

// I(a, 0) = Σₙ (ia)ⁿ / (2ⁿ n! (2n+1)), the series above at b = 0, as two
// polynomials in a² with i's powers folded into the signs: Re I =
// Σₖ c[k] a²ᵏ over even n = 2k, Im I = a Σₖ c[k] a²ᵏ over odd n = 2k + 1.
// Each 2ⁿ n! (2n+1) to n = 15 is exact in a double, so each c is rounded once.
template <std::size_t N>
constexpr std::array<double, N> fromZeroCoefficients(int first) {
  std::array<double, N> c{};
  for (std::size_t k = 0; k < N; ++k) {
    const int n = first + 2 * int(k);
    double denominator = 2.0 * n + 1.0;
    for (int j = 1; j <= n; ++j) denominator *= 2.0 * j;
    c[k] = (k % 2 == 0 ? 1.0 : -1.0) / denominator;
  }
  return c;
}
// At |a| ≤ kMaxPieceTurn the first terms left out (n = 16, 17) are below 3e-20.
constexpr auto kFromZeroEven = fromZeroCoefficients<8>(0);
constexpr auto kFromZeroOdd = fromZeroCoefficients<8>(1);

// I(a, 0) for |a| ≤ kMaxPieceTurn: a clothoid piece leaving κ = 0 (a turn's
// first, or one unwinding to κ = 0 walked back from its end). Full relative
// accuracy down to a → 0, for either sign of a, without roots or divisions.
Planar fromZeroDisplacement(double a) {
  const double t = a * a;
  return {detail::estrin(kFromZeroEven, t), a * detail::estrin(kFromZeroOdd, t)};
}

// I(a, b) for a ≠ 0: the unit displacement of a piece with a = σℓ² and
// b = κ0 ℓ (paper annex A, generalised to κ0 ≠ 0); |a| ≤ kMaxPieceTurn where b = 0.
Planar unitDisplacement(double a, double b) {
  if (b == 0.0) return fromZeroDisplacement(a);
  if (std::abs(a) < kSeriesSharpnessLimit) return seriesDisplacement(a, b);
  // I(a, b) is the complex conjugate of I(−a, −b).
  const bool mirrored = a < 0.0;
  if (mirrored) {
    a = -a;
    b = -b;
  }
  // Complete the square: aτ²/2 + bτ = (π/2) z² − b²/(2a), z = √(a/π) (τ + b/a).
  // One root serves all three: √(π/a) = π/√(πa), √(a/π) = √(πa)/π.
  const double root = std::sqrt(kPi * a);
  const double scale = kPi / root;
  const double z0 = b / root;
  const double z1 = z0 + root / kPi;
  const FresnelCS f0 = fresnel(z0);
  const FresnelCS f1 = fresnel(z1);
  const Planar d = times(polar(scale, -0.5 * b * b / a), {f1.c - f0.c, f1.s - f0.s});
  return {d.x, mirrored ? -d.y : d.y};
}

// The displacement along a clothoid piece of sharpness sigma ≠ 0 and length
// s (negative: walking back) from heading theta and curvature kappa:
// s e^{iθ} I(σs², κs).
Planar clothoidPiece(double theta, double kappa, double sigma, double s) {
  const double a = sigma * s * s;
  const double b = kappa * s;
  // a = 0 where σs² underflows: the piece is an arc to rounding.
  if (a == 0.0) return polar(s * sinc(0.5 * b), theta + 0.5 * b);
  return times(polar(s, theta), unitDisplacement(a, b));
}

// The point reached from p after arc length s (negative: walking back) along
// a clothoid of sharpness sigma ≠ 0 that starts with heading theta and
// curvature kappa, in pieces that turn at most kMaxPieceTurn each.
Planar clothoidEnd(Planar p, double theta, double kappa, double sigma, double s) {
  const double turn = std::max(std::abs(kappa), std::abs(kappa + sigma * s)) * std::abs(s);
  if (!(turn > kMaxPieceTurn)) {
    const Planar d = clothoidPiece(theta, kappa, sigma, s);
    return {p.x + d.x, p.y + d.y};
  }
  const int pieces = int(std::ceil(turn / kMaxPieceTurn));
  const double piece = s / pieces;
  for (int i = 0; i < pieces; ++i) {
    const Planar d = clothoidPiece(theta, kappa, sigma, piece);
    p.x += d.x;
    p.y += d.y;
    theta += kappa * piece + 0.5 * sigma * piece * piece;
    kappa += sigma * piece;
  }
  return p;
}

}  // namespace

Configuration advance(const Configuration& q, double sigma, double s) {
  // Heading and curvature exact, not accumulated. The end heading is within
  // a turn of (−π, π] where the start is there and the piece turns less than
  // 2π, and wrapNear moves it back without std::remainder.
  const double unwrapped_end_heading = q.theta + q.kappa * s + 0.5 * sigma * s * s;
  const double end_heading = planning::wrapNear(unwrapped_end_heading);
  const double kappa_end = q.kappa + sigma * s;
  if (sigma == 0.0) {
    // A line's unit displacement is exactly 1; an arc's, e^{ib/2} sinc(b/2),
    // b = κs, is exact at any turn and turns with the heading in one unit vector.
    const double b = q.kappa * s;
    const Planar d = polar(s * sinc(0.5 * b), q.theta + 0.5 * b);
    return {q.x + d.x, q.y + d.y, end_heading, kappa_end};
  }
  if (q.kappa != 0.0 && std::abs(kappa_end) <= kZeroCurvatureEnd * std::abs(q.kappa)) {
    // A clothoid that unwinds to κ = 0 (a turn's last, an end's transition):
    // walked back from its end it starts at κ = 0, whose first piece is the
    // polynomial I(a, 0) instead of two Fresnel integrals and a phase.
    const Planar back = clothoidEnd({}, unwrapped_end_heading, 0.0, sigma, -s);
    return {q.x - back.x, q.y - back.y, end_heading, kappa_end};
  }
  const Planar end = clothoidEnd({q.x, q.y}, q.theta, q.kappa, sigma, s);
  return {end.x, end.y, end_heading, kappa_end};
}

Path::Path(Configuration start, std::vector<Segment> segments)
    : start_(start), segments_(std::move(segments)) {
  segment_starts_.reserve(segments_.size());
  Configuration q = start_;
  double length = 0.0;  // summed in a register: the calls below could read length_
  for (const Segment& seg : segments_) {
    q.kappa = seg.kappa;
    segment_starts_.push_back(q);
    q = advance(q, seg.sigma, seg.length);
    length += seg.length;
  }
  length_ = length;
  end_ = q;
}

std::size_t Path::locate(double s, double& segment_start) const {
  segment_start = 0.0;
  for (std::size_t i = 0; i + 1 < segments_.size(); ++i) {
    if (s < segment_start + segments_[i].length) return i;
    segment_start += segments_[i].length;
  }
  return segments_.size() - 1;
}

Configuration Path::at(double s) const {
  if (segments_.empty()) return start_;
  s = std::clamp(s, 0.0, length_);
  double segment_start = 0.0;
  const std::size_t i = locate(s, segment_start);
  const double local = std::min(s - segment_start, segments_[i].length);
  return advance(segment_starts_[i], segments_[i].sigma, local);
}

double Path::sigmaAt(double s) const {
  if (segments_.empty() || s >= length_ || s < 0.0) return 0.0;
  double segment_start = 0.0;
  return segments_[locate(s, segment_start)].sigma;
}

std::vector<PathSample> Path::sample(double step) const {
  std::vector<PathSample> samples;
  if (!(step > 0.0)) return samples;
  const auto count = std::size_t(std::floor(length_ / step));
  samples.reserve(count + 2);
  for (std::size_t i = 0; i <= count; ++i) {
    const double s = double(i) * step;
    if (s < length_) samples.push_back({s, at(s)});
  }
  samples.push_back({length_, end()});
  return samples;
}

Path Path::tail(double s) const {
  if (segments_.empty() || s <= 0.0) return *this;
  if (s >= length_) return Path(end(), {});
  double segment_start = 0.0;
  const std::size_t i = locate(s, segment_start);
  const double local = s - segment_start;
  const Configuration q = advance(segment_starts_[i], segments_[i].sigma, local);
  std::vector<Segment> rest;
  rest.reserve(segments_.size() - i);
  rest.push_back({segments_[i].length - local, q.kappa, segments_[i].sigma});
  rest.insert(rest.end(), segments_.begin() + std::ptrdiff_t(i) + 1, segments_.end());
  return Path(q, std::move(rest));
}

Path Path::head(double s) const {
  if (segments_.empty() || s >= length_) return *this;
  if (s <= 0.0) return Path(start_, {});
  double segment_start = 0.0;
  const std::size_t i = locate(s, segment_start);
  std::vector<Segment> first(segments_.begin(), segments_.begin() + std::ptrdiff_t(i) + 1);
  first.back().length = s - segment_start;
  return Path(start_, std::move(first));
}

double Path::totalTurning() const {
  double turning = 0.0;
  for (const Segment& seg : segments_) {
    const double k0 = seg.kappa, k1 = seg.kappa + seg.sigma * seg.length;
    // Where κ changes sign inside a clothoid, |κ| integrates as two triangles.
    turning += (k0 * k1 >= 0.0) ? 0.5 * std::abs(k0 + k1) * seg.length
                                : (k0 * k0 + k1 * k1) / (2.0 * std::abs(seg.sigma));
  }
  return turning;
}

}  // namespace ccpilot::geometry
