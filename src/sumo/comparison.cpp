#include "ccpilot/sumo/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

std::string csvNumber(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

std::string csvOptional(const std::optional<double>& value) { return value ? csvNumber(*value) : ""; }
std::string tableOptional(const std::optional<double>& value) { return value ? formatFigure(*value) : "—"; }

}  // namespace

const std::vector<std::string>& knownControllers() {
  static const std::vector<std::string> names{"dcc", "pp", "sumo-instant", "sumo-duration", "sumo-sl2015"};
  return names;
}

std::vector<std::string> controllerRunArgs(const std::string& controller) {
  if (controller == "dcc" || controller == "pp") return {"--controller", controller};
  const std::string prefix = "sumo-";
  if (controller.rfind(prefix, 0) == 0) {
    const std::string model = controller.substr(prefix.size());
    if (model == "instant" || model == "duration" || model == "sl2015") return {"--controller", "sumo", "--sumo-lc", model};
  }
  throw std::invalid_argument("unknown controller '" + controller + "' (known: " + joined(knownControllers(), ", ") + ")");
}

std::vector<std::string> sumoOptionArgs(const std::string& text) {
  const auto equals = text.find('=');
  const std::string name = text.substr(0, equals);
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("SUMO option '" + text + "': " + why + " (expected NAME=VALUE, e.g. step-length=0.2)");
  };
  if (equals == std::string::npos) bad("no '='");
  if (name.empty()) bad("no name");
  if (name.front() == '-') bad("give the name without dashes");
  if (name.find_first_of(" \t\n") != std::string::npos) bad("white space in the name");
  if (equals + 1 == text.size()) bad("no value");
  return {"--" + name, text.substr(equals + 1)};
}

RunFigures runFigures(const json& summary) {
  RunFigures f;
  std::string entry = "status";
  try {
    f.status = summary.at("status").get<std::string>();
    entry = "message";
    f.message = summary.value("message", std::string());
    f.ok = f.status == "ok";
    f.kind = summary.contains("fleet") ? RunKind::fleet : RunKind::single_ego;
    if (!f.ok) return f;
    const auto number = [&](const json& parent, const std::string& key) {
      entry = key;
      return parent.at(key).get<double>();
    };
    const auto optional = [&](const json& parent, const std::string& key) -> std::optional<double> {
      entry = key;
      const json& value = parent.at(key);
      if (value.is_null()) return std::nullopt;
      return value.get<double>();
    };
    entry = "collisions";
    f.collisions = summary.at("collisions").get<int>();
    entry = "footprint_overlaps";
    f.footprint_overlaps = summary.at("footprint_overlaps").get<int>();
    if (f.kind == RunKind::fleet) {
      entry = "fleet";
      const json& fleet = summary.at("fleet");
      entry = "fleet.controlled";
      f.fleet.controlled = int(fleet.at("controlled").size());
      entry = "fleet.dropped";
      f.fleet.dropped = int(fleet.at("dropped").size());
      entry = "fleet.statistics.controlled";
      const json& controlled = fleet.at("statistics").at("controlled");
      entry = "fleet.statistics.controlled.peak_avg_abs_j_lat";
      const json& j_lat = controlled.at("peak_avg_abs_j_lat");
      f.fleet.peak_avg_j_lat_mean = optional(j_lat, "mean");
      f.fleet.peak_avg_j_lat_p95 = optional(j_lat, "p95");
      f.fleet.peak_avg_j_lat_max = optional(j_lat, "max");
      entry = "fleet.statistics.controlled.peak_abs_a_lat";
      f.fleet.peak_abs_a_lat_max = optional(controlled.at("peak_abs_a_lat"), "max");
      entry = "fleet.traffic";
      const json& traffic = fleet.at("traffic");
      const auto group = [&](const std::string& name) {
        entry = "fleet.traffic." + name;
        const json& g = traffic.at(name);
        entry = "fleet.traffic." + name + ".vehicle_steps";
        if (g.at("vehicle_steps").get<long long>() == 0) return FleetFigures::Traffic{};  // rates of no vehicle
        return FleetFigures::Traffic{optional(g, "mean_speed_mps"), optional(g, "lane_changes_per_km_h"),
                                     optional(g, "throughput_veh_per_h")};
      };
      f.fleet.controlled_traffic = group("controlled");
      f.fleet.uncontrolled_traffic = group("uncontrolled");
      return f;
    }
    entry = "road_frame";
    const json& road = summary.at("road_frame");
    f.peak_abs_a_lat = number(road, "peak_abs_a_lat");
    f.peak_abs_j_lat = number(road, "peak_abs_j_lat");
    f.peak_avg_j_lat = number(road, "peak_avg_j_lat_0_5s");
    f.rms_j_lat = number(road, "rms_j_lat");
    entry = "lane_changes";
    for (const auto& change : summary.at("lane_changes")) f.lane_change_s.push_back(number(change, "duration_s"));
    entry = "fcd";
    const json& fcd = summary.at("fcd");
    entry = "overtakes_completed";
    f.overtakes = fcd.at("overtakes_completed").get<int>();
    entry = "overtakes";
    const json& overtakes = fcd.at("overtakes");
    if (!overtakes.empty()) f.overtake_s = number(overtakes.front(), "duration_s");
    f.min_gap_m = optional(fcd, "min_gap_m");
    f.min_ttc_s = optional(fcd, "min_ttc_s");
  } catch (const json::exception& e) {
    throw std::runtime_error("summary.json: missing or mistyped '" + entry + "' (" + e.what() + ")");
  }
  return f;
}

RunFigures readRunFigures(const fs::path& run_dir) {
  const fs::path file = run_dir / "summary.json";
  std::ifstream in(file);
  RunFigures missing;
  missing.status = "missing";
  if (!in) {
    missing.message = "no " + file.string();
    return missing;
  }
  try {
    return runFigures(json::parse(in));
  } catch (const std::exception& e) {
    missing.message = file.string() + ": " + e.what();
    return missing;
  }
}

RunKind tableKind(const std::vector<RunFigures>& runs, const std::function<std::string(std::size_t)>& label) {
  std::optional<std::size_t> first_single, first_fleet;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!runs[i].kind) continue;
    auto& first = *runs[i].kind == RunKind::fleet ? first_fleet : first_single;
    if (!first) first = i;
  }
  if (first_single && first_fleet)
    throw std::runtime_error("a table holds fleet runs or single-ego runs, not both: " + label(*first_fleet) +
                             " is a fleet run (--ego A,B, --ego-type or --ego-share), " + label(*first_single) +
                             " a single-ego run");
  return first_fleet ? RunKind::fleet : RunKind::single_ego;
}

namespace {
const std::vector<std::string> kSingleEgoColumns{
    "peak_abs_a_lat", "peak_abs_j_lat", "peak_avg_j_lat_0_5s", "rms_j_lat", "lane_changes", "mean_lane_change_s",
    "overtakes",      "overtake_s",     "min_gap_m",           "min_ttc_s", "collisions",   "footprint_overlaps"};
const std::vector<std::string> kFleetColumns{"controlled",
                                             "dropped",
                                             "collisions",
                                             "footprint_overlaps",
                                             "controlled_peak_avg_j_lat_mean",
                                             "controlled_peak_avg_j_lat_p95",
                                             "controlled_peak_avg_j_lat_max",
                                             "controlled_peak_abs_a_lat_max",
                                             "controlled_mean_speed_mps",
                                             "uncontrolled_mean_speed_mps",
                                             "controlled_lane_changes_per_km_h",
                                             "uncontrolled_lane_changes_per_km_h",
                                             "controlled_throughput_veh_per_h",
                                             "uncontrolled_throughput_veh_per_h"};

const std::vector<std::string>& figureColumns(RunKind kind) {
  return kind == RunKind::fleet ? kFleetColumns : kSingleEgoColumns;
}

std::vector<std::string> singleEgoCells(const RunFigures& f) {
  std::optional<double> mean_change;
  if (!f.lane_change_s.empty())
    mean_change = std::accumulate(f.lane_change_s.begin(), f.lane_change_s.end(), 0.0) / double(f.lane_change_s.size());
  return {csvNumber(f.peak_abs_a_lat), csvNumber(f.peak_abs_j_lat),    csvNumber(f.peak_avg_j_lat),
          csvNumber(f.rms_j_lat),      std::to_string(f.lane_change_s.size()), csvOptional(mean_change),
          std::to_string(f.overtakes), csvOptional(f.overtake_s),      csvOptional(f.min_gap_m),
          csvOptional(f.min_ttc_s),    std::to_string(f.collisions),   std::to_string(f.footprint_overlaps)};
}

std::vector<std::string> fleetCells(const RunFigures& f) {
  const FleetFigures& fleet = f.fleet;
  return {std::to_string(fleet.controlled),
          std::to_string(fleet.dropped),
          std::to_string(f.collisions),
          std::to_string(f.footprint_overlaps),
          csvOptional(fleet.peak_avg_j_lat_mean),
          csvOptional(fleet.peak_avg_j_lat_p95),
          csvOptional(fleet.peak_avg_j_lat_max),
          csvOptional(fleet.peak_abs_a_lat_max),
          csvOptional(fleet.controlled_traffic.mean_speed_mps),
          csvOptional(fleet.uncontrolled_traffic.mean_speed_mps),
          csvOptional(fleet.controlled_traffic.lane_changes_per_km_h),
          csvOptional(fleet.uncontrolled_traffic.lane_changes_per_km_h),
          csvOptional(fleet.controlled_traffic.throughput_veh_per_h),
          csvOptional(fleet.uncontrolled_traffic.throughput_veh_per_h)};
}
}  // namespace

std::string figuresCsvHeader(RunKind kind) { return "status," + joined(figureColumns(kind), ","); }

std::string figuresCsvCells(const RunFigures& f, RunKind kind) {
  std::vector<std::string> cells(figureColumns(kind).size());
  if (f.ok) {
    if (f.kind != kind) throw std::logic_error("figuresCsvCells: the run's kind is not the table's");
    cells = kind == RunKind::fleet ? fleetCells(f) : singleEgoCells(f);
  }
  std::string row = f.status;
  for (const auto& cell : cells) row += "," + cell;
  return row;
}

std::string formatFigure(double value) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : value < 0 ? "-inf" : "nan";
  if (value == 0.0) return "0";
  // Round to 3 significant digits first, so 0.09999 prints as 0.100, not 0.1000.
  const auto decade = [](double v) { return int(std::floor(std::log10(std::abs(v)) + 1e-9)); };
  const double scale = std::pow(10.0, 2 - decade(value));
  const double rounded = std::round(value * scale) / scale;
  const int decimals = std::clamp(2 - decade(rounded), 0, 9);  // none from 100 up
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << rounded;
  return out.str();
}

namespace {

std::vector<RunFigures> rowFigures(const std::vector<ComparisonRow>& rows) {
  std::vector<RunFigures> figures;
  for (const auto& row : rows) figures.push_back(row.figures);
  return figures;
}

RunKind rowsKind(const std::vector<ComparisonRow>& rows) {
  return tableKind(rowFigures(rows), [&](std::size_t i) { return rows[i].controller; });
}

std::string singleEgoTableRow(const RunFigures& f) {
  std::vector<std::string> changes;
  for (double d : f.lane_change_s) changes.push_back(formatFigure(d));
  std::ostringstream md;
  md << formatFigure(f.peak_abs_a_lat) << " | " << formatFigure(f.peak_abs_j_lat) << " | "
     << formatFigure(f.peak_avg_j_lat) << " | " << formatFigure(f.rms_j_lat) << " | "
     << (changes.empty() ? "—" : joined(changes, ", ")) << " | " << tableOptional(f.overtake_s) << " | "
     << tableOptional(f.min_gap_m) << " | " << tableOptional(f.min_ttc_s) << " | " << f.collisions << " / "
     << f.footprint_overlaps;
  return md.str();
}

/// "a / b" of the controlled and the uncontrolled vehicles.
std::string pair(const std::optional<double>& controlled, const std::optional<double>& uncontrolled) {
  return tableOptional(controlled) + " / " + tableOptional(uncontrolled);
}

std::string fleetTableRow(const RunFigures& f) {
  const FleetFigures& fleet = f.fleet;
  std::ostringstream md;
  md << fleet.controlled << (fleet.dropped ? " (" + std::to_string(fleet.dropped) + " dropped)" : "") << " | "
     << tableOptional(fleet.peak_avg_j_lat_mean) << " / " << tableOptional(fleet.peak_avg_j_lat_p95) << " / "
     << tableOptional(fleet.peak_avg_j_lat_max) << " | " << tableOptional(fleet.peak_abs_a_lat_max) << " | "
     << pair(fleet.controlled_traffic.mean_speed_mps, fleet.uncontrolled_traffic.mean_speed_mps) << " | "
     << pair(fleet.controlled_traffic.lane_changes_per_km_h, fleet.uncontrolled_traffic.lane_changes_per_km_h)
     << " | " << pair(fleet.controlled_traffic.throughput_veh_per_h, fleet.uncontrolled_traffic.throughput_veh_per_h)
     << " | " << f.collisions << " / " << f.footprint_overlaps;
  return md.str();
}

/// The figure the ratios to DCC compare: a single ego's peak 0.5 s average |j_lat|,
/// a fleet's 95th percentile of it over the controlled vehicles.
std::optional<double> ratioFigure(const RunFigures& f, RunKind kind) {
  if (!f.ok) return std::nullopt;
  return kind == RunKind::fleet ? f.fleet.peak_avg_j_lat_p95 : std::optional<double>(f.peak_avg_j_lat);
}

}  // namespace

std::string comparisonMarkdown(const std::string& scenario, const std::vector<ComparisonRow>& rows) {
  const RunKind kind = rowsKind(rows);
  const bool fleet = kind == RunKind::fleet;
  std::ostringstream md;
  if (fleet)
    md << "**" << scenario << "**, a fleet, from what SUMO executed (per vehicle: peaks in the road frame; "
       << "controlled / uncontrolled: per vehicle-step):\n\n"
       << "| controller | controlled | peak 0.5 s avg \\|j_lat\\| mean / p95 / max [m/s³] | max peak \\|a_lat\\| "
          "[m/s²] | mean speed [m/s] | lane changes [1/(km·h)] | throughput [veh/h] | collisions / overlaps |\n"
       << "|---|---|---|---|---|---|---|---|\n";
  else
    md << "**" << scenario << "**, from SUMO's fcd (lateral figures in the road frame):\n\n"
       << "| controller | peak \\|a_lat\\| [m/s²] | peak \\|j_lat\\| [m/s³] | peak 0.5 s avg \\|j_lat\\| [m/s³] | "
          "RMS j_lat [m/s³] | lane changes [s] | overtake [s] | min gap [m] | min TTC [s] | collisions / overlaps |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
  const std::size_t figure_columns = fleet ? 7 : 9;
  for (const auto& [controller, f] : rows) {
    if (!f.ok) {
      std::string message = f.message;
      std::replace(message.begin(), message.end(), '\n', ' ');
      md << "| " << controller << " | " << f.status << ": " << message;  // in the first figure column
      for (std::size_t k = 0; k < figure_columns; ++k) md << " |";
      md << "\n";
      continue;
    }
    md << "| " << controller << " | " << (fleet ? fleetTableRow(f) : singleEgoTableRow(f)) << " |\n";
  }
  const auto dcc = std::find_if(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.controller == "dcc"; });
  const std::optional<double> dcc_figure = dcc == rows.end() ? std::nullopt : ratioFigure(dcc->figures, kind);
  if (dcc_figure && *dcc_figure > 0) {
    std::vector<std::string> ratios;
    for (const auto& [controller, f] : rows)
      if (const auto figure = ratioFigure(f, kind); controller != "dcc" && figure)
        ratios.push_back(controller + " " + formatFigure(*figure / *dcc_figure) + "×");
    if (!ratios.empty())
      md << "\n" << (fleet ? "95th percentile over the controlled vehicles of the peak" : "Peak")
         << " 0.5 s-average |j_lat| relative to DCC's (" << formatFigure(*dcc_figure) << " m/s³): "
         << joined(ratios, ", ") << ".\n";
  }
  return md.str();
}

void writeComparisonCsv(const fs::path& file, const std::vector<ComparisonRow>& rows) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  const RunKind kind = rowsKind(rows);
  out << "controller," << figuresCsvHeader(kind) << "\n";
  for (const auto& row : rows) out << row.controller << "," << figuresCsvCells(row.figures, kind) << "\n";
}

bool Comparison::all_ok() const {
  return std::all_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.figures.ok; });
}

Comparison compareControllers(const CompareOptions& options) {
  if (options.controllers.empty()) throw std::invalid_argument("no controllers to compare");
  std::set<std::string> seen;
  for (const auto& c : options.controllers) {
    controllerRunArgs(c);
    if (!seen.insert(c).second) throw std::invalid_argument("controller '" + c + "' is listed twice");
  }
  if (options.jobs < 1) throw std::invalid_argument("jobs must be at least 1, got " + std::to_string(options.jobs));
  fs::create_directories(options.out_dir);
  std::vector<ProcessJob> jobs;
  for (const auto& c : options.controllers) {
    const fs::path dir = options.out_dir / c;
    fs::create_directories(dir);
    fs::remove(dir / "summary.json");  // never read a previous run's figures
    std::vector<std::string> args{"run", options.scenario.string(), "--out", dir.string(), "--quiet"};
    const auto controller = controllerRunArgs(c);
    args.insert(args.end(), controller.begin(), controller.end());
    args.insert(args.end(), options.run_args.begin(), options.run_args.end());
    jobs.push_back({args, dir / "run.log"});
  }
  std::size_t done = 0;
  if (options.progress) *options.progress << "compare " << progressBar(0, jobs.size()) << std::flush;
  runProcesses(options.executable, jobs, options.jobs, [&](std::size_t index, const ProcessOutcome& outcome) {
    ++done;
    if (!options.progress) return;
    *options.progress << "\rcompare " << progressBar(done, jobs.size()) << "  " << options.controllers[index]
                      << (outcome.exit_code == 0 ? " ok" : " failed (exit " + std::to_string(outcome.exit_code) + ")")
                      << "          " << std::flush;
  });
  if (options.progress) *options.progress << "\n";

  Comparison result;
  for (const auto& c : options.controllers) {
    RunFigures f = readRunFigures(options.out_dir / c);
    if (f.status == "missing") f.message = "no summary.json;" + logTail(options.out_dir / c / "run.log", 2);
    result.rows.push_back({c, f});
  }
  result.kind = rowsKind(result.rows);  // before any table is written
  result.csv = options.out_dir / "comparison.csv";
  result.markdown = options.out_dir / "comparison.md";
  writeComparisonCsv(result.csv, result.rows);
  const std::string scenario = fs::weakly_canonical(options.scenario).filename().string();
  std::ofstream(result.markdown) << comparisonMarkdown(scenario, result.rows);
  std::vector<std::string> plotted;
  for (const auto& row : result.rows)
    if (row.figures.ok) plotted.push_back(row.controller);
  if (!plotted.empty()) {
    try {
      runPlotScript(options.scripts_dir / "plot_compare.py",
                    {options.out_dir.string(), "--controllers", joined(plotted, ","), "--title", scenario},
                    options.out_dir / "plot_compare.log");
      const std::vector<std::string> names =
          result.kind == RunKind::fleet ? std::vector<std::string>{"compare_fleet.png"}
                                 : std::vector<std::string>{"compare_lateral.png", "compare_peaks.png"};
      for (const auto& name : names) result.plots.push_back(options.out_dir / name);
    } catch (const std::exception& e) {
      result.plot_warning = e.what();
    }
  }
  return result;
}

std::vector<fs::path> plotRun(const fs::path& run_dir, const fs::path& scripts_dir) {
  runPlotScript(scripts_dir / "plot_run.py", {run_dir.string()}, run_dir / "plot.log");
  std::vector<fs::path> plots;
  for (const char* name : {"path.png", "lateral.png"}) {
    if (!fs::exists(run_dir / name))
      throw std::runtime_error("plot_run.py did not write " + (run_dir / name).string());
    plots.push_back(run_dir / name);
  }
  return plots;
}

}  // namespace ccpilot::sumo
