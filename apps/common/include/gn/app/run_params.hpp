// A tool's run parameters as run_params rows and back, from one visitor over its config.
//
// A tool lists its parameters once, as a function template visit(config, v) that calls
// v(name, field, help) for each; the same list then serves the command line, run_params and
// resuming a run from run_params. Fields are arithmetic or std::string.
#pragma once

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"

namespace gn::app {

/// Text of a parameter: doubles in shortest round-trip form, so parsing gives the same bits.
template <typename T>
std::string param_text(const T& value) {
  return fmt::format("{}", value);
}

/// Parses the whole of `text` as a T: std::from_chars, so a value out of T's range (2^64 + 1,
/// 1e400), a sign on an unsigned, trailing characters ("1,5", "4 8") or an empty text fail
/// instead of wrapping or being cut short. A leading '+' is accepted on numbers. Non-finite
/// doubles ("nan", "inf") parse: whether they are allowed is each option's validate() rule.
/// Returns an empty string on success, else why the text is not a value.
template <typename T>
std::string parse_text(std::string_view text, T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    value = std::string(text);
    return {};
  } else {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+')
      text.remove_prefix(1);
    T parsed{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
    if (ec == std::errc::result_out_of_range)
      return std::is_floating_point_v<T>
                 ? "out of the range of a double"
                 : fmt::format("out of range [{}, {}]", std::numeric_limits<T>::min(),
                               std::numeric_limits<T>::max());
    if (ec != std::errc() || end != text.data() + text.size())
      return std::is_floating_point_v<T> ? "not a number"
             : std::is_unsigned_v<T>     ? "not a non-negative integer"
                                         : "not an integer";
    value = parsed;
    return {};
  }
}

/// Parses a stored parameter; throws RuntimeError naming it when the text is not a value.
template <typename T>
void parse_param(const char* name, const std::string& text, T& value) {
  const std::string why = parse_text(text, value);
  if (!why.empty()) runtime_error("stored parameter {} = {} is {}", name, gn::quoted(text), why);
}

/// Every parameter `visit` lists, by name.
template <typename Config, typename Visit>
store::Params collect_params(Config config, Visit&& visit) {
  store::Params out;
  visit(config,
        [&](const char* name, const auto& value, const char*) { out[name] = param_text(value); });
  return out;
}

/// Overwrites every parameter `visit` lists from stored run_params (for --resume).
template <typename Config, typename Visit>
void restore_params(Config& config, const store::Params& params, Visit&& visit) {
  visit(config, [&](const char* name, auto& value, const char*) {
    const auto it = params.find(name);
    if (it == params.end()) runtime_error("stored run has no parameter '{}'", name);
    parse_param(name, it->second, value);
  });
}

}  // namespace gn::app
