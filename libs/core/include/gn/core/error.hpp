// Errors: GN_ASSERT for invariants, exceptions for user and environment errors.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gn {

/// A bad command line, option value or input file: the tool exits with code 2 and the
/// database is left untouched.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure at run time (I/O, database, a simulation that cannot proceed): exit code 1.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws UsageError with an fmt-formatted message.
template <typename... Args>
[[noreturn]] void usage_error(fmt::format_string<Args...> f, Args&&... args) {
  throw UsageError(fmt::format(f, std::forward<Args>(args)...));
}

/// Throws RuntimeError with an fmt-formatted message.
template <typename... Args>
[[noreturn]] void runtime_error(fmt::format_string<Args...> f, Args&&... args) {
  throw RuntimeError(fmt::format(f, std::forward<Args>(args)...));
}

/// A value from the user or a file, as a message shows it: in single quotes, control bytes,
/// quotes and backslashes escaped as \xNN, cut after `max` characters with "...".
/// Messages echo untrusted text only through this, so one error stays one short line.
std::string quoted(std::string_view text, std::size_t max = 60);

/// A whole message made fit for one line on stderr: control bytes escaped as \xNN, cut after
/// `max` bytes with "...". The tools' last line of defence (run_main), whatever threw.
std::string one_line(std::string_view message, std::size_t max = 400);

namespace detail {
[[noreturn]] void assert_failed(const char* expr, const char* file, int line);
}  // namespace detail

}  // namespace gn

/// Invariant check, active in every build type: a failure is a bug in this project.
#define GN_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::gn::detail::assert_failed(#expr, __FILE__, __LINE__))
