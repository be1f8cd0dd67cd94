#pragma once
// One SCC turn (paper §2.2): its shape, its closed-form displacement, its segments.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "ccpilot/geometry/fresnel.hpp"
#include "planning_basics.hpp"
#include "sinc.hpp"

namespace ccpilot::geometry::planning {

// One turn of an SCC path (paper §2.2): clothoid 0 → ±k, arc ±k, clothoid ±k → 0.
// Uninitialised by default, as Vec is: the scan holds arrays of them, which
// need no zeroing; Turn{} is no turn.
struct Turn {
  double sign;  // +1 left, −1 right, 0 when there is no turn
  double peak;  // k ≥ 0
  double sigma1, sigma2;
  double length1, arc_length, length2;
  Vec displacement;  // start → end in the frame of the start heading
  double length() const { return length1 + arc_length + length2; }
};

// What every turn whose peak is capped at κmax shares: its arc's centre and
// where its end lies from there. A left turn's first clothoid ends at
// scale1 (C, S) heading φ1 = κmax²/(2σ1) (eq. 10–12), the arc's centre lies
// 1/κmax to its left; the second clothoid, A1's mirror walked backwards from
// the end, starts 1/κmax from the same centre. So the end lies at
// centre + u(δ)·end_from_centre for every capped deflection δ: a rotation
// about the centre, no Fresnel integral or sine per turn.
struct CappedTurn {
  CappedTurn(double sigma1, double sigma2, double kappa_max) {
    const FresnelCS f1 = fresnel(kappa_max / std::sqrt(kPi * sigma1));
    const FresnelCS f2 = fresnel(kappa_max / std::sqrt(kPi * sigma2));
    const Vec arc_start = unit(kappa_max * kappa_max / (2.0 * sigma1));     // u(φ1)
    const Vec arc_end_back = unit(-kappa_max * kappa_max / (2.0 * sigma2)); // u(−φ2)
    centre = std::sqrt(kPi / sigma1) * Vec(f1.c, f1.s) + Vec(-arc_start.y(), arc_start.x()) / kappa_max;
    end_from_centre = std::sqrt(kPi / sigma2) * Vec(f2.c, -f2.s) +
                      Vec(arc_end_back.y(), -arc_end_back.x()) / kappa_max;
  }
  Vec centre;           // of a left turn's arc, in the frame of its start
  Vec end_from_centre;  // the end of a left turn of δ = 0 from the centre, turned by u(δ)
};

// What all turns of one shape share.
struct ShapeGeometry {
  CappedTurn capped;
  // How far a short-way turn (|δ| ≤ π) can displace its end: below the cap
  // |D| ≤ T, which grows with |δ|; capped, D = c + u(δ) w.
  double reach;
};

// From a small per-thread cache of the last shapes: a planner's queries
// mostly share their bounds (a benchmark set, a controller's replans, the
// end treatments and turns of one query), and each costs two Fresnel
// integrals and two sines.
ShapeGeometry shapeGeometry(double sigma1, double sigma2, double kappa_max);

// The sharpness of a turn's two clothoids and what follows from it alone.
struct TurnShape {
  TurnShape(double s1, double s2, double kappa_limit)
      : sigma1(s1), sigma2(s2), kappa_max(kappa_limit), sigma_peak(std::min(s1, s2)),
        scale1(std::sqrt(kPi / s1)), scale2(std::sqrt(kPi / s2)),
        inverse_sigma1(1.0 / s1), inverse_sigma2(1.0 / s2),
        inverse_scale1(1.0 / std::sqrt(kPi * s1)), inverse_scale2(1.0 / std::sqrt(kPi * s2)) {}
  double sigma1, sigma2, kappa_max;
  double sigma_peak;      // min(σ1, σ2): the peak curvature is √(σ_peak |δ|) (eq. 6–7)
  double scale1, scale2;  // √(π/σ) (eq. 10–11)
  // 1/σ and 1/√(πσ), so that a turn costs multiplications, not divisions
  double inverse_sigma1, inverse_sigma2, inverse_scale1, inverse_scale2;
  // Looked up at the first capped turn: a shape used for one turn only
  // (SCC, each step of planSmoothDcc) need not pay for it.
  const CappedTurn& capped() const { return geometry().capped; }
  double reach() const { return geometry().reach; }

 private:
  const ShapeGeometry& geometry() const {
    if (!geometry_) geometry_ = shapeGeometry(sigma1, sigma2, kappa_max);
    return *geometry_;
  }
  mutable std::optional<ShapeGeometry> geometry_;
};

// Peak curvature of a turn of |deflection| `magnitude` (eq. 6–7), capped at κmax.
inline double turnPeak(double magnitude, const TurnShape& shape) {
  return std::min(std::sqrt(shape.sigma_peak * magnitude), shape.kappa_max);
}

// A turn's peak, its pieces' lengths and its clothoids' deflections k²/(2σ)
// (eq. 6–7, 12), for |deflection| `magnitude` > 0.
struct TurnLengths {
  double peak, length1, arc_length, length2;
  double turn1, arc_turn;
  double total() const { return length1 + arc_length + length2; }
};
inline TurnLengths turnLengths(double magnitude, const TurnShape& shape) {
  TurnLengths l;
  l.peak = turnPeak(magnitude, shape);
  l.length1 = l.peak * shape.inverse_sigma1;
  l.length2 = l.peak * shape.inverse_sigma2;
  l.turn1 = 0.5 * l.peak * l.length1;
  l.arc_turn = magnitude - l.turn1 - 0.5 * l.peak * l.length2;
  // Selects and a division rather than branches: whether a turn has an arc
  // is data the scan cannot predict (0 / peak is exactly 0).
  l.arc_turn = l.arc_turn < kRoundingSlack * magnitude ? 0.0 : l.arc_turn;
  l.arc_length = l.arc_turn / l.peak;
  return l;
}

// Bounds on a turn's displacement D and on how fast it moves with the
// deflection δ, over |δ| up to `largest`, where the turn is capped
// throughout or below the cap throughout. |D| is at most the turn's length
// and its reach. Capped, D = c + u(δ) w turns about the arc's centre:
// |D'| = |w|. Below the cap D' = u(δ) T' + ∫ u⊥(θ) ∂θ/∂δ ds along the turn:
// its first term lies along the turn's end heading, and every piece's length
// scales with √|δ| (T' = T/(2|δ|)); in the second, ∂θ/∂δ is 0 on the first
// clothoid (its shape is fixed by σ1), within [0, ½] on the arc and within
// [0, 1] on the last clothoid.
struct TurnBounds {
  double displacement;
  double bend_rate;     // |D'| less its first term (all of it, capped)
  double stretch_rate;  // |sin δ| |T'| ≤ T/2: the first term across the turn's start heading
};
inline TurnBounds turnBounds(const TurnShape& shape, bool capped, double largest) {
  if (capped) return {shape.reach(), shape.capped().end_from_centre.norm(), 0.0};
  const TurnLengths longest = turnLengths(largest, shape);
  return {std::min(shape.reach(), longest.total()), 0.5 * longest.arc_length + longest.length2,
          0.5 * longest.total()};
}

// `rotation` is the unit vector u(deflection), which the caller knows
// without trigonometry. Inline: the scan and the root searches make a million
// turns a second, and the call alone cost an eighth of each.
inline Turn makeTurn(double deflection, const Vec& rotation, const TurnShape& shape) {
  Turn t{};
  const double magnitude = std::abs(deflection);
  if (magnitude <= kNegligibleDeflection) return t;
  const double sigma1 = shape.sigma1, sigma2 = shape.sigma2, kappa_max = shape.kappa_max;
  t.sign = std::copysign(1.0, deflection);
  t.sigma1 = sigma1;
  t.sigma2 = sigma2;
  const TurnLengths lengths = turnLengths(magnitude, shape);
  t.peak = lengths.peak;
  t.length1 = lengths.length1;
  t.arc_length = lengths.arc_length;
  t.length2 = lengths.length2;
  const double turn1 = lengths.turn1, arc_turn = lengths.arc_turn;
  if (t.peak == kappa_max) {
    // A right turn is a left one mirrored: D = mirror(centre + u(|δ|) w) = mirror(centre) + u(δ) mirror(w).
    const CappedTurn& capped = shape.capped();
    t.displacement = Vec(capped.centre.x(), t.sign * capped.centre.y()) +
                     rotate(Vec(capped.end_from_centre.x(), t.sign * capped.end_from_centre.y()), rotation);
    return t;
  }
  // Clothoid end points by Fresnel integrals (eq. 10–11); A2 is A1's mirror walked backwards.
  const FresnelCS f1 = fresnel(t.peak * shape.inverse_scale1);
  const FresnelCS f2 = sigma1 == sigma2 ? f1 : fresnel(t.peak * shape.inverse_scale2);
  const Vec first = shape.scale1 * Vec(f1.c, t.sign * f1.s);
  const Vec second = rotate(shape.scale2 * Vec(f2.c, -t.sign * f2.s), rotation);
  t.displacement = first + second;
  if (arc_turn > 0.0) t.displacement += t.arc_length * detail::sinc(0.5 * arc_turn) * unit(t.sign * (turn1 + 0.5 * arc_turn));
  return t;
}
Turn makeTurn(double deflection, double sigma1, double sigma2, double kappa_max);

void appendSegment(std::vector<Segment>& out, double length, double kappa, double sigma);
void appendTurn(std::vector<Segment>& out, const Turn& t);

}  // namespace ccpilot::geometry::planning
