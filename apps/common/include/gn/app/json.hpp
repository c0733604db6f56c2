// JSON values for the tools' --json outputs (no JSON library: the documents are small and flat).
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace gn::app {

/// A number in the shortest form that reads back to the same double; null when not finite
/// (JSON has no NaN or infinity: an undefined CI, a missing value).
[[nodiscard]] inline std::string json_number(double v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string("null");
}
[[nodiscard]] inline std::string json_number(std::optional<double> v) {
  return v ? json_number(*v) : std::string("null");
}

/// A string with quotes, backslashes and control bytes escaped.
[[nodiscard]] inline std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + '"';
}

}  // namespace gn::app
