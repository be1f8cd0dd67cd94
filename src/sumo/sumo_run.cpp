#include "ccpilot/sumo/sumo_run.hpp"

#include <libsumo/libsumo.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "ccpilot/control/comfort_metrics.hpp"
#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/run_analysis.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "controlled_vehicle.hpp"
#include "gui_api.hpp"
#include "route_corridor.hpp"
#include "run_support.hpp"

namespace ccpilot::sumo {

namespace {

// An unknown ego's message names this many of the vehicles SUMO loaded.
constexpr std::size_t kLoadedIdsNamed = 8;

json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": malformed JSON: " + e.what());
  }
}

json lateralJson(const control::LateralComfort& c) {
  return {{"peak_abs_a_lat", c.peak_abs_acceleration}, {"rms_a_lat", c.rms_acceleration},
          {"peak_abs_j_lat", c.peak_abs_jerk},        {"peak_avg_j_lat_0_5s", c.peak_average_abs_jerk},
          {"rms_j_lat", c.rms_jerk}};
}

// Ego-vs-other footprint overlaps in the fcd: collisions SUMO may not see
// (other vehicles see the ego only on its front bumper's lane).
int countFootprintOverlaps(const FcdData& fcd, const std::string& ego, double ego_length, double ego_width,
                           const std::map<std::string, std::pair<double, double>>& sizes) {
  const auto& ego_samples = fcd.vehicle(ego);
  std::map<long, const FcdSample*> ego_at;
  for (const auto& s : ego_samples) ego_at[std::lround(s.t * 1000)] = &s;
  int overlaps = 0;
  for (const auto& [id, samples] : fcd.vehicles) {
    if (id == ego) continue;
    const auto size = sizes.count(id) ? sizes.at(id) : std::make_pair(5.0, 1.8);
    for (const auto& s : samples) {
      const auto it = ego_at.find(std::lround(s.t * 1000));
      if (it == ego_at.end()) continue;
      const FcdSample& e = *it->second;
      if (std::hypot(e.x - s.x, e.y - s.y) > ego_length + size.first + 5.0) continue;
      const auto a = vehicleFootprint({e.x, e.y}, fromSumoAngleDeg(e.angle_deg), ego_length, ego_width);
      const auto b = vehicleFootprint({s.x, s.y}, fromSumoAngleDeg(s.angle_deg), size.first, size.second);
      if (footprintsOverlap(a, b)) ++overlaps;
    }
  }
  return overlaps;
}

// summary.json "commands": what became of each commanded lane change.
json commandsJson(const std::vector<control::CommandOutcome>& outcomes) {
  json list = json::array();
  for (const auto& o : outcomes)
    list.push_back({{"t", o.command.time}, {"to", control::sideName(o.command.direction)},
                    {"status", o.status}, {"why", o.why}, {"decided_t", o.decided_at}});
  return list;
}

}  // namespace

Scenario loadScenario(const fs::path& path) {
  Scenario s;
  if (!fs::exists(path)) throw std::runtime_error("scenario '" + path.string() + "' does not exist");
  json config;
  if (fs::is_directory(path)) {
    s.directory = path;
    if (fs::exists(path / "ccpilot.json")) config = readJson(path / "ccpilot.json");
    if (config.contains("sumocfg")) {
      s.sumocfg = path / config["sumocfg"].get<std::string>();
    } else {
      std::vector<fs::path> found;
      for (const auto& entry : fs::directory_iterator(path))
        if (entry.path().extension() == ".sumocfg") found.push_back(entry.path());
      if (found.size() != 1)
        throw std::runtime_error("scenario directory '" + path.string() + "' must hold exactly one .sumocfg (found " +
                                 std::to_string(found.size()) + ")");
      s.sumocfg = found.front();
    }
  } else {
    if (path.extension() != ".sumocfg") throw std::runtime_error("'" + path.string() + "' is not a .sumocfg file or a scenario directory");
    s.sumocfg = path;
    s.directory = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    if (fs::exists(s.directory / "ccpilot.json")) config = readJson(s.directory / "ccpilot.json");
  }
  if (!fs::exists(s.sumocfg)) throw std::runtime_error("SUMO configuration '" + s.sumocfg.string() + "' does not exist");
  s.name = fs::weakly_canonical(s.directory).filename().string();
  try {
    if (config.contains("ego")) s.ego_id = config["ego"].get<std::string>();
    if (config.contains("end")) s.end_time = config["end"].get<double>();
  } catch (const json::exception& e) {
    throw std::runtime_error("ccpilot.json of '" + s.name + "': " + e.what());
  }
  return s;
}

std::vector<std::string> sumoCommand(const Scenario& scenario, const RunOptions& options, const fs::path& out_dir,
                                     std::optional<double> end_time) {
  std::vector<std::string> args{"sumo", "-c", scenario.sumocfg.string(),
                                "--fcd-output", (out_dir / "fcd.xml").string(),
                                "--fcd-output.attributes", "x,y,angle,speed,pos,lane,posLat,acceleration",
                                "--precision", "6",
                                "--collision-output", (out_dir / "collisions.xml").string(),
                                "--collision.action", "warn",
                                "--seed", std::to_string(options.seed),
                                "--no-step-log", "true", "--no-warnings", "true"};
  if (end_time) args.insert(args.end(), {"--end", fixed(*end_time, 3)});
  if (options.driver == EgoDriver::sumo && options.sumo_lane_change == SumoLaneChange::duration)
    args.insert(args.end(), {"--lanechange.duration", "3"});
  if (options.driver == EgoDriver::sumo && options.sumo_lane_change == SumoLaneChange::sl2015)
    args.insert(args.end(), {"--lateral-resolution", "0.8"});
  args.insert(args.end(), options.extra_sumo_args.begin(), options.extra_sumo_args.end());
  return args;
}

namespace {

// The corridor's lanes, for plots and replay: id, SUMO index, width, median
// offset from the reference and the centreline every 10 m.
json lanesJson(const control::Corridor& corridor) {
  const LaneGrid grid(corridor);
  json lanes = json::array();
  for (std::size_t i = 0; i < corridor.lanes().size(); ++i) {
    const control::CorridorLane& lane = corridor.lanes()[i];
    json points = json::array();
    for (double u = 0; u < lane.centre.length(); u += 10.0) {
      const auto q = lane.centre.at(u);
      points.push_back({q.x, q.y});
    }
    const auto q = lane.centre.at(lane.centre.length());
    points.push_back({q.x, q.y});
    json pieces = json::array();
    for (const auto& piece : lane.pieces) pieces.push_back(piece.id);
    lanes.push_back({{"id", lane.pieces.front().id}, {"index", lane.pieces.front().sumo_index},
                     {"width", lane.pieces.front().width}, {"offset", grid.lanes()[i].offset},
                     {"s_begin", lane.s_begin}, {"s_end", lane.s_end}, {"continues", lane.continues},
                     {"pieces", pieces}, {"centre", points}});
  }
  return lanes;
}

/// What the run's outputs say, from SUMO's own (fcd, collisions), into the
/// summary; series.csv and lanes.json beside them.
void analyseRun(const fs::path& out_dir, const std::string& ego, const control::Corridor& corridor,
                const VehicleSizes& sizes, json& summary) {
  const double length = summary["ego_length_m"].get<double>(), width = summary["ego_width_m"].get<double>();
  // Comfort from what SUMO executed (its fcd), not from the controller's log.
  const FcdData fcd = readFcd(out_dir / "fcd.xml");
  const auto& ego_samples = fcd.vehicle(ego);
  const auto poses = toTimedPoses(ego_samples);
  const std::vector<double> offset = laneGridOffsets(ego_samples, corridor);
  const control::ComfortAnalysis comfort = control::analyzeComfort(poses, {}, offset);
  summary["vehicle_frame"] = lateralJson(comfort.summary.lateral);
  summary["road_frame"] = lateralJson(*comfort.summary.road_lateral);
  summary["peak_a_long"] = comfort.summary.peak_acceleration;
  summary["peak_decel"] = comfort.summary.peak_deceleration;
  summary["peak_abs_j_long"] = comfort.summary.peak_abs_longitudinal_jerk;
  summary["peak_abs_kappa"] = comfort.summary.peak_abs_curvature;
  summary["max_kappa_step"] = comfort.summary.max_curvature_step;
  summary.update(executedManoeuvres(fcd, ego, corridor, comfort.series.road_lateral_jerk, sizes, length, width));
  writeComfortSeries(out_dir / "series.csv", poses, offset, comfort.series);
  summary["collisions"] = countCollisions(out_dir / "collisions.xml");
  summary["footprint_overlaps"] = countFootprintOverlaps(fcd, ego, length, width, sizes);
  std::set<std::string> lanes_used;
  for (const auto& s : ego_samples) lanes_used.insert(s.lane);
  summary["lanes_used"] = lanes_used;
  const RouteLanes route_lanes(corridor);
  std::set<std::string> forbidden, off_route;
  for (const auto& lane : lanes_used) {
    if (lane.empty()) continue;
    const RouteLanes::Kind kind = route_lanes.classify(lane);
    if (kind == RouteLanes::Kind::forbidden) forbidden.insert(lane);
    if (kind == RouteLanes::Kind::off_route) off_route.insert(lane);
  }
  summary["entered_forbidden_lane"] = !forbidden.empty();
  summary["route"]["lanes_off_route"] = off_route;
  summary["route"]["stays_on_route"] = off_route.empty();
  std::ofstream(out_dir / "lanes.json") << lanesJson(corridor).dump() << "\n";
}

template <class Api>
RunResult runWith(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.out_dir = options.out_dir.empty() ? fs::path("out") / scenario.name : options.out_dir;
  const std::string ego = options.ego_id.empty() ? scenario.ego_id : options.ego_id;
  const std::optional<double> requested_end = options.end_time >= 0 ? std::optional(options.end_time) : scenario.end_time;
  const fs::path fcd_file = result.out_dir / "fcd.xml", collision_file = result.out_dir / "collisions.xml";
  json summary{{"scenario", scenario.name}, {"sumocfg", fs::absolute(scenario.sumocfg).string()},
               {"controller", driverName(options.driver, options.sumo_lane_change)}, {"ego", ego},
               {"seed", options.seed}};
  std::shared_ptr<const control::Corridor> corridor;
  std::optional<ControlledVehicle<Api>> driven;
  // The route SUMO drives the ego along, followed through reroutes (for the analysis).
  std::optional<CorridorWindow<Api>> sumo_route;
  std::string sumo_route_id;
  int sumo_reroutes = 0;
  // Commands when SUMO drives the ego (the controller keeps its own).
  std::vector<control::CommandedChange> sumo_commands;
  std::vector<control::CommandOutcome> sumo_outcomes;
  double sim_time = 0.0;
  bool sumo_running = false, arrived = false;
  std::size_t steps = 0;
  VehicleSizes sizes;
  LatencyHistogram latency;
  TrafficProjections projections;
  PhaseClock clock;
  try {
    fs::create_directories(result.out_dir);
    std::ofstream ego_csv(result.out_dir / "ego.csv");
    if (!ego_csv) throw std::runtime_error("cannot write " + (result.out_dir / "ego.csv").string());
    writeEgoHeader(ego_csv);
    // plans.jsonl: one JSON object a control step, the path the step was taken
    // on in the one path representation: {"t", "start": {x, y, theta, kappa},
    // "segments": [[length, kappa, sigma], ...], "manoeuvre"}; replay samples it.
    std::ofstream plans_log(result.out_dir / "plans.jsonl");
    if (!std::getenv("SUMO_HOME")) setenv("SUMO_HOME", "/usr/share/sumo", 0);
    const std::vector<std::string> args = sumoCommand(scenario, options, result.out_dir, requested_end);
    // Live view: sumo-gui in real time, closing when the run ends (replay shows it again).
    std::optional<GuiView> view;
    if (options.gui) view.emplace(/*quit_at_end=*/true);
    try {
      PhaseClock::Scope timed(&clock, PhaseClock::sumo_start);
      Api::Simulation::start(view ? view->command(args) : args);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("SUMO failed to start on ") + scenario.sumocfg.string() + ": " + e.what());
    }
    sumo_running = true;
    const double dt = Api::Simulation::getDeltaT();
    // The .sumocfg's own end unless one was asked for; none at all: until the ego arrives.
    const double end_time = requested_end ? *requested_end
                            : Api::Simulation::getEndTime() >= 0 ? Api::Simulation::getEndTime()
                                                                   : kInf;
    summary["end_time"] = std::isfinite(end_time) ? json(end_time) : json(nullptr);
    summary["step_length_s"] = dt;
    // Wait for the ego to depart. SUMO reads a route file as its departures
    // draw near and getLoadedIDList names a step's new vehicles only: a
    // late ego among many is loaded steps after the start. It is unknown
    // once the run would end (or SUMO expects no vehicle more) without it.
    bool ego_loaded = false;
    std::vector<std::string> loaded;  // the first few, for the message
    std::size_t loaded_count = 0;
    auto note_loaded = [&] {
      for (const auto& id : Api::Simulation::getLoadedIDList()) {
        ego_loaded = ego_loaded || id == ego;
        if (loaded.size() < kLoadedIdsNamed) loaded.push_back(id);
        ++loaded_count;
      }
    };
    auto ego_present = [&] {
      const auto ids = Api::Vehicle::getIDList();
      return std::find(ids.begin(), ids.end(), ego) != ids.end();
    };
    note_loaded();
    while (!ego_present()) {
      const double now = Api::Simulation::getTime();
      if (!ego_loaded && (now >= end_time || Api::Simulation::getMinExpectedNumber() == 0)) {
        std::string known;
        for (const auto& id : loaded) known += (known.empty() ? "" : ", ") + id;
        if (loaded_count > loaded.size()) known += " and " + std::to_string(loaded_count - loaded.size()) + " more";
        throw std::runtime_error("unknown ego id '" + ego + "' (vehicles loaded by t = " + fixed(now, 1) +
                                 " s: " + (known.empty() ? "none" : known) + ")");
      }
      if (now >= end_time)
        throw std::runtime_error("ego '" + ego + "' never departed before t = " + fixed(end_time, 1) + " s");
      Api::Simulation::step();
      note_loaded();
    }
    const std::string vclass = Api::Vehicle::getVehicleClass(ego);
    summary["ego_length_m"] = Api::Vehicle::getLength(ego);
    summary["ego_width_m"] = Api::Vehicle::getWidth(ego);
    const std::vector<std::string> route = Api::Vehicle::getRoute(ego);
    const std::size_t route_index = std::size_t(std::max(Api::Vehicle::getRouteIndex(ego), 0));
    const bool ccpilot_drives = options.driver != EgoDriver::sumo;
    try {
      PhaseClock::Scope timed(&clock, PhaseClock::corridors);
      typename ControlledVehicle<Api>::Logs logs{&ego_csv, &plans_log, 1, &latency};
      logs.clock = &clock;
      if (ccpilot_drives)
        driven.emplace(ego, route, route_index, vclass, options, logs);
      else
        sumo_route.emplace(route, route_index, vclass, kInf), sumo_route_id = Api::Vehicle::getRouteID(ego);
    } catch (const control::CorridorError& e) {
      throw std::runtime_error("the route of '" + ego + "' cannot be followed: " + e.what());
    }
    if (!ccpilot_drives) {
      sumo_commands = options.commands;
      std::stable_sort(sumo_commands.begin(), sumo_commands.end(),
                       [](const auto& a, const auto& b) { return a.time < b.time; });
    }
    {  // ego.csv starts where SUMO's fcd does: at the ego's departure. A state
       // read after a step to time T is the one SUMO's fcd writes at T − dt.
      const auto p = Api::Vehicle::getPosition(ego);
      writeEgoRow(ego_csv, {Api::Simulation::getTime() - dt, p.x, p.y, fromSumoAngleDeg(Api::Vehicle::getAngle(ego)), 0, 0,
                            Api::Vehicle::getSpeed(ego), Api::Vehicle::getAcceleration(ego), 0, 0,
                            Api::Vehicle::getLaneIndex(ego), Api::Vehicle::getLateralLanePosition(ego),
                            ccpilot_drives ? "keep" : "sumo", ccpilot_drives ? "depart" : "sumo", 0, kInf, kInf});
    }
    StepPacer pacer(std::chrono::duration<double>(view ? dt : 0.0));
    double last_progress = 0.0;
    // Read the world, drive, step SUMO, record; until the end or the ego's arrival.
    while (Api::Simulation::getTime() < end_time - 0.5 * dt) {
      sim_time = Api::Simulation::getTime();
      std::optional<PhaseClock::Scope> timed;
      timed.emplace(&clock, PhaseClock::world);
      const std::vector<SeenVehicle> world = readVehicles<Api>(sizes);
      if (driven) {
        std::vector<std::size_t> nearby;
        const auto& q = driven->controller().state();
        for (std::size_t i = 0; i < world.size(); ++i)
          if (std::hypot(world[i].x - q.x, world[i].y - q.y) <= kTrafficRangeM) nearby.push_back(i);
        projections.nextStep(world.size());
        timed.reset();
        driven->drive(sim_time, dt, world, nearby, projections, view ? &*view : nullptr);
      } else if (!sumo_commands.empty() && sim_time >= sumo_commands.front().time) {
        const control::CommandedChange command = sumo_commands.front();
        const std::string edge = Api::Vehicle::getRoadID(ego);
        const int lane = Api::Vehicle::getLaneIndex(ego) + command.direction;
        if (lane >= 0 && lane < Api::Edge::getLaneNumber(edge) &&
            drivableFor<Api>(edge + "_" + std::to_string(lane), vclass)) {
          Api::Vehicle::changeLane(ego, lane, 5.0);
          sumo_outcomes.push_back({command, "done", "", sim_time});
        } else {
          sumo_outcomes.push_back(
              {command, "refused", control::noLaneThatWay(command.direction, Api::Vehicle::getLaneID(ego)), sim_time});
        }
        sumo_commands.erase(sumo_commands.begin());
      }
      if (view) {  // centred on the ego's middle where this step puts it (SUMO moves it when it drives)
        const double length = summary["ego_length_m"].get<double>();
        const auto p = Api::Vehicle::getPosition(ego);
        const Eigen::Vector2d middle =
            driven ? vehicleMiddle({driven->controller().state().x, driven->controller().state().y},
                                   driven->controller().state().theta, length)
                   : vehicleMiddle({p.x, p.y}, fromSumoAngleDeg(Api::Vehicle::getAngle(ego)), length);
        view->followEgo(ego, middle.x(), middle.y(), Api::Vehicle::getLaneID(ego));
      }
      timed.emplace(&clock, PhaseClock::sumo_step);
      Api::Simulation::step();
      timed.reset();
      ++steps;
      pacer.wait();  // a live view's real time: no phase of the run's
      timed.emplace(&clock, PhaseClock::bookkeeping);
      const auto teleported = Api::Simulation::getStartingTeleportIDList();
      if (std::find(teleported.begin(), teleported.end(), ego) != teleported.end())
        throw std::runtime_error("SUMO teleported the ego '" + ego + "' at t = " + fixed(sim_time, 1) + " s");
      if (!ego_present()) {
        // SUMO removed it: at its route's end when SUMO drives it, else early.
        if (driven && !driven->arrived(dt))
          throw std::runtime_error("SUMO removed the ego '" + ego + "' at t = " + fixed(sim_time, 1) +
                                   " s before the end of its route");
        arrived = true;
        summary["note"] = "ego arrived at the end of its route at t = " + fixed(sim_time, 1) + " s";
        break;
      }
      const double now = Api::Simulation::getTime();
      if (driven) {
        driven->record(sim_time);
      } else {
        if (followReroute(ego, sumo_route_id, *sumo_route)) ++sumo_reroutes;
        const auto p = Api::Vehicle::getPosition(ego);
        writeEgoRow(ego_csv, {sim_time, p.x, p.y, fromSumoAngleDeg(Api::Vehicle::getAngle(ego)), 0, 0,
                              Api::Vehicle::getSpeed(ego), Api::Vehicle::getAcceleration(ego), 0, 0,
                              Api::Vehicle::getLaneIndex(ego), Api::Vehicle::getLateralLanePosition(ego), "sumo",
                              "sumo", 0, 0, 0});
      }
      // ccpilot drives to the route's end: there the run is over, as when SUMO
      // removes a vehicle it drives there.
      if (driven && driven->arrived(dt)) {
        arrived = true;
        summary["note"] = "ego arrived at the end of its route at t = " + fixed(now, 1) + " s";
        break;
      }
      if (options.progress) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        if (wall - last_progress > 1.0) {
          last_progress = wall;
          std::cerr << "\r  t = " << fixed(now, 1) << (std::isfinite(end_time) ? " / " + fixed(end_time, 1) : "")
                    << " s, real-time factor " << fixed(now / wall, 1) << std::flush;
        }
      }
    }
    if (options.progress && last_progress > 0) std::cerr << "\n";
    // The analysis reads the whole route as driven in one corridor: the one
    // the controller drove on where it spanned it, else built now.
    const CorridorWindow<Api>& window = driven ? driven->corridorWindow() : *sumo_route;
    PhaseClock::Scope timed(&clock, PhaseClock::analysis);
    corridor = window.coversWholeRoute() ? window.corridor()
                                         : std::make_shared<const control::Corridor>(
                                               routeEdges<Api>(window.route(), window.start(), vclass));
    summary["route"] = {{"edges", window.route().size()}, {"corridor_builds", window.builds()},
                        {"reroutes", driven ? driven->reroutes() : sumo_reroutes}};
    summary["route"]["corridor_length_m"] = corridor->length();
    summary["route"]["corridor_lanes"] = corridor->lanes().size();
    Api::Simulation::close();
    sumo_running = false;
    ego_csv.close();
    plans_log.close();
    analyseRun(result.out_dir, ego, *corridor, sizes, summary);
    result.ok = true;
    result.message = summary.value("note", std::string("completed"));
  } catch (const std::exception& e) {
    result.ok = false;
    result.message = e.what();
    if (sumo_running) closeAfterFailure<Api>();
  }
  summary["route_completed"] = arrived;
  std::vector<control::CommandOutcome> outcomes = sumo_outcomes;
  if (driven) {
    control::HighwayController& c = driven->controller();
    c.expirePendingCommands(sim_time);
    outcomes = c.commandOutcomes();
    summary["lane_changes_started"] = c.counts().lane_changes_started;
    summary["lane_changes_completed"] = c.counts().lane_changes_completed;
    summary["lane_changes_aborted"] = c.counts().lane_changes_aborted;
    summary["overtakes_completed"] = c.counts().overtakes_completed;
    json mandatory = json::array();
    for (const auto& m : c.mandatoryChanges())
      mandatory.push_back({{"t", m.t}, {"from_lane", m.from_lane}, {"lane_left_m", m.lane_left_m}});
    summary["mandatory_changes"] = mandatory;
    // What the controller saw each step (vehicles in its path, in its road
    // coordinates); "fcd" holds the same figures from what SUMO executed.
    summary["controller_view"] = {
        {"min_gap_m", std::isfinite(driven->minGap()) ? json(driven->minGap()) : json(nullptr)},
        {"min_ttc_s", std::isfinite(driven->minTtc()) ? json(driven->minTtc()) : json(nullptr)}};
    summary["controller_us_per_step_median"] = latency.median();
    // Where SUMO mapped the ego after each move, if ever off its route.
    summary["route"]["off_route_steps"] = driven->offRouteSteps();
    summary["route"]["lanes_off_route_after_move"] = driven->lanesOffRoute();
    if (driven->offRouteSteps() > 0) summary["route"]["stays_on_route"] = false;
  } else {
    for (const auto& c : sumo_commands) outcomes.push_back({c, "timed_out", "the run ended before the command's time", sim_time});
  }
  summary["commands"] = commandsJson(outcomes);
  summary["wall_time_breakdown_s"] = clock.toJson();
  for (const auto& o : outcomes)
    if (o.status != "done")
      std::cerr << "ccpilot run: warning: lane change to the " << control::sideName(o.command.direction)
                << " commanded at t = " << fixed(o.command.time, 1) << " s "
                << (o.status == "refused" ? "refused" : "timed out") << " at t = " << fixed(o.decided_at, 1)
                << " s: " << o.why << "\n";
  return finishRun(std::move(result), std::move(summary), steps, sim_time, wall_start);
}

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  if (options.fleet()) return runFleet(scenario, options);
  return options.gui ? runWith<Gui>(scenario, options) : runWith<InProcess>(scenario, options);
}

}  // namespace ccpilot::sumo
