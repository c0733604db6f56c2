// Parsing of the shared command line, --help and --version.
#include "gn/app/command_line.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/provenance/identity.hpp"

namespace gn::app {

namespace po = boost::program_options;

void store_argv(int argc, char** argv, const po::options_description& options,
                po::variables_map& vm, const char* positional) {
  // Without a positional option, the words land in a hidden one so that they can be named in
  // the message.
  constexpr const char* kStray = "gn-positional-word";
  po::options_description all;
  all.add(options);
  if (!positional) all.add_options()(kStray, po::value<std::vector<std::string>>());
  po::positional_options_description words;
  words.add(positional ? positional : kStray, -1);
  po::parsed_options parsed =
      po::command_line_parser(argc, argv).options(all).positional(words).run();
  for (const po::option& o : parsed.options) {
    if (o.string_key == kStray && !o.value.empty())
      usage_error("unexpected word {} (every value follows its option, as in --name VALUE)",
                  gn::quoted(o.value.front()));
  }
  po::store(parsed, vm);  // while `all`, which `parsed` points to, lives
}

po::parsed_options parse_config(const std::string& file, const po::options_description& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    usage_error("--config {}: {}", gn::quoted(file),
                std::filesystem::exists(file, ec) ? "not a regular file" : "no such file");
  std::ifstream in(file);
  if (!in) usage_error("cannot read config file {}", gn::quoted(file));
  po::parsed_options parsed = po::parse_config_file(in, options);
  if (in.bad()) usage_error("cannot read config file {}", gn::quoted(file));
  return parsed;
}

bool parse_command_line(int argc, char** argv, const ToolText& tool, SharedOptions shared,
                        const po::options_description& extra, const po::options_description& params,
                        po::variables_map& vm) {
  po::options_description general(fmt::format("{} options", tool.name));
  general.add_options()("help,h", "show this help and exit")(
      "version", "show the version and the identities of the code (model, analysis, build)")(
      "identity", "print the model identity alone (what this tool's runs record) and exit")(
      "db", po::value(&shared.db)->default_value(shared.db), "results database (SQLite)")(
      "config", po::value<std::string>(), "read options from FILE (name = value lines)")(
      "resume", strict_value("resume", shared.resume),
      "resume the unfinished run RUN_ID with its stored parameters")(
      "progress-every", strict_default("progress-every", shared.progress_every),
      "seconds between progress lines on stderr")(
      "quiet,q", po::bool_switch(&shared.quiet),
      "no progress or other messages on stderr (warnings and errors still); the data on stdout "
      "is unchanged");
  for (const auto& option : extra.options()) general.add(option);
  po::options_description all;
  all.add(general).add(params);

  store_argv(argc, argv, all, vm);
  if (vm.count("help")) {
    std::ostringstream help;
    help << tool.usage << '\n' << all << '\n';
    write_stdout(help.str());
    return false;
  }
  if (vm.count("version")) {
    write_stdout(fmt::format("{} {}\n{}", tool.name, provenance::code_version(),
                             provenance::version_lines()));
    return false;
  }
  if (vm.count("identity")) {
    write_stdout(fmt::format("{}\n", provenance::model_identity()));
    return false;
  }
  if (vm.count("config")) {
    po::store(parse_config(vm["config"].as<std::string>(), all), vm);
  }
  po::notify(vm);
  return true;
}

}  // namespace gn::app
