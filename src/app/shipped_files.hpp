#pragma once
// Where the files ccpilot ships beside its binary are: the scenarios
// (sumo_scenarios/) and the plot scripts (scripts/plot_*.py), so every command
// finds them from any working directory.
#include <filesystem>
#include <string>

namespace ccpilot::app {

/// <prefix>/share/ccpilot when this binary runs installed as <prefix>/bin/ccpilot
/// (`cmake --install`), else the source tree it was built from (CCPILOT_SOURCE_DIR).
std::filesystem::path shippedDataDir();
std::filesystem::path shippedScenariosDir();
std::filesystem::path shippedScriptsDir();

/// A scenario as given when it exists (relative to the working directory), else
/// the shipped one it names: "lane_change" or "sumo_scenarios/lane_change".
/// Throws std::invalid_argument saying where the shipped scenarios are and
/// which there are when neither exists.
std::filesystem::path resolveScenario(const std::string& scenario);

}  // namespace ccpilot::app
