#include "ccpilot/sumo/slurm.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "ccpilot/sumo/run_processes.hpp"

namespace ccpilot::sumo {
namespace fs = std::filesystem;
namespace {

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

/// Runs a Slurm tool to completion; its stdout and stderr, together, land in `log`.
struct ToolOutcome {
  int exit_code;
  std::string output;
};
ToolOutcome runTool(const fs::path& program, const std::vector<std::string>& args, const fs::path& log) {
  const int exit_code = runProcesses(program, {{args, log}}, 1).front().exit_code;
  return {exit_code, trimmed(readText(log))};
}

std::string shellQuoted(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void writeScript(const fs::path& file, const std::string& purpose, const std::vector<std::string>& command,
                 const std::string& last_args) {
  std::ofstream out(file);
  out << "#!/bin/sh\n# Written by `ccpilot sweep --slurm`: " << purpose << ".\nexec";
  for (const auto& word : command) out << " " << shellQuoted(word);
  out << " " << last_args << "\n";
  out.close();
  if (!out) throw std::invalid_argument("cannot write " + file.string() + ": is --out writable?");
  fs::permissions(file, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
}

/// sbatch --parsable prints "JOBID" or "JOBID;CLUSTER" last, after any warnings.
std::string submit(const fs::path& sbatch, const std::vector<std::string>& args, const fs::path& log,
                   const std::string& what) {
  const ToolOutcome r = runTool(sbatch, args, log);
  const auto newline = r.output.find_last_of('\n');
  const std::string last = newline == std::string::npos ? r.output : r.output.substr(newline + 1);
  std::smatch id;
  if (r.exit_code != 0 || !std::regex_match(last, id, std::regex(R"(([0-9]+)(;.*)?)")))
    throw SlurmError("sbatch rejected the " + what + " (exit " + std::to_string(r.exit_code) + "):\n" +
                     (r.output.empty() ? "(no output)" : r.output));
  return id[1];
}

}  // namespace

std::string indexRanges(std::vector<std::size_t> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string text;
  for (std::size_t k = 0; k < indices.size();) {
    std::size_t last = k;
    while (last + 1 < indices.size() && indices[last + 1] == indices[last] + 1) ++last;
    if (!text.empty()) text += ',';
    text += std::to_string(indices[k]);
    if (last > k) text.append(1, '-').append(std::to_string(indices[last]));
    k = last + 1;
  }
  return text;
}

std::string slurmArraySpec(const std::vector<std::size_t>& indices, std::size_t max_running) {
  std::string spec = indexRanges(indices);
  if (max_running > 0) spec.append(1, '%').append(std::to_string(max_running));
  return spec;
}

fs::path findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return fs::absolute(candidate);
  }
  throw std::invalid_argument(program + " is not on PATH (PATH=" + (path ? path : "") +
                              "): --slurm submits with sbatch from a Slurm login node");
}

std::vector<std::string> splitSbatchOptions(const std::vector<std::string>& options) {
  std::vector<std::string> args;
  for (const auto& option : options) {
    std::stringstream words(option);
    for (std::string word; words >> word;) args.push_back(word);
  }
  return args;
}

SlurmSweepJobs submitSweepToSlurm(const SlurmSweepOptions& options) {
  if (options.indices.empty()) throw std::invalid_argument("no combinations to submit");
  const fs::path sbatch = findOnPath("sbatch"), scontrol = findOnPath("scontrol"), scancel = findOnPath("scancel");
  const fs::path dir = options.out_dir / "slurm";
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw std::invalid_argument("--out " + options.out_dir.string() + " is not writable: " + error.message());
  // The jobs' logs must be reachable from the nodes, whatever directory they start in.
  const fs::path absolute_dir = fs::absolute(dir);

  SlurmSweepJobs jobs;
  jobs.array_script = absolute_dir / "array.sh";
  jobs.collect_script = absolute_dir / "collect.sh";
  writeScript(jobs.array_script, "array task K runs combination K", options.sweep_command,
              "--index \"$SLURM_ARRAY_TASK_ID\"");
  writeScript(jobs.collect_script, "after the array, sweep.csv and the plots", options.sweep_command, "--collect");

  // Ours first, the user's may override name and output, the array and dependency last.
  const auto sbatchArgs = [&](const std::string& name, const fs::path& output) {
    std::vector<std::string> args{"--parsable", "--job-name=" + name, "--output=" + output.string()};
    args.insert(args.end(), options.sbatch_args.begin(), options.sbatch_args.end());
    return args;
  };
  auto array_args = sbatchArgs("ccpilot-sweep", absolute_dir / "%A_%a.out");
  array_args.insert(array_args.end(), {"--hold", "--array=" + slurmArraySpec(options.indices, options.max_running),
                                       jobs.array_script.string()});
  jobs.array_job = submit(sbatch, array_args, absolute_dir / "sbatch-array.log", "array job");

  // Cancels what was queued so far; says whether that worked.
  const auto cancel = [&](const std::vector<std::string>& ids) {
    const ToolOutcome r = runTool(scancel, ids, absolute_dir / "scancel.log");
    std::string list;
    for (const auto& id : ids) list += (list.empty() ? "" : " ") + id;
    return r.exit_code == 0 ? "(cancelled job " + list + ": nothing is queued)"
                            : "(could not cancel job " + list + ": " + r.output + "; run scancel " + list + ")";
  };
  try {
    auto collect_args = sbatchArgs("ccpilot-sweep-collect", absolute_dir / "collect-%j.out");
    collect_args.insert(collect_args.end(), {"--dependency=afterany:" + jobs.array_job, jobs.collect_script.string()});
    jobs.collect_job = submit(sbatch, collect_args, absolute_dir / "sbatch-collect.log", "collecting job");
  } catch (const SlurmError& e) {
    throw SlurmError(std::string(e.what()) + "\n" + cancel({jobs.array_job}));
  }
  const ToolOutcome released = runTool(scontrol, {"release", jobs.array_job}, absolute_dir / "scontrol-release.log");
  if (released.exit_code != 0)
    throw SlurmError("scontrol release " + jobs.array_job + " failed (exit " + std::to_string(released.exit_code) +
                     "):\n" + released.output + "\n" + cancel({jobs.array_job, jobs.collect_job}));
  jobs.array_output = absolute_dir / (jobs.array_job + "_%a.out");
  jobs.collect_output = absolute_dir / ("collect-" + jobs.collect_job + ".out");
  return jobs;
}

}  // namespace ccpilot::sumo
