#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace ccpilot::app {

/// Each subcommand registers its options on `parent` and sets `run` to the
/// action that executes it (returning the exit code) when it is chosen.
using CommandAction = std::function<int()>;

void addPlanCommand(CLI::App& parent, CommandAction& run);
void addRunCommand(CLI::App& parent, CommandAction& run);
void addCompareCommand(CLI::App& parent, CommandAction& run);
void addTestCommand(CLI::App& parent, CommandAction& run);
void addSweepCommand(CLI::App& parent, CommandAction& run);
void addReplayCommand(CLI::App& parent, CommandAction& run);
void addPaperCommand(CLI::App& parent, CommandAction& run);

}  // namespace ccpilot::app
