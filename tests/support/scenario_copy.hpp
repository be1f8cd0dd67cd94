#pragma once
// Copies of the shipped scenarios for tests that change one thing about them.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tool_run.hpp"

namespace ccpilot::testing {

inline const std::filesystem::path kShippedScenarios = std::filesystem::path(CCPILOT_SOURCE_DIR) / "sumo_scenarios";

/// A copy of shipped scenario `name` under `parent`, its expect.json replaced by
/// `expect` (none if empty).
inline std::filesystem::path copyScenario(const std::string& name, const std::filesystem::path& parent,
                                          const std::string& expect) {
  const std::filesystem::path dir = parent / name;
  std::filesystem::create_directories(dir);
  for (const auto& entry : std::filesystem::directory_iterator(kShippedScenarios / name))
    if (entry.path().filename() != "expect.json") std::filesystem::copy(entry.path(), dir / entry.path().filename());
  if (!expect.empty()) std::ofstream(dir / "expect.json") << expect;
  return dir;
}

/// lane_change with its ego renamed to `ego` in the routes and no "ego" in its
/// ccpilot.json, so a run that is not told the id looks for 'ego' and fails.
inline std::filesystem::path renamedEgoScenario(const std::filesystem::path& parent, const std::string& ego,
                                                const std::string& expect = "") {
  const std::filesystem::path dir = copyScenario("lane_change", parent, expect);
  std::string routes = readFile(dir / "lane_change.rou.xml");
  const std::string from = "<vehicle id=\"ego\"";
  const auto at = routes.find(from);
  if (at == std::string::npos) throw std::runtime_error("lane_change.rou.xml has no vehicle 'ego'");
  routes.replace(at, from.size(), "<vehicle id=\"" + ego + "\"");
  std::ofstream(dir / "lane_change.rou.xml") << routes;
  std::ofstream(dir / "ccpilot.json") << R"({"sumocfg": "lane_change.sumocfg", "end": 40})";
  return dir;
}

}  // namespace ccpilot::testing
