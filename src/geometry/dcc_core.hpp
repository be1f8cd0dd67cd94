#pragma once
// The DCC core between two κ = 0 configurations (paper eq. 13–18): its
// closure R(θC), the scan of θC and the search for the shortest lines.
#include <array>
#include <optional>
#include <vector>

#include "dcc_ends.hpp"

namespace ccpilot::geometry::planning {

struct Sharpness {
  double a1, a2, b1, b2;
};

// Which way round each turn goes to θC (to θB). The short way, |δ| ≤ π, is
// the deflection wrapped to (−π, π], as the paper has it. The long way is a
// loop to the other side, δ − 2π sign δ (|δ| ≥ π): it reaches the goals the
// short ways cannot (nearly parallel or antiparallel ones behind or beside
// the start, the antiparallel one on its own line), the paper's "any target
// configuration". Loops are searched only where the short ways find nothing.
struct Ways {
  bool long_a = false, long_b = false;
  bool any() const { return long_a || long_b; }
};

// The long way round for a short-way deflection; for δ = 0 a full circle,
// which no shortest path holds (Core::evaluate marks it invalid).
inline double longWay(double deflection) { return deflection - std::copysign(2.0 * kPi, deflection); }

// A DCC between two κ = 0 configurations qA, qB (paper eq. 13–17).
struct Core {
  Core(const End& s, const End& g, Sharpness sharpness, double kappa_limit, double length_limit,
       Ways turn_ways = {})
      : start(s), goal(g), sigma(sharpness), ways(turn_ways), max_length(length_limit),
        u_a(unit(s.core.theta)), u_b(unit(g.core.theta)),
        chord(position(g.core) - position(s.core)), chord_length(chord.norm()),
        fixed_length(fixedLength(s) + fixedLength(g)),
        turning(wrapAngle(g.core.theta - s.core.theta)),
        shape_a(sharpness.a1, sharpness.a2, std::min(kappa_limit, s.peak_limit)),
        shape_b(sharpness.b1, sharpness.b2, std::min(kappa_limit, g.peak_limit)),
        sitting_end(s.kind == EndKind::sitting || g.kind == EndKind::sitting) {}

  const End& start;
  const End& goal;
  Sharpness sigma;
  Ways ways;
  double max_length;  // longer solutions are degenerate (near-parallel lines), not paths
  Vec u_a, u_b;       // directions of lA and lB (the θA, θB of eq. 15–16)
  Vec chord;          // qB − qA
  double chord_length;
  double fixed_length;  // what the ends add to the core's length (fixedLength)
  double turning;     // θB − θA, wrapped: the deflections of turns A and B add up to it
  TurnShape shape_a, shape_b;
  bool sitting_end;  // either end sits on its turn's clothoid: only then can a turn miss it

  // Uninitialised by default, as Turn is: the scan holds an array of them.
  struct Eval {
    Turn a, b;
    Vec u_c;       // direction of lC
    Vec residual;  // R(θC) of eq. 17: what the lines lA, lC, lB must cover
    // Both turns meet the sitting ends; with a vanished turn, whether the
    // path does depends on its lines too (see endsMet).
    bool valid;
  };

  // The core at θC = θA + δA. Turn B's deflection is taken from the wrapped
  // turning, so at δA = turning it vanishes exactly, as turn A does at δA = 0:
  // the rest of an earlier plan is often just that (see endsMet).
  // With kLoops the turns go the way `ways` says; without, the short way
  // (the search's hot path, which pays nothing for loops).
  template <bool kLoops = false>
  Eval evaluate(double deflection_a) const {
    Eval e;
    evaluate<kLoops>(e, deflection_a);
    return e;
  }

  template <bool kLoops = false>
  Eval evaluate(double deflection_a, double deflection_b, const Vec& rotation_a, const Vec& u_c) const {
    Eval e;
    evaluate<kLoops>(e, deflection_a, deflection_b, rotation_a, u_c);
    return e;
  }

  // Into e: the scan fills its array in place, a root search reuses one.
  template <bool kLoops = false>
  void evaluate(Eval& e, double deflection_a) const {
    const Vec rotation_a = unit(deflection_a);
    evaluate<kLoops>(e, deflection_a, wrapNear(turning - deflection_a), rotation_a, rotate(u_a, rotation_a));
  }

  template <bool kLoops = false>
  void evaluate(Eval& e, double deflection_a, double deflection_b, const Vec& rotation_a, const Vec& u_c) const {
    // A turn the long way has the same u(δ): only its deflection changes.
    e.a = makeTurn(kLoops && ways.long_a ? longWay(deflection_a) : deflection_a, rotation_a, shape_a);
    evaluateAfterTurnA<kLoops>(e, deflection_a, deflection_b, u_c);
  }

  // With e.a made already (for deflection_a, the way `ways` says).
  template <bool kLoops = false>
  void evaluateAfterTurnA(Eval& e, double deflection_a, double deflection_b, const Vec& u_c) const {
    e.u_c = u_c;
    // u(θB − θC) from the unit vectors of the headings.
    const Vec rotation_b(u_c.dot(u_b), cross(u_c, u_b));
    e.b = makeTurn(kLoops && ways.long_b ? longWay(deflection_b) : deflection_b, rotation_b, shape_b);
    e.valid = !sitting_end || ((e.a.sign == 0.0) | (e.b.sign == 0.0) | (turnMeets(e.a, start) & turnMeets(e.b, goal)));
    // A loop of a vanished turn is a full circle: never part of a shortest path.
    if (kLoops && ((ways.long_a && std::abs(deflection_a) <= kNegligibleDeflection) ||
                   (ways.long_b && std::abs(deflection_b) <= kNegligibleDeflection)))
      e.valid = false;
    e.residual = chord - rotate(e.a.displacement, u_a) - rotate(e.b.displacement, u_c);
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
std::optional<std::array<double, 2>> solveTwoLines(const Vec& r, const Vec& u1, const Vec& u2);

// Lines shorter than this next to a vanished turn count as none: they are
// rounding left-overs (assemble drops pieces this short anyway).
constexpr double kNegligibleLength = 1e-9;  // [m]

// Whether the path keeps its sitting ends on a clothoid of the right sharpness
// that reaches their curvature. With both turns present that is turn A's A1
// and turn B's B2. Where a turn vanished, the clothoid next to a sitting end
// is the next one along the path, if no line comes first: turn B's B1 (A's
// A2), or past both turns the other end's transition. Lines it relies on being
// absent are set to exactly zero.
bool endsMet(const Core& core, const Core::Eval& e, LineLengths& l);

struct CoreSolution {
  LineLengths lines;
  Turn a{}, b{};
  double length = kInf;  // total, including transitions, minus skipped parts
};

// The core's total length, including transitions, minus skipped parts.
double totalLength(const Core& core, const Core::Eval& e, const LineLengths& l);

constexpr int kUniformSamples = 16;  // θC over a full turn ...
constexpr double kUniformSpacing = 2.0 * kPi / kUniformSamples;
constexpr int kChordSamples = 32;    // ... at ±π/2^k about the chord, for small turns ...
constexpr double kChordSampleDepth = 0.25;  // ... down to this fraction of the smaller turn there ...
constexpr int kBreakSamples = 8;     // ... and at the breaks of the core (see scanCore)
constexpr int kMaxScanSamples = kUniformSamples + kChordSamples + kBreakSamples;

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
  // The indices of the breaks, ascending: the two-line paths are looked for
  // there alone (one slot more, written past the last break and not counted).
  std::array<signed char, kBreakSamples + 1> breaks;
  int break_count = 0;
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

Scan scanCore(const Core& core);

// Whether lC's misalignment g = cross(u_c, R) falls strictly as δA goes
// from the window's offset x0 to x1 (x0 < x1: θC − θchord, within ±π/2),
// over a stretch about δA = middle where each turn is capped throughout
// (capped_a, capped_b) or below the cap throughout and neither wraps: then g
// has a root there only where its values at the ends differ in sign.
bool misalignmentFallsAcross(const Core& core, double x0, double x1, double middle, bool capped_a, bool capped_b);

// The shortest path of the core if it is shorter than `shorter_than` (the
// best of the other end treatments, which bounds the search); otherwise
// length ≥ shorter_than.
CoreSolution solveCore(const Core& core, double shorter_than = kInf);

// The segments of a solved core between the actual start and goal.
std::vector<Segment> assemble(const Configuration& start, const End& s, const End& g,
                              const CoreSolution& sol);

}  // namespace ccpilot::geometry::planning
