#include "ccpilot/sumo/scenario_expectations.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <tuple>

#include "ccpilot/sumo/comparison.hpp"
#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<ExpectationKey>& expectationKeys() {
  static const std::vector<ExpectationKey> keys{
      {"description", "string", "free text, ignored"},
      {"controller", "dcc | pp | sumo-instant | sumo-duration | sumo-sl2015", "who drives the ego (default dcc)"},
      {"ego", "string",
       "ego vehicle id (--ego; default: the scenario's ccpilot.json, else 'ego'; `test --ego` overrides it)"},
      {"commands", "[{\"t\": number >= 0, \"to\": \"left\" | \"right\"}, ...]", "commanded lane changes (--lane-change)"},
      {"end", "number > 0", "simulation end [s] (default: the scenario's)"},
      {"seed", "integer", "SUMO random seed (default 42)"},
      {"ego_share", "number in [0, 1]",
       "a fleet: ccpilot drives each departing passenger vehicle with this probability (--ego-share)"},
      {"overtaking", "true | false", "false: the controller never overtakes on its own (--no-overtaking)"},
      {"keep_right", "true | false", "false: no return to the right after overtaking (--no-keep-right)"},
      {"overtakes", "integer >= 0", "completed overtakes, exactly (out of a vehicle's lane, back in ahead of it)"},
      {"lane_changes", "integer >= 0", "completed lane changes, exactly"},
      {"within_s", "number > 0", "overtakes and lane_changes count only those ended by this time [s]"},
      {"collisions", "integer >= 0", "at most this many collisions in SUMO's collision output"},
      {"footprint_overlaps", "integer >= 0", "at most this many ego footprint overlaps in the fcd"},
      {"max_a_lat", "number > 0",
       "peak |lateral acceleration| [m/s^2] at most, road frame: what manoeuvres add to a curve's own (UN R79)"},
      {"max_j_lat", "number > 0", "peak |lateral jerk| [m/s^3] at most, vehicle frame: what occupants feel"},
      {"max_avg_j_lat", "number > 0",
       "peak 0.5 s moving average of |lateral jerk| [m/s^3] at most, vehicle frame (ISO 11270)"},
      {"end_lane", "integer >= 0", "SUMO lane index under the ego at the end"},
      {"min_gap_m", "number >= 0", "bumper-to-bumper gap to any vehicle in the ego's path [m] at least"},
      {"min_ttc_s", "number >= 0", "time-to-collision to any vehicle in the ego's path [s] at least"},
      {"min_lane_change_s", "number > 0", "every lane change lasts at least this [s]"},
      {"max_lane_change_s", "number > 0", "every lane change lasts at most this [s]"},
      {"enters_forbidden_lane", "true | false", "whether the ego enters a lane its class may not use"},
      {"route_completed", "true | false", "whether the ego arrived at the end of its route"},
      {"stays_on_route", "true | false",
       "whether SUMO kept the ego on lanes of its route (its edges and their junction lanes) all along"},
      {"command_outcomes", "[\"done\" | \"refused\" | \"timed_out\", ...]",
       "what became of each commanded lane change, in the order they were decided, exactly"},
      {"fleet_min_controlled", "integer >= 0", "a fleet: at least this many vehicles driven by ccpilot"},
      {"fleet_collisions", "integer >= 0", "a fleet: at most this many collisions in SUMO's collision output"},
      {"fleet_footprint_overlaps", "integer >= 0",
       "a fleet: at most this many footprint overlaps of a controlled vehicle with another (vehicle-steps)"},
      {"fleet_max_avg_j_lat", "number > 0",
       "a fleet: every controlled vehicle's peak 0.5 s average |lateral jerk| [m/s^3] at most, vehicle frame"},
  };
  return keys;
}

namespace {

std::string knownKeys() {
  std::string text;
  for (const auto& k : expectationKeys()) text += (text.empty() ? "" : ", ") + k.key;
  return text;
}

class Parser {
 public:
  Parser(const json& object, std::string source) : object_(object), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    const auto it = object_.find(key);
    throw ExpectationError(source_ + ": '" + key + "' " + what + (it != object_.end() ? ", got " + it->dump() : ""));
  }
  std::optional<double> number(const std::string& key, bool zero_allowed) const {
    if (!object_.contains(key)) return std::nullopt;
    const json& v = object_.at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0 ||
        (!zero_allowed && v.get<double>() == 0))
      fail(key, zero_allowed ? "must be a number >= 0" : "must be a number > 0");
    return v.get<double>();
  }
  std::optional<int> count(const std::string& key, bool negative_allowed = false) const {
    if (!object_.contains(key)) return std::nullopt;
    const json& v = object_.at(key);
    if (!v.is_number_integer() || (!negative_allowed && v.get<long long>() < 0))
      fail(key, negative_allowed ? "must be an integer" : "must be an integer >= 0");
    return v.get<int>();
  }
  std::optional<bool> boolean(const std::string& key) const {
    if (!object_.contains(key)) return std::nullopt;
    if (!object_.at(key).is_boolean()) fail(key, "must be true or false");
    return object_.at(key).get<bool>();
  }

 private:
  const json& object_;
  std::string source_;
};

std::string figure(double value) { return formatFigure(value); }

/// JUnit's time attribute in seconds to the millisecond (pugixml writes a double with 17 digits).
std::string junitSeconds(double seconds) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(3) << seconds;
  return text.str();
}

/// The summary entry at `path` (keys), or nullptr when absent.
const json* entry(const json& summary, std::initializer_list<const char*> path) {
  const json* node = &summary;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &node->at(key);
  }
  return node;
}

}  // namespace

ScenarioExpectations parseExpectations(const json& expect, const std::string& source) {
  if (!expect.is_object()) throw ExpectationError(source + ": must be a JSON object, got " + expect.dump());
  for (const auto& [key, value] : expect.items()) {
    const auto& keys = expectationKeys();
    if (std::none_of(keys.begin(), keys.end(), [&](const ExpectationKey& k) { return k.key == key; }))
      throw ExpectationError(source + ": unknown key '" + key + "' (known: " + knownKeys() + ")");
  }
  const Parser p(expect, source);
  ScenarioExpectations e;
  if (expect.contains("description") && !expect["description"].is_string()) p.fail("description", "must be a string");
  if (expect.contains("controller")) {
    if (!expect["controller"].is_string()) p.fail("controller", "must be a string");
    e.controller = expect["controller"].get<std::string>();
    try {
      controllerRunArgs(e.controller);
    } catch (const std::invalid_argument& error) {
      throw ExpectationError(source + ": 'controller': " + error.what());
    }
  }
  if (expect.contains("ego")) {
    if (!expect["ego"].is_string() || expect["ego"].get<std::string>().empty())
      p.fail("ego", "must be a vehicle id (a non-empty string)");
    e.ego = expect["ego"].get<std::string>();
  }
  if (expect.contains("commands")) {
    const json& commands = expect["commands"];
    if (!commands.is_array()) p.fail("commands", "must be an array of {\"t\": seconds, \"to\": \"left\"|\"right\"}");
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const json& c = commands[i];
      const std::string name = "commands[" + std::to_string(i) + "]";
      const bool well_formed = c.is_object() && c.size() == 2 && c.contains("t") && c["t"].is_number() &&
                               std::isfinite(c["t"].get<double>()) && c["t"].get<double>() >= 0 && c.contains("to") &&
                               (c["to"] == "left" || c["to"] == "right");
      if (!well_formed)
        throw ExpectationError(source + ": '" + name + "' must be {\"t\": number >= 0, \"to\": \"left\"|\"right\"}, got " +
                               c.dump());
      e.commands.push_back({c["t"].get<double>(), c["to"] == "left"});
    }
  }
  e.end_s = p.number("end", false);
  e.seed = p.count("seed", true);
  e.ego_share = p.number("ego_share", true);
  if (e.ego_share && *e.ego_share > 1.0) p.fail("ego_share", "must be a probability in [0, 1]");
  e.overtaking = p.boolean("overtaking").value_or(true);
  e.keep_right = p.boolean("keep_right").value_or(true);
  e.overtakes = p.count("overtakes");
  e.lane_changes = p.count("lane_changes");
  e.within_s = p.number("within_s", false);
  e.collisions = p.count("collisions");
  e.footprint_overlaps = p.count("footprint_overlaps");
  e.max_a_lat = p.number("max_a_lat", false);
  e.max_j_lat = p.number("max_j_lat", false);
  e.max_avg_j_lat = p.number("max_avg_j_lat", false);
  e.end_lane = p.count("end_lane");
  e.min_gap_m = p.number("min_gap_m", true);
  e.min_ttc_s = p.number("min_ttc_s", true);
  e.min_lane_change_s = p.number("min_lane_change_s", false);
  e.max_lane_change_s = p.number("max_lane_change_s", false);
  e.enters_forbidden_lane = p.boolean("enters_forbidden_lane");
  e.route_completed = p.boolean("route_completed");
  e.stays_on_route = p.boolean("stays_on_route");
  e.fleet_min_controlled = p.count("fleet_min_controlled");
  e.fleet_collisions = p.count("fleet_collisions");
  e.fleet_footprint_overlaps = p.count("fleet_footprint_overlaps");
  e.fleet_max_avg_j_lat = p.number("fleet_max_avg_j_lat", false);
  if (expect.contains("command_outcomes")) {
    const json& list = expect["command_outcomes"];
    const auto known = [](const json& v) { return v == "done" || v == "refused" || v == "timed_out"; };
    if (!list.is_array() || !std::all_of(list.begin(), list.end(), known))
      p.fail("command_outcomes", "must be a list of \"done\", \"refused\" or \"timed_out\"");
    e.command_outcomes = list.get<std::vector<std::string>>();
  }
  if (e.within_s && !e.overtakes && !e.lane_changes) p.fail("within_s", "needs 'overtakes' or 'lane_changes' to apply to");
  if (e.min_lane_change_s && e.max_lane_change_s && *e.min_lane_change_s > *e.max_lane_change_s)
    p.fail("min_lane_change_s", "must not exceed 'max_lane_change_s' (" + figure(*e.max_lane_change_s) + ")");
  const bool any_check = e.overtakes || e.lane_changes || e.collisions || e.footprint_overlaps || e.max_a_lat ||
                         e.max_j_lat || e.max_avg_j_lat || e.end_lane || e.min_gap_m || e.min_ttc_s ||
                         e.min_lane_change_s || e.max_lane_change_s || e.enters_forbidden_lane ||
                         e.command_outcomes || e.route_completed || e.stays_on_route || e.fleet_min_controlled ||
                         e.fleet_collisions || e.fleet_footprint_overlaps || e.fleet_max_avg_j_lat;
  if (!any_check) throw ExpectationError(source + ": no check (give at least one of overtakes, collisions, max_a_lat, ...)");
  return e;
}

ScenarioExpectations loadExpectations(const fs::path& scenario_dir) {
  const fs::path file = scenario_dir / "expect.json";
  std::ifstream in(file);
  if (!in) throw ExpectationError(file.string() + ": cannot be read (a scenario for `ccpilot test` needs one)");
  json expect;
  try {
    expect = json::parse(in);
  } catch (const json::exception& e) {
    throw ExpectationError(file.string() + ": malformed JSON: " + e.what());
  }
  return parseExpectations(expect, file.string());
}

std::vector<std::string> expectationRunArgs(const ScenarioExpectations& e) {
  std::vector<std::string> args = controllerRunArgs(e.controller);
  if (e.ego) args.insert(args.end(), {"--ego", *e.ego});
  for (const auto& c : e.commands) {
    std::ostringstream text;
    text << std::setprecision(10) << c.t << ':' << (c.left ? "left" : "right");
    args.insert(args.end(), {"--lane-change", text.str()});
  }
  if (e.end_s) {
    std::ostringstream text;
    text << std::setprecision(10) << *e.end_s;
    args.insert(args.end(), {"--end", text.str()});
  }
  if (e.seed) args.insert(args.end(), {"--seed", std::to_string(*e.seed)});
  if (e.ego_share) {
    std::ostringstream text;
    text << std::setprecision(10) << *e.ego_share;
    args.insert(args.end(), {"--ego-share", text.str()});
  }
  if (!e.overtaking) args.push_back("--no-overtaking");
  if (!e.keep_right) args.push_back("--no-keep-right");
  return args;
}

std::vector<CheckResult> checkExpectations(const ScenarioExpectations& e, const json& summary) {
  const json* status = entry(summary, {"status"});
  if (!status || *status != "ok")
    return {{"run", false, "did not finish: " + summary.value("message", std::string("no summary"))}};
  std::vector<CheckResult> results;
  const auto missing = [&](const std::string& key, const std::string& what) {
    results.push_back({key, false, "summary.json has no " + what});
  };
  // Upper (is_max) or lower bound on a number in the summary; null counts as
  // "never applicable" and passes (e.g. no vehicle ever in the ego's path).
  const auto bound = [&](const std::string& key, const std::optional<double>& limit, bool is_max,
                         std::initializer_list<const char*> path, const std::string& unit) {
    if (!limit) return;
    const json* value = entry(summary, path);
    if (!value || !(value->is_number() || value->is_null())) return missing(key, "number for " + key);
    if (value->is_null()) return results.push_back({key, true, key + " not applicable (never measured)"});
    const double measured = value->get<double>();
    const bool ok = is_max ? measured <= *limit : measured >= *limit;
    results.push_back({key, ok,
                       key + " " + figure(measured) + unit + (ok ? (is_max ? " <= " : " >= ") : (is_max ? " > " : " < ")) +
                           figure(*limit) + unit});
  };
  // Exact count of events (overtakes, lane changes) that ended by within_s.
  const auto events = [&](const std::string& key, const std::optional<int>& expected,
                          std::initializer_list<const char*> path) {
    if (!expected) return;
    const json* list = entry(summary, path);
    if (!list || !list->is_array()) return missing(key, "list for " + key);
    int counted = 0, all = 0;
    for (const auto& event : *list) {
      ++all;
      if (!e.within_s || event.value("end_t", INFINITY) <= *e.within_s) ++counted;
    }
    const bool ok = counted == *expected;
    std::string detail = key + " " + std::to_string(counted) + (ok ? " == " : " != ") + std::to_string(*expected);
    if (e.within_s) detail += " by t = " + figure(*e.within_s) + " s (" + std::to_string(all) + " in the whole run)";
    results.push_back({key, ok, detail});
  };
  // A count in the summary against an upper (is_max) or lower bound.
  const auto count_bound = [&](const std::string& key, const std::optional<int>& limit, bool is_max,
                               std::initializer_list<const char*> path) {
    if (!limit) return;
    const json* value = entry(summary, path);
    if (!value || !value->is_number_integer()) return missing(key, "count " + key);
    const long measured = value->get<long>();
    const bool ok = is_max ? measured <= *limit : measured >= *limit;
    results.push_back({key, ok,
                       key + " " + std::to_string(measured) + (ok ? (is_max ? " <= " : " >= ") : (is_max ? " > " : " < ")) +
                           std::to_string(*limit)});
  };
  const auto at_most = [&](const std::string& key, const std::optional<int>& limit) {
    count_bound(key, limit, true, {key.c_str()});
  };

  events("overtakes", e.overtakes, {"fcd", "overtakes"});
  events("lane_changes", e.lane_changes, {"lane_changes"});
  at_most("collisions", e.collisions);
  at_most("footprint_overlaps", e.footprint_overlaps);
  bound("max_a_lat", e.max_a_lat, true, {"road_frame", "peak_abs_a_lat"}, " m/s^2");
  bound("max_j_lat", e.max_j_lat, true, {"vehicle_frame", "peak_abs_j_lat"}, " m/s^3");
  bound("max_avg_j_lat", e.max_avg_j_lat, true, {"vehicle_frame", "peak_avg_j_lat_0_5s"}, " m/s^3");
  bound("min_gap_m", e.min_gap_m, false, {"fcd", "min_gap_m"}, " m");
  bound("min_ttc_s", e.min_ttc_s, false, {"fcd", "min_ttc_s"}, " s");
  if (e.end_lane) {
    const json* lane = entry(summary, {"fcd", "end_lane"});
    if (!lane) {
      missing("end_lane", "fcd.end_lane");
    } else {
      const bool ok = lane->is_number_integer() && lane->get<int>() == *e.end_lane;
      const std::string measured = lane->is_null() ? "off the lanes" : lane->dump();
      results.push_back({"end_lane", ok, "end_lane " + measured + (ok ? " == " : " != ") + std::to_string(*e.end_lane)});
    }
  }
  if (e.min_lane_change_s || e.max_lane_change_s) {
    const json* changes = entry(summary, {"lane_changes"});
    if (!changes || !changes->is_array()) {
      missing("lane_change_s", "lane_changes list");
    } else {
      for (const auto& [key, limit, is_max] : {std::tuple{"min_lane_change_s", e.min_lane_change_s, false},
                                               std::tuple{"max_lane_change_s", e.max_lane_change_s, true}}) {
        if (!limit) continue;
        std::optional<double> worst;
        for (const auto& c : *changes) {
          const double d = c.value("duration_s", NAN);
          if (!worst || (is_max ? d > *worst : d < *worst)) worst = d;
        }
        if (!worst) {
          results.push_back({key, true, std::string(key) + ": no lane change"});
          continue;
        }
        const bool ok = is_max ? *worst <= *limit : *worst >= *limit;
        results.push_back({key, ok,
                           std::string(is_max ? "longest" : "shortest") + " lane change " + figure(*worst) + " s" +
                               (ok ? (is_max ? " <= " : " >= ") : (is_max ? " > " : " < ")) + figure(*limit) + " s"});
      }
    }
  }
  if (e.command_outcomes) {
    const json* commands = entry(summary, {"commands"});
    if (!commands || !commands->is_array()) {
      missing("command_outcomes", "commands list");
    } else {
      std::vector<std::string> measured;
      for (const auto& c : *commands) measured.push_back(c.value("status", std::string("?")));
      const auto text = [](const std::vector<std::string>& list) {
        std::string joined;
        for (const auto& item : list) joined += (joined.empty() ? "" : ", ") + item;
        return "[" + joined + "]";
      };
      const bool ok = measured == *e.command_outcomes;
      results.push_back({"command_outcomes", ok,
                         "command_outcomes " + text(measured) + (ok ? " == " : " != ") + text(*e.command_outcomes)});
    }
  }
  // A yes/no figure of the summary against the expected one.
  const auto flag = [&](const std::string& key, const std::optional<bool>& expected,
                        std::initializer_list<const char*> path) {
    if (!expected) return;
    const json* value = entry(summary, path);
    if (!value || !value->is_boolean()) return missing(key, key);
    const bool ok = value->get<bool>() == *expected;
    results.push_back({key, ok,
                       key + " " + (value->get<bool>() ? "true" : "false") + (ok ? " == " : " != ") +
                           (*expected ? "true" : "false")});
  };
  flag("enters_forbidden_lane", e.enters_forbidden_lane, {"entered_forbidden_lane"});
  flag("route_completed", e.route_completed, {"route_completed"});
  flag("stays_on_route", e.stays_on_route, {"route", "stays_on_route"});
  if (e.fleet_min_controlled) {
    const json* controlled = entry(summary, {"fleet", "controlled"});
    if (!controlled || !controlled->is_array()) {
      missing("fleet_min_controlled", "fleet.controlled list (not a fleet run?)");
    } else {
      const bool ok = int(controlled->size()) >= *e.fleet_min_controlled;
      results.push_back({"fleet_min_controlled", ok,
                         "fleet_min_controlled " + std::to_string(controlled->size()) + (ok ? " >= " : " < ") +
                             std::to_string(*e.fleet_min_controlled)});
    }
  }
  count_bound("fleet_collisions", e.fleet_collisions, true, {"collisions"});
  count_bound("fleet_footprint_overlaps", e.fleet_footprint_overlaps, true, {"fleet", "footprint_overlaps"});
  bound("fleet_max_avg_j_lat", e.fleet_max_avg_j_lat, true,
        {"fleet", "statistics", "controlled", "peak_avg_abs_j_lat", "max"}, " m/s^3");
  return results;
}

bool ScenarioVerdict::passed() const {
  return !checks.empty() && std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

std::string verdictLine(const ScenarioVerdict& v) {
  std::ostringstream line;
  if (v.passed()) {
    line << "PASS " << v.scenario << " (" << v.controller << ", " << v.checks.size() << " checks, " << figure(v.wall_s)
         << " s)";
    return line.str();
  }
  line << "FAIL " << v.scenario << " (" << v.controller << "):";
  std::string separator = " ";
  for (const auto& c : v.checks)
    if (!c.passed) {
      line << separator << c.detail;
      separator = "; ";
    }
  return line.str();
}

void writeJUnit(const fs::path& file, const std::vector<ScenarioVerdict>& verdicts) {
  pugi::xml_document doc;
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  auto suites = doc.append_child("testsuites");
  auto suite = suites.append_child("testsuite");
  const auto failures = std::count_if(verdicts.begin(), verdicts.end(), [](const ScenarioVerdict& v) { return !v.passed(); });
  double total = 0.0;
  for (const auto& v : verdicts) total += v.wall_s;
  suite.append_attribute("name") = "ccpilot test";
  suite.append_attribute("tests") = static_cast<long long>(verdicts.size());
  suite.append_attribute("failures") = static_cast<long long>(failures);
  suite.append_attribute("errors") = 0;
  suite.append_attribute("time") = junitSeconds(total).c_str();
  for (const auto& v : verdicts) {
    auto testcase = suite.append_child("testcase");
    testcase.append_attribute("classname") = "ccpilot.scenarios";
    testcase.append_attribute("name") = v.scenario.c_str();
    testcase.append_attribute("time") = junitSeconds(v.wall_s).c_str();
    std::string all;
    for (const auto& c : v.checks) all += std::string(c.passed ? "pass: " : "FAIL: ") + c.detail + "\n";
    if (v.passed()) {
      testcase.append_child("system-out").text() = all.c_str();
    } else {
      auto failure = testcase.append_child("failure");
      failure.append_attribute("message") = verdictLine(v).c_str();
      failure.text() = all.c_str();
    }
  }
  if (!doc.save_file(file.c_str(), "  ")) throw std::runtime_error("cannot write " + file.string());
}

std::vector<ScenarioVerdict> testScenarios(const TestOptions& options) {
  if (options.jobs < 1) throw std::invalid_argument("jobs must be at least 1, got " + std::to_string(options.jobs));
  std::vector<ScenarioExpectations> expectations;
  for (const auto& dir : options.scenarios) {
    expectations.push_back(loadExpectations(dir));
    if (!options.ego_id.empty()) expectations.back().ego = options.ego_id;
  }
  std::vector<ScenarioVerdict> verdicts;
  std::vector<ProcessJob> jobs;
  std::map<std::string, int> name_uses;
  std::vector<fs::path> run_dirs;
  for (std::size_t i = 0; i < options.scenarios.size(); ++i) {
    const std::string base = fs::weakly_canonical(options.scenarios[i]).filename().string();
    const int use = name_uses[base]++;
    const std::string name = use == 0 ? base : base + "_" + std::to_string(use + 1);
    const fs::path dir = options.out_dir / name;
    fs::create_directories(dir);
    fs::remove(dir / "summary.json");  // never check a previous run
    std::vector<std::string> args{"run", options.scenarios[i].string(), "--out", dir.string(), "--quiet", "--no-plots"};
    const auto extra = expectationRunArgs(expectations[i]);
    args.insert(args.end(), extra.begin(), extra.end());
    jobs.push_back({args, dir / "run.log"});
    run_dirs.push_back(dir);
    verdicts.push_back({name, expectations[i].controller, {}, 0.0});
  }
  const auto outcomes = runProcesses(options.executable, jobs, options.jobs);
  for (std::size_t i = 0; i < verdicts.size(); ++i) {
    verdicts[i].wall_s = outcomes[i].wall_s;
    std::ifstream in(run_dirs[i] / "summary.json");
    json summary;
    try {
      if (in) summary = json::parse(in);
    } catch (const json::exception&) {
    }
    if (!summary.is_object())
      summary = {{"status", "error"},
                 {"message", "no summary.json (exit " + std::to_string(outcomes[i].exit_code) + ")" +
                                 logTail(jobs[i].log_file, 2)}};
    verdicts[i].checks = checkExpectations(expectations[i], summary);
  }
  return verdicts;
}

std::vector<fs::path> scenarioDirectories(const fs::path& root) {
  if (!fs::is_directory(root)) throw std::runtime_error("'" + root.string() + "' is not a directory");
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    for (const auto& file : fs::directory_iterator(entry.path()))
      if (file.path().extension() == ".sumocfg") {
        dirs.push_back(entry.path());
        break;
      }
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

}  // namespace ccpilot::sumo
