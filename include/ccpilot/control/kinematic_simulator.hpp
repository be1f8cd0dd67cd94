#pragma once
// Exact simulation of the paper's kinematic model (eq. 1) at constant speed:
// ẋ = v cos θ, ẏ = v sin θ, θ̇ = vκ, κ̇ = vσ. With σ piecewise constant every
// piece is a clothoid (or arc, or line) and geometry::advance gives its end in
// closed form, so the state carries no integration error (no Euler steps).
#include <vector>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/path.hpp"

namespace ccpilot::control {

/// One piece of a commanded sharpness profile σ(t): σ held for duration_s.
struct SharpnessCommand {
  double duration_s = 0.0;  ///< [s], ≥ 0
  double sigma = 0.0;       ///< [1/m²]
};

class KinematicSimulator {
 public:
  /// Throws std::invalid_argument unless the state is finite and speed_mps > 0.
  KinematicSimulator(const geometry::Configuration& start, double speed_mps);

  const geometry::Configuration& state() const { return state_; }
  double time() const { return time_s_; }
  double speed() const { return speed_mps_; }

  /// Drives the first speed·duration_s metres of `command`, a path that must
  /// start at the current position and heading (within 1e-9 m, rad; else
  /// std::invalid_argument). Its start curvature may differ from the state's:
  /// that is a curvature jump, which only a controller without a sharpness
  /// bound (pure pursuit) commands. Past the command's end the vehicle keeps
  /// its end curvature (σ = 0). Returns the path driven.
  geometry::Path drive(const geometry::Path& command, double duration_s);

  /// Drives a sharpness profile from the current state (κ stays continuous).
  geometry::Path drive(const std::vector<SharpnessCommand>& profile);

 private:
  geometry::Configuration state_;
  double speed_mps_;
  double time_s_ = 0.0;
};

}  // namespace ccpilot::control
