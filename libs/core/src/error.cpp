// Invariant failures abort with the failing expression and location; untrusted text is
// escaped and capped before it reaches a message.
#include "gn/core/error.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace gn {
namespace {

/// Appends `text` with bytes below 0x20 and 0x7f (and `also`, if any) escaped; stops once `out`
/// holds `max` characters of it and appends "..." then.
void append_escaped(std::string& out, std::string_view text, std::size_t max, const char* also) {
  std::size_t shown = 0;
  for (const char ch : text) {
    if (shown == max) {
      out += "...";
      return;
    }
    const auto byte = static_cast<unsigned char>(ch);
    if (byte < 0x20 || byte == 0x7f || (also && std::strchr(also, ch) && ch != '\0')) {
      out += fmt::format("\\x{:02x}", byte);
    } else {
      out += ch;
    }
    ++shown;
  }
}

}  // namespace

std::string quoted(std::string_view text, std::size_t max) {
  std::string out = "'";
  append_escaped(out, text, max, "'\\");
  out += '\'';
  return out;
}

std::string one_line(std::string_view message, std::size_t max) {
  std::string out;
  append_escaped(out, message, max, nullptr);
  return out;
}

}  // namespace gn

namespace gn::detail {

void assert_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "internal error: assertion '%s' failed at %s:%d\n", expr, file, line);
  std::abort();
}

}  // namespace gn::detail
