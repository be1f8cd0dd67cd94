#pragma once

namespace ccpilot::geometry {

/// Fresnel integrals C(x) = ∫₀ˣ cos(πt²/2) dt and S(x) = ∫₀ˣ sin(πt²/2) dt.
struct FresnelCS {
  double c = 0.0;
  double s = 0.0;
};

/// Both Fresnel integrals at x in double precision (abs. error ≤ 1e-14 on
/// [0, 10], ≤ 1e-12 beyond; odd in x; C, S → 1/2 as x → ∞).
FresnelCS fresnel(double x);

}  // namespace ccpilot::geometry
