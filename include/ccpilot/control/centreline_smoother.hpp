#pragma once
// Smoothing a lane's centre polyline before anyone plans on it
// (road-corridor.md: Apollo's reference-line smoother, CommonRoad's
// resampling): SUMO lane shapes kink at every vertex and edge boundary, and
// following a polyline literally gives curvature spikes, so lateral jerk
// v³σ explodes at road speed.
#include <vector>

#include <Eigen/Core>

namespace ccpilot::control {

struct SmoothingOptions {
  double spacing = 4.0;             ///< resampling step along the polyline [m]
  double smoothing_length = 200.0;  ///< wavelength below which the smoother removes curvature changes [m]
  double tolerance = 0.25;          ///< the line stays this close to the polyline where it can [m]
  double max_tolerance = 0.5;       ///< never farther than this (corners with no transition curve) [m]
};

struct SmoothedPolyline {
  std::vector<Eigen::Vector2d> points;  ///< evenly spaced along the input, ends kept
  std::vector<double> input_arc;        ///< arc length of each point's source along the input polyline [m]
  double max_deviation = 0.0;           ///< largest distance of a point from its source [m]
};

/// Resamples `polyline` every options.spacing metres and smooths it by a
/// Whittaker–Henderson smoother on third differences (minimising
/// Σ w_i |p_i − r_i|² + λ Σ |Δ³ p_i|², the discrete sharpness), reweighting
/// the points that stray beyond the tolerance until they are within it (or
/// within max_tolerance after a bounded number of rounds). The end points stay
/// on the polyline's ends. Throws std::invalid_argument on fewer than two
/// distinct points, non-finite points or options out of range.
SmoothedPolyline smoothPolyline(const std::vector<Eigen::Vector2d>& polyline, const SmoothingOptions& options = {});

}  // namespace ccpilot::control
