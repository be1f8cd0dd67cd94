#pragma once
// The road along a vehicle's route (road-corridor.md): one continuous road
// coordinate over the whole route — s along a smooth reference line, d lateral
// from it, positive left — with the drivable lanes as s-intervals whose lateral
// position is a function of s, so lanes may appear (acceleration lanes,
// widening) and end (lane drops, exits). Each corridor lane is a chain of the
// net's lanes joined by their connections (junction lanes included), with one
// smoothed, C² centreline that the controller plans to. No SUMO here: the
// adapter fills RouteEdge from the net, tests build it by hand.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ccpilot/control/centreline_smoother.hpp"
#include "ccpilot/control/interval_index.hpp"
#include "ccpilot/control/smooth_curve.hpp"

namespace ccpilot::control {

/// One lane of the net (an edge's or a junction's internal lane).
struct NetLane {
  std::string id;
  int sumo_index = 0;          ///< index on its edge (0 = rightmost)
  double width = 3.2;          ///< [m]
  double speed_limit = 0.0;    ///< [m/s], 0 = none
  std::vector<Eigen::Vector2d> shape;  ///< centre polyline, in driving direction
};

/// One edge of the route: its lanes the vehicle may use, right to left, and
/// the connections from them to the next route edge's lanes.
struct RouteEdge {
  std::string id;
  std::vector<NetLane> lanes;
  struct Link {
    std::size_t from = 0, to = 0;  ///< positions in this edge's and the next edge's `lanes`
    std::vector<NetLane> via;      ///< the junction's internal lanes between, in order (may be none)
    /// Whether the connection has priority at its junction (else the vehicle
    /// yields to the foes the junction names: a minor road, a ramp with no
    /// acceleration lane).
    bool priority = true;
  };
  std::vector<Link> links;  ///< empty on the route's last edge
};

/// A lane of the corridor: a chain of net lanes with one smooth centreline.
struct CorridorLane {
  struct Piece {
    std::string id;
    std::string edge;        ///< route edge id; empty for a junction's internal lane
    int sumo_index = 0;
    double width = 3.2, speed_limit = 0.0;
    double begin = 0.0;      ///< where it starts along `centre` [m]
  };
  /// A junction the lane crosses: its internal lanes, between the end of one
  /// edge lane and the start of the next, in reference s.
  struct Junction {
    std::string via;       ///< the first internal lane's id
    std::string from_lane, to_lane;  ///< the edge lanes it joins (from empty where the corridor starts inside it)
    double entry_s = 0.0;  ///< where the lane enters the junction [m]
    double exit_s = 0.0;   ///< where it leaves it [m]
    bool priority = true;  ///< its connection has priority (else: yield)
  };
  SmoothCurve centre;
  std::vector<Piece> pieces;  ///< in driving order
  double s_begin = 0.0, s_end = 0.0;  ///< extent along the reference [m]
  /// Whether it reaches the end of the route (else it ends: a lane drop, an
  /// acceleration lane, a lane the route leaves).
  bool continues = false;
  double smoothing_deviation = 0.0;  ///< largest distance of `centre` from the net's polyline [m]
  std::vector<Junction> junctions;   ///< in driving order
  /// For the speed law's look-ahead: the largest |κ| of `centre` over each
  /// stretch of kPeakCurvatureStepM from u = 0 (every metre of it), so a
  /// junction's short turn is not stepped over.
  static constexpr double kPeakCurvatureStepM = 10.0;
  std::vector<double> peak_curvature;
  /// The largest |κ| of `centre` between u_from and u_to (by those stretches).
  double peakCurvature(double u_from, double u_to) const;

  /// Lateral position of its centre from the reference at reference s (clamped to its extent).
  double offsetAt(double s) const;
  /// Where along `centre` reference s lies [m] (clamped to its extent).
  double centreAt(double s) const;
  /// The net lane under centre parameter u.
  const Piece& pieceAt(double u) const;
  /// The net lane under it at reference s.
  const Piece& pieceAtReference(double s) const { return pieceAt(centreAt(s)); }
  double widthAt(double s) const { return pieceAtReference(s).width; }
  double speedLimitAt(double s) const { return pieceAtReference(s).speed_limit; }
  /// The first junction whose entry lies beyond reference s, if any.
  const Junction* nextJunction(double s) const;

  /// Samples along it: reference s (increasing), its lateral position d
  /// there, and the centre parameter u of the sample.
  std::vector<double> offset_samples_s, offset_samples_d, offset_samples_u;
  /// offset_samples_s's intervals, for the lookups above (built with them).
  IntervalIndex offset_index;
};

struct CorridorOptions {
  SmoothingOptions smoothing;
};

/// Thrown when the route cannot be followed: no connection between two of its
/// edges for the vehicle, an edge with no lane it may use, a lane with no shape.
class CorridorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Corridor {
 public:
  /// Builds the corridor over `route` (at least one edge). Throws CorridorError
  /// naming the edge when the route cannot be followed.
  explicit Corridor(const std::vector<RouteEdge>& route, const CorridorOptions& options = {});

  const SmoothCurve& reference() const { return reference_; }
  double length() const { return reference_.length(); }
  const std::vector<CorridorLane>& lanes() const { return lanes_; }

  /// Road coordinates of a point (s clamped to the reference's ends).
  CurveProjection project(const Eigen::Vector2d& p) const { return reference_.project(p); }
  /// The lane holding (s, d): within half its width of its centre, nearest
  /// first; none off every lane or outside their extents.
  std::optional<std::size_t> laneAt(double s, double d) const;
  /// The lane nearest to (s, d) among those whose extent holds s (the nearest end otherwise).
  std::size_t nearestLane(double s, double d) const;
  /// The lane beside `lane` at s on `side` (+1 left, −1 right), if any.
  std::optional<std::size_t> neighbour(std::size_t lane, double s, int side) const;
  /// How far along the reference `lane` goes past s before it ends [m]; +inf if it continues.
  double remaining(std::size_t lane, double s) const;
  /// Lane changes toward the nearest lane that goes on farther than `lane`
  /// (side and count), or nullopt when `lane` goes as far as any.
  struct RequiredChange {
    int side = 0;
    int count = 0;
    std::size_t toward = 0;  ///< the lane beside `lane` on that side
  };
  std::optional<RequiredChange> requiredChange(std::size_t lane, double s) const;

 private:
  struct Parts {
    std::vector<CorridorLane> lanes;
    SmoothCurve reference;
  };
  static Parts build(const std::vector<RouteEdge>& route, const CorridorOptions& options);
  explicit Corridor(Parts parts);

  std::vector<CorridorLane> lanes_;
  SmoothCurve reference_;
};

}  // namespace ccpilot::control
