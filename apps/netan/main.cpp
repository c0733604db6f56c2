// netan: contact- and force-network analysis of packings. Dispatches to the subcommands.
#include <fmt/format.h>

#include <string>
#include <string_view>

#include "commands.hpp"
#include "gn/app/main_wrapper.hpp"
#include "gn/core/error.hpp"
#include "gn/core/version.hpp"

namespace {

void print_usage() {
  fmt::print(
      "Usage: netan COMMAND [options]   (netan COMMAND --help for its options)\n\n"
      "Commands:\n");
  for (const gn::netan::Command& c : gn::netan::kCommands) {
    fmt::print("  {:<10} {}\n", c.name, c.summary);
  }
}

int netan_main(int argc, char** argv) {
  if (argc < 2) {
    print_usage();
    gn::usage_error("missing command");
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage();
    return 0;
  }
  if (name == "--version") {
    fmt::print("netan {}\n", gn::code_version());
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
