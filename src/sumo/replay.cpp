#include "ccpilot/sumo/replay.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unistd.h>

#include "ccpilot/geometry/path.hpp"
#include "ccpilot/sumo/fcd_reader.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "gui_api.hpp"
#include "video.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A recorded pose this far outside the network's boundary means the run used
// another network (vehicles may leave the road a little, never by 50 m).
constexpr double kOffNetworkMargin = 50.0;  // [m]
constexpr double kTimeKeysPerSecond = 1000.0;  // SUMO's time resolution: 1 ms

long timeKey(double t) { return std::lround(t * kTimeKeysPerSecond); }

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

pugi::xml_document loadXml(const fs::path& file, const std::string& what) {
  pugi::xml_document doc;
  if (!fs::exists(file)) throw ReplayInputError(what + " '" + file.string() + "' does not exist");
  const auto parsed = doc.load_file(file.c_str());
  if (!parsed) throw ReplayInputError(what + " '" + file.string() + "' is not valid XML: " + parsed.description());
  return doc;
}

/// The files named by a sumocfg option (<input><net-file value="a,b"/>), relative to the cfg.
std::vector<fs::path> configFiles(const pugi::xml_document& cfg, const char* option, const fs::path& cfg_dir) {
  std::vector<fs::path> files;
  std::stringstream list(cfg.child("configuration").child("input").child(option).attribute("value").as_string());
  for (std::string name; std::getline(list, name, ',');) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (!name.empty()) files.push_back(fs::path(name).is_absolute() ? fs::path(name) : cfg_dir / name);
  }
  return files;
}

struct Network {
  fs::path file;
  std::map<std::string, std::string> edge_of_lane;
  std::string first_edge;  ///< a non-internal edge, for vehicles first seen off road
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;  ///< convBoundary
};

Network readNetwork(const fs::path& file) {
  const auto doc = loadXml(file, "network");
  Network net;
  net.file = file;
  const auto root = doc.child("net");
  if (!root) throw ReplayInputError("network '" + file.string() + "' has no <net> root");
  const std::string boundary = root.child("location").attribute("convBoundary").as_string();
  if (std::sscanf(boundary.c_str(), "%lf,%lf,%lf,%lf", &net.xmin, &net.ymin, &net.xmax, &net.ymax) != 4)
    throw ReplayInputError("network '" + file.string() + "': <location convBoundary> missing or malformed");
  for (const auto edge : root.children("edge")) {
    const std::string id = edge.attribute("id").as_string();
    const bool internal = std::string(edge.attribute("function").as_string()) == "internal";
    if (net.first_edge.empty() && !internal) net.first_edge = id;
    for (const auto lane : edge.children("lane")) net.edge_of_lane[lane.attribute("id").as_string()] = id;
  }
  if (net.first_edge.empty()) throw ReplayInputError("network '" + file.string() + "' has no edge");
  return net;
}

/// The vehicle types of the run's route files (written to an additional file
/// for sumo-gui, which gets no routes) and which vehicle has which type.
class VehicleTypes {
 public:
  explicit VehicleTypes(const std::vector<fs::path>& route_files) {
    auto root = types_.append_child("additional");
    for (const auto& file : route_files) {
      const auto doc = loadXml(file, "route file");
      for (const auto node : doc.child("routes").children()) {
        const std::string tag = node.name();
        if (tag == "vType" || tag == "vTypeDistribution") root.append_copy(node);
        const char* type = node.attribute("type").as_string(nullptr);
        if (!type) continue;
        if (tag == "vehicle" || tag == "trip") of_vehicle_[node.attribute("id").as_string()] = type;
        if (tag == "flow") of_flow_[node.attribute("id").as_string()] = type;
      }
    }
  }

  bool empty() const { return !types_.child("additional").first_child(); }
  void write(const fs::path& file) const {
    if (!types_.save_file(file.c_str())) throw std::runtime_error("cannot write " + file.string());
  }
  /// The type of vehicle `id` ("<flow>.<n>" for flow vehicles), or SUMO's default.
  std::string of(const std::string& id) const {
    if (const auto it = of_vehicle_.find(id); it != of_vehicle_.end()) return it->second;
    if (const auto dot = id.rfind('.'); dot != std::string::npos)
      if (const auto it = of_flow_.find(id.substr(0, dot)); it != of_flow_.end()) return it->second;
    return "DEFAULT_VEHTYPE";
  }

 private:
  pugi::xml_document types_;
  std::map<std::string, std::string> of_vehicle_, of_flow_;
};

struct PlannedStep {
  geometry::Path path;
  std::string manoeuvre;
};

/// One vehicle's plans.jsonl lines by time key.
using PlanHistory = std::map<long, PlannedStep>;

// A fleet run writes a vehicle's plan at most once a second (and when a
// manoeuvre starts): its latest line is current for this long.
constexpr long kPlanLifetimeKeys = 1000;  // 1.0 s

/// The line of `history` current at time `key`: the latest at or before it,
/// at most kPlanLifetimeKeys old; null if there is none or its path is empty.
const PlanHistory::value_type* currentPlan(const PlanHistory& history, long key) {
  auto after = history.upper_bound(key);
  if (after == history.begin()) return nullptr;
  const auto& latest = *std::prev(after);
  return key - latest.first <= kPlanLifetimeKeys && !latest.second.path.empty() ? &latest : nullptr;
}

/// The plans by vehicle ("id"; a line without one is `ego`'s, as in single-ego runs).
std::map<std::string, PlanHistory> readPlans(const fs::path& file, const std::string& ego) {
  std::map<std::string, PlanHistory> plans;
  std::ifstream in(file);
  if (!in) return plans;  // a run driven by SUMO itself plans nothing
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty()) continue;
    try {
      const json j = json::parse(line);
      const std::string vehicle = j.contains("id") ? j.at("id").get<std::string>() : ego;
      if (vehicle.empty())
        throw ReplayInputError(file.string() + ":" + std::to_string(line_number) +
                               ": a line without \"id\", and summary.json names no \"ego\" it could belong to");
      const auto& start = j.at("start");
      std::vector<geometry::Segment> segments;
      for (const auto& s : j.at("segments")) segments.push_back({s.at(0), s.at(1), s.at(2)});
      plans[vehicle][timeKey(j.at("t"))] = {
          geometry::Path({start.at("x"), start.at("y"), start.at("theta"), start.at("kappa")}, std::move(segments)),
          j.at("manoeuvre")};
    } catch (const json::exception& e) {
      throw ReplayInputError(file.string() + ":" + std::to_string(line_number) + ": " + e.what());
    }
  }
  return plans;
}

/// Everything replay takes from OUTDIR, checked.
struct Recording {
  fs::path sumocfg;
  std::string ego;  ///< summary.json's "ego"; empty if it names none
  /// The vehicles ccpilot drove, in fleet order: summary.json's "fleet":
  /// {"controlled"}, or the ego in a single-ego run.
  std::vector<std::string> controlled;
  double ego_length = 0.0;  ///< [m]; 0 if the summary lacks it (the view then centres the front bumper)
  Network net;
  std::vector<fs::path> route_files;
  FcdData fcd;
  std::map<std::string, PlanHistory> plans;
};

Recording readRecording(const fs::path& out_dir) {
  if (!fs::is_directory(out_dir)) throw ReplayInputError("'" + out_dir.string() + "' is not a directory");
  Recording r;
  const fs::path summary_file = out_dir / "summary.json";
  json summary;
  try {
    std::ifstream in(summary_file);
    if (!in) throw ReplayInputError("'" + out_dir.string() + "' has no summary.json: is it a `ccpilot run` output?");
    summary = json::parse(in);
    r.sumocfg = summary.at("sumocfg").get<std::string>();
    const auto fleet = summary.find("fleet");
    // A single-ego run names its ego; a fleet run may not.
    if (fleet == summary.end() || (summary.contains("ego") && !summary["ego"].is_null()))
      r.ego = summary.at("ego").get<std::string>();
    r.controlled = fleet != summary.end() ? fleet->at("controlled").get<std::vector<std::string>>()
                                          : std::vector<std::string>{r.ego};
    r.ego_length = summary.value("ego_length_m", 0.0);
  } catch (const json::exception& e) {
    throw ReplayInputError(summary_file.string() + ": " + e.what());
  }
  const auto cfg = loadXml(r.sumocfg, "SUMO configuration (summary.json \"sumocfg\")");
  const auto nets = configFiles(cfg, "net-file", r.sumocfg.parent_path());
  if (nets.size() != 1)
    throw ReplayInputError(r.sumocfg.string() + " must name one net-file, names " + std::to_string(nets.size()));
  r.net = readNetwork(nets.front());
  r.route_files = configFiles(cfg, "route-files", r.sumocfg.parent_path());
  const fs::path fcd_file = out_dir / "fcd.xml";
  if (!fs::exists(fcd_file)) throw ReplayInputError("'" + out_dir.string() + "' has no fcd.xml");
  try {
    r.fcd = readFcd(fcd_file);
  } catch (const std::runtime_error& e) {
    throw ReplayInputError(e.what());
  }
  if (r.fcd.vehicles.empty()) throw ReplayInputError(fcd_file.string() + " records no vehicle");
  for (const auto& [id, samples] : r.fcd.vehicles)
    for (const auto& s : samples) {
      const bool lane_known = s.lane.empty() || r.net.edge_of_lane.count(s.lane);
      const bool inside = s.x > r.net.xmin - kOffNetworkMargin && s.x < r.net.xmax + kOffNetworkMargin &&
                          s.y > r.net.ymin - kOffNetworkMargin && s.y < r.net.ymax + kOffNetworkMargin;
      if (!lane_known || !inside)
        throw ReplayInputError("fcd.xml: vehicle '" + id + "' at t = " + fixed(s.t, 2) + " s is " +
                               (lane_known ? "at (" + fixed(s.x, 1) + ", " + fixed(s.y, 1) + "), outside"
                                           : "on lane '" + s.lane + "', which is not in") +
                               " the network " + r.net.file.string() + ": the run used another network");
    }
  r.plans = readPlans(out_dir / "plans.jsonl", r.ego);
  return r;
}

using Frame = std::vector<std::pair<std::string, const FcdSample*>>;

/// The recorded vehicles in sumo-gui: added when they first appear in the fcd,
/// moved to their pose every step, removed when they are gone.
class ReplayedTraffic {
 public:
  ReplayedTraffic(const Network& net, const VehicleTypes& types) : net_(net), types_(types) {}

  /// Before the step: the vehicles of `frame`, at their recorded poses. Returns those added.
  std::vector<std::string> place(const Frame& frame) {
    std::set<std::string> present;
    for (const auto& entry : frame) present.insert(entry.first);
    for (auto it = shown_.begin(); it != shown_.end();) {
      if (present.count(*it)) {
        ++it;
        continue;
      }
      Gui::Vehicle::remove(*it);
      it = shown_.erase(it);
    }
    std::vector<std::string> added;
    for (const auto& [id, sample] : frame) {
      if (shown_.insert(id).second) {
        add(id, sample->lane);
        added.push_back(id);
      }
      Gui::Vehicle::moveToXY(id, "", -1, sample->x, sample->y, sample->angle_deg, kMoveToXYKeepExactPose);
    }
    return added;
  }

  /// After the step: how far each vehicle of `frame` is from its recorded pose.
  void readBack(const Frame& frame, ReplayResult& result) const {
    for (const auto& [id, sample] : frame) {
      const auto p = Gui::Vehicle::getPosition(id);
      const double deviation = std::hypot(p.x - sample->x, p.y - sample->y);
      ++result.samples_compared;
      if (deviation > result.max_deviation_m) {
        result.max_deviation_m = deviation;
        result.worst_vehicle = id;
        result.worst_time = sample->t;
      }
    }
  }

  std::size_t vehiclesSeen() const { return seen_.size(); }

 private:
  // A one-edge route on the vehicle's first lane; moveToXY (keepRoute 2) takes it anywhere.
  void add(const std::string& id, const std::string& lane) {
    const auto on = net_.edge_of_lane.find(lane);
    const std::string edge = on == net_.edge_of_lane.end() ? net_.first_edge : on->second;
    const std::string route = "ccpilot_replay_" + edge;
    if (routes_.insert(route).second) Gui::Route::add(route, {edge});
    Gui::Vehicle::add(id, route, types_.of(id));
    seen_.insert(id);
  }

  const Network& net_;
  const VehicleTypes& types_;
  std::set<std::string> shown_, routes_, seen_;
};

/// The vehicle the view follows: summary.json's ego when the fcd has it;
/// otherwise the controlled vehicle followed so far while it is in the frame,
/// else the frame's first controlled vehicle in fleet order.
class Following {
 public:
  explicit Following(const Recording& rec) {
    for (const auto& id : rec.controlled) rank_.emplace(id, rank_.size());
    fixed_ = !rec.ego.empty() && rec.fcd.vehicles.count(rec.ego);
    if (fixed_) id_ = rec.ego;
  }
  bool fixed() const { return fixed_; }
  /// The vehicle followed (empty before any controlled vehicle appeared).
  const std::string& id() const { return id_; }
  /// The followed vehicle's entry in `frame` (null if it is not there), after
  /// switching to another controlled vehicle of the frame if need be.
  const Frame::value_type* in(const Frame& frame) {
    const Frame::value_type* first = nullptr;
    std::size_t first_rank = 0;
    for (const auto& entry : frame) {
      if (entry.first == id_) return &entry;
      if (fixed_) continue;
      const auto rank = rank_.find(entry.first);
      if (rank != rank_.end() && (!first || rank->second < first_rank)) first = &entry, first_rank = rank->second;
    }
    if (first) id_ = first->first;
    return first;
  }

 private:
  std::unordered_map<std::string, std::size_t> rank_;
  std::string id_;
  bool fixed_ = false;
};

/// A scratch file removed at scope exit.
struct ScratchFile {
  fs::path path;
  ~ScratchFile() {
    std::error_code ignored;
    fs::remove(path, ignored);
  }
};

void checkOptions(const ReplayOptions& o) {
  if (o.speed && !(std::isfinite(*o.speed) && *o.speed > 0))
    throw std::invalid_argument("ReplayOptions.speed must be > 0, got " + std::to_string(*o.speed));
  if (o.every < 1) throw std::invalid_argument("ReplayOptions.every must be >= 1, got " + std::to_string(o.every));
  if (!(o.begin <= o.end))
    throw std::invalid_argument("ReplayOptions.begin (" + std::to_string(o.begin) + ") must not be after end (" +
                                std::to_string(o.end) + ")");
  if (o.fps < 1) throw std::invalid_argument("ReplayOptions.fps must be >= 1, got " + std::to_string(o.fps));
  if (!(std::isfinite(o.view.width_m) && o.view.width_m > 0))
    throw std::invalid_argument("ReplayOptions.view.width_m must be > 0, got " + std::to_string(o.view.width_m));
  if (o.view.window && (o.view.window->width < 1 || o.view.window->height < 1))
    throw std::invalid_argument("ReplayOptions.view.window must be at least 1x1 px");
}

/// The width of a PNG [px] from its IHDR chunk (bytes 16–19, big-endian); 0 if unreadable.
int pngWidth(const fs::path& png) {
  std::ifstream in(png, std::ios::binary);
  unsigned char header[24] = {};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return 0;
  return int(header[16]) << 24 | int(header[17]) << 16 | int(header[18]) << 8 | int(header[19]);
}

/// "\r  t = 12.3 / 40.0 s, frame 123/1000" on stderr, at most a few times a second.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void show(double t, double last_t, std::size_t step, std::size_t steps) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(200) && step + 1 < steps) return;
    last_ = now;
    shown_ = true;
    std::cerr << "\r  rendering t = " << fixed(t, 1) << " / " << fixed(last_t, 1) << " s, step " << step + 1 << "/"
              << steps << std::flush;
  }
  void done(const std::string& then) {
    if (!enabled_) return;
    if (shown_) std::cerr << "\n";
    if (!then.empty()) std::cerr << "  " << then << "\n";
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace

ReplayResult replayRun(const fs::path& out_dir, const ReplayOptions& options) {
  checkOptions(options);
  const Recording rec = readRecording(out_dir);
  // The fcd by time step; its spacing is the run's step length.
  std::map<long, Frame> frames;
  for (const auto& [id, samples] : rec.fcd.vehicles)
    for (const auto& s : samples) frames[timeKey(s.t)].emplace_back(id, &s);
  long step_keys = 0;
  for (auto it = frames.begin(), next = std::next(it); next != frames.end(); ++it, ++next)
    step_keys = step_keys == 0 ? next->first - it->first : std::min(step_keys, next->first - it->first);
  if (step_keys == 0) throw ReplayInputError(rec.fcd.file.string() + " has fewer than 2 time steps");
  const double dt = step_keys / kTimeKeysPerSecond;
  constexpr double kLongestTime = 1e9;  // [s], keeps the unbounded defaults within timeKey's range
  const auto first = frames.lower_bound(timeKey(std::max(options.begin, -kLongestTime)));
  const auto last = frames.upper_bound(timeKey(std::min(options.end, kLongestTime)));
  if (first == last)
    throw ReplayInputError(rec.fcd.file.string() + " has no time step between --begin " + fixed(options.begin, 2) +
                           " and --end " + fixed(options.end, 2) + " (it spans " +
                           fixed(frames.begin()->first / kTimeKeysPerSecond, 2) + " to " +
                           fixed(frames.rbegin()->first / kTimeKeysPerSecond, 2) + " s)");
  const long first_key = first->first, last_key = std::prev(last)->first;
  const std::size_t steps = std::size_t((last_key - first_key) / step_keys) + 1;
  const VehicleTypes types(rec.route_files);
  std::optional<VideoWriter> video;
  if (!options.video.empty()) video.emplace(options.video, options.fps);
  const std::vector<int> video_frames =
      video ? framesPerStep(steps, dt, options.speed.value_or(1.0), options.fps) : std::vector<int>{};
  const bool interactive = options.screenshot_dir.empty() && !video;
  // Before anything starts: NoDisplayError names the problem (unset, or no X server there).
  GuiView view(/*quit_at_end=*/!interactive, options.view);
  if (!options.screenshot_dir.empty()) fs::create_directories(options.screenshot_dir);

  // The view is centred on the ego's middle; until it appears in the window,
  // on where it first does (or was last, if it left before --begin).
  Following following(rec);
  std::string first_followed = following.id();
  if (!following.fixed()) {
    std::cerr << "ccpilot replay: "
              << (rec.ego.empty() ? std::string("summary.json names no ego")
                                  : "the ego '" + rec.ego + "' of summary.json is not in fcd.xml")
              << ": the view follows the first controlled vehicle (summary.json \"fleet\") in the frame\n";
    Following ahead = following;
    for (auto it = first; it != last && first_followed.empty(); ++it)
      if (const auto* entry = ahead.in(it->second)) first_followed = entry->first;
  }
  // sumo-gui knows each vehicle's length once it is added; the summary has the ego's.
  std::map<std::string, double> lengths;
  if (!rec.ego.empty()) lengths[rec.ego] = rec.ego_length;
  // in_gui: the vehicle is in sumo-gui (else an unknown length is taken to be the ego's).
  const auto middle = [&](const FcdSample& s, const std::string& id, bool in_gui) {
    auto length = lengths.find(id);
    if (length == lengths.end() && in_gui) length = lengths.emplace(id, Gui::Vehicle::getLength(id)).first;
    return vehicleMiddle({s.x, s.y}, fromSumoAngleDeg(s.angle_deg),
                         length != lengths.end() ? length->second : rec.ego_length);
  };
  // No ego in the fcd: some vehicle.
  Eigen::Vector2d ego_centre = middle(*first->second.front().second, first->second.front().first, false);
  if (const auto it = rec.fcd.vehicles.find(first_followed); it != rec.fcd.vehicles.end() && !it->second.empty()) {
    const auto& samples = it->second;
    const auto next = std::find_if(samples.begin(), samples.end(),
                                   [&](const FcdSample& s) { return timeKey(s.t) >= first_key; });
    ego_centre = middle(next != samples.end() ? *next : samples.back(), first_followed, false);
  }
  // The palette's colours go to the controlled vehicles in fleet order, but the followed ego (red).
  std::unordered_map<std::string, std::size_t> colour_index;
  for (const auto& id : rec.controlled)
    if (!(following.fixed() && id == rec.ego)) colour_index.emplace(id, colour_index.size());

  ReplayResult result;
  const ScratchFile types_file{fs::temp_directory_path() /
                               ("ccpilot_replay_types_" + std::to_string(::getpid()) + ".xml")};
  std::vector<std::string> args{"sumo", "-n", rec.net.file.string(), "--step-length", fixed(dt, 3),
                                "--begin", fixed(first_key / kTimeKeysPerSecond, 3),
                                "--xml-validation", "never", "--xml-validation.net", "never",
                                "--no-step-log", "true", "--no-warnings", "true",
                                // Recorded overlaps are shown, not resolved.
                                "--collision.action", "none", "--time-to-teleport", "-1"};
  if (!types.empty()) {
    types.write(types_file.path);
    args.insert(args.end(), {"--additional-files", types_file.path.string()});
  }
  if (!std::getenv("SUMO_HOME")) setenv("SUMO_HOME", "/usr/share/sumo", 0);
  Gui::Simulation::start(view.command(args));
  ReplayedTraffic traffic(rec.net, types);
  ProgressLine progress(options.progress && !interactive);
  double now = first_key / kTimeKeysPerSecond;
  try {
    // Pacing is for the window only: screenshots and videos go as fast as sumo-gui draws.
    StepPacer pacer(std::chrono::duration<double>(interactive && options.speed ? dt / *options.speed : 0.0));
    const Frame no_vehicles;
    std::map<std::string, GuiView::FleetPlan> fleet_plans;
    for (long key = first_key; key <= last_key; key += step_keys, ++result.steps) {
      now = key / kTimeKeysPerSecond;
      const auto at = frames.find(key);
      const Frame& frame = at == frames.end() ? no_vehicles : at->second;
      for (const auto& id : traffic.place(frame))
        if (const auto index = colour_index.find(id); index != colour_index.end())
          view.colourControlled(id, index->second);
      const auto* ego = following.in(frame);
      if (ego) ego_centre = middle(*ego->second, ego->first, true);
      view.followEgo(following.id(), ego_centre.x(), ego_centre.y(), ego ? ego->second->lane : "");
      const auto plan_of = [&](const std::string& id) {
        const auto history = rec.plans.find(id);
        return history != rec.plans.end() ? currentPlan(history->second, key) : nullptr;
      };
      const auto* ego_plan = ego ? plan_of(ego->first) : nullptr;
      view.showPlan(ego_plan ? ego_plan->second.path : geometry::Path{}, ego_plan ? ego_plan->second.manoeuvre : "");
      fleet_plans.clear();
      for (const auto& entry : frame)
        if (&entry != ego && colour_index.count(entry.first))
          if (const auto* plan = plan_of(entry.first))
            fleet_plans.emplace(entry.first, GuiView::FleetPlan{&plan->second.path, plan->first});
      view.showFleetPlans(fleet_plans);
      const bool final_step = key + step_keys > last_key;
      fs::path video_frame;
      if (video && video_frames[result.steps] > 0) {
        video_frame = video->addFrame(video_frames[result.steps]);
        view.screenshot(video_frame);
      }
      if (!options.screenshot_dir.empty() && (result.steps % std::size_t(options.every) == 0 || final_step)) {
        char name[32];
        std::snprintf(name, sizeof name, "t%07.2f.png", now);
        result.screenshots.push_back({now, options.screenshot_dir / name, view.polygonIds()});
        view.screenshot(result.screenshots.back().file);
      }
      Gui::Simulation::step();
      view.awaitScreenshots();
      traffic.readBack(frame, result);
      progress.show(now, last_key / kTimeKeysPerSecond, result.steps, steps);
      pacer.wait();
    }
  } catch (const GuiClosedError& e) {
    Gui::Simulation::close();  // nothing left to close but libtraci's side
    result.vehicles = traffic.vehiclesSeen();
    if (interactive) {  // the user stopped it: what was shown so far is the result
      result.closed_at = now;
      return result;
    }
    throw std::runtime_error("replay at t = " + fixed(now, 2) + " s: " + e.what());
  } catch (const std::exception& e) {
    try {
      Gui::Simulation::close();
    } catch (...) {
    }
    throw std::runtime_error("replay at t = " + fixed(now, 2) + " s: " + e.what());
  }
  result.vehicles = traffic.vehiclesSeen();
  Gui::Simulation::close();
  const fs::path first_png = !result.screenshots.empty() ? result.screenshots.front().file
                             : video                      ? video->firstFrame()
                                                          : fs::path{};
  if (!first_png.empty()) result.pixels_per_metre = pngWidth(first_png) / options.view.width_m;
  if (video) {
    progress.done("encoding " + options.video.string() + " with ffmpeg");
    result.video_frames = video->encode();
    result.video_duration_s = double(result.video_frames) / options.fps;
  } else {
    progress.done("");
  }
  return result;
}

}  // namespace ccpilot::sumo
