#pragma once
// `ccpilot sweep`: one scenario over the cross product of parameter values,
// each combination a `ccpilot run` process, one CSV row per run and a plot of
// each figure against each swept parameter.
//
// Combination i of parameters p_1 … p_n (with n_1 … n_n values) picks value
// index (i / (n_2·…·n_n)) mod n_1 of p_1, …: the first --set varies slowest,
// like nested loops in the order given. A run's outputs go to
// DIR/runs/<i, 4 digits>/, so array jobs (Slurm --array) can each run one
// index and a last step collects them.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ccpilot::sumo {

/// "sumo:NAME" sweeps SUMO's own option --NAME (passed through as `run --sumo-opt NAME=VALUE`).
inline constexpr std::string_view kSumoPrefix = "sumo:";

/// A parameter `ccpilot sweep --set NAME=…` may vary: ccpilot's own, or sumo:NAME.
struct SweepParameterInfo {
  std::string name;
  std::string run_option;  ///< the `ccpilot run` option it sets
  std::string value;       ///< what a value must be
};
const std::vector<SweepParameterInfo>& sweepParameters();

struct SweepParameter {
  std::string name;
  std::vector<std::string> values;  ///< as given; validated
};

/// Parses "name=v1,v2,…". Throws std::invalid_argument naming the parameter and
/// the value when the name is unknown, a value is empty or out of range. A
/// sumo:NAME value is checked by SUMO when its run starts.
SweepParameter parseSweepSet(const std::string& text);

/// Product of the value counts; std::invalid_argument on no parameters or a repeated name.
std::size_t combinationCount(const std::vector<SweepParameter>& parameters);
/// Value of each parameter in combination `index` (< combinationCount, else std::out_of_range).
std::vector<std::string> combinationValues(const std::vector<SweepParameter>& parameters, std::size_t index);
/// The `ccpilot run` options of combination `index`.
std::vector<std::string> combinationRunArgs(const std::vector<SweepParameter>& parameters, std::size_t index);
/// A swept ccpilot option also given to every run (e.g. `sweep --end 20 --set end=10,30`)
/// would reach each run twice: std::invalid_argument naming both.
void checkNotAlsoGivenToEveryRun(const std::vector<SweepParameter>& parameters, const std::vector<std::string>& run_args);
/// DIR/runs/<index, zero-padded to 4 digits>.
std::filesystem::path sweepRunDir(const std::filesystem::path& out_dir, std::size_t index);

struct SweepOptions {
  std::filesystem::path scenario;
  std::filesystem::path out_dir;
  std::vector<SweepParameter> parameters;
  int jobs = 2;
  std::filesystem::path executable;   ///< the ccpilot binary to start
  std::filesystem::path scripts_dir;  ///< holds plot_sweep.py
  std::vector<std::string> run_args;  ///< passed to every run (e.g. --end 20)
  std::optional<std::size_t> index;   ///< run only this combination (no table, no plots)
  bool collect_only = false;          ///< run nothing: table and plots from DIR/runs/
  bool progress = true;               ///< progress bar on stderr
};

struct SweepResult {
  std::size_t combinations = 0;
  std::size_t runs_started = 0;
  std::size_t failed = 0;   ///< runs whose summary is missing or not "ok"
  std::vector<std::size_t> not_ok;  ///< their indices (not with `index`)
  std::filesystem::path csv;  ///< empty with `index`
  std::vector<std::filesystem::path> plots;
  std::string plot_warning;
};

/// Combinations of the sweep in out_dir with no result or a failed run (summary missing or not "ok").
std::vector<std::size_t> combinationsWithoutResult(const std::filesystem::path& out_dir, std::size_t combinations);

/// "sweep [####------] 3/10 runs, 1 failed, 1m05s elapsed, ~2m32s left": the remaining
/// time at the pace so far (elapsed per finished run), "?" before the first finishes.
std::string sweepProgressLine(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s);

/// Runs (or, collect_only, only collects) the sweep and writes DIR/sweep.csv:
/// index, one column per parameter, then the comparison figures (comparison.hpp;
/// fleet columns when the runs are fleet runs), plus DIR/sweep_<parameter>.png.
/// Throws std::invalid_argument on bad options, std::runtime_error when single-ego
/// and fleet runs mix (tableKind).
SweepResult runSweep(const SweepOptions& options);

}  // namespace ccpilot::sumo
