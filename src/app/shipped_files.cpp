#include "shipped_files.hpp"

#include <stdexcept>

#include "ccpilot/sumo/run_processes.hpp"
#include "ccpilot/sumo/scenario_expectations.hpp"

namespace ccpilot::app {
namespace fs = std::filesystem;

fs::path shippedDataDir() {
  const fs::path installed = sumo::currentExecutable().parent_path().parent_path() / "share" / "ccpilot";
  return fs::is_directory(installed / "sumo_scenarios") ? installed : fs::path(CCPILOT_SOURCE_DIR);
}

fs::path shippedScenariosDir() { return shippedDataDir() / "sumo_scenarios"; }

fs::path shippedScriptsDir() { return shippedDataDir() / "scripts"; }

fs::path resolveScenario(const std::string& scenario) {
  const fs::path given = scenario;
  if (fs::exists(given)) return given;
  const fs::path shipped = shippedScenariosDir();
  if (given.is_relative()) {
    // NAME alone, or sumo_scenarios/NAME as the README writes it.
    const bool under_shipped = !given.empty() && *given.begin() == "sumo_scenarios";
    const fs::path candidate = under_shipped ? shippedDataDir() / given : shipped / given;
    if (fs::exists(candidate)) return candidate;
  }
  std::string names;
  if (fs::is_directory(shipped))
    for (const auto& dir : sumo::scenarioDirectories(shipped))
      names += (names.empty() ? "" : ", ") + dir.filename().string();
  throw std::invalid_argument("scenario '" + scenario + "' does not exist (the shipped scenarios are in " +
                              shipped.string() + "/: " + (names.empty() ? "none found" : names) + ")");
}

}  // namespace ccpilot::app
