#include "ccpilot/app/cli.hpp"

#include <exception>
#include <iostream>

#include "ccpilot/app/commands.hpp"

namespace ccpilot::app {

int runCli(int argc, char** argv) {
  CLI::App app{"ccpilot: continuous-curvature (DCC) vehicle control for SUMO co-simulation"};
  app.set_version_flag("--version", std::string("ccpilot ") + CCPILOT_VERSION);
  app.require_subcommand(1);
  CommandAction run;
  addPlanCommand(app, run);
  addPaperCommand(app, run);
  addRunCommand(app, run);
  addCompareCommand(app, run);
  addTestCommand(app, run);
  addSweepCommand(app, run);
  addReplayCommand(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    return run();
  } catch (const std::exception& e) {
    std::cerr << "ccpilot: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace ccpilot::app
