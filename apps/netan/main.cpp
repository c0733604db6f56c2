// netan: contact- and force-network analysis of packings. Dispatches to the subcommands.
#include <fmt/format.h>

#include <cstdio>
#include <iterator>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "gn/app/main_wrapper.hpp"
#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/provenance/identity.hpp"

namespace {

std::string usage() {
  std::string out =
      "Usage: netan COMMAND [options]   (netan COMMAND --help for its options)\n\n"
      "Commands:\n";
  for (const gn::netan::Command& c : gn::netan::kCommands) {
    fmt::format_to(std::back_inserter(out), "  {:<10} {}\n", c.name, c.summary);
  }
  return out +
         "\nOutput: data only on stdout, in the format each command states; messages on stderr.\n"
         "'-' is standard input or output wherever a file is read or written.\n"
         "netan --version: the version and the identities of the code; netan --identity: the\n"
         "analysis identity alone (what netan analyze records).\n";
}

int netan_main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(usage().c_str(), stderr);
    gn::usage_error("missing command");
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    gn::app::write_stdout(usage());
    return 0;
  }
  if (name == "--version") {
    gn::app::write_stdout(fmt::format("netan {}\n{}", gn::provenance::code_version(),
                                      gn::provenance::version_lines()));
    return 0;
  }
  if (name == "--identity") {
    gn::app::write_stdout(fmt::format("{}\n", gn::provenance::analysis_identity()));
    return 0;
  }
  for (const gn::netan::Command& c : gn::netan::kCommands) {
    if (c.name == name) {
      std::string prog = fmt::format("netan {}", name);
      argv[1] = prog.data();  // the subcommand sees "netan NAME" as its argv[0]
      return c.run(argc - 1, argv + 1);
    }
  }
  gn::usage_error("unknown command '{}' (see netan --help)", name);
}

}  // namespace

int main(int argc, char** argv) {
  return gn::app::run_main("netan", [&] { return netan_main(argc, argv); });
}
