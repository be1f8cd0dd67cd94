#pragma once
// Many `ccpilot run`s at once: libsumo holds one simulation per process, so
// compare, test and sweep each start the real binary once a run, up to N at a
// time, and read what the runs wrote (summary.json, series.csv).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ccpilot::sumo {

/// One child process: the program's arguments (without argv[0]) and the file
/// that receives its stdout and stderr.
struct ProcessJob {
  std::vector<std::string> args;
  std::filesystem::path log_file;
};

struct ProcessOutcome {
  int exit_code = -1;  ///< the child's exit status, or 128 + signal if it was killed
  double wall_s = 0.0;
};

/// Runs every job as a child of `program` (stdin /dev/null), at most
/// `max_parallel` at a time, started in order. `on_done(index, outcome)` is
/// called in this thread as each finishes. Throws std::invalid_argument on
/// max_parallel < 1 and std::runtime_error naming the program when it cannot
/// be started or a log file cannot be opened.
std::vector<ProcessOutcome> runProcesses(const std::filesystem::path& program, const std::vector<ProcessJob>& jobs,
                                         int max_parallel,
                                         const std::function<void(std::size_t, const ProcessOutcome&)>& on_done = {});

/// The executable of this process (/proc/self/exe), to start more of itself.
std::filesystem::path currentExecutable();

/// The Python with matplotlib and numpy (Debian's; the one on PATH may lack them).
inline const std::filesystem::path kPlotPython = "/usr/bin/python3";

/// Runs a plot script synchronously; its output goes to `log_file`. Throws
/// std::runtime_error with the log's last lines when it fails.
void runPlotScript(const std::filesystem::path& script, const std::vector<std::string>& args,
                   const std::filesystem::path& log_file);

/// The last `count` non-empty lines of a log, each on its own line indented by two spaces.
std::string logTail(const std::filesystem::path& file, std::size_t count);

/// "[#######-------] 7/14" with `width` cells.
std::string progressBar(std::size_t done, std::size_t total, int width = 30);

}  // namespace ccpilot::sumo
