// Option parsing shared by the netan subcommands.
#include "command_options.hpp"

#include <fmt/format.h>

#include <iostream>

namespace gn::netan {

bool parse_options(int argc, char** argv, const boost::program_options::options_description& opts,
                   std::string_view usage, boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  if (vm.count("help")) {
    fmt::print("{}", usage);
    std::cout << opts << '\n';
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace gn::netan
