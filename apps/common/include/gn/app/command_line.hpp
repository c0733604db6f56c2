// The command line the simulation tools share: --help, --version, --db, --config FILE,
// --resume, --progress-every, --quiet, and the tool's run parameters as options.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "gn/app/run_params.hpp"
#include "gn/core/error.hpp"

namespace gn::app {

namespace detail {
template <typename T>
struct Optional : std::false_type {};
template <typename T>
struct Optional<std::optional<T>> : std::true_type {
  using type = T;
};
}  // namespace detail

namespace detail {
/// Parses `word`, the value of --NAME, whole into `value`; UsageError "--NAME 'WORD' is ..."
/// otherwise.
template <typename T>
void parse_word(const char* name, const std::string& word, T& value) {
  const std::string why = parse_text(word, value);
  if (!why.empty()) usage_error("--{} {} is {}", name, gn::quoted(word), why);
}
}  // namespace detail

/// The one way an option's word becomes a value: read as text, then parsed whole by
/// parse_text into `target` (a number, a string, or an optional of either), so that
/// `--seed -1` or `--n 4294967360x` is refused instead of wrapped or cut short. Throws
/// UsageError "--NAME 'WORD' is not ..." (exit 2) when notified with a bad word.
template <typename T>
boost::program_options::typed_value<std::string>* strict_value(const char* name, T& target) {
  return boost::program_options::value<std::string>()->notifier(
      [name, &target](const std::string& word) {
        if constexpr (detail::Optional<T>::value) {
          typename detail::Optional<T>::type value{};
          detail::parse_word(name, word, value);
          target = value;
        } else {
          detail::parse_word(name, word, target);
        }
      });
}

/// strict_value for an option of several words (`--run 3 5 8`, also given repeatedly): each
/// word parsed whole into one element of `target`.
template <typename T>
boost::program_options::typed_value<std::vector<std::string>>* strict_list(const char* name,
                                                                           std::vector<T>& target) {
  return boost::program_options::value<std::vector<std::string>>()->multitoken()->notifier(
      [name, &target](const std::vector<std::string>& words) {
        target.assign(words.size(), T{});
        for (std::size_t k = 0; k < words.size(); ++k)
          detail::parse_word(name, words[k], target[k]);
      });
}

/// strict_value with the current value of `target` as the default (shown by --help).
template <typename T>
boost::program_options::typed_value<std::string>* strict_default(const char* name, T& target) {
  return strict_value(name, target)->default_value(param_text(target));
}

/// Parses argv against `options` into `vm`. Words that belong to no option go to the option
/// named `positional` (e.g. "files" for `netan import ... FILES...`), if given; otherwise they
/// are refused (UsageError naming the first), not dropped: `tapsim --gamma 4 8` must not quietly
/// run Gamma = 4.
void store_argv(int argc, char** argv, const boost::program_options::options_description& options,
                boost::program_options::variables_map& vm, const char* positional = nullptr);

/// Parses the --config FILE (a regular file of name = value lines) against `options`;
/// UsageError if it is missing, unreadable or a directory.
boost::program_options::parsed_options parse_config(
    const std::string& file, const boost::program_options::options_description& options);

/// What --help and --version print.
struct ToolText {
  const char* name;   ///< the program, e.g. "tapsim"
  const char* usage;  ///< the usage line and summary printed above the options
};

/// Where the shared options land (members of the tool's Config).
struct SharedOptions {
  std::string& db;
  double& progress_every;
  bool& quiet;
  std::optional<std::int64_t>& resume;
};

/// One option per run parameter, each defaulting to its current value in the tool's config;
/// `visit(config, add)` calls add(name, value, help) for each (the tools' visit_run_params).
template <typename Config, typename Visit>
boost::program_options::options_description run_param_options(const char* caption, Config& config,
                                                              Visit visit) {
  boost::program_options::options_description params(caption);
  visit(config, [&](const char* name, auto& value, const char* help) {
    params.add_options()(name, strict_default(name, value), help);
  });
  return params;
}

/// Parses argv, then the --config FILE if given (the command line wins), into `shared`, the
/// tool's own options `extra` and its run parameters `params`; `vm` receives every value.
/// Returns false when --help, --version or --identity was printed: the tool exits with 0.
bool parse_command_line(int argc, char** argv, const ToolText& tool, SharedOptions shared,
                        const boost::program_options::options_description& extra,
                        const boost::program_options::options_description& params,
                        boost::program_options::variables_map& vm);

}  // namespace gn::app
