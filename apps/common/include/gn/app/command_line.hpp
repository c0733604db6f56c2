// The command line the simulation tools share: --help, --version, --db, --config FILE,
// --resume, --progress-every, --quiet, and the tool's run parameters as options.
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace gn::app {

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
boost::program_options::options_description run_param_options(const char* caption,
                                                               Config& config, Visit visit) {
  boost::program_options::options_description params(caption);
  visit(config, [&](const char* name, auto& value, const char* help) {
    params.add_options()(name, boost::program_options::value(&value)->default_value(value), help);
  });
  return params;
}

/// Parses argv, then the --config FILE if given (the command line wins), into `shared`, the
/// tool's own options `extra` and its run parameters `params`; `vm` receives every value.
/// Returns false when --help or --version was printed: the tool exits with 0.
bool parse_command_line(int argc, char** argv, const ToolText& tool, SharedOptions shared,
                        const boost::program_options::options_description& extra,
                        const boost::program_options::options_description& params,
                        boost::program_options::variables_map& vm);

}  // namespace gn::app
