#include "ccpilot/geometry/path.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>

#include "ccpilot/geometry/fresnel.hpp"
#include "ccpilot/geometry/unit_vector.hpp"

#include "fresnel_series.hpp"
#include "sinc.hpp"

namespace ccpilot::geometry {
namespace {

using Complex = std::complex<double>;
using detail::sinc;

// Below this |a| = |σ|ℓ² the Fresnel form loses digits (it divides by √a) and
// the power series in a converges in a handful of terms instead.
constexpr double kSeriesSharpnessLimit = 1e-2;
// Longest heading change integrated in one piece: keeps the series in b and
// the Fresnel arguments small, so every piece is accurate to rounding (from
// κ = 0, |a| ≤ 1 < π keeps the piece inside the Fresnel series).
constexpr double kMaxPieceTurn = 1.0;  // [rad]
// A clothoid whose end curvature is this small against its start's ends at
// κ = 0 but for the rounding of κ0 + σs (a few ulp): walked back from there
// it moves by below 1e-15 ℓ²|κ0| from the piece taken exactly.
constexpr double kZeroCurvatureEnd = 1e-15;

// d·e^{iθ} for u = (cos θ, sin θ): the complex product written out, without
// std::complex's rescue of NaN products (a branch per product).
Complex rotated(Complex d, UnitVector u) {
  return {u.cos * d.real() - u.sin * d.imag(), u.sin * d.real() + u.cos * d.imag()};
}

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
  const double z0 = b / std::sqrt(kPi * a);
  const double z1 = z0 + std::sqrt(a / kPi);
  const FresnelCS f0 = fresnel(z0);
  const FresnelCS f1 = fresnel(z1);
  return scale * polar(1.0, -0.5 * b * b / a) * Complex(f1.c - f0.c, f1.s - f0.s);
}

// I(a, 0) for |a| < π: a clothoid piece leaving κ = 0. With z = √(|a|/π),
// I = √(π/|a|) (C(z) ± i S(z)) = (C(z)/z, (a/π) S(z)/z³), both series in
// z⁴ = (a/π)²: no roots, and full relative accuracy down to a = 0.
Complex unitDisplacementFromZero(double a) {
  const double t = a / kPi;
  const FresnelCS sums = detail::fresnelSeriesSums(t * t);
  return {sums.c, t * sums.s};
}

// A pose and, where the formula that reached it had it anyway, the unit vector
// of its heading: a line keeps its start's, a clothoid unwinding to κ = 0 is
// laid out from its end's. Path's walk hands it to the next segment, which
// then takes no sine and cosine of its own (the same bits as unitVector(q.theta)).
struct Pose {
  Configuration q;
  std::optional<UnitVector> heading;
};

UnitVector headingOf(const Pose& pose) { return pose.heading ? *pose.heading : unitVector(pose.q.theta); }

// The position reached from `position` along a clothoid (σ ≠ 0) that starts
// with heading theta (unit vector u) and curvature kappa, after arc length s
// (negative: walking back), in pieces that turn at most kMaxPieceTurn each.
Complex clothoidEnd(Complex position, double theta, UnitVector u, double kappa, double sigma, double s) {
  const double turn = std::max(std::abs(kappa), std::abs(kappa + sigma * s)) * std::abs(s);
  const int pieces = turn > kMaxPieceTurn ? int(std::ceil(turn / kMaxPieceTurn)) : 1;
  const double piece = s / pieces;
  const double a = sigma * piece * piece;
  for (int i = 0;;) {
    // From κ = 0 the piece turns by |a| ≤ kMaxPieceTurn < π.
    const Complex d = kappa == 0.0 ? unitDisplacementFromZero(a) : unitDisplacement(a, kappa * piece);
    position += piece * rotated(d, u);
    if (++i == pieces) return position;
    theta += kappa * piece + 0.5 * a;
    kappa += sigma * piece;
    u = unitVector(theta);
  }
}

// advance, from and to a Pose.
Pose advancePose(const Pose& from, double sigma, double s) {
  const Configuration& q = from.q;
  const double end_heading = wrapAngle(q.theta + q.kappa * s + 0.5 * sigma * s * s);  // exact, not accumulated
  const double end_kappa = q.kappa + sigma * s;
  if (sigma == 0.0) {
    if (q.kappa == 0.0) {
      // A line: its unit displacement is exactly 1, and its heading stays.
      const UnitVector u = headingOf(from);
      Pose to{{q.x + s * u.cos, q.y + s * u.sin, end_heading, end_kappa}, std::nullopt};
      if (end_heading == q.theta) to.heading = u;  // not where wrapAngle moved an unwrapped start
      return to;
    }
    // An arc, exact at any turn: (e^{ib} − 1)/(ib) = e^{ib/2} sinc(b/2), b = κs,
    // turns with the heading in one unit vector.
    const double b = q.kappa * s;
    const Complex d = polar(s * sinc(0.5 * b), q.theta + 0.5 * b);
    return {{q.x + d.real(), q.y + d.imag(), end_heading, end_kappa}, std::nullopt};
  }
  // A clothoid that unwinds to κ = 0 (a turn's last, an end's transition) is
  // walked back from its end, where it starts at κ = 0 with heading θ(u) =
  // θ_end + σu²/2 at u before the end; its end's unit vector serves the next segment.
  const bool unwinds = q.kappa != 0.0 && std::abs(end_kappa) <= kZeroCurvatureEnd * std::abs(q.kappa);
  const double a = sigma * s * s;
  if ((q.kappa == 0.0 || unwinds) && std::abs(a) <= kMaxPieceTurn) {
    // One end at κ = 0, one piece: s e^{iθ₀} I(σs², 0), θ₀ the heading at that end.
    const UnitVector u = unwinds ? unitVector(end_heading) : headingOf(from);
    const Complex d = s * rotated(unitDisplacementFromZero(a), u);
    return {{q.x + d.real(), q.y + d.imag(), end_heading, end_kappa}, unwinds ? std::optional(u) : std::nullopt};
  }
  if (unwinds) {  // longer: walked back in pieces
    const UnitVector u = unitVector(end_heading);
    const Complex back = clothoidEnd(0.0, end_heading, u, 0.0, sigma, -s);
    return {{q.x - back.real(), q.y - back.imag(), end_heading, end_kappa}, u};
  }
  const Complex end = clothoidEnd({q.x, q.y}, q.theta, headingOf(from), q.kappa, sigma, s);
  return {{end.real(), end.imag(), end_heading, end_kappa}, std::nullopt};
}

}  // namespace

Configuration advance(const Configuration& q, double sigma, double s) { return advancePose({q, std::nullopt}, sigma, s).q; }

Path::Path(Configuration start, std::vector<Segment> segments)
    : start_(start), segments_(std::move(segments)) {
  segment_starts_.reserve(segments_.size());
  Pose pose{start_, std::nullopt};
  for (const Segment& seg : segments_) {
    pose.q.kappa = seg.kappa;
    segment_starts_.push_back(pose.q);
    pose = advancePose(pose, seg.sigma, seg.length);
    length_ += seg.length;
  }
  end_ = pose.q;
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
