#pragma once
// Starting real SUMO in-process (libsumo) from a test. libsumo holds one
// simulation per process; ctest runs every TEST in its own process, so each
// test may start and close its own.

#include <libsumo/libsumo.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "ccpilot/sumo/sumo_run.hpp"

namespace ccpilot::sumo::testing {

/// An empty directory of the system's temporary one, named for the test and process.
inline std::filesystem::path scratchDirectory(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ccpilot_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// `ccpilot run` of `scenario` into `out`, without the progress line.
inline RunResult runQuietly(const std::filesystem::path& scenario, RunOptions options,
                            const std::filesystem::path& out) {
  options.out_dir = out;
  options.progress = false;
  return runScenario(loadScenario(scenario), options);
}

/// The .sumocfg of a scenario under sumo_scenarios/<name>/.
inline std::string scenarioConfig(const std::string& scenario) {
  return std::string(CCPILOT_SOURCE_DIR) + "/sumo_scenarios/" + scenario + "/" + scenario + ".sumocfg";
}

/// Headless SUMO running `scenario` for the lifetime of the object.
class HeadlessSumo {
 public:
  explicit HeadlessSumo(const std::string& scenario, const std::vector<std::string>& extra_args = {}) {
    // ctest sets SUMO_HOME; a test binary started by hand may not have it.
    setenv("SUMO_HOME", "/usr/share/sumo", /*overwrite=*/0);
    std::vector<std::string> args{"sumo", "-c", scenarioConfig(scenario), "--no-step-log"};
    args.insert(args.end(), extra_args.begin(), extra_args.end());
    libsumo::Simulation::start(args);
  }
  ~HeadlessSumo() { libsumo::Simulation::close(); }
  HeadlessSumo(const HeadlessSumo&) = delete;
  HeadlessSumo& operator=(const HeadlessSumo&) = delete;

  /// Steps until `vehicle` has been inserted; throws if it is not within max_steps.
  void stepUntilInserted(const std::string& vehicle, int max_steps = 100) {
    for (int step = 0; step < max_steps; ++step) {
      libsumo::Simulation::step();
      for (const std::string& id : libsumo::Vehicle::getIDList()) {
        if (id == vehicle) return;
      }
    }
    throw std::runtime_error("vehicle '" + vehicle + "' not inserted within " + std::to_string(max_steps) + " steps");
  }

  /// Hands `vehicle` to the caller: SUMO's lane-change and speed models stop
  /// overriding the poses sent with moveToXY.
  static void takeControl(const std::string& vehicle) {
    libsumo::Vehicle::setLaneChangeMode(vehicle, 0);
    libsumo::Vehicle::setSpeedMode(vehicle, 0);
  }
};

}  // namespace ccpilot::sumo::testing
