#pragma once
// The pieces of the comfort analysis (comfort_metrics.hpp) that both the batch
// analysis (analyzeComfort) and the online accumulator (StreamingComfort) use, so
// that both compute the same figures from the same samples: the finite-difference
// stencils, heading unwrapping and the vehicle-frame kinematics of one sample.
#include <cmath>
#include <cstddef>

namespace ccpilot::control {

/// Widest stencil: the centred third derivative (5 samples).
inline constexpr int kMaxStencilWidth = 5;
/// Fewest samples a trajectory needs for the third derivative.
inline constexpr std::size_t kMinComfortSamples = 4;
/// Allowed deviation of a sampling step from the trajectory's step, relative.
inline constexpr double kStepRelativeTolerance = 1e-3;

/// The samples first .. first + width - 1 and their weights (per unit step) in a derivative.
struct Stencil {
  int first = 0;
  int width = 0;
  const double* weights = nullptr;
};

/// The stencil of the `order`-th derivative (1..3) at sample `index` of a uniformly
/// sampled series of `count` samples (count > order), by the rules of
/// comfort_metrics.hpp: centred (3 samples for orders 1-2, 5 for order 3) where it
/// fits, else the first (last) min(order + 2, count) samples.
Stencil derivativeStencil(int count, int index, int order);

/// step^-order: the scale of a stencil's weighted sum.
inline double inverseStepPower(double step, int order) { return std::pow(step, -order); }

/// The derivative: Σ_k weights[k] · value_at(first + k), times `scale` (inverseStepPower).
template <typename ValueAt>
double applyStencil(const Stencil& stencil, double scale, ValueAt&& value_at) {
  double sum = 0.0;
  for (int k = 0; k < stencil.width; ++k) sum += stencil.weights[k] * value_at(stencil.first + k);
  return sum * scale;
}

/// The next sample of an unwrapped heading: the previous unwrapped value plus the
/// raw change taken into (-π, π].
double unwrappedHeadingAfter(double previous_unwrapped, double previous_raw, double raw);

/// Time derivatives of the position at one sample [m/s, m/s², m/s³].
struct PlanarDerivatives {
  double vx = 0.0, vy = 0.0;
  double ax = 0.0, ay = 0.0;
  double jx = 0.0, jy = 0.0;
};

/// One sample in the frame of the direction of travel (ComfortSeries' columns).
struct VehicleFrameKinematics {
  bool moving = false;  ///< speed > min_speed: the frame follows the velocity, else the heading
  double speed = 0.0;
  double longitudinal_acceleration = 0.0;
  double lateral_acceleration = 0.0;
  double longitudinal_jerk = 0.0;
  double lateral_jerk = 0.0;
};

/// Projects the derivatives onto the direction of travel (the velocity above
/// min_speed_mps, else the unwrapped heading, which turns at yaw_rate).
VehicleFrameKinematics vehicleFrameKinematics(const PlanarDerivatives& d, double heading, double yaw_rate,
                                              double min_speed_mps);

}  // namespace ccpilot::control
