// Option parsing shared by the netan subcommands.
#pragma once

#include <boost/program_options.hpp>
#include <string_view>

namespace gn::netan {

/// Parses argv into vm. With --help prints `usage` (a few lines ending in a blank line) and the
/// options on stdout and returns false (the command then exits 0); else checks required options
/// (Boost errors, exit 2) and returns true.
bool parse_options(int argc, char** argv, const boost::program_options::options_description& opts,
                   std::string_view usage, boost::program_options::variables_map& vm);

}  // namespace gn::netan
