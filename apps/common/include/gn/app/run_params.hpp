// A tool's run parameters as run_params rows and back, from one visitor over its config.
//
// A tool lists its parameters once, as a function template visit(config, v) that calls
// v(name, field, help) for each; the same list then serves the command line, run_params and
// resuming a run from run_params. Fields are arithmetic or std::string.
#pragma once

#include <fmt/format.h>

#include <charconv>
#include <string>
#include <type_traits>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"

namespace gn::app {

/// Text of a parameter: doubles in shortest round-trip form, so parsing gives the same bits.
template <typename T>
std::string param_text(const T& value) {
  return fmt::format("{}", value);
}

/// Parses a stored parameter; throws RuntimeError naming it when the text is not a value.
template <typename T>
void parse_param(const char* name, const std::string& text, T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    value = text;
  } else {
    T parsed{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), parsed);
    if (ec != std::errc() || end != text.data() + text.size())
      runtime_error("stored parameter {} = '{}' is not a valid value", name, text);
    value = parsed;
  }
}

/// Every parameter `visit` lists, by name.
template <typename Config, typename Visit>
store::Params collect_params(Config config, Visit&& visit) {
  store::Params out;
  visit(config, [&](const char* name, const auto& value, const char*) {
    out[name] = param_text(value);
  });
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
