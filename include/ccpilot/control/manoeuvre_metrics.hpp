#pragma once
// Manoeuvres seen in an executed trajectory (comfort-metrics.md, "per manoeuvre"):
// lane changes, overtakes and the nearest approach to other vehicles, judged
// from road coordinates alone, so they mean the same whoever drove the ego
// (ccpilot's controllers or SUMO's own models). Comfort figures stay in
// comfort_metrics.hpp; here only the jerk series is read, to attribute a peak
// to each lane change.
//
// Road coordinates: arc length s along the road reference (the first drivable
// lane's centre) and lateral offset d from it, positive left [m]; positions are
// front-bumper centres, as SUMO reports them.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ccpilot::control {

/// One drivable lane of the road, by its centre's lateral offset; lanes ordered right to left.
struct RoadLane {
  double offset = 0.0;  ///< [m]
  double width = 3.5;   ///< [m]
};

struct LaneChangeDetection {
  /// A sample is settled on a lane when within this of its centre [m]; a lane
  /// change runs from the last settled sample on one lane to the first on another.
  double centre_tolerance_m = 0.05;
  /// Around a change, the lateral motion runs between the nearest steps slower
  /// than this [m/s] (the jerk floor holds only from rest to rest).
  double rest_speed_mps = 0.002;
};

struct LaneChange {
  double start_t = 0.0, end_t = 0.0;  ///< [s]
  double duration_s = 0.0;
  double lateral_m = 0.0;       ///< offset at the end minus offset at the start [m]
  std::size_t from_lane = 0, to_lane = 0;  ///< positions in the lane list
  double peak_abs_jerk = 0.0;   ///< peak |lateral jerk| over [start_t, end_t] [m/s³]
  /// The whole lateral motion holding the change, from rest to rest (at least
  /// duration_s: the centre tolerance cuts the slow ends off) [s].
  double motion_s = 0.0;
  /// Least possible peak jerk for that motion (bang-bang jerk, 32·|d|/T³ with
  /// its displacement d and duration T, at least one sampling step).
  double jerk_floor = 0.0;
  double peakOverFloor() const { return jerk_floor > 0.0 ? peak_abs_jerk / jerk_floor : 0.0; }
};

/// Lane changes in a lateral offset series `offset` [m] sampled at `t` [s], with
/// the lateral jerk series `jerk` [m/s³] (same length). A change whose ego jumps
/// from one lane centre to another between two samples (SUMO's instantaneous
/// LC2013) is a change of one step. Leaving a lane and settling back on it (a
/// wobble, an aborted change) is not a lane change; neither is a departure that
/// never settles on a lane before the series ends. Throws std::invalid_argument
/// on series of different lengths, an empty lane list or a negative tolerance.
std::vector<LaneChange> detectLaneChanges(const std::vector<double>& t, const std::vector<double>& offset,
                                          const std::vector<double>& jerk, const std::vector<RoadLane>& lanes,
                                          const LaneChangeDetection& options = {});

/// A vehicle's track in road coordinates, samples at increasing times.
struct RoadTrack {
  std::vector<double> t;       ///< [s]
  std::vector<double> s;       ///< front bumper along the reference [m]
  std::vector<double> d;       ///< front bumper lateral offset [m]
  std::vector<double> speed;   ///< [m/s]
  double length = 5.0, width = 1.8;  ///< [m]
};

/// An overtake: the ego leaves the lane of a vehicle it is behind and comes back
/// to that vehicle's lane ahead of it (entirely: its rear ahead of the other's front).
struct Overtake {
  std::vector<std::string> vehicles;  ///< every vehicle passed in the manoeuvre, by id
  double start_t = 0.0;  ///< start of the lane change out of their lane [s]
  double end_t = 0.0;    ///< end of the lane change back into it [s]
  double duration_s() const { return end_t - start_t; }
};

/// Overtakes in the ego's track, given its lane changes (detectLaneChanges on the
/// same samples) and the other vehicles' tracks (sampled at the same times where
/// both exist). A vehicle counts for the change out of a lane when, at that
/// change's start, it is on that lane ahead of the ego (its rear ahead of the
/// ego's front); it is passed when, at the end of the first later change back
/// into its lane, the ego's rear is ahead of its front.
std::vector<Overtake> detectOvertakes(const RoadTrack& ego, const std::vector<LaneChange>& changes,
                                      const std::map<std::string, RoadTrack>& others,
                                      const std::vector<RoadLane>& lanes);

/// Nearest approach to a vehicle in the ego's path (footprints overlapping
/// laterally, |d_other − d_ego| < (w_ego + w_other)/2): bumper-to-bumper gap
/// and time-to-collision gap / closing speed (only while closing).
struct NearestApproach {
  std::optional<double> min_gap_m;  ///< none: no vehicle ever in the ego's path
  std::optional<double> min_ttc_s;  ///< none: never closing on one
};

NearestApproach nearestApproach(const RoadTrack& ego, const std::map<std::string, RoadTrack>& others);

/// Position in `lanes` of the lane holding lateral offset d (within half its
/// width of its centre), or none off the lanes.
std::optional<std::size_t> laneOf(double d, const std::vector<RoadLane>& lanes);

}  // namespace ccpilot::control
