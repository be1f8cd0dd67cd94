#include "ccpilot/sumo/run_processes.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <stdexcept>

extern char** environ;

namespace ccpilot::sumo {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const fs::path& program, const ProcessJob& job) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> argv_strings{program.string()};
  argv_strings.insert(argv_strings.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (auto& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0)
    throw std::runtime_error("cannot start " + program.string() + ": " + std::strerror(error));
  return pid;
}

}  // namespace

std::string logTail(const fs::path& file, std::size_t count) {
  std::ifstream in(file);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    lines.push_back(line.substr(line.rfind('\r') == std::string::npos ? 0 : line.rfind('\r') + 1));
    if (lines.size() > count) lines.pop_front();
  }
  std::string text;
  for (const auto& line : lines) text += "\n  " + line;
  return text;
}

std::vector<ProcessOutcome> runProcesses(const fs::path& program, const std::vector<ProcessJob>& jobs,
                                         int max_parallel,
                                         const std::function<void(std::size_t, const ProcessOutcome&)>& on_done) {
  if (max_parallel < 1) throw std::invalid_argument("jobs must be at least 1, got " + std::to_string(max_parallel));
  for (const auto& job : jobs) {
    // posix_spawn reports an unopenable log only as the child's failure; say why here.
    if (!job.log_file.parent_path().empty()) fs::create_directories(job.log_file.parent_path());
    if (!std::ofstream(job.log_file)) throw std::runtime_error("cannot write " + job.log_file.string());
  }
  std::vector<ProcessOutcome> outcomes(jobs.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && running.size() < std::size_t(max_parallel)) {
      running[spawn(program, jobs[next])] = {next, Clock::now()};
      ++next;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const auto [index, started] = it->second;
    running.erase(it);
    ProcessOutcome& outcome = outcomes[index];
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    outcome.wall_s = std::chrono::duration<double>(Clock::now() - started).count();
    if (on_done) on_done(index, outcome);
  }
  return outcomes;
}

fs::path currentExecutable() { return fs::read_symlink("/proc/self/exe"); }

void runPlotScript(const fs::path& script, const std::vector<std::string>& args, const fs::path& log_file) {
  std::vector<std::string> all{script.string()};
  all.insert(all.end(), args.begin(), args.end());
  const auto outcome = runProcesses(kPlotPython, {{all, log_file}}, 1).front();
  if (outcome.exit_code != 0)
    throw std::runtime_error(script.filename().string() + " failed (exit " + std::to_string(outcome.exit_code) +
                             ", log " + log_file.string() + "):" + logTail(log_file, 5));
}

std::string progressBar(std::size_t done, std::size_t total, int width) {
  const int filled = total == 0 ? width : int(double(done) / double(total) * width);
  std::string bar(std::size_t(width) + 2, '-');
  bar.front() = '[';
  bar.back() = ']';
  std::fill_n(bar.begin() + 1, filled, '#');
  return bar + " " + std::to_string(done) + "/" + std::to_string(total);
}

}  // namespace ccpilot::sumo
