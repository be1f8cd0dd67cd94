#pragma once
// Comfort figures of an executed trajectory (see docs comfort-metrics.md), computed
// from sampled positions by finite differences. Frame: x east, y north [m], heading
// counter-clockwise from +x [rad]; lateral quantities positive = to the left.
//
// Stencils. A derivative of order m at sample i is the m-th derivative of the
// polynomial through a window of samples. Where it fits, the window is the narrowest
// one centred on i that is second-order accurate: 3 samples (i-1..i+1) for m = 1, 2
// and 5 samples (i-2..i+2) for m = 3. Centred, the second derivative is exact for
// cubics and the third for quartics, so a constant-jerk profile is reproduced
// exactly (up to rounding). Near the ends the window is the first (last) m + 2
// samples (one-sided, still second-order): the second derivative there is exact for
// cubics, the third for quartics; with only 4 samples the third derivative uses all
// four (first-order, exact for cubics). The first derivative is exact for quadratics
// everywhere (a cubic's velocity is off by h^2 y'''/6, far below comfort resolution).
// The stencils and the vehicle-frame projection are in trajectory_derivatives.hpp,
// shared with StreamingComfort (streaming_comfort.hpp): the same figures online.
#include <optional>
#include <vector>

namespace ccpilot::control {

/// One sample of an executed trajectory.
struct TimedPose {
  double t = 0.0;        ///< [s]
  double x = 0.0;        ///< [m]
  double y = 0.0;        ///< [m]
  double heading = 0.0;  ///< [rad], CCW from +x; any branch (unwrapped internally)
};

struct ComfortOptions {
  /// Length of the moving average of |lateral jerk| (ISO 11270 / UN R79: 0.5 s),
  /// rounded to a whole number of samples (at least one).
  double jerk_average_window_s = 0.5;
  /// Below this speed the direction of travel is taken from the heading instead of
  /// the velocity, and curvature and sharpness are undefined (reported as 0).
  double min_speed_mps = 1.0;
};

/// Per-sample series, one entry per input sample.
struct ComfortSeries {
  double step_s = 0.0;  ///< mean sampling step
  std::vector<double> t;
  std::vector<double> speed;                      ///< [m/s]
  std::vector<double> longitudinal_acceleration;  ///< along the direction of travel [m/s²]
  std::vector<double> lateral_acceleration;       ///< cross(v̂, a), positive = left [m/s²]
  std::vector<double> longitudinal_jerk;          ///< d(longitudinal_acceleration)/dt [m/s³]
  std::vector<double> lateral_jerk;               ///< d(lateral_acceleration)/dt [m/s³]
  /// Trailing moving average of |lateral_jerk| over the window ending at the sample;
  /// over the samples available where the window would start before the first one.
  std::vector<double> lateral_jerk_average;  ///< [m/s³]
  std::vector<double> yaw_rate;              ///< d(heading)/dt [rad/s]
  std::vector<double> curvature;             ///< κ = a_lat / v² [1/m]
  std::vector<double> sharpness;             ///< σ = dκ/ds [1/m²]
  /// Road frame, only when a lateral offset series was supplied (else empty):
  /// second and third time derivatives of the offset from the reference lane centre.
  std::vector<double> road_lateral_acceleration;  ///< [m/s²]
  std::vector<double> road_lateral_jerk;          ///< [m/s³]
};

/// Lateral figures of one frame (vehicle or road).
struct LateralComfort {
  double peak_abs_acceleration = 0.0;  ///< [m/s²]
  double rms_acceleration = 0.0;       ///< [m/s²]
  double peak_abs_jerk = 0.0;          ///< [m/s³]
  /// Peak of the moving average of |jerk| over complete windows only (over the
  /// whole trajectory when it is shorter than one window). Trailing and centred
  /// averages have the same peak; trailing is reported because it is causal.
  double peak_average_abs_jerk = 0.0;  ///< [m/s³]
  double rms_jerk = 0.0;               ///< [m/s³]
};

struct ComfortSummary {
  LateralComfort lateral;                      ///< vehicle frame
  std::optional<LateralComfort> road_lateral;  ///< only with a lateral offset series
  double peak_acceleration = 0.0;              ///< max(a_long, 0) [m/s²]
  double peak_deceleration = 0.0;              ///< max(−a_long, 0), as a magnitude [m/s²]
  double peak_abs_longitudinal_jerk = 0.0;     ///< [m/s³]
  double peak_abs_yaw_rate = 0.0;              ///< [rad/s]
  /// Curvature figures use only samples faster than ComfortOptions::min_speed_mps
  /// (steps: pairs of consecutive such samples).
  double peak_abs_curvature = 0.0;  ///< [1/m]
  double peak_abs_sharpness = 0.0;  ///< [1/m²]
  double max_curvature_step = 0.0;  ///< max |κ(i+1) − κ(i)| [1/m]
};

struct ComfortAnalysis {
  ComfortSeries series;
  ComfortSummary summary;
};

/// Throws std::invalid_argument unless the window is positive and the speed
/// non-negative, both finite.
void validateComfortOptions(const ComfortOptions& options);

/// Derives the series and their summary from an executed trajectory.
/// `road_lateral_offset` is empty or holds, per sample, the lateral offset [m] from a
/// fixed reference lane centre (positive = left), continuous across lane changes.
/// Throws std::invalid_argument (naming the problem and the sample index) unless
/// there are ≥ 4 samples, all values finite, t strictly increasing with a uniform
/// step (each within 0.1 % of the median step), the offset series matches in length, and
/// the options are positive (window) / non-negative (speed) and finite.
ComfortAnalysis analyzeComfort(const std::vector<TimedPose>& trajectory, const ComfortOptions& options = {},
                               const std::vector<double>& road_lateral_offset = {});

}  // namespace ccpilot::control
