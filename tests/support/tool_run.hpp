#pragma once
// Running the real `ccpilot` binary from a test (app and sumo layers): its exit
// code, stdout, stderr, and scratch directories unique to the test process.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace ccpilot::testing {

struct ToolRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A CSV file ccpilot wrote (comparison.csv, sweep.csv: no cell holds a comma) as
/// one column → cell map a row; a row with another cell count than the header fails the test.
inline std::vector<std::map<std::string, std::string>> csvRows(const std::filesystem::path& file) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    return cells;
  };
  std::istringstream in(readFile(file));
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    auto& row = rows.emplace_back();
    for (std::size_t i = 0; i < std::min(cells.size(), header.size()); ++i) row[header[i]] = cells[i];
  }
  return rows;
}

/// A fresh directory named after the running test, removed at scope exit.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("ccpilot_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()) + tag);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Runs `program <args>` (args shell-quoted where needed) from `directory` and
/// collects exit code, stdout and stderr. `launcher` is a command to start it
/// under, e.g. "env -u DISPLAY".
inline ToolRun runProgramIn(const std::filesystem::path& directory, const std::filesystem::path& program,
                            const std::string& args, const std::string& launcher = "") {
  const ScratchDir io("_io");
  const auto out = io.path() / "stdout", err = io.path() / "stderr";
  const std::string command = "cd '" + directory.string() + "' && SUMO_HOME=/usr/share/sumo " + launcher + " '" +
                              program.string() + "' " + args + " < /dev/null > '" + out.string() + "' 2> '" +
                              err.string() + "'";
  const int status = std::system(command.c_str());
  ToolRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readFile(out);
  run.err = readFile(err);
  return run;
}

/// Runs `ccpilot <args>` from `directory` (default: the source directory, as a user would).
inline ToolRun runCcpilot(const std::string& args, const std::string& launcher = "",
                          const std::filesystem::path& directory = CCPILOT_SOURCE_DIR) {
  return runProgramIn(directory, CCPILOT_BINARY, args, launcher);
}

}  // namespace ccpilot::testing
