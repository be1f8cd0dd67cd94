#include "ccpilot/geometry/path.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "ccpilot/geometry/fresnel.hpp"
#include "ccpilot/geometry/unit_vector.hpp"

#include "sinc.hpp"

namespace ccpilot::geometry {
namespace {

using Complex = std::complex<double>;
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

// r·e^{iθ}, as std::polar but by unitVector.
Complex polar(double r, double theta) {
  const UnitVector u = unitVector(theta);
  return {r * u.cos, r * u.sin};
}


// I(a, b) = ∫₀¹ exp(i (a τ²/2 + b τ)) dτ: the unit displacement of a piece with
// a = σℓ² and b = κ0 ℓ (paper annex A, generalised to κ0 ≠ 0).
Complex unitDisplacement(double a, double b) {
  if (a == 0.0) {
    // Arc or line: (e^{ib} − 1)/(ib) = e^{ib/2} sinc(b/2), free of cancellation.
    return polar(sinc(0.5 * b), 0.5 * b);
  }
  if (std::abs(a) < kSeriesSharpnessLimit) {
    // Σₙ Σₘ (ia/2)ⁿ (ib)ᵐ / (n! m! (2n+m+1)): both series converge fast for
    // |a| < 1e-2, |b| ≤ 1 and have no cancellation.
    Complex sum = 0.0;
    Complex a_power = 1.0;  // (ia/2)ⁿ / n!
    for (int n = 0; n < 12; ++n) {
      Complex b_power = 1.0;  // (ib)ᵐ / m!
      Complex inner = 0.0;
      for (int m = 0; m < 40; ++m) {
        const Complex term = b_power / double(2 * n + m + 1);
        inner += term;
        if (std::norm(term) < 1e-36) break;  // |term| < 1e-18, without a square root
        b_power *= Complex(0.0, b) / double(m + 1);
      }
      const Complex contribution = a_power * inner;
      sum += contribution;
      if (std::norm(contribution) < 1e-36) break;
      a_power *= Complex(0.0, 0.5 * a) / double(n + 1);
    }
    return sum;
  }
  if (a < 0.0) return std::conj(unitDisplacement(-a, -b));
  // Complete the square: aτ²/2 + bτ = (π/2) z² − b²/(2a), z = √(a/π) (τ + b/a).
  const double scale = std::sqrt(kPi / a);
  if (b == 0.0) {
    // From κ = 0 (a clothoid leaving a line): F(0) = 0, no phase.
    const FresnelCS f = fresnel(std::sqrt(a / kPi));
    return scale * Complex(f.c, f.s);
  }
  const double z0 = b / std::sqrt(kPi * a);
  const double z1 = z0 + std::sqrt(a / kPi);
  const FresnelCS f0 = fresnel(z0);
  const FresnelCS f1 = fresnel(z1);
  return scale * polar(1.0, -0.5 * b * b / a) * Complex(f1.c - f0.c, f1.s - f0.s);
}

}  // namespace

Configuration advance(const Configuration& q, double sigma, double s) {
  const double end_heading = q.theta + q.kappa * s + 0.5 * sigma * s * s;
  if (sigma != 0.0 && q.kappa != 0.0 && std::abs(q.kappa + sigma * s) <= kZeroCurvatureEnd * std::abs(q.kappa)) {
    // A clothoid that unwinds to κ = 0 (a turn's last, an end's transition):
    // walked back from its end it starts at κ = 0, whose first piece costs one
    // Fresnel integral instead of two and a phase.
    const Configuration back = advance({0.0, 0.0, end_heading, 0.0}, sigma, -s);
    return {q.x - back.x, q.y - back.y, wrapAngle(end_heading), q.kappa + sigma * s};
  }
  // Split a clothoid so each piece turns at most kMaxPieceTurn; s may be negative (walking back).
  const double kappa_end = q.kappa + sigma * s;
  const double turn = std::max(std::abs(q.kappa), std::abs(kappa_end)) * std::abs(s);
  // An arc's closed form (unitDisplacement at a = 0) is exact at any turn.
  const int pieces = sigma == 0.0 ? 1 : std::max(1, int(std::ceil(turn / kMaxPieceTurn)));
  const double piece = s / pieces;
  Configuration r = q;
  for (int i = 0; i < pieces; ++i) {
    const double a = sigma * piece * piece;
    const double b = r.kappa * piece;
    // A line's unit displacement is exactly 1; an arc's, e^{ib/2} sinc(b/2),
    // turns with the heading in one unit vector.
    const Complex d = a == 0.0 ? polar(piece * sinc(0.5 * b), r.theta + 0.5 * b)
                               : piece * polar(1.0, r.theta) * unitDisplacement(a, b);
    r.x += d.real();
    r.y += d.imag();
    r.theta += b + 0.5 * a;
    r.kappa += sigma * piece;
  }
  r.theta = wrapAngle(end_heading);  // exact, not accumulated
  r.kappa = kappa_end;
  return r;
}

Path::Path(Configuration start, std::vector<Segment> segments)
    : start_(start), segments_(std::move(segments)) {
  segment_starts_.reserve(segments_.size());
  Configuration q = start_;
  for (const Segment& seg : segments_) {
    q.kappa = seg.kappa;
    segment_starts_.push_back(q);
    q = advance(q, seg.sigma, seg.length);
    length_ += seg.length;
  }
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
