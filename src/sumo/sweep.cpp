#include "ccpilot/sumo/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ccpilot/sumo/comparison.hpp"
#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;

const std::vector<SweepParameterInfo>& sweepParameters() {
  static const std::vector<SweepParameterInfo> parameters{
      {"j_lat_max", "--j-lat-max", "number > 0 [m/s^3]"},
      {"a_lat_max", "--a-lat-max", "number > 0 [m/s^2]"},
      {"pp_lookahead", "--pp-lookahead", "number > 0 [s of travel]"},
      {"end", "--end", "number > 0 [s]"},
      {"seed", "--seed", "integer"},
      {"controller", "--controller/--sumo-lc", "dcc, pp, sumo-instant, sumo-duration or sumo-sl2015"},
      {"ego_share", "--ego-share", "number in [0, 1] (a fleet: the share of departing passenger vehicles driven)"},
      {"ego_type", "--ego-type", "a vType id (a fleet: every vehicle of it driven)"},
      {std::string(kSumoPrefix) + "NAME", "--sumo-opt NAME=VALUE", "any value SUMO's option --NAME takes"},
  };
  return parameters;
}

namespace {

/// The SUMO option a "sumo:NAME" parameter passes through, or nullopt for ccpilot's own parameters.
std::optional<std::string> sumoOptionName(const std::string& parameter) {
  if (parameter.rfind(kSumoPrefix, 0) != 0) return std::nullopt;
  return parameter.substr(kSumoPrefix.size());
}

/// `run --sumo-opt NAME=VALUE` for "sumo:NAME"; the syntax is checked here, the
/// name and value by SUMO when the run starts (its error is in the run's summary).
std::vector<std::string> sumoParameterRunArgs(const std::string& option, const std::string& value) {
  const std::string text = option + "=" + value;
  try {
    sumoOptionArgs(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--set ") + std::string(kSumoPrefix) + option + ": " + e.what());
  }
  return {"--sumo-opt", text};
}

const SweepParameterInfo& parameterInfo(const std::string& name) {
  const auto& known = sweepParameters();
  const auto it = std::find_if(known.begin(), known.end(), [&](const SweepParameterInfo& p) { return p.name == name; });
  if (it == known.end()) {
    std::string names;
    for (const auto& p : known) names += (names.empty() ? "" : ", ") + p.name;
    throw std::invalid_argument("--set: unknown parameter '" + name + "' (known: " + names + ")");
  }
  return *it;
}

void validateValue(const SweepParameterInfo& info, const std::string& value) {
  const auto bad = [&] {
    throw std::invalid_argument("--set " + info.name + ": bad value '" + value + "' (expected " + info.value + ")");
  };
  if (info.name == "controller") {
    try {
      controllerRunArgs(value);
    } catch (const std::invalid_argument&) {
      bad();
    }
    return;
  }
  if (info.name == "ego_type") return;  // any id; an unknown vType drives no vehicle
  std::size_t used = 0;
  bool in_range = false;
  try {
    if (info.name == "seed") {
      std::stoll(value, &used);
      in_range = true;
    } else {
      const double v = std::stod(value, &used);
      in_range = info.name == "ego_share" ? v >= 0 && v <= 1 : std::isfinite(v) && v > 0;
    }
  } catch (const std::logic_error&) {  // std::stod's invalid_argument / out_of_range
  }
  if (!in_range || used != value.size()) bad();
}

std::vector<std::string> valueRunArgs(const std::string& name, const std::string& value) {
  if (const auto option = sumoOptionName(name)) return sumoParameterRunArgs(*option, value);
  if (name == "controller") return controllerRunArgs(value);
  return {parameterInfo(name).run_option, value};
}

std::string csvCell(const std::string& text) {
  return text.find_first_of(",\"\n") == std::string::npos ? text : "\"" + text + "\"";
}

}  // namespace

SweepParameter parseSweepSet(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw std::invalid_argument("--set: expected NAME=V1,V2,..., got '" + text + "'");
  SweepParameter p{text.substr(0, equals), {}};
  const auto sumo_option = sumoOptionName(p.name);
  const SweepParameterInfo* info = sumo_option ? nullptr : &parameterInfo(p.name);
  std::stringstream values(text.substr(equals + 1));
  for (std::string value; std::getline(values, value, ',');) {
    if (value.empty()) throw std::invalid_argument("--set " + p.name + ": empty value in '" + text + "'");
    if (info) validateValue(*info, value);
    else sumoParameterRunArgs(*sumo_option, value);
    p.values.push_back(value);
  }
  if (p.values.empty() || text.back() == ',')
    throw std::invalid_argument("--set " + p.name + ": empty value in '" + text + "'");
  return p;
}

std::size_t combinationCount(const std::vector<SweepParameter>& parameters) {
  if (parameters.empty()) throw std::invalid_argument("sweep: no --set NAME=V1,V2,... given");
  std::set<std::string> names;
  std::size_t count = 1;
  for (const auto& p : parameters) {
    if (!names.insert(p.name).second) throw std::invalid_argument("--set " + p.name + " is given twice");
    if (p.values.empty()) throw std::invalid_argument("--set " + p.name + " has no values");
    count *= p.values.size();
  }
  return count;
}

std::vector<std::string> combinationValues(const std::vector<SweepParameter>& parameters, std::size_t index) {
  const std::size_t count = combinationCount(parameters);
  if (index >= count)
    throw std::out_of_range("--index " + std::to_string(index) + " is out of range: the sweep has " +
                            std::to_string(count) + " combinations (0.." + std::to_string(count - 1) + ")");
  std::vector<std::string> values(parameters.size());
  // Mixed radix, the last parameter the fastest digit.
  for (std::size_t k = parameters.size(); k-- > 0;) {
    values[k] = parameters[k].values[index % parameters[k].values.size()];
    index /= parameters[k].values.size();
  }
  return values;
}

std::vector<std::string> combinationRunArgs(const std::vector<SweepParameter>& parameters, std::size_t index) {
  const auto values = combinationValues(parameters, index);
  std::vector<std::string> args;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const auto more = valueRunArgs(parameters[k].name, values[k]);
    args.insert(args.end(), more.begin(), more.end());
  }
  return args;
}

fs::path sweepRunDir(const fs::path& out_dir, std::size_t index) {
  std::ostringstream name;
  name << std::setw(4) << std::setfill('0') << index;
  return out_dir / "runs" / name.str();
}

std::vector<std::size_t> combinationsWithoutResult(const fs::path& out_dir, std::size_t combinations) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < combinations; ++i)
    if (!readRunFigures(sweepRunDir(out_dir, i)).ok) indices.push_back(i);
  return indices;
}

namespace {
/// "42s", "3m05s", "2h07m".
std::string duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  std::ostringstream out;
  out << std::setfill('0');
  if (s < 60) out << s << "s";
  else if (s < 3600) out << s / 60 << "m" << std::setw(2) << s % 60 << "s";
  else out << s / 3600 << "h" << std::setw(2) << s / 60 % 60 << "m";
  return out.str();
}
}  // namespace

std::string sweepProgressLine(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s) {
  std::string line = "sweep " + progressBar(done, total) + " runs, " + std::to_string(failed) + " failed, " +
                     duration(elapsed_s) + " elapsed, ";
  if (done == 0) return line + "? left";
  return line + "~" + duration(elapsed_s / double(done) * double(total - done)) + " left";
}

void checkNotAlsoGivenToEveryRun(const std::vector<SweepParameter>& parameters, const std::vector<std::string>& run_args) {
  for (const auto& p : parameters) {
    if (sumoOptionName(p.name)) continue;
    const std::string& option = parameterInfo(p.name).run_option;
    if (std::find(run_args.begin(), run_args.end(), option) != run_args.end())
      throw std::invalid_argument("--set " + p.name + " and " + option + " are both given: the swept values set " +
                                  option + " of each run");
  }
}

SweepResult runSweep(const SweepOptions& options) {
  SweepResult result;
  result.combinations = combinationCount(options.parameters);
  checkNotAlsoGivenToEveryRun(options.parameters, options.run_args);
  if (options.jobs < 1) throw std::invalid_argument("jobs must be at least 1, got " + std::to_string(options.jobs));
  if (options.index && options.collect_only) throw std::invalid_argument("--index and --collect exclude each other");
  if (options.index) combinationValues(options.parameters, *options.index);  // range check
  std::vector<std::size_t> to_run;
  if (options.index) to_run.push_back(*options.index);
  else if (!options.collect_only)
    for (std::size_t i = 0; i < result.combinations; ++i) to_run.push_back(i);

  std::vector<ProcessJob> jobs;
  for (std::size_t i : to_run) {
    const fs::path dir = sweepRunDir(options.out_dir, i);
    fs::create_directories(dir);
    fs::remove(dir / "summary.json");  // never collect a previous run
    std::vector<std::string> args{"run", options.scenario.string(), "--out", dir.string(), "--quiet", "--no-plots"};
    const auto values = combinationRunArgs(options.parameters, i);
    args.insert(args.end(), values.begin(), values.end());
    args.insert(args.end(), options.run_args.begin(), options.run_args.end());
    jobs.push_back({args, dir / "run.log"});
  }
  std::size_t done = 0, failed_runs = 0;
  const auto started = std::chrono::steady_clock::now();
  const auto show = [&] {
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    // Padded: a shorter line must not leave the end of the last one behind the \r.
    if (options.progress)
      std::cerr << "\r" << std::left << std::setw(78) << sweepProgressLine(done, jobs.size(), failed_runs, elapsed_s)
                << std::flush;
  };
  if (!jobs.empty()) show();
  runProcesses(options.executable, jobs, options.jobs, [&](std::size_t, const ProcessOutcome& outcome) {
    ++done;
    if (outcome.exit_code != 0) ++failed_runs;
    show();
  });
  if (options.progress && !jobs.empty()) std::cerr << "\n";
  result.runs_started = jobs.size();
  if (options.index) {
    result.failed = readRunFigures(sweepRunDir(options.out_dir, *options.index)).ok ? 0 : 1;
    return result;
  }

  std::vector<RunFigures> runs;
  for (std::size_t i = 0; i < result.combinations; ++i) runs.push_back(readRunFigures(sweepRunDir(options.out_dir, i)));
  const RunKind kind = tableKind(runs, [&](std::size_t i) {
    return "run " + std::to_string(i) + " (" + sweepRunDir(options.out_dir, i).string() + ")";
  });
  result.csv = options.out_dir / "sweep.csv";
  std::ofstream csv(result.csv);
  if (!csv) throw std::runtime_error("cannot write " + result.csv.string());
  csv << "index";
  for (const auto& p : options.parameters) csv << "," << p.name;
  csv << "," << figuresCsvHeader(kind) << "\n";
  for (std::size_t i = 0; i < result.combinations; ++i) {
    const RunFigures& figures = runs[i];
    if (!figures.ok) {
      ++result.failed;
      result.not_ok.push_back(i);
    }
    csv << i;
    for (const auto& value : combinationValues(options.parameters, i)) csv << "," << csvCell(value);
    csv << "," << figuresCsvCells(figures, kind) << "\n";
  }
  csv.close();
  std::string names;
  for (const auto& p : options.parameters) names += (names.empty() ? "" : ",") + p.name;
  try {
    runPlotScript(options.scripts_dir / "plot_sweep.py", {result.csv.string(), "--params", names},
                  options.out_dir / "plot_sweep.log");
    for (const auto& p : options.parameters) result.plots.push_back(options.out_dir / ("sweep_" + p.name + ".png"));
  } catch (const std::exception& e) {
    result.plot_warning = e.what();
  }
  return result;
}

}  // namespace ccpilot::sumo
