#pragma once
// The path a controller follows: a polyline (way-points joined by lines, heading
// jumps at the vertices) or one of the planner's own continuous-curvature paths,
// parametrised by arc length s. Frame: x east, y north [m], heading CCW from +x.
#include <vector>

#include "ccpilot/geometry/configuration.hpp"
#include "ccpilot/geometry/path.hpp"

namespace ccpilot::control {

struct Point2 {
  double x = 0.0;  ///< [m]
  double y = 0.0;  ///< [m]
};

/// The nearest point of a reference to a given position.
struct ReferenceProjection {
  double s = 0.0;            ///< arc length of the nearest point [m]
  double x = 0.0, y = 0.0;   ///< the nearest point [m]
  double heading = 0.0;      ///< reference heading there [rad]
  double curvature = 0.0;    ///< reference curvature there [1/m]
  /// Distance to the nearest point, positive when the position is left of the
  /// reference (inside a counter-clockwise loop), negative when right of it [m].
  double cross_track = 0.0;
};

class ReferencePath {
 public:
  /// Lines through `points` (at least 2, consecutive points at least 1e-9 m apart).
  /// To go round a loop several times, repeat its points (the square's two laps).
  static ReferencePath polyline(const std::vector<Point2>& points);
  /// The pieces of a planned path, unchanged (its curvature is continuous).
  static ReferencePath fromPath(const geometry::Path& path);

  double length() const { return length_; }

  /// Reference configuration at arc length s. Before 0 and past length() the
  /// reference goes on straight along its first (last) heading with κ = 0, so a
  /// look-ahead target past the end is still defined.
  geometry::Configuration at(double s) const;

  /// Arc lengths where the heading jumps (the turning vertices of a polyline), increasing.
  const std::vector<double>& corners() const { return corners_; }

  /// Nearest point of the reference, arc length in [0, length()] (ties: the smallest).
  ReferenceProjection project(double x, double y) const;
  /// Nearest point with arc length in [s_min, s_max]: how a follower keeps to
  /// the current lap of a reference that revisits itself. Parts of the interval
  /// before 0 or past length() are the straight continuations of at(). Throws
  /// std::invalid_argument unless s_min ≤ s_max, both finite.
  ReferenceProjection project(double x, double y, double s_min, double s_max) const;

 private:
  /// One segment of the reference starting at arc length s0 at configuration start.
  struct Piece {
    double s0 = 0.0;
    geometry::Configuration start;
    geometry::Segment segment;
  };

  ReferencePath() = default;
  void append(const geometry::Configuration& start, const geometry::Segment& segment);
  ReferenceProjection projectOnto(const Piece& piece, double x, double y, double from, double to) const;

  std::vector<Piece> pieces_;
  std::vector<double> corners_;
  double length_ = 0.0;
};

}  // namespace ccpilot::control
