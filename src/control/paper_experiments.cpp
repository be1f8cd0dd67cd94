#include "ccpilot/control/paper_experiments.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "ccpilot/geometry/planner.hpp"

extern char** environ;

namespace ccpilot::control {
namespace {

using geometry::Configuration;
using geometry::kPi;
using nlohmann::json;
namespace fs = std::filesystem;

// ------------------------------------------------------------ the cases
// α = 1 makes every clothoid's sharpness σmax (eq. 2–5): the paper's fig. 6
// compares "paths with different sharpness" σmax = 0.25, 0.5, 1.
const geometry::ClothoidAlphas kSharpest{1.0, 1.0, 1.0, 1.0};
constexpr double kPeriod = 0.1;  // [s], the paper's control period

const std::vector<double> kSquareSpeeds{0.5, 1.0, 2.0};           // [m/s]
const std::vector<double> kSquareLookaheads{1.0, 1.5, 2.0, 3.0};  // [m]
const std::vector<double> kSweepLookaheads{1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0};  // [m]
constexpr double kSweepSpeed = 1.0;        // [m/s]
constexpr double kFigureLookahead = 1.5;   // the paper's fig. 7 look-ahead [m]
const std::vector<double> kLineSigmaMax{0.25, 0.5, 1.0};  // [1/m²]
constexpr double kCaseSpeed = 1.0;  // [m/s]: line and way-points, and a single square run's default

// The look-ahead of the line (the paper's), the way-points and a single square run (fig. 7's).
double caseLookahead(PaperCase which) {
  switch (which) {
    case PaperCase::line: return 10.0;
    case PaperCase::waypoints: return 3.0;
    default: return kFigureLookahead;
  }
}

// Runs stop at the reference's end; a run still going after ten times the
// time to drive the reference once is recorded as not having reached it.
constexpr double kTimeLimitFactor = 10.0;

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Five way-points, turning 53° left, 53° right and 63° right, in the spirit of fig. 5a.
const std::vector<Point2> kWaypoints{{0, 0}, {10, 0}, {16, 8}, {26, 8}, {30, 0}};

double polylineLength(const std::vector<Point2>& points) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    length += std::hypot(points[i + 1].x - points[i].x, points[i + 1].y - points[i].y);
  return length;
}

}  // namespace

std::vector<Point2> paperSquareTwoLaps() {
  const std::vector<Point2> corners{{0, 0}, {6, 0}, {6, 6}, {0, 6}};
  std::vector<Point2> points;
  for (int lap = 0; lap < 2; ++lap) points.insert(points.end(), corners.begin(), corners.end());
  points.push_back(corners.front());
  return points;
}

ControllerSettings paperSettings(ControllerKind kind, double speed_mps, double lookahead_m,
                                 const PaperSetup& setup) {
  ControllerSettings s;
  s.kind = kind;
  s.target = setup.target;
  s.speed_mps = speed_mps;
  s.lookahead_m = lookahead_m;
  s.period_s = kPeriod;
  s.bounds = setup.bounds;
  s.alphas = kSharpest;
  return s;
}

namespace {

std::string controllerLabel(ControllerKind kind) { return kind == ControllerKind::dcc ? "DCC" : "PP"; }

PaperRun makeRun(PaperCase which, const ControllerSettings& settings) {
  PaperRun run;
  run.which = which;
  run.settings = settings;
  const std::string kind(toString(settings.kind));
  switch (which) {
    case PaperCase::line:
      // The x-axis toward +x, from behind the start so the cross-track is y throughout.
      run.reference_points = {{-20, 0}, {100, 0}};
      run.start = {0, 5, -135.0 * kPi / 180.0, 0};
      run.name = kind;
      run.label = controllerLabel(settings.kind);
      if (settings.kind == ControllerKind::dcc) {
        run.name += "_sigma_max_" + number(settings.bounds.sigma_max);
        run.label += " σmax = " + number(settings.bounds.sigma_max);
      }
      break;
    case PaperCase::waypoints:
      run.reference_points = kWaypoints;
      run.start = {0, 0, 0, 0};
      run.name = kind;
      run.label = controllerLabel(settings.kind);
      break;
    case PaperCase::square:
    case PaperCase::lookahead:
      run.reference_points = paperSquareTwoLaps();
      run.start = {0, 0, 0, 0};
      run.name = kind + "_v" + number(settings.speed_mps) + "_la" + number(settings.lookahead_m);
      run.label = controllerLabel(settings.kind) + " v = " + number(settings.speed_mps) + " m/s, LA = " +
                  number(settings.lookahead_m) + " m";
      break;
  }
  run.max_duration_s = kTimeLimitFactor * polylineLength(run.reference_points) / settings.speed_mps;
  return run;
}

const std::map<PaperCase, std::string_view> kCaseNames{{PaperCase::line, "line"},
                                                        {PaperCase::waypoints, "waypoints"},
                                                        {PaperCase::square, "square"},
                                                        {PaperCase::lookahead, "lookahead"}};

// ------------------------------------------------------------ metrics
// The run as samples at every period start plus its end: time, progress, cross-track.
struct Samples {
  std::vector<double> t, progress, cross_track, heading_error;
};

Samples samplesOf(const ClosedLoopRun& run) {
  Samples out;
  for (const ExecutedStep& step : run.steps) {
    out.t.push_back(step.t_s);
    out.progress.push_back(step.progress_s);
    out.cross_track.push_back(step.nearest.cross_track);
    out.heading_error.push_back(geometry::wrapAngle(step.state.theta - step.nearest.heading));
  }
  out.t.push_back(run.final_t_s);
  out.progress.push_back(run.final_progress_s);
  out.cross_track.push_back(run.final_nearest.cross_track);
  out.heading_error.push_back(geometry::wrapAngle(run.final_state.theta - run.final_nearest.heading));
  return out;
}

// Settling windows (see RunMetrics) as sample index ranges [begin, end).
struct Window {
  std::size_t begin, end;
};

std::vector<Window> settlingWindows(const Samples& samples, const ReferencePath& reference, double lookahead) {
  std::vector<double> starts{samples.progress.front()};
  for (double corner : reference.corners())
    if (corner > starts.front()) starts.push_back(corner);
  const auto first_at = [&](double s) {
    return std::size_t(std::find_if(samples.progress.begin(), samples.progress.end(),
                                    [s](double progress) { return progress >= s; }) -
                       samples.progress.begin());
  };
  std::vector<Window> windows;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::size_t begin = first_at(starts[k]);
    const std::size_t end = k + 1 < starts.size() ? first_at(starts[k + 1] - lookahead) : samples.t.size();
    if (begin < end) windows.push_back({begin, end});
  }
  return windows;
}

}  // namespace

std::string_view toString(PaperCase which) { return kCaseNames.at(which); }

std::optional<PaperCase> paperCaseFromString(std::string_view name) {
  for (const auto& [which, text] : kCaseNames)
    if (text == name) return which;
  return std::nullopt;
}

namespace {

bool isPaperSetup(const PaperSetup& setup) {
  const geometry::CurvatureBounds& b = setup.bounds;
  return b.kappa_max == kPaperBounds.kappa_max && b.sigma_min == kPaperBounds.sigma_min &&
         b.sigma_max == kPaperBounds.sigma_max && setup.target == DccTarget::shortest;
}

void requirePaperSetupOutsideTheSquare(PaperCase which, const PaperSetup& setup) {
  if ((which == PaperCase::line || which == PaperCase::waypoints) && !isPaperSetup(setup))
    throw std::invalid_argument("the " + std::string(toString(which)) +
                                " case keeps the paper's bounds and target; only square and lookahead take others");
}

}  // namespace

std::vector<PaperRun> paperRuns(PaperCase which, const PaperSetup& setup) {
  requirePaperSetupOutsideTheSquare(which, setup);
  std::vector<PaperRun> runs;
  switch (which) {
    case PaperCase::line:
      for (double sigma_max : kLineSigmaMax) {
        ControllerSettings s = paperSettings(ControllerKind::dcc, kCaseSpeed, caseLookahead(which));
        s.bounds.sigma_max = sigma_max;
        runs.push_back(makeRun(which, s));
      }
      runs.push_back(makeRun(which, paperSettings(ControllerKind::pure_pursuit, kCaseSpeed, caseLookahead(which))));
      break;
    case PaperCase::waypoints:
      for (ControllerKind kind : {ControllerKind::dcc, ControllerKind::pure_pursuit})
        runs.push_back(makeRun(which, paperSettings(kind, kCaseSpeed, caseLookahead(which))));
      break;
    case PaperCase::square:
      for (ControllerKind kind : {ControllerKind::dcc, ControllerKind::pure_pursuit})
        for (double v : kSquareSpeeds)
          for (double la : kSquareLookaheads) runs.push_back(makeRun(which, paperSettings(kind, v, la, setup)));
      break;
    case PaperCase::lookahead:
      for (ControllerKind kind : {ControllerKind::dcc, ControllerKind::pure_pursuit})
        for (double la : kSweepLookaheads)
          runs.push_back(makeRun(which, paperSettings(kind, kSweepSpeed, la, setup)));
      break;
  }
  return runs;
}

PaperRun paperRun(PaperCase which, ControllerKind kind, std::optional<double> speed_mps,
                  std::optional<double> lookahead_m, const PaperSetup& setup) {
  if (which == PaperCase::lookahead)
    throw std::invalid_argument("the lookahead case is a sweep; a single run takes line, waypoints or square");
  requirePaperSetupOutsideTheSquare(which, setup);
  const ControllerSettings settings =
      paperSettings(kind, speed_mps.value_or(kCaseSpeed), lookahead_m.value_or(caseLookahead(which)), setup);
  validate(settings);
  return makeRun(which, settings);
}

RunMetrics measureRun(const ClosedLoopRun& run, const ReferencePath& reference, const ControllerSettings& settings) {
  RunMetrics m;
  const double v = settings.speed_mps;
  for (const ExecutedStep& step : run.steps) {
    m.overshoot_m = std::max(m.overshoot_m, -step.nearest.cross_track);
    m.max_kappa_jump = std::max(m.max_kappa_jump, step.kappa_jump());
    m.max_target_distance_m = std::max(m.max_target_distance_m, step.target_distance_m);
    if (step.source == CommandSource::planned && step.target_distance_m > settings.lookahead_m) ++m.stretched_steps;
    for (const geometry::Segment& seg : step.driven.segments()) {
      m.max_abs_kappa = std::max({m.max_abs_kappa, std::abs(seg.kappa), std::abs(seg.kappa + seg.sigma * seg.length)});
      if (seg.length > 0.0) m.max_abs_sigma = std::max(m.max_abs_sigma, std::abs(seg.sigma));
    }
    switch (step.source) {
      case CommandSource::planned: ++m.planned_steps; break;
      case CommandSource::previous_plan: ++m.previous_plan_steps; break;
      case CommandSource::farther_target: ++m.farther_target_steps; break;
      case CommandSource::unwind: ++m.unwind_steps; break;
      case CommandSource::pure_pursuit: ++m.pure_pursuit_steps; break;
    }
  }
  m.overshoot_m = std::max(m.overshoot_m, -run.final_nearest.cross_track);
  m.path_length_m = v * run.final_t_s;
  m.final_cross_track_m = run.final_nearest.cross_track;
  m.reached_end = run.reached_end;
  const Samples samples = samplesOf(run);
  bool all_settled = true;
  double worst = 0.0;
  for (const Window& w : settlingWindows(samples, reference, settings.lookahead_m)) {
    std::size_t settled_from = w.begin;  // first sample after the last one outside the tolerance
    for (std::size_t i = w.begin; i < w.end; ++i)
      if (std::abs(samples.cross_track[i]) >= kSettlingTolerance) settled_from = i + 1;
    if (settled_from == w.end) {
      m.settling_by_window_m.push_back(std::nullopt);
      all_settled = false;
    } else {
      const double distance = v * (samples.t[settled_from] - samples.t[w.begin]);
      m.settling_by_window_m.push_back(distance);
      worst = std::max(worst, distance);
    }
  }
  if (all_settled && !m.settling_by_window_m.empty()) m.settling_distance_m = worst;
  const double initial_error = std::abs(samples.heading_error.front());
  constexpr double kAligned = 1e-9;  // [rad]
  for (std::size_t i = 0; i < samples.t.size() && initial_error > kAligned; ++i) {
    if (std::abs(samples.heading_error[i]) <= 0.5 * initial_error) {
      m.half_turn_distance_m = v * samples.t[i];
      break;
    }
  }
  return m;
}

namespace {

// ------------------------------------------------------------ files
void writeText(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

json optionalJson(const std::optional<double>& value) { return value ? json(*value) : json(nullptr); }

json paramsJson(const PaperRun& run) {
  const ControllerSettings& s = run.settings;
  json points = json::array();
  for (const Point2& p : run.reference_points) points.push_back({p.x, p.y});
  return {{"case", toString(run.which)},
          {"controller", toString(s.kind)},
          {"target", toString(s.target)},
          {"speed_mps", s.speed_mps},
          {"lookahead_m", s.lookahead_m},
          {"period_s", s.period_s},
          {"kappa_max", s.bounds.kappa_max},
          {"sigma_min", s.bounds.sigma_min},
          {"sigma_max", s.bounds.sigma_max},
          {"alphas", {s.alphas.a1, s.alphas.a2, s.alphas.b1, s.alphas.b2}},
          {"start", {{"x", run.start.x}, {"y", run.start.y}, {"theta", run.start.theta}, {"kappa", run.start.kappa}}},
          {"reference_polyline", points},
          {"max_duration_s", run.max_duration_s}};
}

// At most this many fallback periods are listed one by one in summary.json (all are counted).
constexpr std::size_t kListedFallbacks = 100;

json summaryJson(const PaperRun& run, const ClosedLoopRun& closed, const RunMetrics& m) {
  json settling = json::array();
  for (const auto& d : m.settling_by_window_m) settling.push_back(optionalJson(d));
  json fallbacks = json::array();
  for (const ExecutedStep& step : closed.steps) {
    if (step.source == CommandSource::planned || step.source == CommandSource::pure_pursuit) continue;
    if (fallbacks.size() == kListedFallbacks) break;
    fallbacks.push_back({{"t", step.t_s}, {"command", toString(step.source)}, {"why", step.note}});
  }
  return {{"name", run.name},
          {"label", run.label},
          {"overshoot_m", m.overshoot_m},
          {"settling_distance_m", optionalJson(m.settling_distance_m)},
          {"settling_by_window_m", settling},
          {"settling_tolerance_m", kSettlingTolerance},
          {"half_turn_distance_m", optionalJson(m.half_turn_distance_m)},
          {"max_abs_kappa", m.max_abs_kappa},
          {"max_abs_sigma", m.max_abs_sigma},
          {"max_kappa_jump", m.max_kappa_jump},
          {"path_length_m", m.path_length_m},
          {"final_cross_track_m", m.final_cross_track_m},
          {"reached_end", m.reached_end},
          {"duration_s", closed.final_t_s},
          {"commands",
           {{"planned", m.planned_steps},
            {"previous_plan", m.previous_plan_steps},
            {"farther_target", m.farther_target_steps},
            {"unwind", m.unwind_steps},
            {"pure_pursuit", m.pure_pursuit_steps}}},
          {"stretched_steps", m.stretched_steps},
          {"max_target_distance_m", m.max_target_distance_m},
          {"fallbacks", fallbacks},
          {"params", paramsJson(run)}};
}

std::string trajectoryCsv(const ClosedLoopRun& closed, double speed_mps) {
  std::ostringstream out;
  out.precision(10);  // sub-micrometre at these distances
  out << "t,x,y,theta,kappa,sigma,v,cross_track\n";
  for (const ExecutedStep& step : closed.steps) {
    const Configuration& q = step.state;
    out << step.t_s << ',' << q.x << ',' << q.y << ',' << q.theta << ',' << step.driven.start().kappa << ','
        << step.driven.sigmaAt(0.0) << ',' << speed_mps << ',' << step.nearest.cross_track << '\n';
  }
  return out.str();
}

std::string referenceCsv(const std::vector<Point2>& points) {
  std::ostringstream out;
  out.precision(12);
  out << "x,y\n";
  for (const Point2& p : points) out << p.x << ',' << p.y << '\n';
  return out.str();
}

struct Outcome {
  PaperRun run;
  RunMetrics metrics;
  fs::path dir;
};

void drawFigures(const json& figures, const fs::path& dir, const PlotTool& plot, std::ostream& log) {
  const fs::path manifest = dir / "figures.json";
  writeText(manifest, json{{"figures", figures}}.dump(2) + "\n");
  const std::string python = plot.python.string(), script = plot.script.string(), spec = manifest.string();
  std::vector<char*> argv{const_cast<char*>(python.c_str()), const_cast<char*>(script.c_str()),
                          const_cast<char*>(spec.c_str()), nullptr};
  log << "plotting: " << python << " " << script << " " << spec << "\n" << std::flush;
  pid_t pid = 0;
  if (const int error = posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ); error != 0)
    throw std::runtime_error("cannot start the plotting tool " + python + ": " + std::strerror(error));
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("the plotting tool failed: " + python + " " + script + " " + spec);
  fs::remove(manifest);
}

json runFigure(const fs::path& dir) { return {{"kind", "run"}, {"dir", dir.string()}}; }

json runEntries(const std::vector<const Outcome*>& outcomes) {
  json entries = json::array();
  for (const Outcome* o : outcomes) entries.push_back({{"dir", o->dir.string()}, {"label", o->run.label}});
  return entries;
}

std::vector<const Outcome*> select(const std::vector<Outcome>& outcomes,
                                   const std::function<bool(const PaperRun&)>& keep) {
  std::vector<const Outcome*> chosen;
  for (const Outcome& o : outcomes)
    if (keep(o.run)) chosen.push_back(&o);
  return chosen;
}

bool isDcc(const PaperRun& r) { return r.settings.kind == ControllerKind::dcc; }

// "κmax 1 1/m, σ 0.1–1 1/m², shortest DCC": what a square run's DCC was given.
std::string setupText(const ControllerSettings& s) {
  return "κmax " + number(s.bounds.kappa_max) + " 1/m, σ " + number(s.bounds.sigma_min) + "–" +
         number(s.bounds.sigma_max) + " 1/m², " + std::string(toString(s.target)) + " DCC";
}

// The overview figures of a case (file name → manifest entry), drawn next to its runs.
json caseFigures(PaperCase which, const std::vector<Outcome>& outcomes, const fs::path& dir) {
  json figures = json::array();
  const std::string setup = outcomes.empty() ? std::string() : "\n" + setupText(outcomes.front().run.settings);
  const auto paths_figure = [&](const std::string& file, const std::string& title,
                                const std::function<bool(const PaperRun&)>& keep) {
    json groups = json::array();
    for (bool dcc : {true, false}) {
      groups.push_back({{"title", dcc ? "DCC" : "pure pursuit"},
                        {"runs", runEntries(select(outcomes, [&](const PaperRun& r) {
                           return isDcc(r) == dcc && keep(r);
                         }))}});
    }
    figures.push_back({{"kind", "paths"}, {"output", (dir / file).string()}, {"title", title}, {"groups", groups}});
  };
  switch (which) {
    case PaperCase::line:
    case PaperCase::waypoints:
      figures.push_back({{"kind", "overview"},
                         {"output", (dir / "overview.png").string()},
                         {"title", which == PaperCase::line ? "Line following, start (0, 5, -135°), LA = 10 m, v = 1 m/s"
                                                            : "Way-points, LA = 3 m, v = 1 m/s"},
                         {"runs", runEntries(select(outcomes, [](const PaperRun&) { return true; }))}});
      break;
    case PaperCase::square:
      for (double la : kSquareLookaheads)
        paths_figure("paths_la" + number(la) + ".png", "Square, two laps, LA = " + number(la) + " m" + setup,
                     [la](const PaperRun& r) { return r.settings.lookahead_m == la; });
      break;
    case PaperCase::lookahead: {
      paths_figure("paths.png", "Square, v = " + number(kSweepSpeed) + " m/s, look-ahead sweep" + setup,
                   [](const PaperRun&) { return true; });
      json series = json::array();
      for (bool dcc : {true, false}) {
        json x = json::array(), overshoot = json::array(), settling = json::array();
        for (const Outcome* o : select(outcomes, [dcc](const PaperRun& r) { return isDcc(r) == dcc; })) {
          x.push_back(o->run.settings.lookahead_m);
          overshoot.push_back(o->metrics.overshoot_m);
          settling.push_back(optionalJson(o->metrics.settling_distance_m));
        }
        series.push_back({{"label", dcc ? "DCC" : "pure pursuit"}, {"x", x}, {"overshoot", overshoot},
                          {"settling", settling}});
      }
      figures.push_back({{"kind", "sweep"},
                         {"output", (dir / "sweep.png").string()},
                         {"title", "Square, v = " + number(kSweepSpeed) + " m/s: overshoot and settling vs LA" + setup},
                         {"series", series}});
      break;
    }
  }
  return figures;
}

std::string runsCsv(const std::vector<Outcome>& outcomes) {
  std::ostringstream out;
  out.precision(8);
  out << "name,controller,target,speed_mps,lookahead_m,kappa_max,sigma_min,sigma_max,overshoot_m,"
         "settling_distance_m,max_kappa_jump,max_abs_kappa,max_abs_sigma,path_length_m,final_cross_track_m,"
         "reached_end,previous_plan_steps,farther_target_steps,unwind_steps,stretched_steps,max_target_distance_m\n";
  for (const Outcome& o : outcomes) {
    const RunMetrics& m = o.metrics;
    const ControllerSettings& s = o.run.settings;
    out << o.run.name << ',' << toString(s.kind) << ',' << (isDcc(o.run) ? toString(s.target) : "") << ','
        << s.speed_mps << ',' << s.lookahead_m << ',' << s.bounds.kappa_max << ',' << s.bounds.sigma_min << ','
        << s.bounds.sigma_max << ',' << m.overshoot_m << ',';
    if (m.settling_distance_m) out << *m.settling_distance_m;
    out << ',' << m.max_kappa_jump << ',' << m.max_abs_kappa << ',' << m.max_abs_sigma << ',' << m.path_length_m
        << ',' << m.final_cross_track_m << ',' << (m.reached_end ? "true" : "false") << ','
        << m.previous_plan_steps << ',' << m.farther_target_steps << ',' << m.unwind_steps << ','
        << m.stretched_steps << ',' << m.max_target_distance_m << '\n';
  }
  return out.str();
}

std::vector<Outcome> simulateCase(PaperCase which, const PaperSetup& setup, const fs::path& dir, std::ostream& log) {
  std::vector<Outcome> outcomes;
  for (const PaperRun& run : paperRuns(which, setup)) {
    const fs::path run_dir = dir / run.name;
    const RunMetrics m = writeRun(run, run_dir);
    log << toString(which) << "/" << run.name << ": overshoot " << m.overshoot_m << " m, settling "
        << (m.settling_distance_m ? number(*m.settling_distance_m) + " m" : std::string("not settled"))
        << ", max kappa jump " << m.max_kappa_jump << " 1/m"
        << (m.fallback_steps() > 0 ? ", fallbacks " + std::to_string(m.fallback_steps()) : std::string())
        << (m.stretched_steps > 0 ? ", stretched " + std::to_string(m.stretched_steps) : std::string()) << "\n";
    outcomes.push_back({run, m, run_dir});
  }
  writeText(dir / "runs.csv", runsCsv(outcomes));
  return outcomes;
}

json caseFiguresWithRuns(PaperCase which, const std::vector<Outcome>& outcomes, const fs::path& dir) {
  json figures = json::array();
  for (const Outcome& o : outcomes) figures.push_back(runFigure(o.dir));
  for (const json& f : caseFigures(which, outcomes, dir)) figures.push_back(f);
  return figures;
}

// ------------------------------------------------------------ the report
constexpr double kMonotoneTolerance = 1e-3;    // [m]: overshoot changes below 1 mm are ties
constexpr double kContinuityTolerance = 1e-9;  // [1/m]

std::string metres(double value, int digits = 3) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << value;
  return out.str();
}

std::string settlingText(const RunMetrics& m) {
  return m.settling_distance_m ? metres(*m.settling_distance_m, 2) : std::string("not settled");
}

double settlingOrInfinity(const RunMetrics& m) {
  return m.settling_distance_m.value_or(std::numeric_limits<double>::infinity());
}

const Outcome& find(const std::vector<Outcome>& outcomes, ControllerKind kind, double v, double la) {
  for (const Outcome& o : outcomes)
    if (o.run.settings.kind == kind && o.run.settings.speed_mps == v && o.run.settings.lookahead_m == la) return o;
  throw std::logic_error("missing run " + std::string(toString(kind)) + " v " + number(v) + " la " + number(la));
}

std::string verdict(bool holds) { return holds ? "**holds**" : "**fails**"; }

// Monotone overshoot in LA for one controller at speed v: the steps that break it.
std::vector<std::string> monotoneBreaks(const std::vector<Outcome>& outcomes, ControllerKind kind, double v,
                                        const std::vector<double>& lookaheads, bool decreasing) {
  std::vector<std::string> breaks;
  for (std::size_t i = 0; i + 1 < lookaheads.size(); ++i) {
    const double a = find(outcomes, kind, v, lookaheads[i]).metrics.overshoot_m;
    const double b = find(outcomes, kind, v, lookaheads[i + 1]).metrics.overshoot_m;
    if (decreasing ? b > a + kMonotoneTolerance : b < a - kMonotoneTolerance)
      breaks.push_back("v " + number(v) + ": LA " + number(lookaheads[i]) + " → " + number(lookaheads[i + 1]) +
                       " m gives " + metres(a) + " → " + metres(b) + " m");
  }
  return breaks;
}

std::string joined(const std::vector<std::string>& items, std::size_t limit = 6) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < limit; ++i) out += (i ? "; " : "") + items[i];
  if (items.size() > limit) out += "; … (" + std::to_string(items.size()) + " in all)";
  return out;
}

std::vector<ClaimVerdict> squareClaims(const std::vector<Outcome>& square, const std::vector<Outcome>& sweep) {
  std::vector<ClaimVerdict> claims;
  std::vector<std::string> overshooting, dcc_worse, dcc_slower;
  std::size_t cells = 0;
  double worst_dcc = 0.0;
  for (double v : kSquareSpeeds) {
    for (double la : kSquareLookaheads) {
      ++cells;
      const RunMetrics& d = find(square, ControllerKind::dcc, v, la).metrics;
      const RunMetrics& p = find(square, ControllerKind::pure_pursuit, v, la).metrics;
      const std::string cell = "v " + number(v) + ", LA " + number(la);
      worst_dcc = std::max(worst_dcc, d.overshoot_m);
      if (d.overshoot_m >= kSettlingTolerance) overshooting.push_back(cell + ": " + metres(d.overshoot_m) + " m");
      if (d.overshoot_m > p.overshoot_m)
        dcc_worse.push_back(cell + ": DCC " + metres(d.overshoot_m) + " m > PP " + metres(p.overshoot_m) + " m");
      if (!(settlingOrInfinity(d) < settlingOrInfinity(p)))
        dcc_slower.push_back(cell + ": DCC " + settlingText(d) + " vs PP " + settlingText(p));
    }
  }
  claims.push_back({"DCC is over-damped on the square: it never leaves the square by " +
                        metres(kSettlingTolerance, 2) + " m or more",
                    overshooting.empty(),
                    overshooting.empty() ? "largest DCC overshoot " + metres(worst_dcc) + " m"
                                         : std::to_string(overshooting.size()) + " of " + std::to_string(cells) +
                                               " runs overshoot: " + joined(overshooting),
                    "over_damped"});
  claims.push_back({"DCC's overshoot is at most pure pursuit's at every v and LA", dcc_worse.empty(),
                    dcc_worse.empty() ? "all " + std::to_string(cells) + " cells"
                                      : std::to_string(dcc_worse.size()) + " of " + std::to_string(cells) +
                                            " cells fail: " + joined(dcc_worse),
                    "overshoot_vs_pp"});
  claims.push_back({"DCC settles in a shorter distance than pure pursuit at every v and LA (worst window)",
                    dcc_slower.empty(),
                    dcc_slower.empty() ? "all " + std::to_string(cells) + " cells"
                                       : std::to_string(dcc_slower.size()) + " of " + std::to_string(cells) +
                                             " cells fail: " + joined(dcc_slower),
                    "settling_vs_pp"});
  std::vector<std::string> dcc_breaks, pp_breaks;
  for (double v : kSquareSpeeds) {
    for (const auto& b : monotoneBreaks(square, ControllerKind::dcc, v, kSquareLookaheads, true)) dcc_breaks.push_back(b);
    for (const auto& b : monotoneBreaks(square, ControllerKind::pure_pursuit, v, kSquareLookaheads, false))
      pp_breaks.push_back(b);
  }
  const auto sweep_dcc = monotoneBreaks(sweep, ControllerKind::dcc, kSweepSpeed, kSweepLookaheads, true);
  const auto sweep_pp = monotoneBreaks(sweep, ControllerKind::pure_pursuit, kSweepSpeed, kSweepLookaheads, false);
  claims.push_back({"DCC's overshoot shrinks as LA grows, at every v (square grid, 1 mm ties allowed)",
                    dcc_breaks.empty(), dcc_breaks.empty() ? "non-increasing at every v" : joined(dcc_breaks),
                    "dcc_trend"});
  claims.push_back({"Pure pursuit's overshoot grows as LA grows, at every v (square grid)", pp_breaks.empty(),
                    pp_breaks.empty() ? "non-decreasing at every v" : joined(pp_breaks), "pp_trend"});
  claims.push_back({"The same two trends over the look-ahead sweep (v = " + number(kSweepSpeed) + " m/s, LA " +
                        number(kSweepLookaheads.front()) + "–" + number(kSweepLookaheads.back()) + " m)",
                    sweep_dcc.empty() && sweep_pp.empty(),
                    (sweep_dcc.empty() ? std::string("DCC non-increasing") : "DCC: " + joined(sweep_dcc)) + "; " +
                        (sweep_pp.empty() ? std::string("PP non-decreasing") : "PP: " + joined(sweep_pp)),
                    "sweep_trends"});
  return claims;
}

ClaimVerdict continuityClaim(const std::vector<const std::vector<Outcome>*>& cases) {
  double dcc_jump = 0.0, pp_min_jump = std::numeric_limits<double>::infinity();
  double max_sigma = 0.0, sigma_limit = 0.0;
  bool bounds_kept = true;
  for (const auto* outcomes : cases) {
    for (const Outcome& o : *outcomes) {
      if (isDcc(o.run)) {
        dcc_jump = std::max(dcc_jump, o.metrics.max_kappa_jump);
        max_sigma = std::max(max_sigma, o.metrics.max_abs_sigma);
        sigma_limit = std::max(sigma_limit, o.run.settings.bounds.sigma_max);
        bounds_kept = bounds_kept && o.metrics.max_abs_sigma <= o.run.settings.bounds.sigma_max * (1 + 1e-12) &&
                      o.metrics.max_abs_kappa <= o.run.settings.bounds.kappa_max * (1 + 1e-12);
      } else {
        pp_min_jump = std::min(pp_min_jump, o.metrics.max_kappa_jump);
      }
    }
  }
  return {"DCC's curvature is continuous and within its bounds in every run; pure pursuit's jumps",
          dcc_jump <= kContinuityTolerance && bounds_kept && pp_min_jump > kContinuityTolerance,
          "largest DCC κ jump " + number(dcc_jump) + " 1/m, \\|σ\\| ≤ " + number(max_sigma) + " 1/m² (bound " +
              number(sigma_limit) + "); smallest PP max κ jump per run " + metres(pp_min_jump) + " 1/m",
          "continuity"};
}

ClaimVerdict sharpnessClaim(const std::vector<Outcome>& line) {
  std::vector<const Outcome*> dcc = select(line, isDcc);
  bool faster = true;
  std::string turn, settle;
  const auto half_turn = [](const RunMetrics& m) {
    return m.half_turn_distance_m.value_or(std::numeric_limits<double>::infinity());
  };
  for (std::size_t i = 0; i < dcc.size(); ++i) {
    const RunMetrics& m = dcc[i]->metrics;
    const std::string sigma = "σmax " + number(dcc[i]->run.settings.bounds.sigma_max) + ": ";
    turn += (i ? ", " : "") + sigma +
            (m.half_turn_distance_m ? metres(*m.half_turn_distance_m, 2) + " m" : std::string("never"));
    settle += (i ? ", " : "") + sigma + settlingText(m) + (m.settling_distance_m ? " m" : "");
    if (i > 0 && !(half_turn(m) < half_turn(dcc[i - 1]->metrics))) faster = false;
  }
  return {"Line following: the higher the sharpness, the faster DCC turns toward the line", faster,
          "half-turn distance " + turn + " (settling on the line, not claimed by the paper: " + settle + ")",
          "sharpness"};
}

// The paper's square trends restricted to the sweep's look-aheads ≥ min_lookahead.
ClaimVerdict longLookaheadClaim(const std::vector<Outcome>& sweep, double min_lookahead) {
  std::vector<double> lookaheads;
  for (double la : kSweepLookaheads)
    if (la >= min_lookahead) lookaheads.push_back(la);
  ClaimVerdict claim{"Sweep at LA ≥ 2D = " + metres(min_lookahead, 2) +
                  " m only: DCC's overshoot ≤ PP's, shrinking with LA; PP's growing",
              false, "no look-ahead of the sweep is that long", "long_lookahead"};
  if (lookaheads.empty()) return claim;
  std::vector<std::string> problems = monotoneBreaks(sweep, ControllerKind::dcc, kSweepSpeed, lookaheads, true);
  for (const auto& b : monotoneBreaks(sweep, ControllerKind::pure_pursuit, kSweepSpeed, lookaheads, false))
    problems.push_back("PP " + b);
  std::string values;
  for (double la : lookaheads) {
    const double d = find(sweep, ControllerKind::dcc, kSweepSpeed, la).metrics.overshoot_m;
    const double p = find(sweep, ControllerKind::pure_pursuit, kSweepSpeed, la).metrics.overshoot_m;
    if (d > p) problems.push_back("LA " + number(la) + ": DCC " + metres(d) + " m > PP " + metres(p) + " m");
    values += (values.empty() ? "" : ", ") + std::string("LA ") + number(la) + ": " + metres(d) + " / " + metres(p);
  }
  claim.holds = problems.empty();
  claim.evidence = "overshoot DCC / PP [m]: " + values + (problems.empty() ? "" : "; fails: " + joined(problems));
  return claim;
}

std::string imageLink(const fs::path& root, const fs::path& file, const std::string& caption) {
  return "![" + caption + "](" + fs::relative(file, root).generic_string() + ")\n";
}


// The square's claims on one setup's square grid and sweep, the last two the
// long-look-ahead restriction and curvature continuity.
std::vector<ClaimVerdict> allSquareClaims(const std::vector<Outcome>& square, const std::vector<Outcome>& sweep) {
  std::vector<ClaimVerdict> claims = squareClaims(square, sweep);
  const ControllerSettings& s = square.front().run.settings;
  claims.push_back(longLookaheadClaim(sweep, 2.0 * quarterTurnExtent(s.bounds)));
  claims.push_back(continuityClaim({&square, &sweep}));
  return claims;
}

// ------------------------------------------------------------ the bounds study
struct Simulated {
  ClosedLoopRun closed;
  RunMetrics metrics;
};

Simulated simulate(const PaperRun& run) {
  const ReferencePath reference = ReferencePath::polyline(run.reference_points);
  ClosedLoopRun closed = runClosedLoop(reference, run.start, run.settings, run.max_duration_s);
  const RunMetrics metrics = measureRun(closed, reference, run.settings);
  return {std::move(closed), metrics};
}

// Runs already simulated in the study: pure pursuit sees κmax only, and the
// square grid and the sweep share their v = 1 runs.
using RunKey = std::tuple<ControllerKind, DccTarget, double, double, double, double, double>;
RunKey runKey(const ControllerSettings& s) {
  if (s.kind == ControllerKind::pure_pursuit)
    return {s.kind, DccTarget::shortest, s.bounds.kappa_max, 0.0, 0.0, s.speed_mps, s.lookahead_m};
  return {s.kind, s.target, s.bounds.kappa_max, s.bounds.sigma_min, s.bounds.sigma_max, s.speed_mps, s.lookahead_m};
}

// A case's runs without files; each run simulated once is also appended to `simulated`.
std::vector<Outcome> simulateWithoutFiles(PaperCase which, const PaperSetup& setup, std::map<RunKey, RunMetrics>& done,
                                          std::vector<Outcome>& simulated) {
  std::vector<Outcome> outcomes;
  for (const PaperRun& run : paperRuns(which, setup)) {
    auto [it, fresh] = done.try_emplace(runKey(run.settings));
    if (fresh) it->second = simulate(run).metrics;
    outcomes.push_back({run, it->second, {}});
    if (fresh) simulated.push_back(outcomes.back());
  }
  return outcomes;
}

// One cell's verdicts; the runs it simulated are appended to `runs` (see simulateWithoutFiles).
BoundsCell studyCell(const PaperSetup& setup, std::map<RunKey, RunMetrics>& done, std::vector<Outcome>& runs) {
  BoundsCell cell;
  cell.bounds = setup.bounds;
  cell.turn_extent_m = quarterTurnExtent(setup.bounds);
  const std::vector<Outcome> square = simulateWithoutFiles(PaperCase::square, setup, done, runs);
  const std::vector<Outcome> sweep = simulateWithoutFiles(PaperCase::lookahead, setup, done, runs);
  cell.claims = squareClaims(square, sweep);
  cell.claims.push_back(continuityClaim({&square, &sweep}));
  for (double la : kSquareLookaheads) {
    BoundsCell::AtLookahead at{la, true, true, true};
    for (double v : kSquareSpeeds) {
      const RunMetrics& d = find(square, ControllerKind::dcc, v, la).metrics;
      const RunMetrics& p = find(square, ControllerKind::pure_pursuit, v, la).metrics;
      at.over_damped = at.over_damped && d.overshoot_m < kSettlingTolerance;
      at.overshoot_vs_pp = at.overshoot_vs_pp && d.overshoot_m <= p.overshoot_m;
      at.settling_vs_pp = at.settling_vs_pp && settlingOrInfinity(d) < settlingOrInfinity(p);
    }
    cell.by_lookahead.push_back(at);
  }
  for (const auto* outcomes : {&square, &sweep}) {
    for (const Outcome& o : *outcomes) {
      if (isDcc(o.run)) {
        cell.worst_dcc_overshoot_m = std::max(cell.worst_dcc_overshoot_m, o.metrics.overshoot_m);
        cell.dcc_fallback_steps += o.metrics.fallback_steps();
      } else {
        cell.worst_pp_overshoot_m = std::max(cell.worst_pp_overshoot_m, o.metrics.overshoot_m);
      }
    }
  }
  return cell;
}

std::size_t holdingCount(const BoundsCell& cell) {
  return std::size_t(std::count_if(cell.claims.begin(), cell.claims.end(), [](const ClaimVerdict& c) { return c.holds; }));
}

// The cells that pass and have no other passing cell with both bounds at most theirs.
std::vector<std::size_t> smallestCells(const std::vector<BoundsCell>& cells,
                                       const std::function<bool(const BoundsCell&)>& passes) {
  std::vector<std::size_t> smallest;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (!passes(cells[i])) continue;
    const bool dominated = std::any_of(cells.begin(), cells.end(), [&](const BoundsCell& other) {
      return &other != &cells[i] && passes(other) && other.bounds.kappa_max <= cells[i].bounds.kappa_max &&
             other.bounds.sigma_max <= cells[i].bounds.sigma_max;
    });
    if (!dominated) smallest.push_back(i);
  }
  return smallest;
}

// The smallest holding cells, then the figures' cell (see BoundsStudy).
void chooseCells(BoundsStudy& study) {
  const auto& cells = study.cells;
  study.smallest_holding = smallestCells(cells, [](const BoundsCell& cell) { return cell.allHold(); });
  const auto better = [&](std::size_t a, std::size_t b) {  // a before b?
    if (study.smallest_holding.empty() && holdingCount(cells[a]) != holdingCount(cells[b]))
      return holdingCount(cells[a]) > holdingCount(cells[b]);
    return cells[a].turn_extent_m > cells[b].turn_extent_m;
  };
  std::vector<std::size_t> candidates = study.smallest_holding;
  if (candidates.empty())
    for (std::size_t i = 0; i < cells.size(); ++i) candidates.push_back(i);
  if (!candidates.empty()) study.chosen = *std::min_element(candidates.begin(), candidates.end(), better);
}

std::string boundsCsv(const BoundsStudy& study) {
  std::ostringstream out;
  out.precision(8);
  out << "kappa_max,sigma_min,sigma_max,target,turn_extent_m";
  if (!study.cells.empty())
    for (const ClaimVerdict& c : study.cells.front().claims) out << ',' << c.key;
  out << ",all_hold,worst_dcc_overshoot_m,worst_pp_overshoot_m,dcc_fallback_steps\n";
  for (const BoundsCell& cell : study.cells) {
    out << cell.bounds.kappa_max << ',' << cell.bounds.sigma_min << ',' << cell.bounds.sigma_max << ','
        << toString(study.grid.target) << ',' << cell.turn_extent_m;
    for (const ClaimVerdict& c : cell.claims) out << ',' << (c.holds ? "true" : "false");
    out << ',' << (cell.allHold() ? "true" : "false") << ',' << cell.worst_dcc_overshoot_m << ','
        << cell.worst_pp_overshoot_m << ',' << cell.dcc_fallback_steps << '\n';
  }
  return out.str();
}

std::string numbers(const std::vector<double>& values, const std::string& separator) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : separator) + number(v);
  return out;
}

std::string boundsText(const geometry::CurvatureBounds& b) {
  return "κmax = " + number(b.kappa_max) + " 1/m, σmax = " + number(b.sigma_max) + " 1/m²";
}

// The study's figures: a heat map per claim over κmax × σmax, and the per-run
// claims at each (2D, LA) of the square grid.
json boundsFigures(const BoundsStudy& study, const fs::path& dir) {
  const BoundsGrid& grid = study.grid;
  const std::size_t columns = grid.sigma_max.size();
  json extent = json::array(), claims = json::array();
  for (std::size_t k = 0; k < grid.kappa_max.size(); ++k) {
    json row = json::array();
    for (std::size_t j = 0; j < columns; ++j) row.push_back(study.cells[k * columns + j].turn_extent_m);
    extent.push_back(row);
  }
  for (std::size_t c = 0; c < study.cells.front().claims.size(); ++c) {
    json holds = json::array();
    for (std::size_t k = 0; k < grid.kappa_max.size(); ++k) {
      json row = json::array();
      for (std::size_t j = 0; j < columns; ++j) row.push_back(study.cells[k * columns + j].claims[c].holds);
      holds.push_back(row);
    }
    claims.push_back({{"title", study.cells.front().claims[c].statement}, {"holds", holds}});
  }
  json panels = json::array();
  const std::vector<std::pair<std::string, bool BoundsCell::AtLookahead::*>> per_run{
      {"DCC over-damped (overshoot < 0.05 m) at every v", &BoundsCell::AtLookahead::over_damped},
      {"DCC overshoot ≤ PP's at every v", &BoundsCell::AtLookahead::overshoot_vs_pp},
      {"DCC settles sooner than PP at every v", &BoundsCell::AtLookahead::settling_vs_pp}};
  for (const auto& [title, member] : per_run) {
    json points = json::array();
    for (const BoundsCell& cell : study.cells)
      for (const BoundsCell::AtLookahead& at : cell.by_lookahead)
        points.push_back({{"two_d", 2.0 * cell.turn_extent_m}, {"la", at.lookahead_m}, {"holds", at.*member}});
    panels.push_back({{"title", title}, {"points", points}});
  }
  const BoundsCell& chosen = study.cells[study.chosen];
  const std::string target = std::string(toString(grid.target)) + " DCC, σmin " + number(grid.sigma_min) + " 1/m²";
  return json::array(
      {{{"kind", "bounds"},
        {"output", (dir / "claims.png").string()},
        {"title", "Square claims by bounds (" + target + "); cell text: 2D [m]"},
        {"kappa_max", grid.kappa_max},
        {"sigma_max", grid.sigma_max},
        {"extent", extent},
        {"claims", claims},
        {"chosen", {chosen.bounds.kappa_max, chosen.bounds.sigma_max}}},
       {{"kind", "extent"},
        {"output", (dir / "extent.png").string()},
        {"title", "Per-run square claims against 2D(κmax, σmax) and LA (" + target + ")"},
        {"panels", panels}}});
}

// The study as a markdown section; links relative to `root`.
std::string boundsMarkdown(const fs::path& root, const fs::path& dir, const BoundsStudy& study) {
  const BoundsGrid& grid = study.grid;
  std::ostringstream md;
  md << "Grid: κmax ∈ {" << numbers(grid.kappa_max, ", ") << "} 1/m × σmax ∈ {" << numbers(grid.sigma_max, ", ")
     << "} 1/m², σmin = " << number(grid.sigma_min) << " 1/m², α = 1 (every clothoid at σmax), target: "
     << toString(grid.target) << " DCC. Each cell runs the square grid (v ∈ {0.5, 1, 2} m/s × LA ∈ {1, 1.5, 2, 3} "
        "m) and the look-ahead sweep (v = 1 m/s, LA 1–5 m), DCC and pure pursuit (which takes κmax only), and "
        "checks the square claims on them. D is the extent of a 90° DCC turn at the cell's bounds; the shortest "
        "DCC into a corner loops unless LA ≥ 2D.\n\n";
  md << "| claim | cells where it holds | smallest bounds where it holds (2D [m]) |\n|---|---|---|\n";
  for (std::size_t c = 0; c < study.cells.front().claims.size(); ++c) {
    std::size_t n = 0;
    for (const BoundsCell& cell : study.cells) n += cell.claims[c].holds;
    std::string smallest;
    for (std::size_t i : smallestCells(study.cells, [c](const BoundsCell& cell) { return cell.claims[c].holds; }))
      smallest += (smallest.empty() ? "" : "; ") + boundsText(study.cells[i].bounds) + " (" +
                  metres(2 * study.cells[i].turn_extent_m, 2) + ")";
    md << "| " << study.cells.front().claims[c].statement << " | " << n << " of " << study.cells.size() << " | "
       << (smallest.empty() ? std::string("none") : smallest) << " |\n";
  }
  md << "\nClaims holding per cell (of " << study.cells.front().claims.size()
     << "; **bold**: all), with 2D [m]:\n\n| κmax \\\\ σmax |";
  for (double sigma : grid.sigma_max) md << ' ' << number(sigma) << " |";
  md << "\n|---|";
  for (std::size_t j = 0; j < grid.sigma_max.size(); ++j) md << "---|";
  md << "\n";
  for (std::size_t k = 0; k < grid.kappa_max.size(); ++k) {
    md << "| " << number(grid.kappa_max[k]) << " |";
    for (std::size_t j = 0; j < grid.sigma_max.size(); ++j) {
      const BoundsCell& cell = study.cells[k * grid.sigma_max.size() + j];
      const std::string count = std::to_string(holdingCount(cell));
      md << ' ' << (cell.allHold() ? "**" + count + "**" : count) << " (" << metres(2 * cell.turn_extent_m, 2)
         << ") |";
    }
    md << "\n";
  }
  md << "\n";
  if (study.smallest_holding.empty()) {
    md << "**No cell of the grid has every square claim hold.**";
  } else {
    md << "**The smallest bounds for which every square claim holds** (no other holding cell has both bounds at "
          "most these): ";
    for (std::size_t i = 0; i < study.smallest_holding.size(); ++i) {
      const BoundsCell& cell = study.cells[study.smallest_holding[i]];
      md << (i ? "; " : "") << boundsText(cell.bounds) << " (2D = " << metres(2 * cell.turn_extent_m, 2) << " m)";
    }
    md << ".";
  }
  const BoundsCell& chosen = study.cells[study.chosen];
  md << " The study's chosen cell (" << (study.smallest_holding.empty()
                                             ? "the most claims holding, the least agile among ties"
                                             : "of those, the least agile: the largest turn extent")
     << "): " << boundsText(chosen.bounds) << ", 2D = " << metres(2 * chosen.turn_extent_m, 2)
     << " m (a turning radius of " << metres(1.0 / chosen.bounds.kappa_max, 2)
     << " m and, at the square's fastest v = " << number(kSquareSpeeds.back()) << " m/s, a lateral jerk v³σmax of "
     << number(std::pow(kSquareSpeeds.back(), 3) * chosen.bounds.sigma_max) << " m/s³); there "
     << holdingCount(chosen) << " of " << chosen.claims.size() << " claims hold";
  std::vector<std::string> failing;
  for (const ClaimVerdict& c : chosen.claims)
    if (!c.holds) failing.push_back(c.statement + " (" + c.evidence + ")");
  md << (failing.empty() ? std::string(".") : "; failing: " + joined(failing, failing.size()) + ".") << "\n\n";
  md << imageLink(root, dir / "claims.png", "square claims by kappa_max and sigma_max")
     << imageLink(root, dir / "extent.png", "per-run claims against 2D and LA")
     << "\nEvery cell's verdicts are in " << fs::relative(dir / "bounds.csv", root).generic_string()
     << ", every run's figures in " << fs::relative(dir / "runs.csv", root).generic_string()
     << " (pure pursuit's once per κmax: it does not see σ).\n";
  return md.str();
}

BoundsStudy studyBounds(const BoundsGrid& grid, const fs::path& dir, const PlotTool& plot, std::ostream& log) {
  validate(grid);
  fs::create_directories(dir);
  BoundsStudy study;
  study.grid = grid;
  std::map<RunKey, RunMetrics> done;
  std::vector<Outcome> runs;
  for (double kappa_max : grid.kappa_max) {
    for (double sigma_max : grid.sigma_max) {
      const PaperSetup setup{{kappa_max, grid.sigma_min, sigma_max}, grid.target};
      study.cells.push_back(studyCell(setup, done, runs));
      const BoundsCell& cell = study.cells.back();
      log << "bounds/" << boundsText(cell.bounds) << ": 2D " << metres(2 * cell.turn_extent_m, 2) << " m, "
          << holdingCount(cell) << " of " << cell.claims.size() << " claims hold\n";
    }
  }
  chooseCells(study);
  writeText(dir / "bounds.csv", boundsCsv(study));
  writeText(dir / "runs.csv", runsCsv(runs));
  drawFigures(boundsFigures(study, dir), dir, plot, log);
  return study;
}

// ------------------------------------------------------------ the report
// The square grid and the sweep of one setup, with their files and figures.
struct Variant {
  std::string title;
  PaperSetup setup;
  std::vector<Outcome> square, sweep;
  fs::path square_dir, sweep_dir;
  std::vector<ClaimVerdict> claims;
};

std::string setupTitle(const PaperSetup& setup) {
  return boundsText(setup.bounds) + ", " + std::string(toString(setup.target)) + " DCC";
}

DccTarget otherTarget(DccTarget target) {
  return target == DccTarget::shortest ? DccTarget::loop_free : DccTarget::shortest;
}

std::string squareTable(const std::vector<Outcome>& square) {
  std::ostringstream md;
  md << "| v [m/s] | LA [m] | DCC overshoot [m] | PP overshoot [m] | DCC settling [m] | PP settling [m] | "
        "DCC max κ jump [1/m] | PP max κ jump [1/m] | DCC fallback periods | DCC stretched periods |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (double v : kSquareSpeeds) {
    for (double la : kSquareLookaheads) {
      const RunMetrics& d = find(square, ControllerKind::dcc, v, la).metrics;
      const RunMetrics& p = find(square, ControllerKind::pure_pursuit, v, la).metrics;
      md << "| " << number(v) << " | " << number(la) << " | " << metres(d.overshoot_m) << " | "
         << metres(p.overshoot_m) << " | " << settlingText(d) << " | " << settlingText(p) << " | "
         << number(d.max_kappa_jump) << " | " << metres(p.max_kappa_jump) << " | " << d.fallback_steps()
         << (d.reached_end ? "" : " (did not finish)") << " | " << d.stretched_steps << " |\n";
    }
  }
  return md.str();
}

std::string sweepTable(const std::vector<Outcome>& sweep) {
  std::ostringstream md;
  md << "| LA [m] | DCC overshoot [m] | PP overshoot [m] | DCC settling [m] | PP settling [m] | DCC fallback "
        "periods | DCC stretched periods (farthest target [m]) |\n|---|---|---|---|---|---|---|\n";
  for (double la : kSweepLookaheads) {
    const RunMetrics& d = find(sweep, ControllerKind::dcc, kSweepSpeed, la).metrics;
    const RunMetrics& p = find(sweep, ControllerKind::pure_pursuit, kSweepSpeed, la).metrics;
    md << "| " << number(la) << " | " << metres(d.overshoot_m) << " | " << metres(p.overshoot_m) << " | "
       << settlingText(d) << " | " << settlingText(p) << " | " << d.fallback_steps()
       << (d.reached_end ? "" : " (did not finish)") << " | " << d.stretched_steps << " ("
       << metres(d.max_target_distance_m, 1) << ") |\n";
  }
  return md.str();
}

// A bounds study and where its files are.
struct StudyFiles {
  const BoundsStudy* study;
  fs::path dir;
};

// "holds in 3 of 56 cells of the bounds study (shortest DCC)"; empty if the study has no such claim.
std::string studyCount(const StudyFiles& files, const std::string& key) {
  const BoundsStudy& study = *files.study;
  const auto& claims = study.cells.front().claims;
  const auto in_study = std::find_if(claims.begin(), claims.end(), [&](const ClaimVerdict& c) { return c.key == key; });
  if (in_study == claims.end()) return "";
  const std::size_t index = std::size_t(in_study - claims.begin());
  std::size_t cells = 0;
  for (const BoundsCell& cell : study.cells) cells += cell.claims[index].holds;
  return std::to_string(cells) + " of " + std::to_string(study.cells.size()) + " cells of the bounds study (" +
         std::string(toString(study.grid.target)) + " DCC)";
}

// "κmax = 10 1/m, σmax = 50 1/m² (2D = 0.42 m) or …" for the given cells.
std::string cellsText(const BoundsStudy& study, const std::vector<std::size_t>& cells) {
  std::string out;
  for (std::size_t i : cells)
    out += (out.empty() ? "" : " or ") + boundsText(study.cells[i].bounds) + " (2D = " +
           metres(2 * study.cells[i].turn_extent_m, 2) + " m)";
  return out;
}

// The answer first: how many square claims hold for each setup, and where the
// bounds studies find them holding.
std::string inShort(const std::vector<Variant>& variants, const std::vector<StudyFiles>& studies) {
  const auto held = [](const std::vector<ClaimVerdict>& claims) {
    const auto n = std::count_if(claims.begin(), claims.end(), [](const ClaimVerdict& c) { return c.holds; });
    return std::to_string(n) + " of " + std::to_string(claims.size());
  };
  std::ostringstream md;
  md << "## In short\n\n";
  for (const Variant& v : variants) {
    std::vector<std::string> holding;
    for (const ClaimVerdict& c : v.claims)
      if (c.holds) holding.push_back(c.key);
    double worst = 0.0;
    for (const auto* outcomes : {&v.square, &v.sweep})
      for (const Outcome& o : *outcomes)
        if (isDcc(o.run)) worst = std::max(worst, o.metrics.overshoot_m);
    md << "- " << v.title << ": " << held(v.claims) << " square claims hold"
       << (holding.empty() ? std::string() : " (" + joined(holding, holding.size()) + ")")
       << "; DCC's largest overshoot " << metres(worst) << " m.\n";
  }
  for (const StudyFiles& files : studies) {
    const BoundsStudy& study = *files.study;
    md << "- Bounds study, " << toString(study.grid.target) << " DCC, " << study.cells.size() << " cells (κmax "
       << numbers(study.grid.kappa_max, ", ") << " 1/m × σmax " << numbers(study.grid.sigma_max, ", ") << " 1/m²): ";
    if (study.smallest_holding.empty()) {
      md << "no cell has every square claim hold; at most " << held(study.cells[study.chosen].claims) << " (at "
         << boundsText(study.cells[study.chosen].bounds) << ")";
    } else {
      md << "every square claim holds in "
         << std::count_if(study.cells.begin(), study.cells.end(), [](const BoundsCell& cell) { return cell.allHold(); })
         << " cells, the smallest " << cellsText(study, study.smallest_holding);
    }
    const auto& claims = study.cells.front().claims;
    for (std::size_t c = 0; c < claims.size(); ++c) {
      if (claims[c].key != "over_damped") continue;
      const std::vector<std::size_t> smallest =
          smallestCells(study.cells, [c](const BoundsCell& cell) { return cell.claims[c].holds; });
      const auto n = std::count_if(study.cells.begin(), study.cells.end(),
                                   [c](const BoundsCell& cell) { return cell.claims[c].holds; });
      md << "; DCC is over-damped in " << n << " cells"
         << (smallest.empty() ? std::string() : ", the smallest " + cellsText(study, smallest));
    }
    md << ".\n";
  }
  md << "\nThe claim keys are bounds.csv's columns; a setup is checked on eight claims, the study's seven and the "
        "sweep restricted to LA ≥ 2D (long_lookahead); the tables below give each claim in full with its "
        "evidence.\n\n";
  return md.str();
}

std::string reportMarkdown(const fs::path& root, const std::vector<Outcome>& line,
                           const std::vector<Outcome>& waypoints, const std::vector<Variant>& variants,
                           const std::vector<StudyFiles>& studies) {
  const BoundsStudy& study = *studies.front().study;
  const Variant& main = variants.front();
  const std::vector<Outcome>& square = main.square;
  const std::vector<Outcome>& sweep = main.sweep;
  const geometry::CurvatureBounds& bounds = main.setup.bounds;
  std::ostringstream md;
  const double extent = quarterTurnExtent(bounds);
  md << "# The paper's experiments, reproduced\n\n"
     << "Girbés, Armesto, Tornero, *Continuous-Curvature Control of Mobile Robots with Constrained "
        "Kinematics*, IFAC 2011, §3. Generated by `ccpilot paper all --out "
     << root.generic_string()
     << "` (deterministic: the same build writes the same numbers; about a minute of CPU); do not edit by "
        "hand.\n\n"
     << inShort(variants, studies) << "## Set-up\n\n"
     << "- Exact kinematic simulation of eq. 1 at constant speed: every control period (T = " << number(kPeriod)
     << " s) the vehicle drives the commanded curvature/sharpness profile in closed form (clothoids, arcs, "
        "lines), no integration error.\n"
     << "- Bounds of the square and the look-ahead sweep: " << setupTitle(main.setup) << ", σmin = "
     << number(bounds.sigma_min)
     << " 1/m² (the paper's, from its line-following case, unless given with --kappa-max, --sigma-min, "
        "--sigma-max; the paper states none for the square). Line and way-points: κmax = 1 1/m, σ ∈ [0.1, 1] 1/m² "
        "(line case σmax 0.25, 0.5, 1). α = 1 for every clothoid, so each clothoid uses σmax (the paper's "
        "\"paths with different sharpness\").\n"
     << "- Target (both controllers): the reference configuration at arc length s + LA, s the vehicle's "
        "progress along the reference (its projection, searched only ahead of the previous one, within LA + 1 m).\n"
     << "- DCC: every period the shortest DCC path (planDcc) from the vehicle's (x, y, θ, κ) to the target "
        "(with the reference heading and curvature there); the first v·T metres are driven. When the planner "
        "has no solution: the rest of the last plan, else the target at 2·LA, else κ unwound toward 0 at σmax "
        "for one period (all logged in summary.json, counted as fallback periods below).\n"
     << "- Target choice (`--target`): *shortest* is the above. *loop-free* reads the paper's \"a target "
        "configuration is selected by finding a point that is at least separated a given Look-Ahead distance LA "
        "... satisfying specific application conditions (in order to discard multiple solutions)\" (§2.3) as: "
        "when the shortest DCC to s + LA winds a full turn (its net heading change ∫κ ds is not the target's "
        "heading change wrapped to (−π, π]), the target moves on along the reference "
     << number(kStretchStep) << " m at a time, at most " << number(kMaxStretch)
     << " m beyond LA, until the shortest DCC to it does not (none: the looping path to s + LA is driven). "
        "Periods driven to a moved target are counted as stretched periods.\n"
     << "- Pure pursuit: κ = 2 sin α / d toward the target at s + LA (d its distance), clipped to κmax, held "
        "for the period.\n"
     << "- Overshoot: the largest distance right of the reference (outside the counter-clockwise square). "
        "Settling: after the start and after each corner, the distance driven until |cross-track| stays below "
     << metres(kSettlingTolerance, 2)
     << " m up to where the target reaches the next corner (next corner − LA); the table gives the worst over "
        "the run, \"not settled\" when some window never settles. Max κ jump: the largest curvature "
        "discontinuity at a period boundary. Half-turn distance (line case): the distance driven until the "
        "heading error to the reference is first half its initial value.\n\n";

  std::vector<ClaimVerdict> claims = main.claims;
  claims.back() = continuityClaim({&line, &waypoints, &square, &sweep});  // over every case, not the square's only
  claims.push_back(sharpnessClaim(line));
  md << "## Claims at " << setupTitle(main.setup) << "\n\n| claim | verdict | evidence |\n|---|---|---|\n";
  for (const ClaimVerdict& c : claims)
    md << "| " << c.statement << " | " << verdict(c.holds) << " | " << c.evidence << " |\n";

  md << "\n## Which bounds and target choice each square claim holds for\n\n"
     << "| claim |";
  for (const Variant& v : variants) md << ' ' << v.title << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < variants.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t c = 0; c < main.claims.size(); ++c) {
    md << "| " << main.claims[c].statement << " |";
    for (const Variant& v : variants) md << ' ' << verdict(v.claims[c].holds) << " |";
    md << "\n";
  }
  md << "\nIn words:\n\n";
  for (std::size_t c = 0; c < main.claims.size(); ++c) {
    std::string holds, fails;
    for (const Variant& v : variants) {
      std::string& list = v.claims[c].holds ? holds : fails;
      list += (list.empty() ? "" : "; ") + v.title;
    }
    md << "- " << main.claims[c].statement << ": holds at " << (holds.empty() ? "none of these" : holds)
       << "; fails at " << (fails.empty() ? "none of these" : fails);
    for (const StudyFiles& files : studies)
      if (const std::string count = studyCount(files, main.claims[c].key); !count.empty())
        md << "; holds in " << count;
    md << ".\n";
  }
  for (std::size_t i = 1; i < variants.size(); ++i) {
    md << "\n### Evidence at " << variants[i].title << "\n\n| claim | verdict | evidence |\n|---|---|---|\n";
    for (const ClaimVerdict& c : variants[i].claims)
      md << "| " << c.statement << " | " << verdict(c.holds) << " | " << c.evidence << " |\n";
  }

  double pp_worst = 0.0;
  for (const Outcome& o : square)
    if (!isDcc(o.run)) pp_worst = std::max(pp_worst, o.metrics.overshoot_m);
  md << "\n## Why (where a claim fails)\n\n"
     << "A 90° DCC turn at " << boundsText(bounds) << " (σ = σmax) needs D = " << metres(extent)
     << " m both before and beside the corner (clothoid, arc, clothoid between two lines). The target is on "
        "the next edge only once the vehicle is within LA of the corner, and the DCC to it can turn left "
        "without looping only while the vehicle is still at least D before the corner and the target at least "
        "D past it, which needs LA ≥ 2D = "
     << metres(2 * extent)
     << " m. Below that, the shortest DCC path to the target is a loop the other way, outside the square, "
        "which the controller follows faithfully: κ stays continuous and within bounds, but the motion is not "
        "over-damped. At larger look-aheads the target can be reached without a loop, but the shortest DCC "
        "from before the corner to a target on the next edge with that edge's heading swings outward first "
        "(a short right turn, then the left turn), so DCC still leaves the square, by decimetres (the sweep's "
        "table). Stretching the look-ahead until the DCC is loop-free (the loop-free target) removes the loops "
        "but not that outward swing. Pure pursuit has no such constraint: it saturates at κmax and cuts back to "
        "the edge (largest square overshoot "
     << metres(pp_worst)
     << " m). The paper does not give its bounds for the square; a turn extent small compared with LA is "
        "what its claims need, which the bounds study below measures.\n\n"
     << "With bounds far above the paper's (2D well below the shortest LA), DCC stays within centimetres of the "
        "square and below pure pursuit's overshoot, but both controllers then cut each corner toward a target LA "
        "ahead: the shortest DCC to a target on the edge with the edge's heading is nearly a straight line to it, "
        "so the vehicle approaches the edge no faster than the target recedes, and at LA ≥ 2 m neither controller "
        "settles to 5 cm before the target reaches the next corner. The settling claim counts that as a failure "
        "(\"not settled\" for both is not \"DCC sooner\"); at LA ≤ 1.5 m DCC does settle sooner there. The "
        "monotone-overshoot claim for DCC fails there only by millimetres against overshoots of 1–5 cm (one "
        "control period at v = 2 m/s is 0.2 m). The evidence tables above give the numbers.\n\n";

  md << "## Where the square claims hold: the bounds study\n\n"
     << boundsMarkdown(root, studies.front().dir, study);
  for (std::size_t i = 1; i < studies.size(); ++i)
    md << "\n### The same study with the " << toString(studies[i].study->grid.target) << " target\n\n"
       << boundsMarkdown(root, studies[i].dir, *studies[i].study);

  const Variant& at_bounds = variants[2];
  md << "\n## Square (fig. 7): controller × v × LA\n\n"
     << "Left: " << main.title << " (" << fs::relative(main.square_dir, root).generic_string() << "/); right: "
     << at_bounds.title << " (" << fs::relative(at_bounds.square_dir, root).generic_string() << "/).\n\n"
     << "| " << main.title << " | " << at_bounds.title << " |\n|---|---|\n";
  const auto inline_image = [&](const fs::path& file, const std::string& caption) {
    std::string link = imageLink(root, file, caption);
    link.pop_back();  // inside a table cell
    return link;
  };
  for (double la : kSquareLookaheads) {
    const std::string file = "paths_la" + number(la) + ".png";
    md << "| " << inline_image(main.square_dir / file, "square, LA = " + number(la) + " m") << " | "
       << inline_image(at_bounds.square_dir / file, "square, LA = " + number(la) + " m, " + at_bounds.title)
       << " |\n";
  }
  md << "\n### " << main.title << "\n\n" << squareTable(square);
  md << "\n### " << at_bounds.title << "\n\n" << squareTable(at_bounds.square);

  md << "\n## Look-ahead sweep (fig. 8): square, v = " << number(kSweepSpeed) << " m/s\n\n"
     << "| " << main.title << " | " << at_bounds.title << " |\n|---|---|\n";
  for (const auto& [file, caption] : {std::pair<std::string, std::string>{"sweep.png", "overshoot and settling vs LA"},
                                      {"paths.png", "paths over the look-ahead sweep"}})
    md << "| " << inline_image(main.sweep_dir / file, caption) << " | "
       << inline_image(at_bounds.sweep_dir / file, caption + ", " + at_bounds.title) << " |\n";
  md << "\n### " << main.title << "\n\n" << sweepTable(sweep);
  md << "\n### " << at_bounds.title << "\n\n" << sweepTable(at_bounds.sweep);
  for (const Variant& v : variants) {
    if (&v == &main || &v == &at_bounds) continue;
    md << "\n### The other target choice: " << v.title << "\n\n" << squareTable(v.square) << "\n"
       << sweepTable(v.sweep) << "\n"
       << inline_image(v.square_dir / ("paths_la" + number(kFigureLookahead) + ".png"),
                       "square, LA = " + number(kFigureLookahead) + " m, " + v.title)
       << "\n" << inline_image(v.sweep_dir / "sweep.png", "sweep, " + v.title) << "\n";
  }

  const auto small_table = [&](const std::vector<Outcome>& outcomes) {
    md << "| run | half-turn distance [m] | overshoot [m] | settling [m] | final cross-track [m] | "
          "max \\|κ\\| [1/m] | max \\|σ\\| [1/m²] | max κ jump [1/m] |\n|---|---|---|---|---|---|---|---|\n";
    for (const Outcome& o : outcomes) {
      const RunMetrics& m = o.metrics;
      md << "| " << o.run.label << " | "
         << (m.half_turn_distance_m ? metres(*m.half_turn_distance_m, 2) : std::string("—")) << " | "
         << metres(m.overshoot_m) << " | " << settlingText(m) << " | "
         << metres(m.final_cross_track_m) << " | " << metres(m.max_abs_kappa) << " | " << metres(m.max_abs_sigma)
         << " | " << number(m.max_kappa_jump) << " |\n";
    }
  };
  md << "\n## Line following (fig. 6): start (0, 5, −135°, 0), LA = 10 m, v = 1 m/s\n\n";
  small_table(line);
  md << "\n" << imageLink(root, root / "line" / "overview.png", "line following");
  md << "\n## Way-points (fig. 5a): " << kWaypoints.size() << " way-points, LA = 3 m, v = 1 m/s\n\n";
  small_table(waypoints);
  md << "\n" << imageLink(root, root / "waypoints" / "overview.png", "way-points");
  md << "\nEach run's directory <case>/<run>/ holds summary.json (its figures, parameters and fallback log), "
        "path.png, kappa.png and sigma.png (the paper's bounds' cases only), and trajectory.csv and "
        "reference.csv, which the repository does not keep; each case's table of figures is <case>/runs.csv.\n";
  return md.str();
}

}  // namespace

double quarterTurnExtent(const geometry::CurvatureBounds& bounds) {
  constexpr double kFar = 100.0;  // [m], lines long enough for any bounds the study takes
  const geometry::PlanResult turn =
      geometry::planScc({0, 0, 0, 0}, {kFar, kFar, kPi / 2, 0}, bounds, kSharpest.a1, kSharpest.a2);
  if (!turn.ok()) throw std::logic_error("quarter turn: " + turn.message);
  return kFar - turn.path.segments().front().length;
}

bool BoundsCell::allHold() const {
  return !claims.empty() && std::all_of(claims.begin(), claims.end(), [](const ClaimVerdict& c) { return c.holds; });
}

void validate(const BoundsGrid& grid) {
  const auto check = [](const std::vector<double>& values, const std::string& name, double at_least) {
    if (values.empty()) throw std::invalid_argument("bounds grid: " + name + " has no values");
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!(values[i] > 0.0) || !std::isfinite(values[i]) || values[i] < at_least)
        throw std::invalid_argument("bounds grid: " + name + " value " + number(values[i]) +
                                    " must be finite, > 0 and >= " + number(at_least));
      if (i > 0 && !(values[i] > values[i - 1]))
        throw std::invalid_argument("bounds grid: " + name + " must be strictly increasing (got " +
                                    number(values[i - 1]) + " then " + number(values[i]) + ")");
    }
  };
  if (!(grid.sigma_min > 0.0) || !std::isfinite(grid.sigma_min))
    throw std::invalid_argument("bounds grid: sigma_min must be finite and > 0 (got " + number(grid.sigma_min) + ")");
  check(grid.kappa_max, "kappa_max", 0.0);
  check(grid.sigma_max, "sigma_max", grid.sigma_min);
}

BoundsStudy runBoundsStudy(const BoundsGrid& grid, const fs::path& dir, const PlotTool& plot, std::ostream& log) {
  BoundsStudy study = studyBounds(grid, dir, plot, log);
  writeText(dir / "BOUNDS.md", "# Where the paper's square claims hold\n\nGenerated by `ccpilot paper bounds --out " +
                                   dir.generic_string() + " --kappa-grid " + numbers(grid.kappa_max, ",") +
                                   " --sigma-grid " + numbers(grid.sigma_max, ",") + " --sigma-min " +
                                   number(grid.sigma_min) + " --target " + std::string(toString(grid.target)) +
                                   "`; do not edit by hand.\n\n" + boundsMarkdown(dir, dir, study));
  log << "wrote " << (dir / "BOUNDS.md").string() << "\n";
  return study;
}

RunMetrics writeRun(const PaperRun& run, const fs::path& dir) {
  const Simulated simulated = simulate(run);
  fs::create_directories(dir);
  writeText(dir / "trajectory.csv", trajectoryCsv(simulated.closed, run.settings.speed_mps));
  writeText(dir / "reference.csv", referenceCsv(run.reference_points));
  writeText(dir / "summary.json", summaryJson(run, simulated.closed, simulated.metrics).dump(2) + "\n");
  return simulated.metrics;
}

void runSinglePaperRun(const PaperRun& run, const fs::path& dir, const PlotTool& plot, std::ostream& log) {
  const RunMetrics m = writeRun(run, dir);
  log << run.name << ": overshoot " << m.overshoot_m << " m, settling "
      << (m.settling_distance_m ? number(*m.settling_distance_m) + " m" : std::string("not settled"))
      << ", max kappa jump " << m.max_kappa_jump << " 1/m\n";
  drawFigures(json::array({runFigure(dir)}), dir, plot, log);
}

void runPaperCase(PaperCase which, const PaperSetup& setup, const fs::path& dir, const PlotTool& plot,
                  std::ostream& log) {
  fs::create_directories(dir);
  const std::vector<Outcome> outcomes = simulateCase(which, setup, dir, log);
  drawFigures(caseFiguresWithRuns(which, outcomes, dir), dir, plot, log);
}

void runAllPaperCases(const fs::path& dir, const PlotTool& plot, std::ostream& log, const PaperSetup& setup,
                      const BoundsGrid& grid) {
  fs::create_directories(dir);
  json figures = json::array();
  const auto simulate_case = [&](PaperCase which, const PaperSetup& s, const fs::path& case_dir, bool run_plots) {
    std::vector<Outcome> outcomes = simulateCase(which, s, case_dir, log);
    const json case_figures = run_plots ? caseFiguresWithRuns(which, outcomes, case_dir)
                                        : caseFigures(which, outcomes, case_dir);
    for (const json& f : case_figures) figures.push_back(f);
    return outcomes;
  };
  const std::vector<Outcome> line = simulate_case(PaperCase::line, {}, dir / "line", true);
  const std::vector<Outcome> waypoints = simulate_case(PaperCase::waypoints, {}, dir / "waypoints", true);
  const fs::path study_dir = dir / "bounds";
  const BoundsStudy study = studyBounds(grid, study_dir, plot, log);
  BoundsGrid other_grid = grid;
  other_grid.target = otherTarget(grid.target);
  const fs::path other_study_dir = dir / ("bounds_" + std::string(toString(other_grid.target)));
  const BoundsStudy other_study = studyBounds(other_grid, other_study_dir, plot, log);
  const PaperSetup other{setup.bounds, otherTarget(setup.target)};
  const PaperSetup chosen{study.cells[study.chosen].bounds, setup.target};
  const PaperSetup chosen_other{chosen.bounds, other.target};
  // The paper-like bounds first (with every run's plots), then the study's chosen bounds.
  std::vector<Variant> variants{{setupTitle(setup), setup, {}, {}, dir / "square", dir / "lookahead", {}},
                                {setupTitle(other), other, {}, {}, dir / ("square_" + std::string(toString(other.target))),
                                 dir / ("lookahead_" + std::string(toString(other.target))), {}},
                                {setupTitle(chosen), chosen, {}, {}, dir / "square_chosen_bounds",
                                 dir / "lookahead_chosen_bounds", {}},
                                {setupTitle(chosen_other), chosen_other, {}, {},
                                 dir / ("square_chosen_bounds_" + std::string(toString(other.target))),
                                 dir / ("lookahead_chosen_bounds_" + std::string(toString(other.target))), {}}};
  for (Variant& v : variants) {
    const bool run_plots = &v == &variants.front();
    v.square = simulate_case(PaperCase::square, v.setup, v.square_dir, run_plots);
    v.sweep = simulate_case(PaperCase::lookahead, v.setup, v.sweep_dir, run_plots);
    v.claims = allSquareClaims(v.square, v.sweep);
  }
  writeText(dir / "REPORT.md", reportMarkdown(dir, line, waypoints, variants, {{&study, study_dir},
                                                                               {&other_study, other_study_dir}}));
  drawFigures(figures, dir, plot, log);
  log << "wrote " << (dir / "REPORT.md").string() << "\n";
}

}  // namespace ccpilot::control
