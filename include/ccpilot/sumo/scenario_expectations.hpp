#pragma once
// `ccpilot test`: a scenario's expect.json says how to run it and what the run
// must show; each scenario runs in its own `ccpilot run` process and its
// summary.json (SUMO's fcd through the metrics modules) is checked.
//
// expect.json is one JSON object. Every key is optional, unknown keys are
// errors, and at least one check must be given. expectationKeys() lists them
// with their meaning (`ccpilot test --keys` prints it).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ccpilot::sumo {

/// A malformed expect.json: the message names the file, the key and the value.
class ExpectationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ExpectationKey {
  std::string key;
  std::string value;    ///< what it takes, e.g. "number > 0"
  std::string meaning;  ///< what it runs or checks
};
/// The key set of expect.json, run settings first, then checks.
const std::vector<ExpectationKey>& expectationKeys();

struct ScenarioExpectations {
  // How to run the scenario.
  std::string controller = "dcc";  ///< see comparison.hpp knownControllers()
  std::optional<std::string> ego;  ///< the ego vehicle's id (default: the scenario's)
  struct Command {
    double t = 0.0;  ///< [s]
    bool left = true;
  };
  std::vector<Command> commands;  ///< commanded lane changes
  std::optional<double> end_s;
  std::optional<int> seed;
  std::optional<double> ego_share;  ///< a fleet run (--ego-share)
  bool overtaking = true, keep_right = true;
  // What the run must show.
  std::optional<int> overtakes, lane_changes;  ///< exact counts, of those ended by within_s
  std::optional<double> within_s;
  std::optional<int> collisions, footprint_overlaps;  ///< at most
  std::optional<double> max_a_lat, max_j_lat, max_avg_j_lat;
  std::optional<int> end_lane;
  std::optional<double> min_gap_m, min_ttc_s;
  std::optional<double> min_lane_change_s, max_lane_change_s;
  std::optional<bool> enters_forbidden_lane, route_completed, stays_on_route;
  std::optional<std::vector<std::string>> command_outcomes;  ///< done | refused | timed_out, in order
  // A fleet's figures.
  std::optional<int> fleet_min_controlled, fleet_collisions, fleet_footprint_overlaps;  ///< at least; at most
  std::optional<double> fleet_max_avg_j_lat;
};

/// Parses an expect.json object; `source` (the file) prefixes every message.
/// Throws ExpectationError on a non-object, an unknown key, a value of the
/// wrong type or range, within_s without overtakes or lane_changes, or no check.
ScenarioExpectations parseExpectations(const nlohmann::json& expect, const std::string& source);
/// Reads scenario_dir/expect.json (ExpectationError when missing or not JSON).
ScenarioExpectations loadExpectations(const std::filesystem::path& scenario_dir);

/// The `ccpilot run` options the expectations ask for (controller, ego, commands, end, seed).
std::vector<std::string> expectationRunArgs(const ScenarioExpectations& expectations);

struct CheckResult {
  std::string key;
  bool passed = false;
  std::string detail;  ///< the measured value against the expected one
};

/// Checks a run's summary. A run that did not finish ("status" not "ok") is one
/// failed check "run"; a summary entry a check needs that is missing fails that check.
std::vector<CheckResult> checkExpectations(const ScenarioExpectations& expectations, const nlohmann::json& summary);

struct ScenarioVerdict {
  std::string scenario;
  std::string controller;
  std::vector<CheckResult> checks;
  double wall_s = 0.0;
  bool passed() const;
};

/// "PASS name (controller, N checks, 0.4 s)" or "FAIL name (controller): what failed; …".
std::string verdictLine(const ScenarioVerdict& verdict);

/// JUnit XML: one testsuite, one testcase per scenario, a <failure> listing the failed checks.
void writeJUnit(const std::filesystem::path& file, const std::vector<ScenarioVerdict>& verdicts);

struct TestOptions {
  std::vector<std::filesystem::path> scenarios;  ///< directories holding expect.json
  std::filesystem::path out_dir;                 ///< runs go to out_dir/<scenario>/
  int jobs = 2;
  std::filesystem::path executable;  ///< the ccpilot binary to start
  std::string ego_id;                ///< non-empty: every run's ego, over what expect.json names
};

/// Loads every expect.json first (ExpectationError before anything runs), then
/// runs the scenarios in parallel processes and checks them, in the given order.
std::vector<ScenarioVerdict> testScenarios(const TestOptions& options);

/// The scenario directories (holding a .sumocfg) directly under `root`, sorted.
std::vector<std::filesystem::path> scenarioDirectories(const std::filesystem::path& root);

}  // namespace ccpilot::sumo
