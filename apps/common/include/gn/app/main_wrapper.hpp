// Runs a tool's body and maps its errors to exit codes.
#pragma once

#include <functional>

namespace gn::app {

/// Exit codes of every tool.
enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2 };

/// Calls body(), then closes standard output (data that cannot be delivered is an error); prints
/// one line "<tool>: error: ..." on stderr for an exception and returns 2 for bad usage or input
/// (gn::UsageError, Boost.Program_options errors), 1 otherwise. A broken pipe on standard output
/// or error ends the process by SIGPIPE without a message (gn::app::BrokenPipe, output.hpp).
int run_main(const char* tool, const std::function<int()>& body);

}  // namespace gn::app
