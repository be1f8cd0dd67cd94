#include "dcc_core.hpp"

#include <algorithm>
#include <cmath>

namespace ccpilot::geometry::planning {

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

namespace {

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

}  // namespace

double totalLength(const Core& core, const Core::Eval& e, const LineLengths& l) {
  return l.a + l.b + l.c + e.a.length() + e.b.length() + core.fixed_length;
}

namespace {

void keepIfShorter(CoreSolution& best, const Core& core, const Core::Eval& e, const LineLengths& l) {
  const double length = totalLength(core, e, l);
  if (length < best.length && length <= core.max_length) best = {l, e.a, e.b, length};
}

constexpr int kDipEvaluations = 16;  // probes for a sign change in a dip (solveBracket) ...
constexpr double kDipWidth = 1e-2;   // ... until its minimum is pinned to this fraction of its width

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
  // Below this cosine of the angle between a heading and the chord, the
  // first offset is finer than kChordSampleDepth of that turn.
  static double nearChordCosine() {
    static const double cosine = std::cos(chordOffset(firstChordLevel()) / kChordSampleDepth) - 1e-9;
    return cosine;
  }
  std::array<Vec, kUniformSamples> uniform;
  std::array<Vec, kChordSamples / 2> chord_offset;
};

// Turn A at the uniform samples depends on its shape alone: made once per
// thread for the last shape seen, so that queries of one shape (a benchmark
// set, a controller's replans) copy them instead of making them (at
// σ = κmax = 1, six of the sixteen with Fresnel integrals).
const std::array<Turn, kUniformSamples>& uniformTurns(const TurnShape& shape, const ScanRotations& rotations) {
  struct Made {
    double sigma1 = 0.0, sigma2 = 0.0, kappa_max = 0.0;  // the shape they are of (none yet: σ > 0)
    std::array<Turn, kUniformSamples> turns;
  };
  thread_local Made made;
  if (made.sigma1 != shape.sigma1 || made.sigma2 != shape.sigma2 || made.kappa_max != shape.kappa_max) {
    for (int i = 0; i < kUniformSamples; ++i)
      made.turns[i] = makeTurn(ScanRotations::uniformDeflection(i), rotations.uniform[i], shape);
    made.sigma1 = shape.sigma1;
    made.sigma2 = shape.sigma2;
    made.kappa_max = shape.kappa_max;
  }
  return made.turns;
}

}  // namespace

namespace {

// Whether a turn of this deflection cannot be the one a sitting end is on
// (turnMeets without making the turn): it bends the other way or stays
// below the end's curvature.
bool missesSittingEnd(const End& end, double deflection, const TurnShape& shape) {
  const double magnitude = std::abs(deflection);
  return end.kind == EndKind::sitting &&
         ((magnitude > kNegligibleDeflection) & !reaches(end, std::copysign(1.0, deflection), turnPeak(magnitude, shape)));
}

// Whether turns of these deflections, both present, miss a sitting end of
// the core: then no path has them (with a vanished turn, endsMet decides).
inline bool turnsMissSittingEnds(const Core& core, double turn_a, double turn_b) {
  return (std::abs(turn_a) > kNegligibleDeflection) & (std::abs(turn_b) > kNegligibleDeflection) &
         (missesSittingEnd(core.start, turn_a, core.shape_a) | missesSittingEnd(core.goal, turn_b, core.shape_b));
}

// An arc of δA, centre ± half_width on the circle.
struct Arc {
  double centre = 0.0, half_width = kPi;
  bool holds(double deflection, double margin = 0.0) const {
    return std::abs(wrapNear(deflection - centre)) <= half_width + margin;
  }
  // Whether δA in [lo, hi] (lo ≤ hi in (−π, π]) meets the arc.
  bool meets(double lo, double hi) const {
    double to_centre = centre - lo;
    if (to_centre < 0.0) to_centre += 2.0 * kPi;
    return to_centre <= hi - lo || holds(lo) || holds(hi);
  }
};

// A stretch of lC's window where both turns reach κmax: its single-line
// paths in closed form (solveCappedRoots), no samples.
struct CappedPiece {
  double lo, hi;          // δA, lo < hi in [−π, π]
  double sign_a, sign_b;  // the way the turns bend there
};

// A stretch of lC's window where a turn stays below κmax but lC's
// misalignment falls all the way across (misalignmentFallsAcross): its one root, if
// any, from the signs at its ends, no samples.
struct FallingPiece {
  double lo, hi;     // δA, lo < hi in [−π, π]
  double b_at_lo;    // turn B's deflection at lo: θB − θA − δA unwrapped across the stretch
};

}  // namespace

// With A, B the turns' displacements turned by θA and θC (eq. 17:
// R = chord − A − B) and δB = θB − θA − δA, g' = −u_c·R + cross(u_c, R'),
// R' = −A' − B⊥ + D_B' turned by θC. Turn B turning with θC moves R by −B⊥,
// across u_c by −u_c·B, which cancels the u_c·B in u_c·R: so
//   g' = −u_c·chord + u_c·A − cross(u_c, A') + (D_B')_y (in B's frame),
// turn B's own displacement gone. u_c·chord ≥ |chord| cos(angle of u_c to
// the chord), u_c·A ≤ |D_A|; A' crosses u_c by its bend_rate alone (its
// first term lies along turn A's end heading, u_c); D_B' leaves B's start
// heading by bend_rate and stretch_rate (turnBounds).
bool misalignmentFallsAcross(const Core& core, double x0, double x1, double middle, bool capped_a, bool capped_b) {
  const double half = 0.5 * (x1 - x0);
  const TurnBounds turn_a = turnBounds(core.shape_a, capped_a, std::abs(middle) + half);
  const TurnBounds turn_b = turnBounds(core.shape_b, capped_b, std::abs(wrapNear(core.turning - middle)) + half);
  const double offset = std::max(std::abs(x0), std::abs(x1));
  const double lever = core.chord_length * (1.0 - 0.5 * offset * offset) - turn_a.displacement;  // cos x ≥ 1 − x²/2
  const double rate = turn_a.bend_rate + turn_b.bend_rate + turn_b.stretch_rate;
  return lever > rate * (1.0 + 1e-6) + 1e-9;
}

namespace {

// Which lines can close a core of short-way turns, from what the turns can
// reach: R = chord − D_A turned by θA − D_B turned by θC (eq. 17) lies
// within ρ = reach_A + reach_B of the chord. Where the chord is longer than
// ρ, a single line l u (l ≥ 0) points within α = asin(ρ/|chord|) of the
// chord and there is no path without lines: lA alone only if θA is that
// close to the chord's heading, lB alone only if θB is, and lC alone only
// where θC = θA + δA is, a window of δA about θchord − θA.
struct LineCone {
  double reach = kInf;                // ρ
  bool narrow = false;                // |chord| > ρ: what follows applies
  bool line_a = true, line_b = true;  // lA (lB) alone may close the core
  bool ray_a = true, ray_b = true;    // the chord is within ρ of lA's (lB's) ray
  bool lines_ab = true;               // lA and lB together may close it
  Arc window;                         // of δA, for lC alone
  // Where only lC can close the core (split): the window's stretches where
  // both turns reach κmax, and the arcs about the others, to be sampled.
  bool split = false;
  static constexpr int kMaxCuts = 12;  // the window's two ends and up to ten inside (splitWindow)
  std::array<CappedPiece, kMaxCuts - 1> capped;
  int capped_count = 0;
  std::array<FallingPiece, kMaxCuts - 1> falling;
  int falling_count = 0;
  std::array<Arc, kMaxCuts - 1> sampled;
  int sampled_count = 0;

  LineCone() = default;  // no cone: any line may close the core (loops reach further)
  explicit LineCone(const Core& core) {
    // The rounding of R (a few ulp of the chord) and of the bound itself.
    reach = (core.shape_a.reach() + core.shape_b.reach()) * (1.0 + 1e-9) + 1e-9 +
            kRoundingSlack * core.chord_length;
    if (!(core.chord_length > reach)) return;
    narrow = true;
    ray_a = nearRay(core, core.u_a);
    ray_b = nearRay(core, core.u_b);
    line_a = ray_a && core.start.line_allowed;
    line_b = ray_b && core.goal.line_allowed;
    lines_ab = core.start.line_allowed && core.goal.line_allowed && nearCone(core, core.u_a, core.u_b, ray_a, ray_b);
    window.centre = std::atan2(cross(core.u_a, core.chord), core.u_a.dot(core.chord));
    window.half_width = std::asin(reach / core.chord_length) * (1.0 + 1e-9) + 1e-12;
    if (!line_a && !line_b) splitWindow(core);
  }
  // Whether the chord is within ρ of the line l u, l ≥ 0 (|chord| > ρ).
  bool nearRay(const Core& core, const Vec& u) const {
    return (u.dot(core.chord) > 0.0) & (std::abs(cross(u, core.chord)) <= reach);
  }
  // Whether the chord is within ρ of the cone of l1 u1 + l2 u2 (l1, l2 ≥ 0),
  // given whether it is of each ray.
  static bool nearCone(const Core& core, const Vec& u1, const Vec& u2, bool ray_1, bool ray_2) {
    const double turn = cross(u1, u2);
    const bool inside =
        (turn != 0.0) & (cross(u1, core.chord) * turn >= 0.0) & (cross(core.chord, u2) * turn >= 0.0);
    return inside | ray_1 | ray_2;
  }
  // Whether two lines, lA and lC (lC and lB, lA and lB), can close the core
  // with turn C along u_c: the chord within ρ of one of their cones (of lA
  // and lB's, whatever u_c: lines_ab).
  bool admitsTwoLines(const Core& core, const Vec& u_c) const {
    const bool ray_c = nearRay(core, u_c);
    return (core.start.line_allowed & nearCone(core, core.u_a, u_c, ray_a, ray_c)) |
           (core.goal.line_allowed & nearCone(core, u_c, core.u_b, ray_c, ray_b)) | lines_ab;
  }
  // Whether a root search for lC alone over δA in [lo, hi] can find a path.
  bool admitsC(double lo, double hi) const {
    if (!narrow) return true;
    if (!split) return window.meets(lo, hi);
    for (int i = 0; i < sampled_count; ++i)
      if (sampled[i].meets(lo, hi)) return true;
    return false;
  }

 private:
  // The window cut where a turn reaches κmax (|δ| = κmax²/σ, eq. 6–7, a
  // little beyond for rounding), where turn A wraps (±π) and where turn B
  // does: each stretch between two cuts is capped or not throughout.
  void splitWindow(const Core& core) {
    split = true;
    const double cap_a = core.shape_a.kappa_max * core.shape_a.kappa_max / core.shape_a.sigma_peak * (1.0 + 1e-9);
    const double cap_b = core.shape_b.kappa_max * core.shape_b.kappa_max / core.shape_b.sigma_peak * (1.0 + 1e-9);
    const double c = window.centre, w = window.half_width;
    std::array<double, kMaxCuts> cuts;  // as offsets from the centre
    int count = 0;
    cuts[count++] = -w;
    auto cut = [&](double deflection) {
      const double x = wrapNear(deflection - c);
      if (std::abs(x) < w) cuts[count++] = x;
    };
    if (cap_a < kPi) { cut(cap_a); cut(-cap_a); }
    if (cap_b < kPi) { cut(core.turning + cap_b); cut(core.turning - cap_b); }
    cut(kPi);
    cut(wrapNear(core.turning - kPi));
    // Where a turn vanishes (so that a stretch's turns are least at its ends,
    // as lengthBound takes them; outside the window but where the chord is
    // within a rounding of ρ from θA or θB) and where it first meets a
    // sitting end (a stretch that misses one holds no path).
    cut(0.0);
    cut(core.turning);
    if (core.start.kind == EndKind::sitting) cut(sittingDeflection(core.start, core.sigma.a1, core.sigma.a2));
    if (core.goal.kind == EndKind::sitting)
      cut(wrapNear(core.turning - sittingDeflection(core.goal, core.sigma.b1, core.sigma.b2)));
    cuts[count++] = w;
    std::sort(cuts.begin(), cuts.begin() + count);
    for (int i = 0; i + 1 < count; ++i) {
      const double x0 = cuts[i], x1 = cuts[i + 1];
      if (!(x1 > x0)) continue;
      const double unwrapped = c + 0.5 * (x0 + x1), middle = wrapNear(unwrapped);
      const double deflection_b = wrapNear(core.turning - middle);
      if (core.sitting_end && turnsMissSittingEnds(core, middle, deflection_b)) continue;
      if (std::abs(middle) > cap_a && std::abs(deflection_b) > cap_b) {
        // No wrap of turn A inside: the middle's shift into (−π, π] serves the ends
        // (of the falling pieces too).
        const double shift = middle - unwrapped;
        capped[capped_count++] = {c + x0 + shift, c + x1 + shift, middle > 0.0 ? 1.0 : -1.0,
                                  deflection_b > 0.0 ? 1.0 : -1.0};
      } else if (misalignmentFallsAcross(core, x0, x1, middle, std::abs(middle) > cap_a,
                                         std::abs(deflection_b) > cap_b)) {
        const double lo = c + x0 + (middle - unwrapped);
        falling[falling_count++] = {lo, c + x1 + (middle - unwrapped), deflection_b + (middle - lo)};
      } else {
        sampled[sampled_count++] = {middle, 0.5 * (x1 - x0)};
      }
    }
  }
};

}  // namespace

namespace {

// A break of the core (see Scan): δA, u(δA) and, at turn B's wrap, the side
// (−1 for turn B = −π, the limit from below; +1 for +π; 0 elsewhere).
struct Break {
  double deflection;
  Vec rotation;
  int side;
};
struct Breaks {
  std::array<Break, kBreakSamples> items;
  int size = 0;
  double b_wrap = kInf;  // δA where turn B wraps, if within (−π, π)
};

Breaks coreBreaks(const Core& core) {
  static const Vec right_half_turn = unit(-kPi), left_half_turn = unit(kPi);
  Breaks breaks;
  auto add = [&](double deflection, const Vec& rotation, int side = 0) {
    breaks.items[breaks.size++] = {deflection, rotation, side};
  };
  add(-kPi, right_half_turn);  // a right half turn, the limit from above of turn A's wrap
  add(kPi, left_half_turn);
  // Turn B wraps at θC = θB − π; away from turn A's own wrap, both of its half turns.
  // u(θB − θA) from the headings' unit vectors, and u(θB − θA − π) = −u(θB − θA).
  const Vec turning_rotation(core.u_a.dot(core.u_b), cross(core.u_a, core.u_b));
  const double b_wrap = wrapNear(core.turning - kPi);
  if (std::abs(b_wrap) < kPi) {
    breaks.b_wrap = b_wrap;
    add(b_wrap, -turning_rotation, -1);
    add(b_wrap, -turning_rotation, 1);
  }
  add(0.0, Vec(1.0, 0.0));
  add(core.turning, turning_rotation);
  // Where a turn first reaches a sitting end's curvature, |δ| = κ²/σ. A turn
  // the long way reaches it beyond 2π − |δ| in the scan's coordinate where
  // κ²/σ is in [π, 2π) (below π every loop reaches it).
  auto loop_break = [](double deflection, bool long_way) {
    return long_way && std::abs(deflection) >= kPi && std::abs(deflection) < 2.0 * kPi ? longWay(deflection)
                                                                                        : deflection;
  };
  auto add_at = [&](double deflection) { add(deflection, unit(deflection)); };
  if (core.start.kind == EndKind::sitting)
    add_at(loop_break(sittingDeflection(core.start, core.sigma.a1, core.sigma.a2), core.ways.long_a));
  if (core.goal.kind == EndKind::sitting)
    add_at(wrapNear(core.turning -
                    loop_break(sittingDeflection(core.goal, core.sigma.b1, core.sigma.b2), core.ways.long_b)));
  return breaks;
}

// Turn B's deflection at δA, `side` a sample's at turn B's wrap: there the
// side's half turn; at turn A's half turns the limit from inside (−π, π),
// so for turning 0 it is −π at δA = π, where wrapNear would give +π.
double turnBAt(const Core& core, double deflection, int side) {
  if (side != 0) return side * kPi;
  return deflection == kPi && core.turning == 0.0 ? -kPi : wrapNear(core.turning - deflection);
}

}  // namespace

// scanCore for a core of short-way turns (kLoops false) or with loops. With
// skip_unmet, samples whose turns miss a sitting end (invalid, both turns
// present) are not evaluated: their eval is invalid, with a zero residual
// (its turns unset: only valid evaluations' turns are read). With a split
// cone (a path's lines only lC alone, within its window: LineCone), the
// samples between the breaks are taken only within three uniform spacings
// of the arcs it leaves to be sampled (no two samples of the whole scan are
// farther apart than one): so every interval that reaches such an arc has
// its ends within one spacing of it, and it and the four samples about it
// that a dip is judged by (findSingleLines) are those of the whole scan.
// The breaks are kept within the window, and away from it where two lines
// may close the core.
template <bool kLoops>
Scan scanWays(const Core& core, bool skip_unmet, const LineCone* cone = nullptr) {
  static const ScanRotations rotations;
  const double theta_a = core.start.core.theta;
  const double chord_length = core.chord_length;
  Scan scan;
  struct Sample {
    double deflection;
    int side;  // at turn B's wrap
    bool at_break;
    signed char uniform;  // index of a uniform sample, −1 for the others
    Vec rotation;         // u(deflection)
    // Ordered by δ and side; of equal ones a break first, so that unique keeps it.
    bool operator<(const Sample& other) const {
      if (deflection != other.deflection) return deflection < other.deflection;
      if (side != other.side) return side < other.side;
      return at_break && !other.at_break;
    }
    bool operator==(const Sample& other) const { return deflection == other.deflection && side == other.side; }
  };
  std::array<Sample, kMaxScanSamples> samples;
  const bool skip_sitting = skip_unmet && core.sitting_end;
  // Whether the turns at θC = θA + δ (turn B's deflection given), the ways
  // `ways` says, miss a sitting end: then the sample is no path, the search
  // reads nothing of it.
  auto unmet = [&](double deflection, double deflection_b) {
    return turnsMissSittingEnds(core, kLoops && core.ways.long_a ? longWay(deflection) : deflection,
                                kLoops && core.ways.long_b ? longWay(deflection_b) : deflection_b);
  };
  auto near_sampled = [&](double deflection) {
    if (!cone) return true;
    bool near = false;
    for (int i = 0; i < cone->sampled_count; ++i) near |= cone->sampled[i].holds(deflection, 3.0 * kUniformSpacing);
    return near;
  };
  auto add_known = [&](double deflection, const Vec& rotation, int side = 0) {
    if (cone && !cone->window.holds(deflection) && !near_sampled(deflection) &&
        !cone->admitsTwoLines(core, rotate(core.u_a, rotation)))
      return;
    samples[scan.size++] = {deflection, side, true, -1, rotation};
  };
  // The samples between the breaks are left out where they would be unmet:
  // they only bracket roots, and no root of an unmet stretch is a path. A
  // sitting end's turn is met on one interval of δ, whose ends are breaks.
  auto add_between = [&](double deflection, const Vec& rotation, signed char uniform = -1) {
    if (!near_sampled(deflection)) return;
    if (skip_sitting && unmet(deflection, wrapNear(core.turning - deflection))) return;
    samples[scan.size++] = {deflection, 0, false, uniform, rotation};
  };
  if (skip_sitting || cone) {
    for (int i = 0; i < kUniformSamples; ++i)
      add_between(ScanRotations::uniformDeflection(i), rotations.uniform[i], static_cast<signed char>(i));
  } else {
    for (int i = 0; i < kUniformSamples; ++i)
      samples[i] = {ScanRotations::uniformDeflection(i), 0, false, static_cast<signed char>(i), rotations.uniform[i]};
    scan.size = kUniformSamples;
  }
  const int uniform_count = scan.size;
  // Both headings more than the first offset's reach from the chord (by their
  // cosines, with a margin far above the rounding of atan2): no chord samples,
  // and no atan2 for θchord.
  const double near_chord = ScanRotations::nearChordCosine() * chord_length;
  if (!(core.u_a.dot(core.chord) < near_chord && core.u_b.dot(core.chord) < near_chord)) {
    const double theta_chord = chord_length > 0 ? std::atan2(core.chord.y(), core.chord.x()) : theta_a;
    // u(θchord − θA)
    const Vec chord_rotation = chord_length > 0 ? Vec(core.u_a.dot(core.chord) / chord_length,
                                                      cross(core.u_a, core.chord) / chord_length)
                                                : Vec(1.0, 0.0);
    const double smaller_chord_turn = std::min(std::abs(wrapNear(theta_chord - theta_a)),
                                               std::abs(wrapNear(core.goal.core.theta - theta_chord)));
    for (int k = ScanRotations::firstChordLevel(); k < kChordSamples / 2; ++k) {
      const double offset = ScanRotations::chordOffset(k);
      if (offset < kChordSampleDepth * smaller_chord_turn) break;
      const Vec& u = rotations.chord_offset[k];
      add_between(wrapNear(theta_chord + offset - theta_a), rotate(chord_rotation, u));
      add_between(wrapNear(theta_chord - offset - theta_a), rotate(chord_rotation, Vec(u.x(), -u.y())));
    }
  }
  const Breaks breaks = coreBreaks(core);
  scan.b_wrap = breaks.b_wrap;
  for (int i = 0; i < breaks.size; ++i) {
    const Break& at = breaks.items[i];
    add_known(at.deflection, at.rotation, at.side);
  }
  // The uniform samples come first and in order: sort the rest and merge.
  std::sort(samples.begin() + uniform_count, samples.begin() + scan.size);
  std::array<Sample, kMaxScanSamples> merged;
  std::merge(samples.begin(), samples.begin() + uniform_count, samples.begin() + uniform_count,
             samples.begin() + scan.size, merged.begin());
  scan.size = int(std::unique(merged.begin(), merged.begin() + scan.size) - merged.begin());
  // A loop of turn A is not the short turn made there.
  const std::array<Turn, kUniformSamples>* uniform_turns =
      kLoops && core.ways.long_a ? nullptr : &uniformTurns(core.shape_a, rotations);
  for (int i = 0; i < scan.size; ++i) {
    const auto [deflection, side, at_break, uniform, rotation_a] = merged[i];
    scan.breaks[scan.break_count] = static_cast<signed char>(i);  // kept only at a break
    scan.break_count += at_break;
    scan.deflection[i] = deflection;
    scan.side[i] = side;
    const double deflection_b = turnBAt(core, deflection, side);
    if (skip_sitting && unmet(deflection, deflection_b)) {
      Core::Eval& e = scan.eval[i];
      e.valid = false;
      e.u_c = Vec(1.0, 0.0);
      e.residual = Vec(0.0, 0.0);
      continue;
    }
    const Vec u_c = rotate(core.u_a, rotation_a);
    Core::Eval& e = scan.eval[i];
    if (uniform >= 0 && uniform_turns) {
      e.a = (*uniform_turns)[uniform];
      core.evaluateAfterTurnA<kLoops>(e, deflection, deflection_b, u_c);
    } else {
      core.evaluate<kLoops>(e, deflection, deflection_b, rotation_a, u_c);
    }
  }
  // With the unmet samples left out, neighbours may lie on either side of an
  // unmet stretch (a vanished turn's sample and a met one): not joined.
  for (int i = 0; i + 1 < scan.size; ++i) {
    scan.joined[i] = scan.eval[i].valid && scan.eval[i + 1].valid && scan.belowWrap(i) == scan.belowWrap(i + 1);
    if (scan.joined[i] && skip_sitting) {
      const double middle = 0.5 * (scan.deflection[i] + scan.deflection[i + 1]);
      scan.joined[i] = !unmet(middle, wrapNear(core.turning - middle));
    }
  }
  return scan;
}

namespace {

// Two-line paths (one line forced to zero, eq. 15–16) at the breaks of the
// scan, for one choice of zero line. Between the breaks they are never the
// shortest: there both turns bend and both lines are positive, and moving θC
// shortens the path until a line vanishes (a single-line path, a root of a
// misalignment: findSingleLines) or a turn does (a break), as a Dubins path
// never has two turns between lines. Measured: refining the two-line minima
// between the samples (24 golden-section probes each) shortened none of
// 45000 seeded queries of nine families by more than 4e-11 of its length;
// tests/geometry/shortest_test.cpp checks the planner against a dense search
// that refines them all. The lines cover at least |R|: a break whose turns
// and |R| cannot beat the best has no two-line path worth solving.
void keepTwoLinePathsAt(const Core& core, const Core::Eval& e, CoreSolution& best) {
  if (!e.valid || e.a.length() + e.b.length() + core.fixed_length + e.residual.norm() >= best.length) return;
  for (ZeroLine zero : {ZeroLine::b, ZeroLine::a, ZeroLine::c})
    if (const auto l = lineLengths(core, e, zero)) keepIfShorter(best, core, e, *l);
}

void keepTwoLinePaths(const Core& core, const Scan& scan, CoreSolution& best) {
  for (int k = 0; k < scan.break_count; ++k) keepTwoLinePathsAt(core, scan.eval[scan.breaks[k]], best);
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
template <bool kLoops>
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
    core.evaluate<kLoops>(e, deflection_a);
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
  int lowest;           // a dip: the sample of least |g|, lo ≤ lowest ≤ hi; −1 for a sign change
  double length_bound;  // no path with θC in the bracket is shorter
};

// Below what the excess of a turn the long way (|δ| ≥ π) of length over
// displacement cannot go: not monotone there, it is least at the half turn
// (an arc's excess |δ|/κ − 2 sin(|δ|/2)/κ rises from π on; the clothoids
// only add length).
double loopExcess(const TurnShape& shape) {
  const Turn half = makeTurn(kPi, Vec(-1.0, 0.0), shape);
  return half.length() - half.displacement.norm();
}

// No path with θC between the evaluations first and last (consecutive scan
// samples, or a stretch's ends) is shorter than this. Turn
// lengths T grow with |δ| and so does the excess T − |D| of a turn's length
// over its displacement (checked on a grid of 20000 deflections for 100
// shapes, σ1, σ2 in [0.01, 3], κmax in [0.05, 5]); no turn vanishes strictly
// between samples (where one does is a sample). The lines cover at least
// |chord| − |D_A| − |D_B|, so the core is at least |chord| plus both excesses.
double lengthBound(const Core& core, const Core::Eval* first, const Core::Eval* last) {
  double turn_a = kInf, turn_b = kInf, excess_a = kInf, excess_b = kInf;
  for (const Core::Eval* e = first; e <= last; ++e) {
    const Turn &a = e->a, &b = e->b;
    turn_a = std::min(turn_a, a.length());
    turn_b = std::min(turn_b, b.length());
    excess_a = std::min(excess_a, a.length() - a.displacement.norm());
    excess_b = std::min(excess_b, b.length() - b.displacement.norm());
  }
  if (core.ways.long_a) excess_a = loopExcess(core.shape_a);
  if (core.ways.long_b) excess_b = loopExcess(core.shape_b);
  return std::max(turn_a + turn_b, core.chord_length + excess_a + excess_b) + core.fixed_length;
}

using Misalignments = std::array<double, kMaxScanSamples>;

// At most one bracket per slot and pair of neighbouring samples.
struct Brackets {
  std::array<RootBracket, 3 * kMaxScanSamples> items;
  int size = 0;
  void push_back(const RootBracket& b) { items[size++] = b; }
  RootBracket* begin() { return items.data(); }
  RootBracket* end() { return items.data() + size; }
};

// The single-line paths at the samples themselves (the degenerate points of
// the core, a vanished turn or a half turn, are sampled exactly), and the
// brackets of the others.
void findSingleLines(const Core& core, const Scan& scan, LineSlot slot, const LineCone& cone, Misalignments& g,
                     CoreSolution& best, Brackets& brackets) {
  for (int i = 0; i < scan.size; ++i) {
    g[i] = misalignment(core, scan.eval[i], slot);
    if (std::abs(g[i]) <= kDegenerateMiss) keepSingleLine(core, scan.eval[i], slot, kDegenerateMiss, best);
  }
  const auto& joined = scan.joined;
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
  // lC alone closes the core only within the cone's window.
  auto push = [&](int lo, int hi, int lowest) {
    if (slot != LineSlot::c || cone.admitsC(scan.deflection[lo], scan.deflection[hi]))
      brackets.push_back({slot, lo, hi, lowest, lengthBound(core, &scan.eval[lo], &scan.eval[hi])});
  };
  for (int i = 0; i + 1 < scan.size; ++i) {
    if (!joined[i]) continue;
    if (g[i] * g[i + 1] <= 0.0) {
      push(i, i + 1, -1);
      continue;
    }
    // Of one sign here: |g| at both samples.
    const double here = std::abs(g[i]), next = std::abs(g[i + 1]);
    // The dip about sample i + 1.
    const int mid = i + 1;
    if (here >= next && mid + 1 < scan.size && joined[mid] && g[mid] * g[mid + 1] > 0.0 &&
        next <= std::abs(g[mid + 1])) {
      const double sign = g[i] > 0.0 ? 1.0 : -1.0;
      if (dips(i, mid, sign) || dips(i - 1, mid, sign) || dips(mid, mid, sign)) {
        push(i, mid + 1, mid);
        continue;
      }
    }
    // |g| falling so fast toward the lower sample that the same slope would
    // cross zero within another interval, where a dip has no neighbour to
    // fit a parabola to: at the ends of a continuous piece of the core (a
    // wrap of turn B, the scan's ends) and at a cusp.
    if (!(std::min(here, next) < std::abs(next - here))) continue;
    const int lower = here < next ? i : i + 1;
    const bool at_edge = lower == 0 || lower + 1 == scan.size || !joined[lower - 1] || !joined[lower] ||
                         scan.deflection[lower] == 0.0 || scan.deflection[lower] == core.turning;
    if (at_edge) push(i, i + 1, lower);
  }
}

// Whether both turns reach κmax, bending the same way, at scan samples lo
// and hi: then they do so all the way between (|δ| of each is linear there and
// no turn vanishes strictly between samples).
bool cappedBetween(const Core& core, const Scan& scan, int lo, int hi) {
  const Turn &a_lo = scan.eval[lo].a, &a_hi = scan.eval[hi].a, &b_lo = scan.eval[lo].b, &b_hi = scan.eval[hi].b;
  const double cap_a = core.shape_a.kappa_max, cap_b = core.shape_b.kappa_max;
  return a_lo.sign != 0.0 && a_lo.sign == a_hi.sign && b_lo.sign != 0.0 && b_lo.sign == b_hi.sign &&
         a_lo.peak == cap_a && a_hi.peak == cap_a && b_lo.peak == cap_b && b_hi.peak == cap_b;
}

// A capped turn's displacement is c + u(δ)·w (CappedTurn), c and w mirrored
// for a right turn.
Vec mirrored(const Vec& v, double sign) { return {v.x(), sign * v.y()}; }

// The single-line paths between samples lo and hi where both turns are
// capped, in closed form. There R(θC) = K − m turned by θC (eq. 17 with
// D_A = c_A + u(δA) w_A, D_B = c_B + u(δB) w_B, θC + δB = θB): K = chord −
// c_A turned by θA − w_B turned by θB, m = w_A + c_B. The misalignment of a
// line slot is then a0 + a1 cos δA + a2 sin δA, whose roots are those of a
// line and the unit circle: CC-Dubins' tangents between two circles.
// For δA strictly between lo_deflection and hi_deflection (within (−π, π]),
// where turn A bends sign_a-wards and turn B sign_b-wards.
template <bool kLoops>
void solveCappedRoots(const Core& core, double sign_a, double sign_b, LineSlot slot, double lo_deflection,
                      double hi_deflection, CoreSolution& best) {
  const CappedTurn &turn_a = core.shape_a.capped(), &turn_b = core.shape_b.capped();
  const Vec& u_a = core.u_a;
  const Vec& u_b = core.u_b;
  const Vec k = core.chord - rotate(mirrored(turn_a.centre, sign_a), u_a) -
                rotate(mirrored(turn_b.end_from_centre, sign_b), u_b);
  const Vec m = mirrored(turn_a.end_from_centre, sign_a) + mirrored(turn_b.centre, sign_b);
  // u_c = cos δ u_a + sin δ u_a⊥ gives the coefficients.
  double a0, a1, a2;
  if (slot == LineSlot::c) {
    a0 = -m.y(); a1 = cross(u_a, k); a2 = -u_a.dot(k);
  } else if (slot == LineSlot::a) {
    a0 = cross(u_a, k); a1 = -m.y(); a2 = -m.x();
  } else {
    const double cos_t = u_a.dot(u_b), sin_t = cross(u_a, u_b);
    a0 = cross(u_b, k); a1 = m.x() * sin_t - m.y() * cos_t; a2 = -m.x() * cos_t - m.y() * sin_t;
  }
  const double rho = std::sqrt(a1 * a1 + a2 * a2);
  if (!(rho > 0.0)) return;
  const double t = -a0 / rho;
  if (!(std::abs(t) <= 1.0)) return;
  // u(δ) = t n ± √(1 − t²) n⊥ with n = (a1, a2)/ρ.
  const Vec n(a1 / rho, a2 / rho), normal(-n.y(), n.x());
  const double across = std::sqrt(1.0 - t * t);
  for (double side : {-1.0, 1.0}) {
    const Vec rotation = t * n + side * across * normal;
    double deflection = std::atan2(rotation.y(), rotation.x());
    // Into [lo, lo + 2π).
    if (deflection < lo_deflection) deflection += 2.0 * kPi;
    if (!(deflection > lo_deflection && deflection < hi_deflection)) continue;
    const Core::Eval e = core.evaluate<kLoops>(deflection, wrapNear(core.turning - deflection), rotation,
                                               rotate(u_a, rotation));
    keepSingleLine(core, e, slot, kClosureTolerance, best);
    if (across == 0.0) break;
  }
}

// The single-line path of a falling piece: the misalignment falls across it,
// so a root lies inside only where it is positive at lo and negative at hi.
// Its ends are evaluated as the limits from inside (turn B's deflection
// unwrapped across the piece, as at a wrap of turn B).
template <bool kLoops>
void solveFallingPiece(const Core& core, const FallingPiece& piece, CoreSolution& best) {
  std::array<Core::Eval, 2> ends;
  const std::array<double, 2> deflection{piece.lo, piece.hi};
  for (int i = 0; i < 2; ++i) {
    const Vec rotation = unit(deflection[i]);
    core.evaluate<kLoops>(ends[i], deflection[i], piece.b_at_lo - (deflection[i] - piece.lo), rotation,
                          rotate(core.u_a, rotation));
  }
  if (lengthBound(core, &ends[0], &ends[1]) >= best.length) return;
  // A root at an end, as the scan keeps one at a sample: a cut where a turn
  // reaches κmax is no sample of the scan nor a break.
  for (const Core::Eval& e : ends) keepSingleLine(core, e, LineSlot::c, kDegenerateMiss, best);
  const double g_lo = misalignment(core, ends[0], LineSlot::c), g_hi = misalignment(core, ends[1], LineSlot::c);
  if (g_lo > 0.0 && g_hi < 0.0) solveRoot<kLoops>(core, LineSlot::c, piece.lo, g_lo, piece.hi, g_hi, best);
}

// The single-line paths of a bracket. A dip is searched for a sign change
// first (Brent's minimisation), and both of its roots are solved.
template <bool kLoops>
void solveBracket(const Core& core, const Scan& scan, const RootBracket& bracket, const Misalignments& g,
                  CoreSolution& best) {
  const int lo = bracket.lo, hi = bracket.hi, lowest = bracket.lowest;
  if (cappedBetween(core, scan, lo, hi)) {
    solveCappedRoots<kLoops>(core, scan.eval[lo].a.sign, scan.eval[lo].b.sign, bracket.slot, scan.deflection[lo],
                             scan.deflection[hi], best);
    return;
  }
  if (lowest < 0) {
    solveRoot<kLoops>(core, bracket.slot, scan.deflection[lo], g[lo], scan.deflection[hi], g[hi], best);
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
    const Core::Eval e = core.evaluate<kLoops>(u);
    if (!e.valid) return;
    const double fu = sign * misalignment(core, e, bracket.slot);
    if (fu <= 0.0) {
      solveRoot<kLoops>(core, bracket.slot, a, sign * fa, u, sign * fu, best);
      solveRoot<kLoops>(core, bracket.slot, u, sign * fu, b, sign * fb, best);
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

// Where a split cone leaves no arc to sample, the paths besides its pieces'
// lie at the breaks: a single line exactly there, or two lines where the
// cone admits them. These are what the scan of the breaks alone would give
// (the breaks it keeps, findSingleLines at its samples, keepTwoLinePaths),
// without the scan.
template <bool kLoops>
void keepBreakPaths(const Core& core, const LineCone& cone, CoreSolution& best) {
  const Breaks breaks = coreBreaks(core);
  for (int i = 0; i < breaks.size; ++i) {
    const Break& at = breaks.items[i];
    const Vec u_c = rotate(core.u_a, at.rotation);
    if (!cone.window.holds(at.deflection) && !cone.admitsTwoLines(core, u_c)) continue;
    const double deflection_b = turnBAt(core, at.deflection, at.side);
    if (core.sitting_end && turnsMissSittingEnds(core, at.deflection, deflection_b)) continue;
    Core::Eval e;
    core.evaluate<kLoops>(e, at.deflection, deflection_b, at.rotation, u_c);
    if (std::abs(misalignment(core, e, LineSlot::c)) <= kDegenerateMiss)
      keepSingleLine(core, e, LineSlot::c, kDegenerateMiss, best);
    keepTwoLinePathsAt(core, e, best);
  }
}

template <bool kLoops>
CoreSolution solveWays(const Core& core, double shorter_than) {
  const LineCone cone = kLoops ? LineCone() : LineCone(core);
  const bool line_a = slotAllowed(core, LineSlot::a) && cone.line_a;
  const bool line_b = slotAllowed(core, LineSlot::b) && cone.line_b;
  // Where only lC can close the core, only its window needs samples, and
  // its capped and falling stretches not even those.
  CoreSolution best;
  best.length = shorter_than;
  // The capped stretches' single-line paths first, in closed form: the best
  // of them prunes the brackets below.
  for (int i = 0; i < cone.capped_count; ++i) {
    const CappedPiece& piece = cone.capped[i];
    solveCappedRoots<kLoops>(core, piece.sign_a, piece.sign_b, LineSlot::c, piece.lo, piece.hi, best);
  }
  for (int i = 0; i < cone.falling_count; ++i) solveFallingPiece<kLoops>(core, cone.falling[i], best);
  // Where the cone leaves no arc to sample, the rest lies at the breaks; and
  // where both ends sit on their turns (no lA, no lB) there is no rest: a
  // break could only hold a single-line path between two stretches that
  // miss a sitting end, or one with a vanished turn, which a sitting end
  // beside it admits only without lC (endsMet).
  if (cone.split && cone.sampled_count == 0) {
    if (core.start.line_allowed || core.goal.line_allowed) keepBreakPaths<kLoops>(core, cone, best);
    return best;
  }
  const Scan scan = scanWays<kLoops>(core, true, cone.split ? &cone : nullptr);
  // A path without lines: the core closes by its turns alone, as the rest of
  // a plan whose lines are behind the start does (at the samples where a turn
  // vanishes, such as δA = turning for a start on turn B); none where the
  // chord is longer than the turns reach (LineCone).
  for (int i = 0; i < scan.size && !cone.narrow; ++i) {
    LineLengths none;
    if (scan.eval[i].valid && scan.eval[i].residual.norm() <= kDegenerateMiss &&
        endsMet(core, scan.eval[i], none))
      keepIfShorter(best, core, scan.eval[i], none);
  }
  // Single-line paths between the samples cost a root search each: from the
  // bracket with the lowest bound up, while it could still beat the best.
  std::array<Misalignments, 3> g;
  Brackets brackets;
  if (line_a) findSingleLines(core, scan, LineSlot::a, cone, g[int(LineSlot::a)], best, brackets);
  findSingleLines(core, scan, LineSlot::c, cone, g[int(LineSlot::c)], best, brackets);
  if (line_b) findSingleLines(core, scan, LineSlot::b, cone, g[int(LineSlot::b)], best, brackets);
  std::sort(brackets.begin(), brackets.end(),
            [](const RootBracket& x, const RootBracket& y) { return x.length_bound < y.length_bound; });
  for (const RootBracket& bracket : brackets) {
    if (bracket.length_bound >= best.length) break;
    solveBracket<kLoops>(core, scan, bracket, g[int(bracket.slot)], best);
  }
  // Two-line paths last: the single-line ones, nearly always the shortest,
  // rule most breaks out unsolved.
  keepTwoLinePaths(core, scan, best);
  return best;
}

}  // namespace

Scan scanCore(const Core& core) {
  return core.ways.any() ? scanWays<true>(core, false) : scanWays<false>(core, false);
}

CoreSolution solveCore(const Core& core, double shorter_than) {
  return core.ways.any() ? solveWays<true>(core, shorter_than) : solveWays<false>(core, shorter_than);
}

// The segments of a solved core between the actual start and goal.
std::vector<Segment> assemble(const Configuration& start, const End& s, const End& g,
                              const CoreSolution& sol) {
  std::vector<Segment> segments;
  segments.reserve(11);  // two transitions, three lines, two turns of three pieces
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

}  // namespace ccpilot::geometry::planning
