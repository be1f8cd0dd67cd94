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
#include <set>
#include <sstream>

#include "ccpilot/control/comfort_metrics.hpp"
#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/run_analysis.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "gui_api.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Within this of its road's end [m] the ego driven by ccpilot has reached it
// (lane centres are clamped there, so it would otherwise stand still).
constexpr double kRoadEndMarginM = 0.5;

// The run loop is a template over the SUMO API: libsumo in-process, or Gui
// (gui_api.hpp), the same calls through libtraci to a sumo-gui window.
struct InProcess {
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using Lane = libsumo::Lane;
  using Edge = libsumo::Edge;
};

json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(file.string() + ": malformed JSON: " + e.what());
  }
}

template <class Api>
bool drivableFor(const std::string& lane, const std::string& vclass) {
  const auto disallowed = Api::Lane::getDisallowed(lane);
  if (std::find(disallowed.begin(), disallowed.end(), vclass) != disallowed.end()) return false;
  const auto allowed = Api::Lane::getAllowed(lane);
  return allowed.empty() || std::find(allowed.begin(), allowed.end(), vclass) != allowed.end();
}

// The drivable lanes of `edge` for the ego's class, right to left, with smooth centrelines.
template <class Api>
control::RoadModel buildRoad(const std::string& edge, const std::string& vclass) {
  control::RoadModel road;
  const int count = Api::Edge::getLaneNumber(edge);
  for (int i = 0; i < count; ++i) {
    const std::string id = edge + "_" + std::to_string(i);
    if (!drivableFor<Api>(id, vclass)) continue;
    // Knots about every 5 m, so the spline follows long straight segments closely.
    std::vector<Eigen::Vector2d> points;
    for (const auto& p : Api::Lane::getShape(id).value) {
      const Eigen::Vector2d next(p.x, p.y);
      if (!points.empty()) {
        const Eigen::Vector2d last = points.back();
        // floor, not ceil: a vertex spacing just over 5 m (an arc) is left alone,
        // else chord midpoints between arc points make the spline zig-zag.
        const int pieces = std::max(1, int(std::floor((next - last).norm() / 5.0)));
        for (int k = 1; k < pieces; ++k) points.push_back(last + (next - last) * (double(k) / pieces));
      }
      points.push_back(next);
    }
    road.lanes.push_back({id, i, Api::Lane::getWidth(id), Api::Lane::getMaxSpeed(id),
                          control::SmoothCurve(points), 0.0});
  }
  if (road.lanes.empty()) throw std::runtime_error("edge '" + edge + "' has no lane the ego's class '" + vclass + "' may use");
  for (auto& lane : road.lanes) {
    const auto mid = lane.centre.at(0.5 * lane.centre.length());
    lane.offset = road.reference().project({mid.x, mid.y}).lateral;
  }
  return road;
}

struct EgoRow {
  double t, x, y, theta, kappa, sigma, v, a_long, a_lat, j_lat;
  int lane;
  double lateral_offset;
  std::string manoeuvre, planner_status;
  double plan_time_us, min_gap, min_ttc;
};

void writeEgoHeader(std::ostream& out) {
  out << "t,x,y,theta,kappa,sigma,v,a_long,a_lat,j_lat,lane,lateral_offset,manoeuvre,planner_status,"
         "plan_time_us,min_gap,min_ttc\n";
}

void writeEgoRow(std::ostream& out, const EgoRow& r) {
  out << std::setprecision(10) << r.t << ',' << r.x << ',' << r.y << ',' << r.theta << ',' << r.kappa
      << ',' << r.sigma << ',' << r.v << ',' << r.a_long << ',' << r.a_lat << ',' << r.j_lat << ','
      << r.lane << ',' << r.lateral_offset << ',' << r.manoeuvre << ',' << r.planner_status << ','
      << r.plan_time_us << ',' << r.min_gap << ',' << r.min_ttc << '\n';
}

// One plans.jsonl line, {"manoeuvre", "segments": [[length, kappa, sigma]…],
// "start": {kappa, theta, x, y}, "t"}, with keys in the order nlohmann::json
// writes them and numbers in shortest round-trip form: written directly, as
// it runs every step (building the json objects cost 3 µs a line).
void writePlanLine(std::ostream& out, double t, const geometry::Path& plan, const std::string& manoeuvre) {
  char buffer[32];
  auto number = [&](double value) {
    if (!std::isfinite(value)) {
      out << "null";
      return;
    }
    out.write(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr - buffer);
  };
  out << "{\"manoeuvre\":" << json(manoeuvre).dump() << ",\"segments\":[";
  const char* separator = "";
  for (const geometry::Segment& seg : plan.segments()) {
    out << separator << '[';
    number(seg.length);
    out << ',';
    number(seg.kappa);
    out << ',';
    number(seg.sigma);
    out << ']';
    separator = ",";
  }
  const geometry::Configuration& p0 = plan.start();
  out << "],\"start\":{\"kappa\":";
  number(p0.kappa);
  out << ",\"theta\":";
  number(p0.theta);
  out << ",\"x\":";
  number(p0.x);
  out << ",\"y\":";
  number(p0.y);
  out << "},\"t\":";
  number(t);
  out << "}\n";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

json lateralJson(const control::LateralComfort& c) {
  return {{"peak_abs_a_lat", c.peak_abs_acceleration}, {"rms_a_lat", c.rms_acceleration},
          {"peak_abs_j_lat", c.peak_abs_jerk},        {"peak_avg_j_lat_0_5s", c.peak_average_abs_jerk},
          {"rms_j_lat", c.rms_jerk}};
}

int countCollisions(const fs::path& file) {
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) return 0;  // SUMO writes nothing when there were none
  int n = 0;
  for ([[maybe_unused]] auto c : doc.child("collisions").children("collision")) ++n;
  return n;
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

std::string driverName(EgoDriver d, SumoLaneChange lc) {
  switch (d) {
    case EgoDriver::dcc: return "dcc";
    case EgoDriver::pure_pursuit: return "pp";
    case EgoDriver::sumo:
      return lc == SumoLaneChange::instant ? "sumo-instant" : lc == SumoLaneChange::duration ? "sumo-duration" : "sumo-sl2015";
  }
  return "?";
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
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

namespace {

template <class Api>
RunResult runWith(const Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.out_dir = options.out_dir.empty() ? fs::path("out") / scenario.name : options.out_dir;
  const std::string ego = options.ego_id.empty() ? scenario.ego_id : options.ego_id;
  const double end_time = options.end_time >= 0 ? options.end_time : scenario.end_time;
  const fs::path fcd_file = result.out_dir / "fcd.xml", collision_file = result.out_dir / "collisions.xml";
  json summary{{"scenario", scenario.name}, {"sumocfg", fs::absolute(scenario.sumocfg).string()},
               {"controller", driverName(options.driver, options.sumo_lane_change)}, {"ego", ego},
               {"end_time", end_time}, {"seed", options.seed}};
  std::vector<double> controller_us;
  std::optional<control::HighwayController> controller;
  double sim_time = 0.0, min_gap = kInf, min_ttc = kInf;
  bool sumo_running = false;
  std::size_t steps = 0;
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
    std::vector<std::string> args{"sumo", "-c", scenario.sumocfg.string(),
                                  "--fcd-output", fcd_file.string(),
                                  "--fcd-output.attributes", "x,y,angle,speed,pos,lane,posLat,acceleration",
                                  "--precision", "6",
                                  "--collision-output", collision_file.string(),
                                  "--collision.action", "warn",
                                  "--seed", std::to_string(options.seed),
                                  "--end", fixed(end_time, 3),
                                  "--no-step-log", "true", "--no-warnings", "true"};
    if (options.driver == EgoDriver::sumo && options.sumo_lane_change == SumoLaneChange::duration)
      args.insert(args.end(), {"--lanechange.duration", "3"});
    if (options.driver == EgoDriver::sumo && options.sumo_lane_change == SumoLaneChange::sl2015)
      args.insert(args.end(), {"--lateral-resolution", "0.8"});
    // Live view: sumo-gui in real time, closing when the run ends (replay shows it again).
    std::optional<GuiView> view;
    if (options.gui) view.emplace(/*quit_at_end=*/true);
    try {
      Api::Simulation::start(view ? view->command(args) : args);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("SUMO failed to start on ") + scenario.sumocfg.string() + ": " + e.what());
    }
    sumo_running = true;
    const double dt = Api::Simulation::getDeltaT();
    // Wait for the ego to depart.
    const auto loaded = Api::Simulation::getLoadedIDList();
    if (std::find(loaded.begin(), loaded.end(), ego) == loaded.end()) {
      std::string known;
      for (const auto& id : loaded) known += (known.empty() ? "" : ", ") + id;
      throw std::runtime_error("unknown ego id '" + ego + "' (vehicles loaded at start: " + known + ")");
    }
    auto ego_present = [&] {
      const auto ids = Api::Vehicle::getIDList();
      return std::find(ids.begin(), ids.end(), ego) != ids.end();
    };
    while (!ego_present()) {
      if (Api::Simulation::getTime() >= end_time)
        throw std::runtime_error("ego '" + ego + "' never departed before t = " + fixed(end_time, 1) + " s");
      Api::Simulation::step();
    }
    const std::string vclass = Api::Vehicle::getVehicleClass(ego);
    control::HighwayParams params = options.params;
    params.ego_length = Api::Vehicle::getLength(ego);
    params.ego_width = Api::Vehicle::getWidth(ego);
    params.max_speed = Api::Vehicle::getMaxSpeed(ego);
    const control::RoadModel road = buildRoad<Api>(Api::Vehicle::getRoadID(ego), vclass);
    if (options.driver != EgoDriver::sumo && road.lanes.size() < 2)
      throw std::runtime_error("edge '" + Api::Vehicle::getRoadID(ego) + "' has no drivable neighbour lane for the ego");
    summary["ego_length_m"] = params.ego_length;
    summary["ego_width_m"] = params.ego_width;
    std::map<std::string, std::pair<double, double>> sizes;  // id → length, width
    const bool ccpilot_drives = options.driver != EgoDriver::sumo;
    if (ccpilot_drives) {
      params.lateral = options.driver == EgoDriver::dcc ? control::LateralController::dcc
                                                         : control::LateralController::pure_pursuit;
      controller.emplace(road, params, options.commands);
      const auto p = Api::Vehicle::getPosition(ego);
      controller->reset({p.x, p.y, fromSumoAngleDeg(Api::Vehicle::getAngle(ego)), 0.0},
                        Api::Vehicle::getSpeed(ego));
      Api::Vehicle::setLaneChangeMode(ego, 0);
      Api::Vehicle::setSpeedMode(ego, 0);
    }
    StepPacer pacer(std::chrono::duration<double>(view ? dt : 0.0));
    std::vector<control::CommandedChange> sumo_commands = options.commands;
    double last_progress = 0.0;
    // Where the ego was last seen, whoever drives it: leaving the network there
    // is "reached the end of its road" or "left early".
    const auto departure = Api::Vehicle::getPosition(ego);
    Eigen::Vector2d last_ego_xy(departure.x, departure.y);
    const auto note_road_end = [&](double t) {
      summary["note"] = "ego reached the end of its road at t = " + fixed(t, 1) + " s";
    };
    while (Api::Simulation::getTime() < end_time - 0.5 * dt) {
      sim_time = Api::Simulation::getTime();
      std::vector<control::TrafficVehicle> traffic;
      for (const auto& id : Api::Vehicle::getIDList()) {
        if (id == ego) continue;
        if (!sizes.count(id)) sizes[id] = {Api::Vehicle::getLength(id), Api::Vehicle::getWidth(id)};
        const auto p = Api::Vehicle::getPosition(id);
        const auto proj = road.reference().project({p.x, p.y});
        traffic.push_back({id, proj.s, proj.lateral, Api::Vehicle::getSpeed(id), sizes[id].first, sizes[id].second});
      }
      EgoRow row{};
      if (ccpilot_drives) {
        const control::ControlStep step = controller->step(sim_time, dt, traffic);
        controller_us.push_back(step.plan_time_us);
        Api::Vehicle::moveToXY(ego, "", -1, step.q.x, step.q.y, toSumoAngleDeg(step.q.theta), kMoveToXYKeepExactPose);
        if (view) view->showPlan(step.plan, step.manoeuvre);
        const double v = step.speed;
        row = {sim_time + dt, step.q.x, step.q.y, step.q.theta, step.q.kappa, step.sigma, v, step.acceleration,
               v * v * step.q.kappa, v * v * v * step.sigma + 2.0 * v * step.acceleration * step.q.kappa,
               step.lane, step.lateral_offset, step.manoeuvre, step.planner_status, step.plan_time_us,
               step.min_gap, step.min_ttc};
        writePlanLine(plans_log, sim_time, step.plan, step.manoeuvre);
        min_gap = std::min(min_gap, step.min_gap);
        min_ttc = std::min(min_ttc, step.min_ttc);
      } else if (!sumo_commands.empty() && sim_time >= sumo_commands.front().time) {
        const int lane = Api::Vehicle::getLaneIndex(ego) + sumo_commands.front().direction;
        Api::Vehicle::changeLane(ego, lane, 5.0);
        sumo_commands.erase(sumo_commands.begin());
      }
      if (view) {  // centred on the ego's middle where this step puts it (SUMO moves it when it drives)
        const auto p = Api::Vehicle::getPosition(ego);
        const Eigen::Vector2d middle =
            ccpilot_drives ? vehicleMiddle({row.x, row.y}, row.theta, params.ego_length)
                           : vehicleMiddle({p.x, p.y}, fromSumoAngleDeg(Api::Vehicle::getAngle(ego)), params.ego_length);
        view->followEgo(ego, middle.x(), middle.y(), Api::Vehicle::getLaneID(ego));
      }
      Api::Simulation::step();
      ++steps;
      pacer.wait();
      if (!ego_present()) {
        const auto proj = road.reference().project(last_ego_xy);
        if (proj.s < road.reference().length() - 50.0)
          throw std::runtime_error("ego '" + ego + "' left the simulation early at t = " + fixed(sim_time, 1) + " s");
        note_road_end(sim_time);
        break;
      }
      if (!ccpilot_drives) {
        const auto p = Api::Vehicle::getPosition(ego);
        row = {Api::Simulation::getTime(), p.x, p.y, fromSumoAngleDeg(Api::Vehicle::getAngle(ego)), 0, 0,
               Api::Vehicle::getSpeed(ego), Api::Vehicle::getAcceleration(ego), 0, 0,
               Api::Vehicle::getLaneIndex(ego), Api::Vehicle::getLateralLanePosition(ego), "sumo", "sumo", 0, 0, 0};
      }
      writeEgoRow(ego_csv, row);
      last_ego_xy = {row.x, row.y};
      // ccpilot drives only on the ego's road: at its end the run is over, as
      // when SUMO removes a vehicle it drives there.
      if (ccpilot_drives && road.reference().project(last_ego_xy).s >= road.reference().length() - kRoadEndMarginM) {
        note_road_end(row.t);
        break;
      }
      if (options.progress) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        if (wall - last_progress > 1.0) {
          last_progress = wall;
          std::cerr << "\r  t = " << fixed(Api::Simulation::getTime(), 1) << " / " << fixed(end_time, 1)
                    << " s, real-time factor " << fixed(Api::Simulation::getTime() / wall, 1) << std::flush;
        }
      }
    }
    if (options.progress && last_progress > 0) std::cerr << "\n";
    Api::Simulation::close();
    sumo_running = false;
    ego_csv.close();
    // Comfort from what SUMO executed (its fcd), not from the controller's log.
    const FcdData fcd = readFcd(fcd_file);
    const auto& ego_samples = fcd.vehicle(ego);
    const auto poses = toTimedPoses(ego_samples);
    std::vector<double> offset;
    for (const auto& p : poses) offset.push_back(road.reference().project({p.x, p.y}).lateral);
    const control::ComfortAnalysis comfort = control::analyzeComfort(poses, {}, offset);
    summary["vehicle_frame"] = lateralJson(comfort.summary.lateral);
    summary["road_frame"] = lateralJson(*comfort.summary.road_lateral);
    summary["peak_a_long"] = comfort.summary.peak_acceleration;
    summary["peak_decel"] = comfort.summary.peak_deceleration;
    summary["peak_abs_j_long"] = comfort.summary.peak_abs_longitudinal_jerk;
    summary["peak_abs_kappa"] = comfort.summary.peak_abs_curvature;
    summary["max_kappa_step"] = comfort.summary.max_curvature_step;
    summary.update(executedManoeuvres(fcd, ego, road, comfort.series.road_lateral_jerk, sizes, params.ego_length,
                                      params.ego_width));
    writeComfortSeries(result.out_dir / "series.csv", poses, offset, comfort.series);
    summary["collisions"] = countCollisions(collision_file);
    summary["footprint_overlaps"] = countFootprintOverlaps(fcd, ego, params.ego_length, params.ego_width, sizes);
    std::set<std::string> lanes_used;
    for (const auto& s : ego_samples) lanes_used.insert(s.lane);
    summary["lanes_used"] = lanes_used;
    bool forbidden = false;  // SUMO maps the ego onto lanes its class may use only, if at all
    for (const auto& lane : lanes_used)
      forbidden |= !lane.empty() && std::none_of(road.lanes.begin(), road.lanes.end(),
                                                 [&](const control::LaneModel& l) { return l.id == lane; });
    summary["entered_forbidden_lane"] = forbidden;
    // The road's drivable lanes, for plots and replay.
    json lanes = json::array();
    for (const auto& lane : road.lanes) {
      json points = json::array();
      for (double s = 0; s < lane.centre.length(); s += 10.0) {
        const auto q = lane.centre.at(s);
        points.push_back({q.x, q.y});
      }
      const auto q = lane.centre.at(lane.centre.length());
      points.push_back({q.x, q.y});
      lanes.push_back({{"id", lane.id}, {"index", lane.sumo_index}, {"width", lane.width}, {"offset", lane.offset}, {"centre", points}});
    }
    std::ofstream(result.out_dir / "lanes.json") << lanes.dump() << "\n";
    result.ok = true;
    result.message = summary.value("note", std::string("completed"));
  } catch (const std::exception& e) {
    result.ok = false;
    result.message = e.what();
    if (sumo_running) {
      try {
        Api::Simulation::close();
      } catch (...) {
      }
    }
  }
  if (controller) {
    const auto& c = controller->counts();
    summary["lane_changes_started"] = c.lane_changes_started;
    summary["lane_changes_completed"] = c.lane_changes_completed;
    summary["lane_changes_aborted"] = c.lane_changes_aborted;
    summary["overtakes_completed"] = c.overtakes_completed;
  }
  summary["min_gap_m"] = std::isfinite(min_gap) ? json(min_gap) : json(nullptr);
  summary["min_ttc_s"] = std::isfinite(min_ttc) ? json(min_ttc) : json(nullptr);
  summary["steps"] = steps;
  summary["controller_us_per_step_median"] = median(controller_us);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary["wall_time_s"] = wall;
  summary["real_time_factor"] = wall > 0 ? sim_time / wall : 0.0;
  summary["status"] = result.ok ? "ok" : "error";
  summary["message"] = result.message;
  result.summary = summary;
  try {
    std::ofstream(result.out_dir / "summary.json") << summary.dump(2) << "\n";
  } catch (...) {
  }
  return result;
}

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  return options.gui ? runWith<Gui>(scenario, options) : runWith<InProcess>(scenario, options);
}

}  // namespace ccpilot::sumo
