#pragma once

namespace ccpilot::app {

/// Exit codes of the command-line tool.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     ///< the run failed or an expectation did not hold
inline constexpr int kExitUsage = 2;       ///< bad arguments or malformed input

/// Parses argv, runs the chosen subcommand and returns the process exit code.
int runCli(int argc, char** argv);

}  // namespace ccpilot::app
