// netan's subcommands: each parses its own options and returns an exit code.
#pragma once

#include <span>
#include <string_view>

namespace gn::netan {

/// A subcommand: `netan NAME ARGS...`. `run` receives the arguments after NAME (argv[0] is
/// "netan NAME", for messages) and throws gn::UsageError or Boost.Program_options errors on bad
/// usage; main maps exceptions to exit codes.
struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(int argc, char** argv);
};

/// `netan file`: analyse one packing given as CSV files, print JSON (file_command.cpp).
int file_command(int argc, char** argv);

/// Every subcommand, in the order `netan --help` lists them. To add one, declare its function
/// above and append it here.
inline constexpr Command kCommands[] = {
    {"file", "analyse one packing from CSV files (disks, contacts) and print JSON", file_command},
};

}  // namespace gn::netan
