// `ccpilot run` with a fleet (issue #12): many vehicles driven by ccpilot in
// one SUMO run, each with its own corridor and controller, among the vehicles
// SUMO drives. Each step: read the world, admit the vehicles that departed,
// drive each controlled vehicle (front ones first, its lane change visible to
// those after it), step SUMO, then account for arrivals and removals. The
// figures are kept per vehicle as it goes (streaming comfort from the poses
// SUMO executed, lane changes, footprint overlaps), so memory does not grow
// with simulated time.
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "ccpilot/control/fleet_selection.hpp"
#include "ccpilot/control/fleet_statistics.hpp"
#include "ccpilot/control/spatial_grid.hpp"
#include "ccpilot/control/streaming_comfort.hpp"
#include "controlled_vehicle.hpp"
#include "run_support.hpp"

namespace ccpilot::sumo {
namespace {

// A controlled vehicle sees the vehicles within this of it [m]: on a dense
// motorway the 400 m of a single ego would be a hundred vehicles to project
// each step, and the controller reads none beyond its gap checks' reach.
constexpr double kFleetTrafficRangeM = 200.0;
// A plans.jsonl line per controlled vehicle this often (and when a manoeuvre starts) [steps].
constexpr int kFleetPlanEvery = 10;
// Footprints are compared with the vehicles within this of a controlled one [m].
constexpr double kOverlapRangeM = 25.0;

/// What a run keeps of each vehicle while it is on the road.
struct Observed {
  control::StreamingComfort comfort;
  bool controlled = false;
};

/// Which net lanes continue into which (their links, junction lanes
/// included), asked once per pair: a change of edge along a connection is no
/// lane change.
template <class Api>
class Continuations {
 public:
  bool operator()(std::string_view from, std::string_view to) {
    std::string key = std::string(from) + '\n' + std::string(to);
    if (const auto known = known_.find(key); known != known_.end()) return known->second;
    bool continues = false;
    for (const auto& link : Api::Lane::getLinks(std::string(from)))
      continues |= link.approachedLane == to || link.approachedInternal == to;
    return known_.emplace(std::move(key), continues).first->second;
  }

 private:
  control::StringMap<bool> known_;
};

template <class Api>
double roadLength() {
  double length = 0.0;
  for (const auto& edge : Api::Edge::getIDList())
    if (!edge.empty() && edge.front() != ':') length += Api::Lane::getLength(edge + "_0");
  return length;
}

/// Collisions SUMO reported, per vehicle (collider and victim).
std::map<std::string, int> collisionsByVehicle(const fs::path& file) {
  std::map<std::string, int> count;
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) return count;
  for (auto c : doc.child("collisions").children("collision")) {
    ++count[c.attribute("collider").as_string()];
    ++count[c.attribute("victim").as_string()];
  }
  return count;
}

template <class Api>
class FleetRun {
 public:
  FleetRun(const Scenario& scenario, const RunOptions& options)
      : scenario_(scenario),
        options_(options),
        selection_({options.fleet_ids, options.fleet_vtype, options.fleet_share, std::uint64_t(options.seed)}) {}

  RunResult run() {
    const auto wall_start = std::chrono::steady_clock::now();
    RunResult result;
    result.out_dir = options_.out_dir.empty() ? fs::path("out") / scenario_.name : options_.out_dir;
    json summary{{"scenario", scenario_.name}, {"sumocfg", fs::absolute(scenario_.sumocfg).string()},
                 {"controller", driverName(options_.driver, options_.sumo_lane_change)}, {"seed", options_.seed}};
    const std::optional<double> requested_end =
        options_.end_time >= 0 ? std::optional(options_.end_time) : scenario_.end_time;
    bool sumo_running = false;
    double sim_time = 0.0;
    std::size_t steps = 0;
    try {
      fs::create_directories(result.out_dir);
      plans_.open(result.out_dir / "plans.jsonl");
      if (!plans_) throw std::runtime_error("cannot write " + (result.out_dir / "plans.jsonl").string());
      if (!std::getenv("SUMO_HOME")) setenv("SUMO_HOME", "/usr/share/sumo", 0);
      try {
        PhaseClock::Scope timed(&clock_, PhaseClock::sumo_start);
        Api::Simulation::start(sumoCommand(scenario_, options_, result.out_dir, requested_end));
      } catch (const std::exception& e) {
        throw std::runtime_error(std::string("SUMO failed to start on ") + scenario_.sumocfg.string() + ": " + e.what());
      }
      sumo_running = true;
      dt_ = Api::Simulation::getDeltaT();
      const double end_time = requested_end ? *requested_end
                              : Api::Simulation::getEndTime() >= 0 ? Api::Simulation::getEndTime()
                                                                     : kInf;
      summary["end_time"] = std::isfinite(end_time) ? json(end_time) : json(nullptr);
      summary["step_length_s"] = dt_;
      traffic_.emplace(roadLength<Api>(), dt_,
                       [this](std::string_view from, std::string_view to) { return continuations_(from, to); });
      double last_progress = 0.0;
      // Without an end: until every vehicle has left and none is to come.
      while (Api::Simulation::getTime() < end_time - 0.5 * dt_ &&
             (std::isfinite(end_time) || Api::Simulation::getMinExpectedNumber() > 0)) {
        sim_time = Api::Simulation::getTime();
        std::optional<PhaseClock::Scope> timed;
        timed.emplace(&clock_, PhaseClock::world);
        std::vector<SeenVehicle> world = readVehicles<Api>(sizes_, /*with_lanes=*/true);
        timed.emplace(&clock_, PhaseClock::corridors);
        admit();
        timed.emplace(&clock_, PhaseClock::bookkeeping);
        observe(world, sim_time - dt_);
        timed.reset();
        driveAll(world, sim_time);
        timed.emplace(&clock_, PhaseClock::sumo_step);
        Api::Simulation::step();
        timed.emplace(&clock_, PhaseClock::bookkeeping);
        ++steps;
        leaveAndRecord(sim_time);
        timed.reset();
        if (options_.progress) {
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
          if (wall - last_progress > 1.0) {
            last_progress = wall;
            std::cerr << "\r  t = " << fixed(sim_time, 1) << (std::isfinite(end_time) ? " / " + fixed(end_time, 1) : "")
                      << " s, " << fleet_.size() << " controlled of " << world.size() << " vehicles, real-time factor "
                      << fixed(sim_time / wall, 1) << std::flush;
          }
        }
      }
      if (options_.progress && last_progress > 0) std::cerr << "\n";
      // The vehicles still on the road at the end: their figures so far.
      PhaseClock::Scope timed(&clock_, PhaseClock::analysis);
      std::vector<std::string> remaining;
      for (const auto& [id, observed] : observed_) remaining.push_back(id);
      for (const auto& id : remaining) finish(id);
      Api::Simulation::close();
      sumo_running = false;
      plans_.close();
      result.ok = true;
      result.message = "completed: " + std::to_string(controlled_order_.size()) + " vehicles driven by ccpilot";
    } catch (const std::exception& e) {
      result.ok = false;
      result.message = e.what();
      if (sumo_running) closeAfterFailure<Api>();
    }
    const auto collisions = collisionsByVehicle(result.out_dir / "collisions.xml");
    for (auto& v : figures_) v.collisions = collisions.count(v.id) ? collisions.at(v.id) : 0;
    {
      std::ofstream csv(result.out_dir / "vehicles.csv");
      control::writeVehiclesCsv(csv, figures_);
    }
    // summary.json "ego": the scenario's ego when ccpilot drove it, else the first it drove (replay follows it).
    const bool ego_controlled =
        std::find(controlled_order_.begin(), controlled_order_.end(), scenario_.ego_id) != controlled_order_.end();
    summary["ego"] = ego_controlled ? json(scenario_.ego_id)
                     : controlled_order_.empty() ? json(nullptr)
                                                 : json(controlled_order_.front());
    json dropped = json::array();
    for (const auto& d : dropped_) dropped.push_back({{"id", d.id}, {"t", d.t}, {"why", d.why}});
    int collisions_total = 0;
    for (const auto& [id, n] : collisions) collisions_total += n;
    summary["collisions"] = collisions_total / 2;  // each one names two vehicles
    summary["footprint_overlaps"] = overlaps_;
    summary["fleet"] = {{"selection", {{"ids", options_.fleet_ids},
                                       {"vtype", options_.fleet_vtype},
                                       {"share", options_.fleet_share ? json(*options_.fleet_share) : json(nullptr)}}},
                        {"controlled", controlled_order_},
                        {"driven_by", options_.driver == EgoDriver::sumo ? "sumo" : "ccpilot"},
                        {"dropped", dropped},
                        {"statistics", control::fleetStatistics(figures_)},
                        {"traffic", traffic_ ? traffic_->toJson() : json(nullptr)},
                        {"footprint_overlaps", overlaps_},
                        {"controller_us_per_step_median", latency_.median()},
                        {"max_vehicles_at_once", max_present_},
                        {"max_controlled_at_once", max_controlled_}};
    summary["wall_time_breakdown_s"] = clock_.toJson();
    return finishRun(std::move(result), std::move(summary), steps, sim_time, wall_start);
  }

 private:
  struct Dropped {
    std::string id;
    double t;
    std::string why;
  };

  /// The vehicles that departed this step: observed from now on, and driven
  /// by ccpilot when the selection says so.
  void admit() {
    for (const auto& id : Api::Simulation::getDepartedIDList()) {
      const std::string vtype = Api::Vehicle::getTypeID(id), vclass = Api::Vehicle::getVehicleClass(id);
      const bool selected = selection_.drives({id, vtype, vclass});
      observed_.emplace(id, Observed{control::StreamingComfort(dt_), selected});
      if (!selected) continue;
      controlled_order_.push_back(id);
      if (options_.driver == EgoDriver::sumo) continue;
      try {
        fleet_.emplace(id, std::make_unique<ControlledVehicle<Api>>(
                               id, Api::Vehicle::getRoute(id),
                               std::size_t(std::max(Api::Vehicle::getRouteIndex(id), 0)), vclass, options_,
                               typename ControlledVehicle<Api>::Logs{nullptr, &plans_, kFleetPlanEvery, &latency_,
                                                                     &corridors_, kFleetTrafficRangeM, &clock_}));
      } catch (const std::exception& e) {
        // Its route cannot be followed: SUMO drives it, and the summary says why.
        dropped_.push_back({id, Api::Simulation::getTime(), std::string("not driven: ") + e.what()});
      }
    }
  }

  /// The poses SUMO executed in the last step (fcd time `t`): comfort per
  /// vehicle, the traffic figures, and footprint overlaps of the controlled.
  void observe(const std::vector<SeenVehicle>& world, double t) {
    observed_of_.assign(world.size(), nullptr);
    driver_of_.assign(world.size(), nullptr);
    std::vector<control::TrafficSample> samples;
    samples.reserve(world.size());
    std::vector<control::PlanePoint> points;
    points.reserve(world.size());
    for (std::size_t i = 0; i < world.size(); ++i) {
      const SeenVehicle& v = world[i];
      points.push_back({v.x, v.y});
      const auto known = observed_.find(v.id);
      if (known == observed_.end()) continue;
      observed_of_[i] = &known->second;
      if (const auto driven = fleet_.find(v.id); driven != fleet_.end()) driver_of_[i] = driven->second.get();
      known->second.comfort.push(t, v.x, v.y, v.heading);
      samples.push_back({v.id, known->second.controlled, v.speed, v.edge, std::max(v.lane, 0)});
    }
    if (t >= 0.0) traffic_->addStep(samples);
    grid_.build(points);
    projections_.nextStep(world.size());
    max_present_ = std::max(max_present_, world.size());
    max_controlled_ = std::max(max_controlled_, fleet_.size());
    const auto controlled = [&](std::size_t i) { return observed_of_[i] && observed_of_[i]->controlled; };
    footprints_.clear();
    for (const SeenVehicle& v : world) footprints_.push_back(vehicleFootprint({v.x, v.y}, v.heading, v.length, v.width));
    for (std::size_t i = 0; i < world.size(); ++i) {
      if (!controlled(i)) continue;
      grid_.query(world[i].x, world[i].y, kOverlapRangeM, near_);
      for (std::size_t j : near_) {
        // A pair of controlled vehicles is counted once.
        if (j == i || (controlled(j) && j < i)) continue;
        if (footprintsOverlap(footprints_[i], footprints_[j])) ++overlaps_;
      }
    }
  }

  /// Each controlled vehicle plans and is placed, the front ones first, each
  /// one's lane change published before the next one looks: of two heading
  /// for one gap, the one ahead takes it.
  void driveAll(std::vector<SeenVehicle>& world, double t) {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < world.size(); ++i)
      if (driver_of_[i])
        order.emplace_back(-(world[i].x * std::cos(world[i].heading) + world[i].y * std::sin(world[i].heading)), i);
    std::sort(order.begin(), order.end());
    for (const auto& [key, i] : order) {
      {
        PhaseClock::Scope timed(&clock_, PhaseClock::world);
        grid_.query(world[i].x, world[i].y, kFleetTrafficRangeM, near_);
      }
      driver_of_[i]->drive(t, dt_, world, near_, projections_, nullptr);
      world[i].changing_to = driver_of_[i]->changingTo();
    }
  }

  /// After the step: the vehicles that arrived, were teleported or removed,
  /// and the controlled ones' rows; a controlled vehicle at its route's end
  /// is taken off the road as arrived.
  void leaveAndRecord(double t) {
    for (const auto& id : Api::Simulation::getArrivedIDList()) {
      // SUMO's arrival (its arrivalPos may lie before the route's end).
      if (observed_.count(id)) leave(id, Leaving::arrived);
    }
    for (const auto& id : Api::Simulation::getStartingTeleportIDList()) {
      if (!fleet_.count(id)) continue;
      dropped_.push_back({id, t, "teleported by SUMO"});
      Api::Vehicle::remove(id, libsumo::REMOVE_VAPORIZED);
      leave(id, Leaving::removed);
    }
    // Controlled vehicles gone without being reported (removed through
    // another client): dropped, before their rows are read.
    const auto ids = Api::Vehicle::getIDList();
    const std::size_t present =
        std::size_t(std::count_if(ids.begin(), ids.end(), [&](const std::string& id) { return fleet_.count(id); }));
    if (present < fleet_.size()) {
      const control::StringSet on_road(ids.begin(), ids.end());
      std::vector<std::string> gone;
      for (const auto& [id, vehicle] : fleet_)
        if (!on_road.count(id)) gone.push_back(id);
      for (const auto& id : gone) {
        dropped_.push_back({id, t, "removed by SUMO"});
        leave(id, Leaving::removed);
      }
    }
    std::vector<std::string> at_end;
    for (auto& [id, vehicle] : fleet_) {
      vehicle->record(t);
      if (vehicle->arrived(dt_)) at_end.push_back(id);
    }
    for (const auto& id : at_end) {
      Api::Vehicle::remove(id, libsumo::REMOVE_ARRIVED);
      leave(id, Leaving::arrived);
    }
  }

  enum class Leaving { arrived, removed };

  /// A vehicle leaves the road: its figures first, then the traffic figures
  /// forget it (they hold its lane changes; the other way round, vehicles.csv
  /// had 0 for every vehicle that left).
  void leave(const std::string& id, Leaving how) {
    const bool controlled = observed_.at(id).controlled;
    finish(id);
    if (how == Leaving::arrived)
      traffic_->addArrival(id, controlled);
    else
      traffic_->addRemoval(id);
  }

  /// A vehicle leaves the run (or the run ends with it on the road): its figures are final.
  void finish(const std::string& id) {
    const auto known = observed_.find(id);
    if (known == observed_.end()) return;
    control::VehicleFigures f;
    f.id = id;
    f.controlled = known->second.controlled;
    f.distance_m = known->second.comfort.distance();
    f.lane_changes = traffic_ ? traffic_->laneChangesOf(id) : 0;
    if (const auto comfort = known->second.comfort.finish()) {
      f.peak_abs_a_lat = comfort->peak_abs_lateral_acceleration;
      f.peak_avg_abs_j_lat = comfort->peak_average_abs_lateral_jerk;
    }
    if (const auto driven = fleet_.find(id); driven != fleet_.end()) {
      if (std::isfinite(driven->second->minTtc())) f.min_ttc_s = driven->second->minTtc();
      fleet_.erase(driven);
    }
    figures_.push_back(std::move(f));
    observed_.erase(known);
  }

  const Scenario& scenario_;
  const RunOptions& options_;
  control::FleetSelection selection_;
  double dt_ = 0.1;
  std::ofstream plans_;
  VehicleSizes sizes_;
  LatencyHistogram latency_;
  PhaseClock clock_;
  control::SpatialGrid grid_{kFleetTrafficRangeM / 2};
  Continuations<Api> continuations_;
  CorridorCache corridors_;
  std::optional<control::TrafficFigures> traffic_;
  control::StringMap<std::unique_ptr<ControlledVehicle<Api>>> fleet_;
  control::StringMap<Observed> observed_;
  // This step's world: each vehicle's record and driver (none: not observed, SUMO drives it).
  std::vector<Observed*> observed_of_;
  std::vector<ControlledVehicle<Api>*> driver_of_;
  std::vector<std::size_t> near_;
  std::vector<Footprint> footprints_;  // this step's, one a vehicle
  TrafficProjections projections_;
  std::vector<std::string> controlled_order_;
  std::vector<control::VehicleFigures> figures_;
  std::vector<Dropped> dropped_;
  long overlaps_ = 0;
  std::size_t max_present_ = 0, max_controlled_ = 0;
};

}  // namespace

RunResult runFleet(const Scenario& scenario, const RunOptions& options) {
  if (options.gui) {
    RunResult r;
    r.message = "a fleet is not shown live (--gui): run it headless and replay its outputs (`ccpilot replay`)";
    return r;
  }
  return FleetRun<InProcess>(scenario, options).run();
}

}  // namespace ccpilot::sumo
