// Option parsing shared by the netan subcommands.
#include "command_options.hpp"

#include <fmt/format.h>

#include <sstream>

#include "gn/app/output.hpp"

namespace gn::netan {

bool parse_options(int argc, char** argv, const boost::program_options::options_description& opts,
                   std::string_view usage, boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  po::store(po::parse_command_line(argc, argv, opts), vm);
  if (vm.count("help")) {
    std::ostringstream help;
    help << usage << opts << '\n';
    app::write_stdout(help.str());
    return false;
  }
  po::notify(vm);
  return true;
}

}  // namespace gn::netan
