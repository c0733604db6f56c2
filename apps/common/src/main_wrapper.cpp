// Error-to-exit-code mapping shared by the tools.
#include "gn/app/main_wrapper.hpp"

#include <fmt/format.h>

#include <boost/program_options/errors.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <system_error>

#include "gn/app/output.hpp"
#include "gn/core/error.hpp"

namespace gn::app {
namespace {

/// The error line, made one line (control bytes escaped, length capped, whatever threw);
/// never throws (standard error may be the broken pipe).
void say(const char* tool, const char* what, const char* hint = "") noexcept {
  try {
    std::fprintf(stderr, "%s: error: %s%s\n", tool, one_line(what).c_str(), hint);
  } catch (...) {  // no memory for the escaped copy
    std::fprintf(stderr, "%s: error: %s%s\n", tool, what, hint);
  }
}

/// Ends the process as a write to a closed pipe does by default: killed by SIGPIPE (status 141
/// in a shell), no message. Destructors have run (temporary files are gone) by now.
int end_by_sigpipe() {
  std::signal(SIGPIPE, SIG_DFL);
  sigset_t pipe;
  sigemptyset(&pipe);
  sigaddset(&pipe, SIGPIPE);
  sigprocmask(SIG_UNBLOCK, &pipe, nullptr);
  std::raise(SIGPIPE);
  return 128 + SIGPIPE;
}

}  // namespace

int run_main(const char* tool, const std::function<int()>& body) {
  // A write to a closed pipe then fails with EPIPE, which the output layer turns into
  // BrokenPipe: the stack unwinds (transactions roll back, temporary files are removed) first.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    const int code = body();
    close_stdout();
    return code;
  } catch (const BrokenPipe&) {
    return end_by_sigpipe();
  } catch (const UsageError& e) {
    say(tool, e.what());
    return kExitUsage;
  } catch (const boost::program_options::error& e) {
    say(tool, e.what(), fmt::format(" (see {} --help)", tool).c_str());
    return kExitUsage;
  } catch (const std::system_error& e) {
    // fmt::print(stderr, ...) throws this when a message cannot be written.
    if (e.code() == std::errc::broken_pipe) return end_by_sigpipe();
    say(tool, e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    say(tool, e.what());
    return kExitFailure;
  }
}

}  // namespace gn::app
