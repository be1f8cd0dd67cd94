#include "ccpilot/geometry/planner.hpp"

#include "query_checks.hpp"
#include "vec2.hpp"
#include "sinc.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "ccpilot/geometry/fresnel.hpp"
#include "ccpilot/geometry/unit_vector.hpp"

namespace ccpilot::geometry {
namespace {

using Vec = detail::Vec2;
using detail::sinc;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec unit(double theta) {
  const UnitVector u = unitVector(theta);
  return {u.cos, u.sin};
}
double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }
// Rotation by the angle whose unit vector is u = (cos, sin).
Vec rotate(const Vec& v, const Vec& u) { return {u.x() * v.x() - u.y() * v.y(), u.y() * v.x() + u.x() * v.y()}; }
Vec rotate(const Vec& v, double theta) { return rotate(v, unit(theta)); }
Vec position(const Configuration& q) { return {q.x, q.y}; }
// wrapAngle without std::remainder for angles within a turn of (−π, π], as
// differences of wrapped angles are; ±2π is exact there (Sterbenz).
double wrapNear(double angle) {
  if (angle > kPi && angle <= 3.0 * kPi) return angle - 2.0 * kPi;
  if (angle <= -kPi && angle > -3.0 * kPi) return angle + 2.0 * kPi;
  return angle > -kPi && angle <= kPi ? angle : wrapAngle(angle);
}

// Relative slack for lengths and bounds that come out of rounding.
constexpr double kRoundingSlack = 1e-12;
// A plan must land on its goal this closely, or it is reported as an error.
constexpr double kClosureTolerance = 1e-8;  // [m] and [rad]
// A solution at a degenerate point of the core (a vanished turn, two parallel
// lines, no line at all) may miss closure by this much, a tenth of the above:
// the rest of an earlier plan, replanned from a point on it, lands there with
// that plan's own miss (below 1e-10 m) and the rounding of its end pieces.
constexpr double kDegenerateMiss = 1e-9;  // [m]
// Turns of smaller deflection are no turn: the heading they would add is
// far below kClosureTolerance, and a turn of rounding size (1e-16 rad) would
// still be 2·sqrt(1e-16/σ) long (1e-5 m at σ = 1e-6), which no line absorbs
// when the path has none.
constexpr double kNegligibleDeflection = 1e-12;  // [rad]

// ---------------------------------------------------------------- SCC turn
// One turn of an SCC path (paper §2.2): clothoid 0 → ±k, arc ±k, clothoid ±k → 0.
struct Turn {
  double sign = 0.0;  // +1 left, −1 right, 0 when there is no turn
  double peak = 0.0;  // k ≥ 0
  double sigma1 = 0.0, sigma2 = 0.0;
  double length1 = 0.0, arc_length = 0.0, length2 = 0.0;
  Vec displacement = Vec::Zero();  // start → end in the frame of the start heading
  double length() const { return length1 + arc_length + length2; }
};

// What every turn whose peak is capped at κmax shares: the Fresnel end points
// of its clothoids and the headings where the arc between them begins and ends.
struct CappedTurn {
  CappedTurn(double sigma1, double sigma2, double kappa_max)
      : fresnel1(fresnel(kappa_max / std::sqrt(kPi * sigma1))),
        fresnel2(fresnel(kappa_max / std::sqrt(kPi * sigma2))),
        arc_start(unit(kappa_max * kappa_max / (2.0 * sigma1))),
        arc_end_back(unit(-kappa_max * kappa_max / (2.0 * sigma2))) {}
  FresnelCS fresnel1, fresnel2;
  Vec arc_start;     // u(κmax²/(2σ1)), the heading after the first clothoid
  Vec arc_end_back;  // u(−κmax²/(2σ2)), back from the end heading over the second
};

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
  // Computed at the first capped turn: a shape used for one turn only (SCC,
  // each step of planSmoothDcc) need not pay for it.
  const CappedTurn& capped() const {
    if (!capped_) capped_.emplace(sigma1, sigma2, kappa_max);
    return *capped_;
  }

 private:
  mutable std::optional<CappedTurn> capped_;
};

// `rotation` is the unit vector u(deflection), which the caller knows
// without trigonometry.
Turn makeTurn(double deflection, const Vec& rotation, const TurnShape& shape) {
  Turn t;
  const double magnitude = std::abs(deflection);
  if (magnitude <= kNegligibleDeflection) return t;
  const double sigma1 = shape.sigma1, sigma2 = shape.sigma2, kappa_max = shape.kappa_max;
  t.sign = deflection > 0.0 ? 1.0 : -1.0;
  t.sigma1 = sigma1;
  t.sigma2 = sigma2;
  // Peak curvature (eq. 6–7) and clothoid deflections k²/(2σ) (eq. 12).
  t.peak = std::min(std::sqrt(shape.sigma_peak * magnitude), kappa_max);
  t.length1 = t.peak * shape.inverse_sigma1;
  t.length2 = t.peak * shape.inverse_sigma2;
  const double turn1 = 0.5 * t.peak * t.length1;
  const double turn2 = 0.5 * t.peak * t.length2;
  double arc_turn = magnitude - turn1 - turn2;
  if (arc_turn < kRoundingSlack * magnitude) arc_turn = 0.0;
  t.arc_length = arc_turn > 0.0 ? arc_turn / t.peak : 0.0;
  // Clothoid end points by Fresnel integrals (eq. 10–11); A2 is A1's mirror walked backwards.
  const CappedTurn* capped = t.peak == kappa_max ? &shape.capped() : nullptr;
  const FresnelCS f1 = capped ? capped->fresnel1 : fresnel(t.peak * shape.inverse_scale1);
  const FresnelCS f2 = capped ? capped->fresnel2
                       : sigma1 == sigma2 ? f1 : fresnel(t.peak * shape.inverse_scale2);
  const Vec first = shape.scale1 * Vec(f1.c, t.sign * f1.s);
  const Vec second = rotate(shape.scale2 * Vec(f2.c, -t.sign * f2.s), rotation);
  t.displacement = first + second;
  if (arc_turn > 0.0 && capped) {
    // The arc from heading φ1 = θA1 to φ2 = |δ| − θA2 covers
    // (sin φ2 − sin φ1, cos φ1 − cos φ2) / k, mirrored for a right turn.
    const Vec& begin = capped->arc_start;
    const Vec end = rotate(Vec(rotation.x(), t.sign * rotation.y()), capped->arc_end_back);
    t.displacement += Vec(end.y() - begin.y(), t.sign * (begin.x() - end.x())) / t.peak;
  } else if (arc_turn > 0.0) {
    t.displacement += t.arc_length * sinc(0.5 * arc_turn) * unit(t.sign * (turn1 + 0.5 * arc_turn));
  }
  return t;
}

Turn makeTurn(double deflection, double sigma1, double sigma2, double kappa_max) {
  return makeTurn(deflection, unit(deflection), TurnShape(sigma1, sigma2, kappa_max));
}

void appendSegment(std::vector<Segment>& out, double length, double kappa, double sigma) {
  if (length > 0.0) out.push_back({length, kappa, sigma});
}

void appendTurn(std::vector<Segment>& out, const Turn& t) {
  appendSegment(out, t.length1, 0.0, t.sign * t.sigma1);
  appendSegment(out, t.arc_length, t.sign * t.peak, 0.0);
  appendSegment(out, t.length2, t.sign * t.peak, -t.sign * t.sigma2);
}

// ------------------------------------------------------ curvature at the ends
// How the path leaves the start (or reaches the goal) when its curvature is not 0.
enum class EndKind {
  plain,     // κ = 0 there: the DCC core starts (ends) right at it
  sitting,   // on clothoid A1 (B2), as the paper assumes (eq. 22–23)
  transition // unwind κR to 0 (wind up 0 → κT) with an admissible clothoid first
};

struct End {
  EndKind kind = EndKind::plain;
  Configuration core;             // qA (qB): κ = 0
  bool line_allowed = true;       // lA (lB) may be > 0
  double required_sign = 0.0;     // sitting: the turn must bend this way ...
  double required_peak = 0.0;     // ... and reach this |κ|
  double skipped_length = 0.0;    // sitting: part of A1 (B2) behind the start (past the goal)
  Segment transition;             // transition: the clothoid driven before qA (after qB)
  double peak_limit = kInf;       // sitting on the arc of a turn capped there: its turn peaks at |κ|
};

// The start side: `q` is the start configuration; A1 has sharpness sigma_sit.
// A sitting end whose |κ| is this close to κmax (relative) sits on the arc of
// a capped turn: its turn peaks at |κ| itself, so that the rest of a plan at
// κmax is still one when the caller raises κmax to admit that curvature (as
// the highway controller does by 1e-9).
constexpr double kOnTheCap = 1e-6;

End makeStartEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max) {
  End e;
  e.kind = kind;
  e.core = q;
  if (kind == EndKind::plain) return e;
  const double sign = q.kappa > 0.0 ? 1.0 : -1.0;
  if (kind == EndKind::sitting) {
    // Walk A1 back to κ = 0 for its origin qA (eq. 22); lA = 0.
    e.skipped_length = std::abs(q.kappa) / sigma_sit;
    e.core = advance(q, sign * sigma_sit, -e.skipped_length);
    e.line_allowed = false;
    e.required_sign = sign;
    e.required_peak = std::abs(q.kappa);
    if (e.required_peak >= kappa_max * (1.0 - kOnTheCap)) e.peak_limit = e.required_peak;
  } else {
    e.transition = {std::abs(q.kappa) / sigma_transition, q.kappa, -sign * sigma_transition};
    e.core = advance(q, e.transition.sigma, e.transition.length);
  }
  e.core.kappa = 0.0;
  return e;
}

// The goal side: `q` is the goal configuration; B2 has sharpness sigma_sit.
End makeGoalEnd(EndKind kind, const Configuration& q, double sigma_sit, double sigma_transition, double kappa_max) {
  End e;
  e.kind = kind;
  e.core = q;
  if (kind == EndKind::plain) return e;
  const double sign = q.kappa > 0.0 ? 1.0 : -1.0;
  if (kind == EndKind::sitting) {
    // Walk B2 on to κ = 0 for the virtual end qB (eq. 23); lB = 0.
    e.skipped_length = std::abs(q.kappa) / sigma_sit;
    e.core = advance(q, -sign * sigma_sit, e.skipped_length);
    e.line_allowed = false;
    e.required_sign = sign;
    e.required_peak = std::abs(q.kappa);
    if (e.required_peak >= kappa_max * (1.0 - kOnTheCap)) e.peak_limit = e.required_peak;
  } else {
    const double length = std::abs(q.kappa) / sigma_transition;
    e.transition = {length, 0.0, sign * sigma_transition};
    e.core = advance(q, e.transition.sigma, -length);
  }
  e.core.kappa = 0.0;
  return e;
}

std::vector<EndKind> endKinds(double kappa) {
  if (kappa == 0.0) return {EndKind::plain};
  return {EndKind::sitting, EndKind::transition};
}

double fixedLength(const End& e) {
  return (e.kind == EndKind::transition ? e.transition.length : 0.0) - e.skipped_length;
}

// Whether a clothoid that bends `sign`-wards up to |κ| = peak can be the one
// a sitting end is on.
bool reaches(const End& e, double sign, double peak) {
  return sign == e.required_sign && peak >= e.required_peak * (1.0 - kRoundingSlack);
}

bool turnMeets(const Turn& t, const End& e) {
  return e.kind != EndKind::sitting || reaches(e, t.sign, t.peak);
}

// ------------------------------------------------------------ the DCC core
struct Sharpness {
  double a1, a2, b1, b2;
};

// A DCC between two κ = 0 configurations qA, qB (paper eq. 13–17).
struct Core {
  Core(const End& s, const End& g, Sharpness sharpness, double kappa_limit, double length_limit)
      : start(s), goal(g), sigma(sharpness), max_length(length_limit),
        u_a(unit(s.core.theta)), u_b(unit(g.core.theta)),
        chord(position(g.core) - position(s.core)),
        turning(wrapAngle(g.core.theta - s.core.theta)),
        shape_a(sharpness.a1, sharpness.a2, std::min(kappa_limit, s.peak_limit)),
        shape_b(sharpness.b1, sharpness.b2, std::min(kappa_limit, g.peak_limit)) {}

  const End& start;
  const End& goal;
  Sharpness sigma;
  double max_length;  // longer solutions are degenerate (near-parallel lines), not paths
  Vec u_a, u_b;       // directions of lA and lB (the θA, θB of eq. 15–16)
  Vec chord;          // qB − qA
  double turning;     // θB − θA, wrapped: the deflections of turns A and B add up to it
  TurnShape shape_a, shape_b;

  struct Eval {
    Turn a, b;
    Vec u_c;       // direction of lC
    Vec residual;  // R(θC) of eq. 17: what the lines lA, lC, lB must cover
    // Both turns meet the sitting ends; with a vanished turn, whether the
    // path does depends on its lines too (see endsMet).
    bool valid = false;
  };

  // The core at θC = θA + δA. Turn B's deflection is taken from the wrapped
  // turning, so at δA = turning it vanishes exactly, as turn A does at δA = 0:
  // the rest of an earlier plan is often just that (see endsMet).
  Eval evaluate(double deflection_a) const {
    const Vec rotation_a = unit(deflection_a);
    const Vec u_c = rotate(u_a, rotation_a);
    return evaluate(deflection_a, wrapNear(turning - deflection_a), rotation_a, u_c);
  }

  Eval evaluate(double deflection_a, double deflection_b, const Vec& rotation_a, const Vec& u_c) const {
    Eval e;
    e.u_c = u_c;
    // u(θB − θC) from the unit vectors of the headings.
    const Vec rotation_b(u_c.dot(u_b), cross(u_c, u_b));
    e.a = makeTurn(deflection_a, rotation_a, shape_a);
    e.b = makeTurn(deflection_b, rotation_b, shape_b);
    e.valid = e.a.sign == 0.0 || e.b.sign == 0.0 || (turnMeets(e.a, start) && turnMeets(e.b, goal));
    e.residual = chord - rotate(e.a.displacement, u_a) - rotate(e.b.displacement, u_c);
    return e;
  }
};

// Which line is forced to zero (eq. 15–16 then is a 2×2 linear system).
enum class ZeroLine { b, a, c };

struct LineLengths {
  double a = 0.0, c = 0.0, b = 0.0;
};

// Solves R = l1 u(θ1) + l2 u(θ2); nullopt when a length is negative or the
// lines are parallel and R is not along them. Parallel lines in the same
// direction either lie end to end (a vanished turn between them) or take
// any split of one length, for the turns between them do not move with it.
// Near-parallel lines amplify the rounding of R by 1/|det| (2e-6 m at
// det = 3e-11 for a 0.6 m R): a solution that misses by more than
// kDegenerateMiss (plus the rounding of R itself) is none.
std::optional<std::array<double, 2>> solveTwoLines(const Vec& r, const Vec& u1, const Vec& u2) {
  const double det = cross(u1, u2);
  const double r_norm = r.norm();
  const double allowed_miss = kDegenerateMiss + kRoundingSlack * r_norm;
  if (std::abs(det) < 1e-12) {
    const double along = u1.dot(r);
    if (u1.dot(u2) < 0.0 || std::abs(cross(u1, r)) > allowed_miss || along < -kRoundingSlack * (1.0 + r_norm))
      return std::nullopt;
    return std::array<double, 2>{std::max(along, 0.0), 0.0};
  }
  std::array<double, 2> l{cross(r, u2) / det, cross(u1, r) / det};
  // A line that comes out slightly negative is none (its rounding, or the
  // miss of the plan the goal came from); the miss check below bounds it.
  for (double& v : l) {
    if (v < -allowed_miss) return std::nullopt;
    v = std::max(v, 0.0);
  }
  if (!((r - l[0] * u1 - l[1] * u2).squaredNorm() <= allowed_miss * allowed_miss)) return std::nullopt;
  return l;
}

// Lines shorter than this next to a vanished turn count as none: they are
// rounding left-overs (assemble drops pieces this short anyway).
constexpr double kNegligibleLength = 1e-9;  // [m]

// Whether the path keeps its sitting ends on a clothoid of the right sharpness
// that reaches their curvature. With both turns present that is turn A's A1
// and turn B's B2. Where a turn vanished, the clothoid next to a sitting end
// is the next one along the path, if no line comes first: turn B's B1 (A's
// A2), or past both turns the other end's transition. Lines it relies on being
// absent are set to exactly zero.
bool endsMet(const Core& core, const Core::Eval& e, LineLengths& l) {
  const bool a_turns = e.a.sign != 0.0, b_turns = e.b.sign != 0.0;
  if (a_turns && b_turns) return e.valid;
  const End &s = core.start, &g = core.goal;
  const Sharpness& sigma = core.sigma;
  auto none = [](double& line) {
    if (line > kNegligibleLength) return false;
    line = 0.0;
    return true;
  };
  if (s.kind == EndKind::sitting) {
    // A1's sharpness walked the start back to qA.
    bool met;
    if (a_turns) met = turnMeets(e.a, s);
    else if (!none(l.c)) met = false;
    else if (b_turns) met = sigma.b1 == sigma.a1 && reaches(s, e.b.sign, e.b.peak);
    else met = none(l.b) && g.kind == EndKind::transition && sigma.b1 == sigma.a1 &&
               reaches(s, g.transition.sigma > 0.0 ? 1.0 : -1.0, std::abs(g.transition.sigma * g.transition.length));
    if (!met) return false;
  }
  if (g.kind == EndKind::sitting) {
    bool met;
    if (b_turns) met = turnMeets(e.b, g);
    else if (!none(l.c)) met = false;
    else if (a_turns) met = sigma.a2 == sigma.b2 && reaches(g, e.a.sign, e.a.peak);
    else met = none(l.a) && s.kind == EndKind::transition && sigma.a2 == sigma.b2 &&
               reaches(g, s.transition.kappa > 0.0 ? 1.0 : -1.0, std::abs(s.transition.kappa));
    if (!met) return false;
  }
  return true;
}

std::optional<LineLengths> lineLengths(const Core& core, const Core::Eval& e, ZeroLine zero) {
  if (!e.valid) return std::nullopt;
  std::optional<std::array<double, 2>> l;
  LineLengths lines;
  switch (zero) {
    case ZeroLine::b:
      if (!core.start.line_allowed || !(l = solveTwoLines(e.residual, core.u_a, e.u_c))) return std::nullopt;
      lines = {(*l)[0], (*l)[1], 0.0};
      break;
    case ZeroLine::a:
      if (!core.goal.line_allowed || !(l = solveTwoLines(e.residual, e.u_c, core.u_b))) return std::nullopt;
      lines = {0.0, (*l)[0], (*l)[1]};
      break;
    case ZeroLine::c:
      if (!core.start.line_allowed || !core.goal.line_allowed ||
          !(l = solveTwoLines(e.residual, core.u_a, core.u_b)))
        return std::nullopt;
      lines = {(*l)[0], 0.0, (*l)[1]};
      break;
  }
  if (!endsMet(core, e, lines)) return std::nullopt;
  return lines;
}

struct CoreSolution {
  LineLengths lines;
  Turn a, b;
  double length = kInf;  // total, including transitions, minus skipped parts
};

double totalLength(const Core& core, const Core::Eval& e, const LineLengths& l) {
  return l.a + l.b + l.c + e.a.length() + e.b.length() + fixedLength(core.start) +
         fixedLength(core.goal);
}

void keepIfShorter(CoreSolution& best, const Core& core, const Core::Eval& e, const LineLengths& l) {
  const double length = totalLength(core, e, l);
  if (length < best.length && length <= core.max_length) best = {l, e.a, e.b, length};
}

constexpr int kUniformSamples = 16;  // θC over a full turn ...
constexpr double kUniformSpacing = 2.0 * kPi / kUniformSamples;
constexpr int kChordSamples = 32;    // ... at ±π/2^k about the chord, for small turns ...
constexpr double kChordSampleDepth = 0.25;  // ... down to this fraction of the smaller turn there ...
constexpr int kBreakSamples = 8;     // ... and at the breaks of the core (see scanCore)
constexpr int kMaxScanSamples = kUniformSamples + kChordSamples + kBreakSamples;
constexpr int kDipEvaluations = 16;  // probes for a sign change in a dip (solveBracket) ...
constexpr double kDipWidth = 1e-2;   // ... until its minimum is pinned to this fraction of its width

// The scan of θC, by the deflection δ of turn A in (−π, π], ascending and
// without duplicates: uniform (away from ±π and 0); at ±π/16, ±π/32, … about
// the chord direction qA → qB (the first offsets finer than the uniform
// spacing), down to a quarter of the smaller turn there (θC = θchord) and at
// most to ±π/2¹⁶, so the small turns of road-scale
// queries (1e-4 rad and less) are bracketed at every scale; and at the breaks
// of the core, where the feasible intervals of θC often end and the shortest
// path lies: both sides of the wraps of turn A (δ = ±π) and of turn B, where
// R(θC) jumps (a half turn to one side becomes one to the other side),
// exactly at the half turns, the vanishing of either turn, where R(θC) has a
// cusp, and where a turn first reaches the curvature of a sitting end.
struct Scan {
  int size = 0;
  std::array<double, kMaxScanSamples> deflection;
  std::array<bool, kMaxScanSamples> at_break;
  // At turn B's wrap, the side the sample belongs to: −1 for turn B = −π (the
  // limit from below), +1 for +π; 0 elsewhere.
  std::array<int, kMaxScanSamples> side;
  std::array<Core::Eval, kMaxScanSamples> eval;
  double b_wrap = kInf;  // δ where turn B wraps from −π to π
  bool belowWrap(int i) const { return deflection[i] < b_wrap || (deflection[i] == b_wrap && side[i] < 0); }
  // Whether samples i and i + 1 are valid and the core is continuous between
  // them (no wrap of turn B), so that a root between them is one of the core.
  std::array<bool, kMaxScanSamples> joined;
};

// Smallest |deflection| of a turn that reaches the curvature of a sitting end:
// min(σ1, σ2) |δ| ≥ κ² (eq. 6–7), nudged past the rounding of the turn; signed.
double sittingDeflection(const End& e, double sigma1, double sigma2) {
  const double exact = e.required_peak * e.required_peak / std::min(sigma1, sigma2);
  return e.required_sign * (exact * (1.0 + 4.0 * kRoundingSlack) + 1e-15);
}

// u(δ) of the uniform samples, and u(π/2^k) of the offsets about the chord:
// the scan turns unit vectors by them rather than take sines of its angles.
struct ScanRotations {
  ScanRotations() {
    for (int i = 0; i < kUniformSamples; ++i) uniform[i] = unit(uniformDeflection(i));
    for (int k = 0; k < kChordSamples / 2; ++k) chord_offset[k] = unit(chordOffset(k));
  }
  static double uniformDeflection(int i) { return -kPi + (i + 0.5) * kUniformSpacing; }
  static constexpr double chordOffset(int k) { return kPi / double(2 << k); }  // π/2^(k+1)
  // The first offset finer than the uniform spacing: coarser ones add nothing.
  static constexpr int firstChordLevel() {
    int k = 0;
    while (chordOffset(k) >= kUniformSpacing) ++k;
    return k;
  }
  std::array<Vec, kUniformSamples> uniform;
  std::array<Vec, kChordSamples / 2> chord_offset;
};

Scan scanCore(const Core& core) {
  static const ScanRotations rotations;
  const double theta_a = core.start.core.theta;
  const double chord_length = core.chord.norm();
  const double theta_chord = chord_length > 0 ? std::atan2(core.chord.y(), core.chord.x()) : theta_a;
  // u(θchord − θA)
  const Vec chord_rotation = chord_length > 0 ? Vec(core.u_a.dot(core.chord) / chord_length,
                                                    cross(core.u_a, core.chord) / chord_length)
                                              : Vec(1.0, 0.0);
  Scan scan;
  struct Sample {
    double deflection;
    int side;  // at turn B's wrap
    bool at_break;
    Vec rotation;  // u(deflection)
    // Ordered by δ and side; of equal ones a break first, so that unique keeps it.
    bool operator<(const Sample& other) const {
      if (deflection != other.deflection) return deflection < other.deflection;
      if (side != other.side) return side < other.side;
      return at_break && !other.at_break;
    }
    bool operator==(const Sample& other) const { return deflection == other.deflection && side == other.side; }
  };
  std::array<Sample, kMaxScanSamples> samples;
  auto add = [&](double deflection, int side = 0) {
    samples[scan.size++] = {deflection, side, true, unit(deflection)};
  };
  auto add_between = [&](double deflection, const Vec& rotation) {
    samples[scan.size++] = {deflection, 0, false, rotation};
  };
  for (int i = 0; i < kUniformSamples; ++i) add_between(ScanRotations::uniformDeflection(i), rotations.uniform[i]);
  const double smaller_chord_turn = std::min(std::abs(wrapNear(theta_chord - theta_a)),
                                             std::abs(wrapNear(core.goal.core.theta - theta_chord)));
  for (int k = ScanRotations::firstChordLevel(); k < kChordSamples / 2; ++k) {
    const double offset = ScanRotations::chordOffset(k);
    if (offset < kChordSampleDepth * smaller_chord_turn) break;
    const Vec& u = rotations.chord_offset[k];
    add_between(wrapNear(theta_chord + offset - theta_a), rotate(chord_rotation, u));
    add_between(wrapNear(theta_chord - offset - theta_a), rotate(chord_rotation, Vec(u.x(), -u.y())));
  }
  add(-kPi);  // a right half turn, the limit from above of turn A's wrap
  add(kPi);
  // Turn B wraps at θC = θB − π; away from turn A's own wrap, both of its half turns.
  const double b_wrap = wrapNear(core.turning - kPi);
  if (std::abs(b_wrap) < kPi) {
    scan.b_wrap = b_wrap;
    add(b_wrap, -1);
    add(b_wrap, 1);
  }
  add(0.0);
  add(core.turning);
  if (core.start.kind == EndKind::sitting) add(sittingDeflection(core.start, core.sigma.a1, core.sigma.a2));
  if (core.goal.kind == EndKind::sitting)
    add(wrapNear(core.turning - sittingDeflection(core.goal, core.sigma.b1, core.sigma.b2)));
  std::sort(samples.begin(), samples.begin() + scan.size);
  scan.size = int(std::unique(samples.begin(), samples.begin() + scan.size) - samples.begin());
  for (int i = 0; i < scan.size; ++i) {
    const auto [deflection, side, at_break, rotation_a] = samples[i];
    scan.at_break[i] = at_break;
    scan.deflection[i] = deflection;
    scan.side[i] = side;
    // Turn B at turn A's half turns, as the limit from inside (−π, π): for
    // turning 0 it is −π at δA = π, where wrapNear would give +π.
    double deflection_b = side * kPi;
    if (side == 0) deflection_b = deflection == kPi && core.turning == 0.0 ? -kPi : wrapNear(core.turning - deflection);
    scan.eval[i] = core.evaluate(deflection, deflection_b, rotation_a, rotate(core.u_a, rotation_a));
  }
  for (int i = 0; i + 1 < scan.size; ++i)
    scan.joined[i] = scan.eval[i].valid && scan.eval[i + 1].valid && scan.belowWrap(i) == scan.belowWrap(i + 1);
  return scan;
}

// Two-line paths (one line forced to zero, eq. 15–16) at the breaks of the
// scan, for one choice of zero line. Between the breaks they are never the
// shortest: there both turns bend and both lines are positive, and moving θC
// shortens the path until a line vanishes (a single-line path, a root of a
// misalignment: findSingleLines) or a turn does (a break), as a Dubins path
// never has two turns between lines. Measured: refining the two-line minima
// between the samples (24 golden-section probes each) shortened none of
// 45000 seeded queries of nine families by more than 4e-11 of its length;
// tests/geometry/shortest_test.cpp checks the planner against a dense search
// that refines them all.
void keepTwoLinePaths(const Core& core, const Scan& scan, ZeroLine zero, CoreSolution& best) {
  for (int i = 0; i < scan.size; ++i)
    if (scan.at_break[i])
      if (const auto l = lineLengths(core, scan.eval[i], zero)) keepIfShorter(best, core, scan.eval[i], *l);
}

// Where the shortest path has a single line, the minimum of eq. 18 sits on the
// boundary of the two-line feasible set; solve it directly: R(θC) ∥ u(θ_line)
// (for lC alone this is eq. 24), a root of the misalignment
// cross(u(θ_line), R(θC)) between continuous neighbours of the scan.
enum class LineSlot { a, c, b };

bool slotAllowed(const Core& core, LineSlot slot) {
  if (slot == LineSlot::a) return core.start.line_allowed;
  if (slot == LineSlot::b) return core.goal.line_allowed;
  return true;
}

Vec lineDirection(const Core& core, const Core::Eval& e, LineSlot slot) {
  if (slot == LineSlot::a) return core.u_a;
  if (slot == LineSlot::b) return core.u_b;
  return e.u_c;
}

double misalignment(const Core& core, const Core::Eval& e, LineSlot slot) {
  return cross(lineDirection(core, e, slot), e.residual);
}

// The single-line path where the misalignment is within `tolerance` of zero.
void keepSingleLine(const Core& core, const Core::Eval& e, LineSlot slot, double tolerance, CoreSolution& best) {
  if (!e.valid || !(std::abs(misalignment(core, e, slot)) <= tolerance)) return;
  const double length = lineDirection(core, e, slot).dot(e.residual);
  if (length < -(kDegenerateMiss + kRoundingSlack * e.residual.norm())) return;
  LineLengths lines;
  (slot == LineSlot::a ? lines.a : slot == LineSlot::c ? lines.c : lines.b) = std::max(length, 0.0);
  if (endsMet(core, e, lines)) keepIfShorter(best, core, e, lines);
}

// The Anderson–Björck scale of a bracket end kept twice in a row.
double keptEndScale(double g, double g_replaced) {
  const double m = 1.0 - g / g_replaced;
  return m > 0.0 ? m : 0.5;
}

// Regula falsi (Anderson–Björck) for a root of the misalignment inside
// (lo, hi), whose values g_lo, g_hi differ in sign; keeps the single-line
// path it gives. The ends themselves are not evaluated again: one may be the
// limit of a wrap from this side (see Scan), which evaluate() would put on
// the other side.
void solveRoot(const Core& core, LineSlot slot, double lo, double g_lo, double hi, double g_hi,
               CoreSolution& best) {
  Core::Eval e;
  double deflection_a = lo, g = g_lo;
  // An end kept twice in a row has its value scaled by 1 − g/g_replaced (or
  // halved, as Illinois does, where that is not positive): 4.2 evaluations
  // per root on general poses, against 5.1 with Illinois's halving alone.
  int side = 0;
  for (int k = 0; k < 100; ++k) {
    deflection_a = g_hi == g_lo ? 0.5 * (lo + hi) : (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    if (!(deflection_a > lo && deflection_a < hi)) deflection_a = 0.5 * (lo + hi);
    if (!(deflection_a > lo && deflection_a < hi)) break;
    e = core.evaluate(deflection_a);
    if (!e.valid) return;
    g = misalignment(core, e, slot);
    if (std::abs(g) < 1e-13 * (1.0 + e.residual.norm()) || hi - lo < 1e-15) break;
    if (g * g_hi > 0.0) {
      if (side == -1) g_lo *= keptEndScale(g, g_hi);
      hi = deflection_a; g_hi = g;
      side = -1;
    } else {
      if (side == 1) g_hi *= keptEndScale(g, g_lo);
      lo = deflection_a; g_lo = g;
      side = 1;
    }
  }
  // A jump, not a root, if the misalignment stays above kClosureTolerance.
  if (deflection_a > lo && deflection_a < hi) keepSingleLine(core, e, slot, kClosureTolerance, best);
}

// Whether the parabola through three points (x0 < x1 < x2, all y > 0) has a
// minimum below zero.
bool parabolaDipsBelowZero(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double slope_left = (y1 - y0) / (x1 - x0), slope_right = (y2 - y1) / (x2 - x1);
  const double curvature = (slope_right - slope_left) / (x2 - x0);  // half the second derivative
  const double slope = slope_right - curvature * (x2 - x1);         // at x1
  return curvature > 0.0 && y1 - slope * slope / (4.0 * curvature) < 0.0;
}

// Where the misalignment of a line slot may have a root between scan
// samples: a sign change from sample lo to hi = lo + 1, or a dip of |g|
// toward zero between lo and hi (two roots, no sign change).
struct RootBracket {
  LineSlot slot;
  int lo, hi;           // scan samples
  int lowest = -1;      // a dip: the sample of least |g|, lo ≤ lowest ≤ hi; −1 for a sign change
  double length_bound;  // no path with θC in the bracket is shorter
};

// No path with θC between scan samples lo and hi is shorter than this. Turn
// lengths T grow with |δ| and so does the excess T − |D| of a turn's length
// over its displacement (checked on a grid of 20000 deflections for 100
// shapes, σ1, σ2 in [0.01, 3], κmax in [0.05, 5]); no turn vanishes strictly
// between samples (where one does is a sample). The lines cover at least
// |chord| − |D_A| − |D_B|, so the core is at least |chord| plus both excesses.
double lengthBound(const Core& core, const Scan& scan, int lo, int hi) {
  double turn_a = kInf, turn_b = kInf, excess_a = kInf, excess_b = kInf;
  for (int i = lo; i <= hi; ++i) {
    const Turn &a = scan.eval[i].a, &b = scan.eval[i].b;
    turn_a = std::min(turn_a, a.length());
    turn_b = std::min(turn_b, b.length());
    excess_a = std::min(excess_a, a.length() - a.displacement.norm());
    excess_b = std::min(excess_b, b.length() - b.displacement.norm());
  }
  return std::max(turn_a + turn_b, core.chord.norm() + excess_a + excess_b) + fixedLength(core.start) +
         fixedLength(core.goal);
}

using Misalignments = std::array<double, kMaxScanSamples>;

// The single-line paths at the samples themselves (the degenerate points of
// the core, a vanished turn or a half turn, are sampled exactly), and the
// brackets of the others.
void findSingleLines(const Core& core, const Scan& scan, LineSlot slot, Misalignments& g, CoreSolution& best,
                     std::vector<RootBracket>& brackets) {
  for (int i = 0; i < scan.size; ++i) g[i] = misalignment(core, scan.eval[i], slot);
  const auto& joined = scan.joined;
  for (int i = 0; i < scan.size; ++i)
    if (std::abs(g[i]) <= kDegenerateMiss) keepSingleLine(core, scan.eval[i], slot, kDegenerateMiss, best);
  // A parabola through a dip (three samples of one sign, the middle one of
  // least |g|) or one sample further on either side (the dip of a function
  // steeper on one side is missed by the first alone), in δ and, at a cusp
  // of R(θC) where a turn vanishes (δA = 0, δA = turning), in √ of the
  // distance to it: near one g goes as √δ.
  auto dips = [&](int first, int lowest, double sign) {
    if (first < 0 || first + 2 >= scan.size || !joined[first] || !joined[first + 1] ||
        g[first] * g[lowest] <= 0.0 || g[first + 2] * g[lowest] <= 0.0)
      return false;
    const double* d = &scan.deflection[first];
    if (parabolaDipsBelowZero(d[0], sign * g[first], d[1], sign * g[first + 1], d[2], sign * g[first + 2]))
      return true;
    const double cusp = std::abs(d[1]) <= std::abs(d[1] - core.turning) ? 0.0 : core.turning;
    if (d[0] != cusp && d[1] != cusp && d[2] != cusp) return false;
    auto from_cusp = [&](double x) { return std::copysign(std::sqrt(std::abs(x - cusp)), x - cusp); };
    return parabolaDipsBelowZero(from_cusp(d[0]), sign * g[first], from_cusp(d[1]), sign * g[first + 1],
                                 from_cusp(d[2]), sign * g[first + 2]);
  };
  for (int i = 0; i + 1 < scan.size; ++i) {
    if (!joined[i]) continue;
    if (g[i] * g[i + 1] <= 0.0) {
      brackets.push_back({slot, i, i + 1, -1, lengthBound(core, scan, i, i + 1)});
      continue;
    }
    const double sign = g[i] > 0.0 ? 1.0 : -1.0;
    const int lower = sign * g[i] < sign * g[i + 1] ? i : i + 1;
    // The dip about sample i + 1.
    const int mid = i + 1;
    if (lower == mid && mid + 1 < scan.size && joined[mid] && g[mid] * g[mid + 1] > 0.0 &&
        sign * g[mid] <= sign * g[mid + 1] &&
        (dips(i, mid, sign) || dips(i - 1, mid, sign) || dips(mid, mid, sign))) {
      brackets.push_back({slot, i, mid + 1, mid, lengthBound(core, scan, i, mid + 1)});
      continue;
    }
    // |g| falling so fast toward the lower sample that the same slope would
    // cross zero within another interval, where a dip has no neighbour to
    // fit a parabola to: at the ends of a continuous piece of the core (a
    // wrap of turn B, the scan's ends) and at a cusp.
    const bool at_edge = lower == 0 || lower + 1 == scan.size || !joined[lower - 1] || !joined[lower] ||
                         scan.deflection[lower] == 0.0 || scan.deflection[lower] == core.turning;
    if (at_edge && sign * g[lower] < std::abs(g[i + 1] - g[i]))
      brackets.push_back({slot, i, i + 1, lower, lengthBound(core, scan, i, i + 1)});
  }
}

// The single-line paths of a bracket. A dip is searched for a sign change
// first (Brent's minimisation), and both of its roots are solved.
void solveBracket(const Core& core, const Scan& scan, const RootBracket& bracket, const Misalignments& g,
                  CoreSolution& best) {
  const int lo = bracket.lo, hi = bracket.hi, lowest = bracket.lowest;
  if (lowest < 0) {
    solveRoot(core, bracket.slot, scan.deflection[lo], g[lo], scan.deflection[hi], g[hi], best);
    return;
  }
  // sign·g minimised from the lowest sample (parabolic steps, golden-section
  // ones where a parabola would leave the bracket), until a value of the
  // other sign shows the two roots or the minimum is pinned down.
  const double sign = g[lowest] > 0.0 ? 1.0 : -1.0;
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));
  double a = scan.deflection[lo], b = scan.deflection[hi], fa = sign * g[lo], fb = sign * g[hi];
  double x = scan.deflection[lowest], w = x, v = x, fx = sign * g[lowest], fw = fx, fv = fx;
  const double tolerance = kDipWidth * (b - a);
  double step = 0.0, previous_step = 0.0;
  for (int k = 0; k < kDipEvaluations; ++k) {
    const double middle = 0.5 * (a + b);
    if (std::abs(x - middle) <= 2.0 * tolerance - 0.5 * (b - a)) return;  // a minimum of one sign: no roots
    bool parabolic = false;
    if (std::abs(previous_step) > tolerance) {
      const double r = (x - w) * (fx - fv), q0 = (x - v) * (fx - fw);
      double p = (x - v) * q0 - (x - w) * r, q = 2.0 * (q0 - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      if (std::abs(p) < std::abs(0.5 * q * previous_step) && p > q * (a - x) && p < q * (b - x)) {
        previous_step = step;
        step = p / q;
        parabolic = true;
        if (x + step - a < 2.0 * tolerance || b - (x + step) < 2.0 * tolerance)
          step = std::copysign(tolerance, middle - x);
      }
    }
    if (!parabolic) {
      previous_step = x >= middle ? a - x : b - x;
      step = golden * previous_step;
    }
    const double u = std::abs(step) >= tolerance ? x + step : x + std::copysign(tolerance, step);
    const Core::Eval e = core.evaluate(u);
    if (!e.valid) return;
    const double fu = sign * misalignment(core, e, bracket.slot);
    if (fu <= 0.0) {
      solveRoot(core, bracket.slot, a, sign * fa, u, sign * fu, best);
      solveRoot(core, bracket.slot, u, sign * fu, b, sign * fb, best);
      return;
    }
    if (fu <= fx) {
      if (u >= x) { a = x; fa = fx; } else { b = x; fb = fx; }
      v = w; fv = fw;
      w = x; fw = fx;
      x = u; fx = fu;
    } else {
      if (u < x) { a = u; fa = fu; } else { b = u; fb = fu; }
      if (fu <= fw || w == x) {
        v = w; fv = fw;
        w = u; fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u; fv = fu;
      }
    }
  }
}

CoreSolution solveCore(const Core& core) {
  const Scan scan = scanCore(core);
  CoreSolution best;
  // A path without lines: the core closes by its turns alone, as the rest of
  // a plan whose lines are behind the start does (at the samples where a turn
  // vanishes, such as δA = turning for a start on turn B).
  for (int i = 0; i < scan.size; ++i) {
    LineLengths none;
    if (scan.eval[i].valid && scan.eval[i].residual.norm() <= kDegenerateMiss &&
        endsMet(core, scan.eval[i], none))
      keepIfShorter(best, core, scan.eval[i], none);
  }
  for (ZeroLine zero : {ZeroLine::b, ZeroLine::a, ZeroLine::c}) keepTwoLinePaths(core, scan, zero, best);
  // Single-line paths between the samples cost a root search each: from the
  // bracket with the lowest bound up, while it could still beat the best.
  std::array<Misalignments, 3> g;
  std::vector<RootBracket> brackets;
  for (LineSlot slot : {LineSlot::a, LineSlot::c, LineSlot::b})
    if (slotAllowed(core, slot)) findSingleLines(core, scan, slot, g[int(slot)], best, brackets);
  std::sort(brackets.begin(), brackets.end(),
            [](const RootBracket& x, const RootBracket& y) { return x.length_bound < y.length_bound; });
  for (const RootBracket& bracket : brackets) {
    if (bracket.length_bound >= best.length) break;
    solveBracket(core, scan, bracket, g[int(bracket.slot)], best);
  }
  return best;
}

// The segments of a solved core between the actual start and goal.
std::vector<Segment> assemble(const Configuration& start, const End& s, const End& g,
                              const CoreSolution& sol) {
  std::vector<Segment> segments;
  if (s.kind == EndKind::transition) segments.push_back(s.transition);
  appendSegment(segments, sol.lines.a, 0.0, 0.0);
  appendTurn(segments, sol.a);
  appendSegment(segments, sol.lines.c, 0.0, 0.0);
  appendTurn(segments, sol.b);
  appendSegment(segments, sol.lines.b, 0.0, 0.0);
  if (g.kind == EndKind::transition) segments.push_back(g.transition);
  if (s.kind == EndKind::sitting) {
    // Drop the part of A1 behind the start; the path starts exactly at κR.
    Segment& first = segments.front();
    first.length = std::max(0.0, first.length - s.skipped_length);
    first.kappa = start.kappa;
  }
  if (g.kind == EndKind::sitting) {
    Segment& last = segments.back();
    last.length = std::max(0.0, last.length - g.skipped_length);
  }
  // Pieces of kNegligibleLength and less are rounding left-overs of a
  // vanishing turn; their curvature change (≤ σmax·1e-9) is far below any tolerance.
  std::erase_if(segments, [](const Segment& seg) { return seg.length <= kNegligibleLength; });
  return segments;
}

// ------------------------------------------------------------- validation
using detail::checkBounds;
using detail::checkConfiguration;

std::optional<std::string> checkAlpha(double alpha, const char* name) {
  if (std::isfinite(alpha) && alpha >= 0.0 && alpha <= 1.0) return std::nullopt;
  std::ostringstream msg;
  msg << "alpha " << name << " must be in [0, 1] (got " << alpha << ")";
  return msg.str();
}

std::optional<std::string> checkQuery(const Configuration& start, const Configuration& goal,
                                      const CurvatureBounds& bounds,
                                      std::initializer_list<std::pair<const char*, double>> alphas) {
  if (auto e = checkBounds(bounds)) return e;
  if (auto e = checkConfiguration(start, "start", bounds.kappa_max)) return e;
  if (auto e = checkConfiguration(goal, "goal", bounds.kappa_max)) return e;
  for (const auto& [name, value] : alphas)
    if (auto e = checkAlpha(value, name)) return e;
  return std::nullopt;
}

PlanResult errorResult(std::string message) { return {PlanStatus::error, std::move(message), {}}; }

// A plan made with the start at the origin (see planFromOrigin): its
// segments, or why there are none.
struct Draft {
  PlanStatus status = PlanStatus::ok;
  std::string message;
  std::vector<Segment> segments;
};
Draft noSolution(std::string message) { return {PlanStatus::no_solution, std::move(message), {}}; }

// Rounding of the absolute positions along a path, per unit of their
// magnitude: a few ulp per segment (1.2e-7 m each at 1e9 m), which no plan beats.
constexpr double kPositionRounding = 32.0 * std::numeric_limits<double>::epsilon();

// Every ok path is checked against its goal: a miss is a bug, never a result.
PlanResult verified(Path path, const Configuration& goal) {
  const Configuration end = path.end();
  const double miss = std::hypot(end.x - goal.x, end.y - goal.y);
  const double heading_miss = std::abs(wrapAngle(end.theta - goal.theta));
  const double magnitude = std::max({std::abs(path.start().x), std::abs(path.start().y),
                                     std::abs(goal.x), std::abs(goal.y)});
  const double allowed = kClosureTolerance * (1.0 + path.length()) + kPositionRounding * magnitude;
  if (!(miss <= allowed) || !(heading_miss <= kClosureTolerance)) {
    std::ostringstream msg;
    msg << "internal error: path misses the goal by " << miss << " m, " << heading_miss << " rad";
    return errorResult(msg.str());
  }
  return {PlanStatus::ok, "", std::move(path)};
}

// Ten times the distance plus four full circles and four longest clothoids:
// anything longer is a near-singular line solution, reported as no solution.
double maxLength(const Configuration& start, const Configuration& goal, const CurvatureBounds& b) {
  const double distance = std::hypot(goal.x - start.x, goal.y - start.y);
  return 10.0 * (distance + 4.0 * 2.0 * kPi / b.kappa_max + 4.0 * b.kappa_max / b.sigma_min);
}

}  // namespace

double sharpnessFromAlpha(double alpha, const CurvatureBounds& bounds) {
  return alpha * (bounds.sigma_max - bounds.sigma_min) + bounds.sigma_min;
}

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok: return "ok";
    case PlanStatus::no_solution: return "no_solution";
    case PlanStatus::error: return "error";
  }
  return "error";
}

namespace {

// The planners proper, for a start at the origin (see fromStart).
Draft sccFromOrigin(const Configuration& start, const Configuration& goal,
                    const CurvatureBounds& bounds, double alpha1, double alpha2) {
  const double deflection = wrapAngle(goal.theta - start.theta);
  const Turn turn = makeTurn(deflection, sharpnessFromAlpha(alpha1, bounds),
                             sharpnessFromAlpha(alpha2, bounds), bounds.kappa_max);
  const Vec r = position(goal) - position(start) - rotate(turn.displacement, start.theta);
  std::vector<Segment> segments;
  if (deflection == 0.0) {
    const Vec u = unit(start.theta);
    if (std::abs(cross(u, r)) > kClosureTolerance || u.dot(r) < 0.0)
      return noSolution("goal has the start heading but is not straight ahead");
    appendSegment(segments, u.dot(r), 0.0, 0.0);
  } else {
    const auto lines = solveTwoLines(r, unit(start.theta), unit(goal.theta));
    if (!lines) return noSolution("the turn cannot be joined to both configurations by lines of length >= 0");
    appendSegment(segments, (*lines)[0], 0.0, 0.0);
    appendTurn(segments, turn);
    appendSegment(segments, (*lines)[1], 0.0, 0.0);
  }
  return {PlanStatus::ok, "", std::move(segments)};
}

Draft dccFromOrigin(const Configuration& start, const Configuration& goal,
                    const CurvatureBounds& bounds, const ClothoidAlphas& alphas) {
  const Sharpness sigma{sharpnessFromAlpha(alphas.a1, bounds), sharpnessFromAlpha(alphas.a2, bounds),
                        sharpnessFromAlpha(alphas.b1, bounds), sharpnessFromAlpha(alphas.b2, bounds)};
  CoreSolution best;
  End best_start, best_goal;
  for (EndKind sk : endKinds(start.kappa)) {
    // A transition at the start plays the role of a previous turn's A2; at the goal, B1's.
    const End s = makeStartEnd(sk, start, sigma.a1, sigma.a2, bounds.kappa_max);
    for (EndKind gk : endKinds(goal.kappa)) {
      const End g = makeGoalEnd(gk, goal, sigma.b2, sigma.b1, bounds.kappa_max);
      // The core's path is at least as long as its chord: a shorter path
      // found already rules it out.
      if ((position(g.core) - position(s.core)).norm() + fixedLength(s) + fixedLength(g) >= best.length) continue;
      const CoreSolution sol = solveCore(Core{s, g, sigma, bounds.kappa_max, maxLength(start, goal, bounds)});
      if (sol.length < best.length) {
        best = sol;
        best_start = s;
        best_goal = g;
      }
    }
  }
  if (!std::isfinite(best.length)) return noSolution("no DCC path satisfies the bounds for this query");
  return {PlanStatus::ok, "", assemble(start, best_start, best_goal, best)};
}

// ------------------------------------------------------------ line-free DCC
// Which turn of a line-free path is pinned to vanish: the rest of an earlier
// line-free plan, from a point past its first turn's peak, has one turn (or
// none) left, and there R(θC) has a cusp Newton cannot converge on.
enum class Vanished { none, a, b, both };

// θ of an end's κ = 0 configuration is the configuration's θ + shift/σ when
// its clothoid has sharpness σ (makeStartEnd, makeGoalEnd).
double headingShift(EndKind kind, double kappa, bool at_goal) {
  const double half_square = 0.5 * std::copysign(kappa * kappa, kappa);
  if (kind == EndKind::plain) return 0.0;
  return (kind == EndKind::sitting) == at_goal ? half_square : -half_square;
}

// The line-free DCC for one choice of end treatments: four clothoids of one
// sharpness σ and no lines, R(σ, θC) = 0 (eq. 17 with lA = lC = lB = 0).
class LineFree {
 public:
  struct Candidate {
    double sigma = kInf;
    End s, g;
    CoreSolution sol;  // length ∞ where a sitting end is not met
  };

  LineFree(EndKind sk, EndKind gk, const Configuration& start, const Configuration& goal,
           const CurvatureBounds& bounds)
      : sk_(sk), gk_(gk), start_(start), goal_(goal), bounds_(bounds),
        // Newton stays above a quarter of σmin: far below it the clothoids grow
        // as κ/σ without limit and evaluating them costs as much. Above σmax it
        // may go on, so that the message can say which sharpness the goal needs.
        log_sigma_low_(std::log(bounds.sigma_min / 4.0)),
        tolerance_(kLineFreeTolerance * (1.0 + std::hypot(goal.x - start.x, goal.y - start.y))) {}

  // R at (ln σ, θC), with turn A, B or both pinned to vanish (θC then unused);
  // `c` is the path it describes.
  Vec residual(double log_sigma, double theta_c, Vanished vanished, Candidate& c) const {
    if (!(log_sigma >= log_sigma_low_)) return Vec(kInf, kInf);
    const double sigma = std::exp(log_sigma);
    c.sigma = sigma;
    c.s = makeStartEnd(sk_, start_, sigma, sigma, bounds_.kappa_max);
    c.g = makeGoalEnd(gk_, goal_, sigma, sigma, bounds_.kappa_max);
    const Core core{c.s, c.g, {sigma, sigma, sigma, sigma}, bounds_.kappa_max, kInf};
    Core::Eval e;
    switch (vanished) {
      case Vanished::none: e = core.evaluate(wrapNear(theta_c - c.s.core.theta)); break;
      case Vanished::a: e = core.evaluate(0.0); break;
      case Vanished::b: e = core.evaluate(core.turning); break;
      case Vanished::both: e = core.evaluate(0.0, 0.0, Vec(1.0, 0.0), core.u_a); break;
    }
    LineLengths none;
    c.sol = {none, e.a, e.b, e.valid && endsMet(core, e, none) ? totalLength(core, e, none) : kInf};
    return e.residual;
  }

  // Damped Newton in (ln σ, θC) from (σ0, θC0).
  std::optional<Candidate> solve(double sigma0, double theta_c0) const {
    Candidate c;
    Eigen::Vector2d x(std::log(sigma0), theta_c0);
    Vec f = residual(x[0], x[1], Vanished::none, c);
    for (int iteration = 0; iteration < kIterations && f.norm() > tolerance_; ++iteration) {
      Eigen::Matrix2d jacobian;
      Candidate probe;
      const Vec slope_sigma = (residual(x[0] + kStep, x[1], Vanished::none, probe) - f) / kStep;
      const Vec slope_theta = (residual(x[0], x[1] + kStep, Vanished::none, probe) - f) / kStep;
      jacobian << slope_sigma.x(), slope_theta.x(), slope_sigma.y(), slope_theta.y();
      if (!(std::abs(jacobian.determinant()) > 1e-300)) break;
      Eigen::Vector2d delta = -jacobian.partialPivLu().solve(Eigen::Vector2d(f.x(), f.y()));
      const double limit = std::max(std::abs(delta[0]) / 2.0, std::abs(delta[1]) / 0.3);
      if (limit > 1.0) delta /= limit;  // keep each Newton step local
      if (!descend(x, delta, f, c, Vanished::none)) break;
    }
    return converged(f, c, tolerance_);
  }

  // The path at σ with a turn vanished, if it closes (as in solveSharpness):
  // the rest of a plan from a point past its first turn's peak, at once.
  std::optional<Candidate> closesVanished(double sigma, Vanished vanished) const {
    Candidate c;
    return converged(residual(std::log(sigma), 0.0, vanished, c), c, tolerance_ + kDegenerateMiss);
  }

  // Gauss–Newton in ln σ alone from σ0, with a turn pinned to vanish: R is
  // then two equations in one unknown, met only by the rest of a plan of that
  // shape (which the hint of its sharpness starts at), and only as closely as
  // that plan met its goal: up to kDegenerateMiss.
  std::optional<Candidate> solveSharpness(double sigma0, Vanished vanished) const {
    double x = std::log(sigma0);
    Candidate c;
    Vec f = residual(x, 0.0, vanished, c);
    auto at = [&](double log_sigma, Candidate& trial) { return residual(log_sigma, 0.0, vanished, trial); };
    gaussNewton(x, f, c, at);
    return converged(f, c, tolerance_ + kDegenerateMiss);
  }

  // Gauss–Newton in θC alone at σ from θC0, for the rest of a plan at that
  // sharpness (as closely as in solveSharpness). The unknown is w = ±√|δ| of
  // the smaller turn at θC0, δ = w|w|: R has a cusp where a turn vanishes,
  // and the small turn of a lane change's rest lies next to it.
  std::optional<Candidate> solveTurn(double sigma, double theta_c0) const {
    Candidate c;
    residual(std::log(sigma), theta_c0, Vanished::none, c);
    const double deflection_a = wrapNear(theta_c0 - c.s.core.theta);
    const double deflection_b = wrapNear(wrapNear(c.g.core.theta - c.s.core.theta) - deflection_a);
    const bool of_a = std::abs(deflection_a) <= std::abs(deflection_b);
    const double deflection0 = of_a ? deflection_a : deflection_b;
    return solveTurn(sigma, of_a, std::copysign(std::sqrt(std::abs(deflection0)), deflection0));
  }
  // The same from w0 of turn A (`of_a`) or B; from w0 = 0, where that turn
  // vanishes, Gauss–Newton goes down the side where it bends the right way.
  std::optional<Candidate> solveTurn(double sigma, bool of_a, double w0) const {
    const double log_sigma = std::log(sigma);
    Candidate c;
    residual(log_sigma, 0.0, Vanished::none, c);
    const double theta_a = c.s.core.theta;
    const double turning = wrapNear(c.g.core.theta - theta_a);
    double x = w0;
    auto at = [&](double w, Candidate& trial) {
      const double deflection = w * std::abs(w);
      return residual(log_sigma, theta_a + (of_a ? deflection : turning - deflection), Vanished::none, trial);
    };
    Vec f = at(x, c);
    gaussNewton(x, f, c, at);
    return converged(f, c, tolerance_ + kDegenerateMiss);
  }

  // Both turns vanished: the path is the ends' clothoids alone, so θA(σ) = θB(σ)
  // fixes σ in closed form (θ + shift/σ at either end) and the core's chord
  // must vanish too.
  std::optional<Candidate> solveEmptyCore() const {
    const double turning = wrapAngle(goal_.theta - start_.theta);
    const double sigma = (headingShift(sk_, start_.kappa, false) - headingShift(gk_, goal_.kappa, true)) / turning;
    if (!(sigma > 0.0) || !std::isfinite(sigma)) return std::nullopt;
    Candidate c;
    const Vec f = residual(std::log(sigma), 0.0, Vanished::both, c);
    if (!(f.norm() <= kDegenerateMiss) || !std::isfinite(c.sol.length)) return std::nullopt;
    return c;
  }

  // Starting points: the small-angle symmetric lane change σ ≈ 32 d / L³
  // (dcc-method.md) for the chord at σ0, and θC from the chord or at the goal heading.
  double laneChangeSharpness(double sigma0) const {
    Candidate c;
    residual(std::log(sigma0), 0.0, Vanished::none, c);
    const Vec chord = rotate(position(c.g.core) - position(c.s.core), -c.s.core.theta);
    return chord.x() > 0.0 && chord.y() != 0.0 ? 32.0 * std::abs(chord.y()) / std::pow(chord.x(), 3) : 0.0;
  }
  // θC where |R| has its deepest local minima over θC at σ0, the deepest
  // first: at the hint, one of them is the rest of the plan. Sampled as the
  // DCC scan does (scanCore) and evenly in √|δ| of either turn, for R has a
  // cusp where a turn vanishes and road turns are small (1e-3 rad and less).
  std::vector<double> scannedThetaGuesses(double sigma0, int count) const {
    constexpr int kSamples = 24;  // per turn
    Candidate c;
    residual(std::log(sigma0), 0.0, Vanished::none, c);
    const Core core{c.s, c.g, {sigma0, sigma0, sigma0, sigma0}, bounds_.kappa_max, kInf};
    const Scan scan = scanCore(core);
    std::vector<std::pair<double, double>> samples;  // (δA, |R|)
    for (int i = 0; i < scan.size; ++i) samples.push_back({scan.deflection[i], scan.eval[i].residual.norm()});
    for (int i = 0; i < kSamples; ++i) {
      const double u = std::sqrt(kPi) * (2.0 * (i + 0.5) / kSamples - 1.0);
      for (double deflection : {u * std::abs(u), wrapNear(core.turning - u * std::abs(u))})
        samples.push_back({deflection, core.evaluate(deflection).residual.norm()});
    }
    std::sort(samples.begin(), samples.end());
    std::vector<std::pair<double, double>> minima;  // (|R|, θC)
    for (int i = 0; i < int(samples.size()); ++i) {
      const double r = samples[i].second;
      if ((i == 0 || r <= samples[i - 1].second) && (i + 1 == int(samples.size()) || r <= samples[i + 1].second))
        minima.push_back({r, c.s.core.theta + samples[i].first});
    }
    std::sort(minima.begin(), minima.end());
    std::vector<double> theta;
    for (int i = 0; i < int(minima.size()) && i < count; ++i) theta.push_back(minima[i].second);
    return theta;
  }
  std::array<double, 2> thetaGuesses(double sigma0) const {
    Candidate c;
    residual(std::log(sigma0), 0.0, Vanished::none, c);
    const double theta_a = c.s.core.theta, theta_b = c.g.core.theta;
    const Vec chord = position(c.g.core) - position(c.s.core);
    const double theta_chord = std::atan2(chord.y(), chord.x());
    return {theta_a + 2.0 * wrapAngle(theta_chord - theta_a) - 0.5 * wrapAngle(theta_b - theta_a), theta_b};
  }

 private:
  static constexpr int kIterations = 25;
  static constexpr double kStep = 1e-7;  // finite-difference step in ln σ and θC
  // Closure of a line-free solution, per metre of start–goal distance: ten
  // times the rounding of R over a few hundred metres, and far inside
  // kDegenerateMiss, so that replans of the plan's rest find it closed.
  static constexpr double kLineFreeTolerance = 1e-13;

  // Minimises |R(x)| from x by Gauss–Newton steps (at most 2 in x), each
  // halved until |R| decreases; `at` evaluates R and the candidate at x.
  template <typename Residual>
  void gaussNewton(double& x, Vec& f, Candidate& c, Residual&& at) const {
    for (int iteration = 0; iteration < kIterations && f.norm() > tolerance_; ++iteration) {
      Candidate trial;
      const Vec slope = (at(x + kStep, trial) - f) / kStep;
      if (!(slope.squaredNorm() > 0.0)) return;
      const double step = std::clamp(-slope.dot(f) / slope.squaredNorm(), -2.0, 2.0);
      double lambda = 1.0;
      Vec f_trial = at(x + step, trial);
      while (!(f_trial.norm() < f.norm()) && lambda > 1e-4) {
        lambda *= 0.5;
        f_trial = at(x + lambda * step, trial);
      }
      if (!(f_trial.norm() < f.norm())) return;
      x += lambda * step;
      f = f_trial;
      c = trial;
    }
  }

  // A step from x along delta, halved until |R| decreases; false if it does not.
  bool descend(Eigen::Vector2d& x, const Eigen::Vector2d& delta, Vec& f, Candidate& c, Vanished vanished) const {
    double lambda = 1.0;
    Candidate trial;
    Vec f_trial = residual(x[0] + delta[0], x[1] + delta[1], vanished, trial);
    while (!(f_trial.norm() < f.norm()) && lambda > 1e-4) {
      lambda *= 0.5;
      f_trial = residual(x[0] + lambda * delta[0], x[1] + lambda * delta[1], vanished, trial);
    }
    if (!(f_trial.norm() < f.norm())) return false;
    x += lambda * delta;
    f = f_trial;
    c = trial;
    return true;
  }

  std::optional<Candidate> converged(const Vec& f, const Candidate& c, double tolerance) const {
    if (!(f.norm() <= tolerance) || !std::isfinite(c.sol.length)) return std::nullopt;
    return c;
  }

  EndKind sk_, gk_;
  const Configuration& start_;
  const Configuration& goal_;
  const CurvatureBounds& bounds_;
  double log_sigma_low_;
  double tolerance_;
};

Draft smoothDccFromOrigin(const Configuration& start, const Configuration& goal,
                          const CurvatureBounds& bounds, double sigma_hint) {
  const double slack = kRoundingSlack * bounds.sigma_max;
  auto in_bounds = [&](double sigma) {
    return sigma <= bounds.sigma_max + slack && sigma >= bounds.sigma_min - slack;
  };
  // A hint outside the bounds (the plan of another speed) is no rest to keep.
  const bool hinted = sigma_hint > 0.0 && std::isfinite(sigma_hint) && in_bounds(sigma_hint);
  // A path at the hint's sharpness is the rest of the plan the hint came from:
  // it comes first, so that replanning a manoeuvre keeps its sharpness
  // profile; otherwise the smallest sharpness within the bounds, and outside
  // them the one nearest, for the message.
  auto at_hint = [&](double sigma) { return hinted && std::abs(sigma - sigma_hint) <= 1e-9 * sigma_hint; };
  auto better = [&](const LineFree::Candidate& c, const LineFree::Candidate& than) {
    if (!std::isfinite(than.sigma)) return true;
    if (at_hint(c.sigma) != at_hint(than.sigma)) return at_hint(c.sigma);
    if (at_hint(c.sigma)) return c.sol.length < than.sol.length;
    if (in_bounds(c.sigma) != in_bounds(than.sigma)) return in_bounds(c.sigma);
    if (in_bounds(c.sigma)) return c.sigma < than.sigma;
    return std::abs(std::log(c.sigma / bounds.sigma_max)) < std::abs(std::log(than.sigma / bounds.sigma_max));
  };
  LineFree::Candidate best;
  auto consider = [&](const std::optional<LineFree::Candidate>& c) {
    if (c && better(*c, best)) best = *c;
  };
  std::vector<LineFree> problems;
  for (EndKind sk : endKinds(start.kappa))
    for (EndKind gk : endKinds(goal.kappa)) problems.emplace_back(sk, gk, start, goal, bounds);
  // The rest of a plan at the hint: with one turn or none left, it closes at
  // once; with both, θC at σ = hint; then σ with a turn pinned.
  if (hinted) {
    auto done = [&] { return at_hint(best.sigma); };
    for (const LineFree& p : problems) {
      if (!done()) consider(p.closesVanished(sigma_hint, Vanished::a));
      if (!done()) consider(p.closesVanished(sigma_hint, Vanished::b));
      if (!done()) consider(p.solveEmptyCore());
    }
    for (const LineFree& p : problems)
      for (double theta_c0 : p.thetaGuesses(sigma_hint))
        if (!done()) consider(p.solveTurn(sigma_hint, theta_c0));
    for (const LineFree& p : problems) {
      for (bool of_a : {true, false})
        if (!done()) consider(p.solveTurn(sigma_hint, of_a, 0.0));
      if (!done()) consider(p.solveSharpness(sigma_hint, Vanished::a));
      if (!done()) consider(p.solveSharpness(sigma_hint, Vanished::b));
    }
    // From the chord's guesses θC may settle elsewhere: then from the deepest
    // minima of |R| over θC.
    for (const LineFree& p : problems)
      for (double theta_c0 : done() ? std::vector<double>{} : p.scannedThetaGuesses(sigma_hint, 3))
        if (!done()) consider(p.solveTurn(sigma_hint, theta_c0));
    if (done()) return {PlanStatus::ok, "", assemble(start, best.s, best.g, best.sol)};
  }
  // Newton from the small-angle lane change's sharpness, then σmax: as the
  // plan the hint came from was found, if it was planned afresh.
  for (const LineFree& p : problems) {
    std::vector<double> sigma_guesses;
    if (const double sigma = p.laneChangeSharpness(bounds.sigma_max); sigma > 0.0)
      sigma_guesses.push_back(sigma);
    sigma_guesses.push_back(bounds.sigma_max);
    std::optional<LineFree::Candidate> found;
    for (double sigma0 : sigma_guesses) {
      for (double theta_c0 : p.thetaGuesses(sigma0))
        if ((found = p.solve(sigma0, theta_c0))) break;
      if (found) break;
    }
    consider(found);
    if (!hinted) consider(p.solveEmptyCore());
  }
  if (!std::isfinite(best.sigma)) return noSolution("no line-free DCC path reaches the goal");
  if (!in_bounds(best.sigma)) {
    std::ostringstream msg;
    msg << "the line-free path needs sharpness " << best.sigma << " 1/m^2, outside ["
        << bounds.sigma_min << ", " << bounds.sigma_max << "]";
    return noSolution(msg.str());
  }
  return {PlanStatus::ok, "", assemble(start, best.s, best.g, best.sol)};
}

// Plans are made with the start at the origin: a path does not depend on
// where it lies, and near the origin positions keep all their digits (1e9 m
// out a double resolves only 1.2e-7 m, coarser than the root tolerances). The
// segments are then laid out from the actual start and checked there.
template <typename Planner>
PlanResult planFromOrigin(const Configuration& start, const Configuration& goal, Planner&& plan) {
  Draft draft = plan(Configuration{0.0, 0.0, start.theta, start.kappa},
                     Configuration{goal.x - start.x, goal.y - start.y, goal.theta, goal.kappa});
  if (draft.status != PlanStatus::ok) return {draft.status, std::move(draft.message), {}};
  return verified(Path(start, std::move(draft.segments)), goal);
}

}  // namespace

PlanResult planScc(const Configuration& start, const Configuration& goal,
                   const CurvatureBounds& bounds, double alpha1, double alpha2) {
  if (auto e = checkQuery(start, goal, bounds, {{"a1", alpha1}, {"a2", alpha2}})) return errorResult(*e);
  if (start.kappa != 0.0 || goal.kappa != 0.0)
    return errorResult("an SCC path needs start.kappa = goal.kappa = 0 (use planDcc)");
  return planFromOrigin(start, goal, [&](const Configuration& s, const Configuration& g) {
    return sccFromOrigin(s, g, bounds, alpha1, alpha2);
  });
}

PlanResult planDcc(const Configuration& start, const Configuration& goal,
                   const CurvatureBounds& bounds, const ClothoidAlphas& alphas) {
  if (auto e = checkQuery(start, goal, bounds,
                          {{"a1", alphas.a1}, {"a2", alphas.a2}, {"b1", alphas.b1}, {"b2", alphas.b2}}))
    return errorResult(*e);
  return planFromOrigin(start, goal, [&](const Configuration& s, const Configuration& g) {
    return dccFromOrigin(s, g, bounds, alphas);
  });
}

PlanResult planSmoothDcc(const Configuration& start, const Configuration& goal,
                         const CurvatureBounds& bounds, double sigma_hint) {
  if (auto e = checkQuery(start, goal, bounds, {})) return errorResult(*e);
  return planFromOrigin(start, goal, [&](const Configuration& s, const Configuration& g) {
    return smoothDccFromOrigin(s, g, bounds, sigma_hint);
  });
}

}  // namespace ccpilot::geometry
