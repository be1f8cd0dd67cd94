#pragma once
#include <vector>

#include "ccpilot/geometry/configuration.hpp"

namespace ccpilot::geometry {

/// One piece of a continuous-curvature path: κ(s) = kappa + sigma·s on
/// [0, length]. A line has kappa = sigma = 0, an arc sigma = 0, a clothoid sigma ≠ 0.
struct Segment {
  double length = 0.0;  ///< [m], ≥ 0
  double kappa = 0.0;   ///< curvature at the segment start [1/m]
  double sigma = 0.0;   ///< sharpness dκ/ds [1/m²]
};

/// Exact configuration reached from q after arc length s along a piece of
/// sharpness sigma starting with curvature q.kappa (closed form of eq. 1).
Configuration advance(const Configuration& q, double sigma, double s);

/// A point of a sampled path.
struct PathSample {
  double s = 0.0;
  Configuration q;
};

/// The one path representation: a start configuration and segments. End pose,
/// sampling, curvature profile and sub-paths all derive from it.
class Path {
 public:
  Path() = default;
  /// Segments must be curvature-continuous with the start (not checked here:
  /// planners build them that way and tests verify it).
  Path(Configuration start, std::vector<Segment> segments);

  const Configuration& start() const { return start_; }
  const std::vector<Segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  double length() const { return length_; }
  Configuration end() const { return end_; }

  /// Configuration at arc length s, clamped to [0, length()].
  Configuration at(double s) const;
  /// Sharpness in force just after arc length s (0 past the end).
  double sigmaAt(double s) const;
  /// Samples every `step` metres plus the end point (step > 0).
  std::vector<PathSample> sample(double step) const;
  /// The part of the path after arc length s, as a path of its own.
  Path tail(double s) const;
  /// The first s metres of the path.
  Path head(double s) const;
  /// Total heading change ∫|κ| ds [rad]: how much the path turns, whichever way.
  double totalTurning() const;

 private:
  /// Index of the segment holding arc length s and the arc length where it starts.
  std::size_t locate(double s, double& segment_start) const;

  Configuration start_;
  std::vector<Segment> segments_;
  std::vector<Configuration> segment_starts_;  // derived cache: start of each segment ...
  Configuration end_;                          // ... and the end
  double length_ = 0.0;
};

}  // namespace ccpilot::geometry
