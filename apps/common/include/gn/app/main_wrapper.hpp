// Runs a tool's body and maps its errors to exit codes (DESIGN §6).
#pragma once

#include <functional>

namespace gn::app {

/// Exit codes of every tool.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

/// Calls body(); prints one line "<tool>: error: ..." on stderr for an exception and returns
/// 2 for bad usage or input (gn::UsageError, Boost.Program_options errors), 1 otherwise.
int run_main(const char* tool, const std::function<int()>& body);

}  // namespace gn::app
