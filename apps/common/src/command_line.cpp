// Parsing of the shared command line, --help and --version.
#include "gn/app/command_line.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/core/version.hpp"

namespace gn::app {

namespace po = boost::program_options;

bool parse_command_line(int argc, char** argv, const ToolText& tool, SharedOptions shared,
                        const po::options_description& extra,
                        const po::options_description& params, po::variables_map& vm) {
  std::int64_t resume = 0;
  po::options_description general(fmt::format("{} options", tool.name));
  general.add_options()("help,h", "show this help and exit")(
      "version", "show the version and exit")("db", po::value(&shared.db)->default_value(shared.db),
                                              "results database (SQLite)")(
      "config", po::value<std::string>(), "read options from FILE (name = value lines)")(
      "resume", po::value(&resume), "resume the unfinished run RUN_ID with its stored parameters")(
      "progress-every", po::value(&shared.progress_every)->default_value(shared.progress_every),
      "seconds between progress lines on stderr")(
      "quiet,q", po::bool_switch(&shared.quiet),
      "no progress or other messages on stderr (warnings and errors still); the data on stdout "
      "is unchanged");
  for (const auto& option : extra.options()) general.add(option);
  po::options_description all;
  all.add(general).add(params);

  po::store(po::parse_command_line(argc, argv, all), vm);
  if (vm.count("help")) {
    std::ostringstream help;
    help << tool.usage << '\n' << all << '\n';
    write_stdout(help.str());
    return false;
  }
  if (vm.count("version")) {
    write_stdout(fmt::format("{} {}\n", tool.name, code_version()));
    return false;
  }
  if (vm.count("config")) {
    const auto file = vm["config"].as<std::string>();
    std::ifstream in(file);
    if (!in) usage_error("cannot read config file '{}'", file);
    po::store(po::parse_config_file(in, all), vm);
  }
  po::notify(vm);
  if (vm.count("resume")) shared.resume = resume;
  return true;
}

}  // namespace gn::app
