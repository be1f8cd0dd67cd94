#!/usr/bin/python3
"""Reference values and approximation coefficients for ccpilot's Fresnel integrals.

    C(x) = ∫₀ˣ cos(πt²/2) dt,   S(x) = ∫₀ˣ sin(πt²/2) dt.

Usage (needs mpmath; run with /usr/bin/python3):
    scripts/make_fresnel_table.py                 writes tests/data/fresnel_reference.csv
    scripts/make_fresnel_table.py --coefficients  prints the generated block of
                                                  src/geometry/fresnel.cpp

Method used by src/geometry/fresnel.cpp (x ≥ 0; the integrals are odd):
  * x < SERIES_END: power series C = x·Σ aₙx⁴ⁿ, S = x³·Σ bₙx⁴ⁿ (relative accuracy near 0).
  * otherwise the auxiliary functions f, g (Abramowitz & Stegun §7.3, DLMF §7.2(iv)),
        C = 1/2 + f·sin(πx²/2) − g·cos(πx²/2),   S = 1/2 − f·cos(πx²/2) − g·sin(πx²/2),
    which are smooth and non-oscillating (f ~ 1/(πx), g ~ 1/(π²x³)):
      - SERIES_END ≤ x < FAR_START: Chebyshev interpolants of f and g on PIECES equal
        pieces, written as polynomials in (x − piece centre);
      - x ≥ FAR_START: Chebyshev interpolants of x·f and x³·g as functions of v = x⁻⁴ on
        [0, FAR_START⁻⁴]. They tend to 1/π and 1/π² as v → 0, so they cover x → ∞
        (an economised form of their asymptotic expansions, DLMF §7.12(ii)).
  * sin and cos of (π/2)·d for |d| ≤ 1/2 (after reducing x² mod 4) by Taylor series.
Every fit is checked against mpmath after rounding its coefficients to double.
"""
import argparse
import math
import pathlib
import random
import sys

import mpmath as mp

mp.mp.dps = 50

REPO = pathlib.Path(__file__).resolve().parent.parent
CSV_PATH = REPO / "tests" / "data" / "fresnel_reference.csv"

SERIES_END = 1.0
FAR_START = 4.0
PIECES = 12
PIECE_WIDTH = (FAR_START - SERIES_END) / PIECES
# Max absolute error allowed for each fitted quantity with double coefficients: well
# below the 1e-14 budget so that double rounding in the C++ evaluation dominates.
FIT_TOLERANCE = mp.mpf("2e-17")
# Past this x, |f|, |g| < 1/(πx) < 4e-17, so C and S are 1/2 to within 4e-17.
NEGLIGIBLE_AUX_START = 2.0**53

HALF = mp.mpf(1) / 2


def fresnel_cs(x):
    x = mp.mpf(x)
    return mp.fresnelc(x), mp.fresnels(x)


def fresnel_cs_via_erf(x):
    """Independent route: C + iS = (1+i)/2 · erf(√π/2 · (1−i) · x) (DLMF §7.2, §7.5)."""
    z = (1 + 1j) / 2 * mp.erf(mp.sqrt(mp.pi) / 2 * (1 - 1j) * mp.mpf(x))
    return z.real, z.imag


def aux_fg(x):
    """The auxiliary functions f and g, from C and S."""
    x = mp.mpf(x)
    c, s = fresnel_cs(x)
    phase = mp.pi * x * x / 2
    cos_p, sin_p = mp.cos(phase), mp.sin(phase)
    f = (HALF - s) * cos_p - (HALF - c) * sin_p
    g = (HALF - c) * cos_p + (HALF - s) * sin_p
    return f, g


def chebyshev_monomials(fun, lo, hi, degree, origin):
    """Interpolates fun at the Chebyshev points of [lo, hi]; returns the coefficients of
    the interpolant in powers of (y − origin), rounded to double."""
    lo, hi, origin = mp.mpf(lo), mp.mpf(hi), mp.mpf(origin)
    n = degree + 1
    angles = [mp.pi * (k + HALF) / n for k in range(n)]
    half, mid = (hi - lo) / 2, (hi + lo) / 2
    values = [fun(mid + half * mp.cos(a)) for a in angles]
    cheb = [2 * mp.fsum(v * mp.cos(j * a) for v, a in zip(values, angles)) / n for j in range(n)]
    cheb[0] /= 2
    # T_j(t) as polynomials in (y − origin), where t = (y − mid)/half.
    t_poly = [(origin - mid) / half, 1 / half]
    chebyshev_polys = [[mp.mpf(1)], t_poly]
    while len(chebyshev_polys) < n:
        chebyshev_polys.append(poly_sub(poly_mul([2 * a for a in t_poly], chebyshev_polys[-1]),
                                        chebyshev_polys[-2]))
    result = [mp.mpf(0)] * n
    for c, poly in zip(cheb, chebyshev_polys):
        for k, a in enumerate(poly):
            result[k] += c * a
    return [float(c) for c in result]


def poly_mul(p, q):
    out = [mp.mpf(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def poly_sub(p, q):
    n = max(len(p), len(q))
    p = p + [mp.mpf(0)] * (n - len(p))
    q = q + [mp.mpf(0)] * (n - len(q))
    return [a - b for a, b in zip(p, q)]


def horner_exact(coefs, y):
    """The polynomial with the given double coefficients, evaluated exactly in mpmath."""
    acc = mp.mpf(0)
    for c in reversed(coefs):
        acc = acc * y + mp.mpf(c)
    return acc


def fit_degree(pieces, grids, truths, max_degree=40):
    """Smallest common degree whose double-rounded interpolants meet FIT_TOLERANCE.
    pieces: list of (fun, lo, hi, origin, weight); the error is |weight(y)·(p − fun)|."""
    for degree in range(2, max_degree + 1):
        fits, worst = [], mp.mpf(0)
        for (fun, lo, hi, origin, weight), grid, truth in zip(pieces, grids, truths):
            coefs = chebyshev_monomials(fun, lo, hi, degree, origin)
            err = max(abs(weight(y) * (horner_exact(coefs, y - mp.mpf(origin)) - t))
                      for y, t in zip(grid, truth))
            worst = max(worst, err)
            fits.append(coefs)
        if worst < FIT_TOLERANCE:
            return degree, fits, worst
    sys.exit(f"no degree ≤ {max_degree} meets the fit tolerance (worst {mp.nstr(worst, 3)})")


def taylor_terms(term, edge_power):
    """Coefficients term(0), term(1), … while the term's size at the edge of the domain,
    |term(k)|·edge_power(k), is at least 2⁻⁵⁶ of the leading one (the terms decrease)."""
    coefs = [term(0)]
    cutoff = abs(coefs[0]) * mp.mpf(2) ** -56
    while abs(term(len(coefs))) * edge_power(len(coefs)) >= cutoff:
        coefs.append(term(len(coefs)))
    return [float(c) for c in coefs]


def series_coefficients():
    q = mp.pi / 2
    # C = Σ (−1)ⁿ (π/2)²ⁿ x⁴ⁿ⁺¹ / ((2n)! (4n+1)),  S = Σ (−1)ⁿ (π/2)²ⁿ⁺¹ x⁴ⁿ⁺³ / ((2n+1)! (4n+3)).
    c_terms = taylor_terms(lambda n: (-1) ** n * q ** (2 * n) / (mp.factorial(2 * n) * (4 * n + 1)),
                           lambda k: mp.mpf(SERIES_END) ** (4 * k))
    s_terms = taylor_terms(lambda n: (-1) ** n * q ** (2 * n + 1)
                           / (mp.factorial(2 * n + 1) * (4 * n + 3)),
                           lambda k: mp.mpf(SERIES_END) ** (4 * k))
    return c_terms, s_terms


def quarter_turn_coefficients():
    q = mp.pi / 2
    # For |d| ≤ 1/2: sin(πd/2) = d·Σ (−1)ᵏ (π/2)²ᵏ⁺¹ d²ᵏ / (2k+1)!,
    #                cos(πd/2) = Σ (−1)ᵏ (π/2)²ᵏ d²ᵏ / (2k)!.
    sin_terms = taylor_terms(lambda k: (-1) ** k * q ** (2 * k + 1) / mp.factorial(2 * k + 1),
                             lambda k: mp.mpf(1) / 4 ** k)
    cos_terms = taylor_terms(lambda k: (-1) ** k * q ** (2 * k) / mp.factorial(2 * k),
                             lambda k: mp.mpf(1) / 4 ** k)
    return sin_terms, cos_terms


def piecewise_fits():
    """f and g on each piece of [SERIES_END, FAR_START] at one common degree, in powers of
    (x − centre). Returns bounds, degree, f fits, g fits, worst error."""
    bounds = [(SERIES_END + i * PIECE_WIDTH, SERIES_END + (i + 1) * PIECE_WIDTH)
              for i in range(PIECES)]
    pieces, grids, truths = [], [], []
    for which in (0, 1):
        fun = lambda x, w=which: aux_fg(x)[w]
        for lo, hi in bounds:
            grid = [mp.mpf(lo) + (hi - lo) * mp.mpf(k) / 60 for k in range(61)]
            pieces.append((fun, lo, hi, (lo + hi) / 2, lambda y: 1))
            grids.append(grid)
            truths.append([fun(y) for y in grid])
    degree, fits, worst = fit_degree(pieces, grids, truths)
    return bounds, degree, fits[:PIECES], fits[PIECES:], worst


def far_fits():
    """x·f(x) and x³·g(x) as polynomials in v = x⁻⁴ on [0, FAR_START⁻⁴]."""
    v_end = 1 / mp.mpf(FAR_START) ** 4
    x_of = lambda v: v ** (-HALF / 2)
    scaled = [lambda v: x_of(v) * aux_fg(x_of(v))[0],
              lambda v: x_of(v) ** 3 * aux_fg(x_of(v))[1]]
    # Error in f is |Δ(x·f)|/x, in g |Δ(x³·g)|/x³; check on x log-spaced in [FAR_START, 4e8].
    xs = [mp.mpf(FAR_START) * mp.mpf(10) ** (mp.mpf(k) / 30) for k in range(241)]
    grid = [1 / x ** 4 for x in xs]
    result = []
    for fun, power in zip(scaled, (1, 3)):
        weight = lambda v, p=power: v ** (mp.mpf(p) / 4)
        result.append(fit_degree([(fun, 0, v_end, 0, weight)], [grid], [[fun(v) for v in grid]]))
    return result


def cpp_array(name, values, comment):
    body = ",\n    ".join(f"{v!r}" for v in values)
    return f"// {comment}\nconstexpr std::array<double, {len(values)}> {name} = {{\n    {body}}};\n"


def print_coefficients():
    c_terms, s_terms = series_coefficients()
    sin_terms, cos_terms = quarter_turn_coefficients()
    bounds, degree, fits_f, fits_g, piece_err = piecewise_fits()
    (far_deg_f, (far_f,), far_err_f), (far_deg_g, (far_g,), far_err_g) = far_fits()
    out = []
    out.append("// ---- Generated by `/usr/bin/python3 scripts/make_fresnel_table.py --coefficients`;")
    out.append("// ---- do not edit by hand. Approximation errors with these double coefficients:")
    out.append(f"// ---- piecewise f and g {mp.nstr(piece_err, 2)}; "
               f"far f {mp.nstr(far_err_f, 2)}, g {mp.nstr(far_err_g, 2)}.")
    out.append(f"constexpr double kSeriesEnd = {SERIES_END!r};")
    out.append(f"constexpr double kFarStart = {FAR_START!r};")
    out.append(f"constexpr double kNegligibleAuxStart = {NEGLIGIBLE_AUX_START!r};  // 2^53")
    out.append(f"constexpr double kPieceWidth = {PIECE_WIDTH!r};")
    out.append(cpp_array("kSeriesC", c_terms, "C(x) = x·Σ kSeriesC[n]·x⁴ⁿ for |x| < kSeriesEnd."))
    out.append(cpp_array("kSeriesS", s_terms, "S(x) = x³·Σ kSeriesS[n]·x⁴ⁿ for |x| < kSeriesEnd."))
    out.append(cpp_array("kSinQuarter", sin_terms, "sin(πd/2) = d·Σ kSinQuarter[k]·d²ᵏ for |d| ≤ 1/2."))
    out.append(cpp_array("kCosQuarter", cos_terms, "cos(πd/2) = Σ kCosQuarter[k]·d²ᵏ for |d| ≤ 1/2."))
    out.append(cpp_array("kFarF", far_f, "x·f(x) = Σ kFarF[k]·vᵏ, v = x⁻⁴, for x ≥ kFarStart."))
    out.append(cpp_array("kFarG", far_g, "x³·g(x) = Σ kFarG[k]·vᵏ, v = x⁻⁴, for x ≥ kFarStart."))
    out.append("// f and g on piece i = [kSeriesEnd + i·kPieceWidth, kSeriesEnd + (i+1)·kPieceWidth),")
    out.append("// as polynomials in (x − centre).")
    out.append("struct AuxPiece {\n  double centre;\n"
               f"  std::array<double, {degree + 1}> f;\n  std::array<double, {degree + 1}> g;\n}};")
    out.append(f"constexpr std::array<AuxPiece, {PIECES}> kPieces = {{{{")
    for (lo, hi), pf, pg in zip(bounds, fits_f, fits_g):
        fmt = lambda cs: ", ".join(f"{c!r}" for c in cs)
        out.append(f"    {{{(lo + hi) / 2!r},\n     {{{fmt(pf)}}},\n     {{{fmt(pg)}}}}},")
    out.append("}};")
    out.append("// ---- End of generated block.")
    print("\n".join(out))
    print(f"series terms C {len(c_terms)}, S {len(s_terms)}; "
          f"trig sin {len(sin_terms)}, cos {len(cos_terms)}; "
          f"piecewise degree {degree}; far degrees f {far_deg_f}, g {far_deg_g}", file=sys.stderr)


def reference_points():
    rng = random.Random(20110828)  # fixed seed: the table must be reproducible
    xs = set()
    xs.update(10.0 * k / 1000 for k in range(1001))              # even grid on [0, 10]
    xs.update(rng.uniform(0.0, 10.0) for _ in range(3000))      # random points on [0, 10]
    xs.update(10.0 ** e for e in range(-100, 0, 7))              # near 0: relative accuracy
    # Both sides of every boundary between methods.
    edges = [SERIES_END + i * PIECE_WIDTH for i in range(PIECES + 1)]
    for edge in edges:
        xs.update([math.nextafter(edge, 0.0), edge, math.nextafter(edge, math.inf)])
    xs.update(10.0 * 10.0 ** (5 * k / 1000) for k in range(1, 1001))  # log-spaced (10, 1e6]
    xs.update(rng.uniform(10.0, 1e6) for _ in range(200))
    xs.update(1e6 * 10.0 ** (k / 4) for k in range(1, 41))             # sparse (1e6, 1e16]
    xs.update([math.nextafter(NEGLIGIBLE_AUX_START, 0.0), NEGLIGIBLE_AUX_START])
    return sorted(xs)


def write_table():
    rows = ["x,C,S"]
    for x in reference_points():
        c, s = fresnel_cs(x)
        c_erf, s_erf = fresnel_cs_via_erf(x)
        if abs(c - c_erf) > mp.mpf("1e-30") or abs(s - s_erf) > mp.mpf("1e-30"):
            sys.exit(f"mpmath routes disagree at x = {x!r}: {c} vs {c_erf}, {s} vs {s_erf}")
        rows.append(f"{x:.17g},{mp.nstr(c, 20)},"
                    f"{mp.nstr(s, 20)}")
    CSV_PATH.parent.mkdir(parents=True, exist_ok=True)
    CSV_PATH.write_text("\n".join(rows) + "\n")
    print(f"wrote {len(rows) - 1} points to {CSV_PATH.relative_to(REPO)}", file=sys.stderr)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--coefficients", action="store_true",
                        help="print the generated C++ block of src/geometry/fresnel.cpp")
    args = parser.parse_args()
    if args.coefficients:
        print_coefficients()
    else:
        write_table()


if __name__ == "__main__":
    main()
