#pragma once
// Figures of a fleet run (issue #12): per-vehicle figures and their vehicles.csv,
// statistics over a group of vehicles, and the traffic figures a market-penetration
// study reads (mean speed, throughput, lane-change rate), for controlled and
// uncontrolled vehicles apart.
#include <cstddef>
#include <functional>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ccpilot/control/string_key.hpp"

namespace ccpilot::control {

/// One vehicle's figures over its time in the run.
struct VehicleFigures {
  std::string id;
  bool controlled = false;  ///< driven by ccpilot
  double distance_m = 0.0;
  int lane_changes = 0;
  std::optional<double> peak_abs_a_lat;      ///< vehicle frame [m/s²]; none when too short to tell
  std::optional<double> peak_avg_abs_j_lat;  ///< peak 0.5 s-average |j_lat| [m/s³]; none when too short
  std::optional<double> min_ttc_s;           ///< none (or +inf): never closing in on a leader
  int collisions = 0;
};

/// vehicles.csv: the header line
///   id,controlled,distance_m,lane_changes,peak_abs_a_lat,peak_avg_abs_j_lat,min_ttc_s,collisions
/// then one line per vehicle in the given order; controlled as 1/0, numbers in the
/// shortest form that reads back to the same double, an empty field for a missing
/// figure or an infinite TTC, an id holding a comma or quote quoted (RFC 4180).
void writeVehiclesCsv(std::ostream& out, const std::vector<VehicleFigures>& vehicles);

/// Statistics of one group: {"vehicles": N, "collisions": total, and per figure
/// (distance_m, lane_changes, peak_abs_a_lat, peak_avg_abs_j_lat, min_ttc_s)
/// {"count", "mean", "min", "p95", "max"}} over the vehicles that have the figure
/// (finite values only; null where there is none). p95 is the nearest-rank
/// percentile: the ⌈0.95·count⌉-th smallest value.
nlohmann::json groupStatistics(std::span<const VehicleFigures> vehicles);

/// {"all": …, "controlled": …, "uncontrolled": …}, each groupStatistics.
nlohmann::json fleetStatistics(const std::vector<VehicleFigures>& vehicles);

/// What TrafficFigures reads of one vehicle in one step.
struct TrafficSample {
  std::string_view id;
  bool controlled = false;
  double speed_mps = 0.0;
  std::string_view edge_id;  ///< SUMO road id (internal junction edges start with ':')
  int lane_index = 0;        ///< 0 = rightmost
};

/// Traffic figures accumulated step by step, O(1) per vehicle and step (a hash map
/// keyed by id holds each present vehicle's last lane).
///
/// A lane change is counted between two consecutive observed steps of a vehicle:
/// on the same edge, |lane index difference| changes (one per lane crossed); onto
/// another edge, one change unless the new lane continues the old one, as
/// `is_continuation(from_lane_id, to_lane_id)` tells (SUMO lane ids "<edge>_<index>";
/// the caller answers from the net's lane connections, internal lanes included).
/// Without the predicate every edge change counts as a continuation.
/// Rates: lane changes / (road length [km] × observed time [h]); throughput:
/// arrivals / observed time [h]; mean speed: over vehicle-steps. Observed time is
/// the number of addStep calls × step.
class TrafficFigures {
 public:
  using ContinuationTest = std::function<bool(std::string_view from_lane, std::string_view to_lane)>;

  /// Throws std::invalid_argument unless road_length_m and step_s are positive and finite.
  TrafficFigures(double road_length_m, double step_s, ContinuationTest is_continuation = {});

  /// One simulation step: every vehicle on the road now. Throws std::invalid_argument
  /// for a non-finite speed or a negative lane index.
  void addStep(std::span<const TrafficSample> vehicles);
  /// A vehicle reached the end of its route (SUMO's arrived list): counts towards
  /// the throughput of its group and forgets its lane.
  void addArrival(std::string_view id, bool controlled);
  /// A vehicle left without arriving (teleported, removed): forgets its lane only.
  void addRemoval(std::string_view id);

  struct Group {
    std::size_t vehicle_steps = 0;
    double speed_sum_mps = 0.0;
    std::size_t arrivals = 0;
    std::size_t lane_changes = 0;
  };
  const Group& controlled() const { return groups_[1]; }
  const Group& uncontrolled() const { return groups_[0]; }
  double observedSeconds() const { return static_cast<double>(steps_) * step_s_; }
  std::size_t trackedVehicles() const { return last_lane_.size(); }
  /// Lane changes counted for a vehicle still tracked (0 for one that is not).
  int laneChangesOf(std::string_view id) const;

  /// {"road_length_m", "observed_s", "controlled": G, "uncontrolled": G} with
  /// G = {"vehicle_steps", "mean_speed_mps" (null without samples), "arrivals",
  /// "throughput_veh_per_h", "lane_changes", "lane_changes_per_km_h"}.
  nlohmann::json toJson() const;

 private:
  struct LastLane {
    std::string edge_id;
    int lane_index = 0;
    int lane_changes = 0;
  };
  int laneChangesBetween(const LastLane& from, const TrafficSample& to) const;

  double road_length_m_;
  double step_s_;
  ContinuationTest is_continuation_;
  std::size_t steps_ = 0;
  Group groups_[2];  ///< [0] uncontrolled, [1] controlled
  StringMap<LastLane> last_lane_;
};

}  // namespace ccpilot::control
