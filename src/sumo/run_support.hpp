#pragma once
// What the SUMO run loops share (internal to the adapter): the API types they
// are templates over, the vehicles read each step, ego.csv and plans.jsonl
// rows, small formatting helpers, and the SUMO command line.
#include <libsumo/libsumo.h>
#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <fstream>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "ccpilot/control/corridor.hpp"
#include "ccpilot/geometry/path.hpp"
#include "ccpilot/sumo/run_analysis.hpp"
#include "ccpilot/sumo/sumo_frame.hpp"
#include "ccpilot/sumo/sumo_run.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Within this of its route's end [m] the ego driven by ccpilot has arrived
// (lane centres end there, so it would otherwise stand still).
constexpr double kRouteEndMarginM = 0.5;
// Vehicles farther than this from the ego are not its traffic [m].
constexpr double kTrafficRangeM = 400.0;
// Signals farther ahead than this are not looked at [m].
constexpr double kSignalHorizonM = 400.0;
// A vehicle with right of way closer to the junction than this much of its
// travel is not crossed in front of (HCM's critical gap for a minor-road
// right turn onto a two-lane major road: 6.2 s) [s].
constexpr double kCriticalGapS = 6.2;

// The run loop is a template over the SUMO API: libsumo in-process, or Gui
// (gui_api.hpp), the same calls through libtraci to a sumo-gui window.
struct InProcess {
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using Lane = libsumo::Lane;
  using Edge = libsumo::Edge;
};

struct EgoRow {
  double t, x, y, theta, kappa, sigma, v, a_long, a_lat, j_lat;
  int lane;
  double lateral_offset;
  std::string manoeuvre, planner_status;
  double plan_time_us, min_gap, min_ttc;
};

inline void writeEgoHeader(std::ostream& out) {
  out << "t,x,y,theta,kappa,sigma,v,a_long,a_lat,j_lat,lane,lateral_offset,manoeuvre,planner_status,"
         "plan_time_us,min_gap,min_ttc\n";
}

inline void writeEgoRow(std::ostream& out, const EgoRow& r) {
  out << std::setprecision(10) << r.t << ',' << r.x << ',' << r.y << ',' << r.theta << ',' << r.kappa
      << ',' << r.sigma << ',' << r.v << ',' << r.a_long << ',' << r.a_lat << ',' << r.j_lat << ','
      << r.lane << ',' << r.lateral_offset << ',' << r.manoeuvre << ',' << r.planner_status << ','
      << r.plan_time_us << ',' << r.min_gap << ',' << r.min_ttc << '\n';
}

// One plans.jsonl line, {"id", "manoeuvre", "segments": [[length, kappa, sigma]…],
// "start": {kappa, theta, x, y}, "t"}, with keys in the order nlohmann::json
// writes them and numbers in shortest round-trip form: written directly, as
// it runs every step (building the json objects cost 3 µs a line).
inline void writePlanLine(std::ostream& out, const std::string& id, double t, const geometry::Path& plan,
                          const std::string& manoeuvre) {
  char buffer[32];
  auto number = [&](double value) {
    if (!std::isfinite(value)) {
      out << "null";
      return;
    }
    out.write(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr - buffer);
  };
  out << "{\"id\":" << json(id).dump();
  out << ",\"manoeuvre\":" << json(manoeuvre).dump() << ",\"segments\":[";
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

inline int countCollisions(const fs::path& file) {
  pugi::xml_document doc;
  if (!doc.load_file(file.c_str())) return 0;  // SUMO writes nothing when there were none
  int n = 0;
  for ([[maybe_unused]] auto c : doc.child("collisions").children("collision")) ++n;
  return n;
}

inline std::string driverName(EgoDriver d, SumoLaneChange lc) {
  switch (d) {
    case EgoDriver::dcc: return "dcc";
    case EgoDriver::pure_pursuit: return "pp";
    case EgoDriver::sumo:
      return lc == SumoLaneChange::instant ? "sumo-instant" : lc == SumoLaneChange::duration ? "sumo-duration" : "sumo-sl2015";
  }
  return "?";
}

inline std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}


/// Every vehicle in the simulation this step, read once (front bumper), and
/// the lane change a ccpilot-driven one is making: where its plan ends.
struct SeenVehicle {
  std::string id;
  double x = 0.0, y = 0.0, speed = 0.0, length = 5.0, width = 1.8;
  double heading = 0.0;  ///< [rad], CCW from +x
  std::string edge;      ///< only when read with lanes
  int lane = -1;
  std::optional<Eigen::Vector2d> changing_to;
};

template <class Api>
std::vector<SeenVehicle> readVehicles(VehicleSizes& sizes, bool with_lanes = false) {
  std::vector<SeenVehicle> seen;
  for (const auto& id : Api::Vehicle::getIDList()) {
    auto size = sizes.find(id);
    if (size == sizes.end())
      size = sizes.emplace(id, std::make_pair(Api::Vehicle::getLength(id), Api::Vehicle::getWidth(id))).first;
    const auto p = Api::Vehicle::getPosition(id);
    SeenVehicle& v = seen.emplace_back();
    v.id = id;
    v.x = p.x;
    v.y = p.y;
    v.speed = Api::Vehicle::getSpeed(id);
    v.length = size->second.first;
    v.width = size->second.second;
    v.heading = fromSumoAngleDeg(Api::Vehicle::getAngle(id));
    if (with_lanes) {
      v.edge = Api::Vehicle::getRoadID(id);
      v.lane = Api::Vehicle::getLaneIndex(id);
    }
  }
  return seen;
}

/// Where the vehicles seen this step lie on the corridors of those looking at
/// them, each projected once per corridor and step: a fleet's vehicles share
/// corridors (one per flow's route) and each is seen by tens of others.
class TrafficProjections {
 public:
  /// A new step with `vehicles` seen (indices into its SeenVehicle list).
  void nextStep(std::size_t vehicles) {
    ++step_;
    slots_ = 2 * vehicles;
    if (step_ % 100 == 0)  // corridors no vehicle drives on any more
      std::erase_if(by_corridor_, [](const auto& entry) { return entry.second.corridor.use_count() == 1; });
  }
  /// Point `which` (0: the vehicle, 1: its lane change's end) of vehicle
  /// `index` at `p`, on `corridor`, searched between s_from and s_to.
  const control::CurveProjection& of(const std::shared_ptr<const control::Corridor>& corridor, std::size_t index,
                                     int which, const Eigen::Vector2d& p, double s_from, double s_to) {
    Seen& seen = by_corridor_[corridor.get()];
    if (!seen.corridor) seen.corridor = corridor;  // held, so its address is not reused within the run
    if (seen.entries.size() < slots_) seen.entries.resize(slots_);
    Entry& e = seen.entries[2 * index + std::size_t(which)];
    if (e.step != step_) {
      e.projection = corridor->reference().project(p, s_from, s_to);
      e.step = step_;
    }
    return e.projection;
  }

 private:
  struct Entry {
    long step = -1;
    control::CurveProjection projection;
  };
  struct Seen {
    std::shared_ptr<const control::Corridor> corridor;
    std::vector<Entry> entries;
  };
  std::map<const control::Corridor*, Seen> by_corridor_;
  long step_ = 0;
  std::size_t slots_ = 0;
};

/// Controller times [µs] in 0.01 µs bins up to 100 µs (beyond: the last bin),
/// so a fleet's median costs no memory that grows with the run.
class LatencyHistogram {
 public:
  void add(double us) {
    ++bins_[std::size_t(std::clamp(us / kBin, 0.0, double(kBins - 1)))];
    ++count_;
  }
  double median() const {
    std::size_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i)
      if ((seen += bins_[i]) * 2 > count_) return (double(i) + 0.5) * kBin;
    return 0.0;
  }

 private:
  static constexpr double kBin = 0.01;
  static constexpr std::size_t kBins = 10000;
  std::vector<std::size_t> bins_ = std::vector<std::size_t>(kBins, 0);
  std::size_t count_ = 0;
};

/// Where a run's wall time goes, summed over its steps: summary.json
/// "wall_time_breakdown_s" (what SUMO costs against what ccpilot adds).
class PhaseClock {
 public:
  enum Phase {
    sumo_start,  ///< Simulation::start: loading the net and routes
    corridors,   ///< building the route corridors
    world,       ///< reading every vehicle's pose from SUMO
    controllers, ///< the controllers' steps, their traffic projected
    signals,     ///< signals and junction foes asked of SUMO
    placement,   ///< Vehicle::moveToXY (SUMO maps the pose onto its lanes)
    sumo_step,   ///< Simulation::step (SUMO's own vehicles, outputs)
    bookkeeping, ///< departures, arrivals, rows and streamed figures
    analysis,    ///< the figures read back from SUMO's outputs
    kPhases
  };
  /// Adds the time from its construction to its end to `phase`.
  class Scope {
   public:
    Scope(PhaseClock* clock, Phase phase) : clock_(clock), phase_(phase) {
      if (clock_) start_ = std::chrono::steady_clock::now();
    }
    ~Scope() {
      if (clock_) clock_->seconds_[phase_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseClock* clock_;
    Phase phase_;
    std::chrono::steady_clock::time_point start_;
  };
  json toJson() const {
    static constexpr const char* kNames[kPhases] = {"sumo_start", "corridors", "world",     "controllers", "signals",
                                                    "placement",  "sumo_step", "bookkeeping", "analysis"};
    json out = json::object();
    for (int p = 0; p < kPhases; ++p) out[kNames[p]] = seconds_[p];
    return out;
  }

 private:
  double seconds_[kPhases] = {};
};

/// The SUMO command line of a run: the scenario's .sumocfg, ccpilot's outputs,
/// the baseline's lane-change model; --end only where the user or ccpilot.json
/// sets one (else the .sumocfg's own begin, end and step length hold).
std::vector<std::string> sumoCommand(const Scenario& scenario, const RunOptions& options, const fs::path& out_dir,
                                     std::optional<double> end_time);

/// Closes SUMO after a failed run; a second failure there changes nothing.
template <class Api>
void closeAfterFailure() {
  try {
    Api::Simulation::close();
  } catch (...) {
  }
}

/// A run's last figures (steps, wall time, real-time factor, status and
/// message) into `summary`, written to OUT/summary.json (a failure to write
/// it loses nothing else); the result carries the summary.
inline RunResult finishRun(RunResult result, json summary, std::size_t steps, double sim_time,
                           std::chrono::steady_clock::time_point wall_start) {
  summary["steps"] = steps;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary["wall_time_s"] = wall;
  summary["real_time_factor"] = wall > 0 ? sim_time / wall : 0.0;
  summary["status"] = result.ok ? "ok" : "error";
  summary["message"] = result.message;
  try {
    std::ofstream(result.out_dir / "summary.json") << summary.dump(2) << "\n";
  } catch (...) {
  }
  result.summary = std::move(summary);
  return result;
}

/// A run that drives several vehicles (RunOptions::fleet()), in fleet_run.cpp.
RunResult runFleet(const Scenario& scenario, const RunOptions& options);

}  // namespace ccpilot::sumo
