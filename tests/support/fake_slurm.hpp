#pragma once
// Stand-ins for sbatch, scontrol and scancel, for tests of what ccpilot asks of
// Slurm without a cluster: each appends its name and arguments to calls.log;
// sbatch answers job ids 101, 102, … or, for a job whose arguments match
// `reject`, sbatch's own rejection message and exit 1.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ccpilot::testing {

inline void writeFakeSlurm(const std::filesystem::path& dir, const std::string& reject = "") {
  std::filesystem::create_directories(dir);
  const auto tool = [&](const std::string& name, const std::string& body) {
    const auto file = dir / name;
    std::ofstream(file) << "#!/bin/sh\necho \"" << name << " $*\" >> '" << (dir / "calls.log").string() << "'\n"
                        << body;
    ::chmod(file.c_str(), 0755);
  };
  const std::string rejection =
      reject.empty() ? "" : "case \"$*\" in *'" + reject + "'*)\n"
                            "  echo 'sbatch: error: Batch job submission failed: Invalid partition name specified' >&2\n"
                            "  exit 1 ;;\nesac\n";
  tool("sbatch", rejection + "echo $((100 + $(grep -c '^sbatch' '" + (dir / "calls.log").string() + "')))\n");
  tool("scontrol", "");
  tool("scancel", "");
}

inline std::string fakeSlurmCalls(const std::filesystem::path& dir) {
  std::ifstream in(dir / "calls.log");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace ccpilot::testing
