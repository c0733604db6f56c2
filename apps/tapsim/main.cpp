// tapsim: tapped 2D granular bed; one equilibrium snapshot per tap into the results database.
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>

#include "gn/app/main_wrapper.hpp"
#include "gn/core/error.hpp"
#include "gn/core/version.hpp"
#include "tapsim_config.hpp"
#include "tapsim_run.hpp"

namespace po = boost::program_options;

namespace {

int tapsim_main(int argc, char** argv) {
  gn::tapsim::Config config;
  std::string config_file;
  std::int64_t resume = 0;
  po::options_description general("tapsim options");
  general.add_options()("help,h", "show this help and exit")(
      "version", "show the version and exit")("db", po::value(&config.db)->default_value(config.db),
                                              "results database (SQLite)")(
      "config", po::value(&config_file), "read options from FILE (name = value lines)")(
      "resume", po::value(&resume), "resume the unfinished run RUN_ID with its stored parameters")(
      "progress-every", po::value(&config.progress_every)->default_value(config.progress_every),
      "seconds between progress lines on stderr")("quiet,q", po::bool_switch(&config.quiet),
                                                  "no progress lines");
  po::options_description model("run parameters (defaults from the paper)");
  gn::tapsim::visit_run_params(config, [&](const char* name, auto& value, const char* help) {
    model.add_options()(name, po::value(&value)->default_value(value), help);
  });
  po::options_description all;
  all.add(general).add(model);

  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, all), vm);
  if (vm.count("help")) {
    fmt::print(
        "Usage: tapsim [--db FILE] --gamma G --taps T [options]\n"
        "Simulates a 2D bed of disks tapped with half-sine pulses and stores every\n"
        "equilibrium packing (seq 0: the deposit, seq k: after tap k). Running the same\n"
        "command again resumes an unfinished run; a finished run is not redone.\n\n");
    std::cout << all << '\n';
    return 0;
  }
  if (vm.count("version")) {
    fmt::print("tapsim {}\n", gn::code_version());
    return 0;
  }
  if (vm.count("config")) {
    config_file = vm["config"].as<std::string>();
    std::ifstream in(config_file);
    if (!in) gn::usage_error("cannot read config file '{}'", config_file);
    po::store(po::parse_config_file(in, all), vm);
  }
  po::notify(vm);
  if (vm.count("resume")) config.resume = resume;
  return gn::tapsim::run(config);
}

}  // namespace

int main(int argc, char** argv) {
  return gn::app::run_main("tapsim", [&] { return tapsim_main(argc, argv); });
}
