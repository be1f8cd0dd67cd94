#pragma once

namespace ccpilot::geometry {

/// cos θ and sin θ.
struct UnitVector {
  double cos = 1.0;
  double sin = 0.0;
};

/// (cos θ, sin θ) within a few units in the last place, faster than std::cos
/// and std::sin together: the planners' inner loops turn by angles near
/// (−π, π]. Beyond |θ| = 1e5 (and for NaN, ±∞) it is std::cos and std::sin.
UnitVector unitVector(double theta);

}  // namespace ccpilot::geometry
