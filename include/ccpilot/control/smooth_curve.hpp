#pragma once
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ccpilot/control/interval_index.hpp"
#include "ccpilot/geometry/configuration.hpp"

namespace ccpilot::control {

/// Where a point lies relative to a curve.
struct CurveProjection {
  double s = 0.0;        ///< curve parameter (≈ arc length) of the closest point [m]
  double lateral = 0.0;  ///< signed distance, positive = left of the curve [m]
};

/// A C²-smooth curve through a polyline (natural cubic spline in x(t), y(t),
/// t = cumulative chord length): tangent and curvature are continuous, unlike
/// the polyline itself, whose curvature is 0 on segments and undefined at
/// vertices. Used for lane centrelines, so targets on curved lanes carry κ ≠ 0.
class SmoothCurve {
 public:
  /// At least two distinct points; throws std::invalid_argument otherwise.
  explicit SmoothCurve(std::vector<Eigen::Vector2d> points);

  double length() const { return t_.back(); }
  /// Pose and curvature at parameter s (clamped to [0, length]).
  geometry::Configuration at(double s) const;
  /// Closest point of the curve to p (s clamped to the curve's ends).
  CurveProjection project(const Eigen::Vector2d& p) const;
  /// Closest point of the curve's part between s_from and s_to to p: on a long
  /// curve (a route), a point known to be near s is found without searching it all.
  CurveProjection project(const Eigen::Vector2d& p, double s_from, double s_to) const;

 private:
  struct Derivatives {
    Eigen::Vector2d r, d1, d2;
  };
  Derivatives evaluate(double s) const;
  /// The polyline segment holding parameter s (the first or last beyond the ends).
  std::size_t segmentAt(double s) const;

  // Bounding boxes of runs of polyline segments, so project() skips the far ones.
  static constexpr std::size_t kSegmentsPerChunk = 16;
  struct Chunk {
    Eigen::AlignedBox2d box;
    std::size_t first = 0, last = 0;  // points first..last, segments first..last−1
  };

  std::vector<Eigen::Vector2d> points_;
  std::vector<double> t_;                 // knots: cumulative chord length
  IntervalIndex knot_index_;              // t_'s intervals
  std::vector<Eigen::Vector2d> moments_;  // second derivatives at the knots
  std::vector<Chunk> chunks_;
};

}  // namespace ccpilot::control
