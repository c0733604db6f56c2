// compress: isotropically compressed periodic packings through jamming, into the results
// database (one snapshot per requested packing fraction, and the jamming point phi_J).
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <fstream>
#include <iostream>

#include "compress_config.hpp"
#include "compress_run.hpp"
#include "gn/app/main_wrapper.hpp"
#include "gn/core/error.hpp"
#include "gn/core/version.hpp"

namespace po = boost::program_options;

namespace {

int compress_main(int argc, char** argv) {
  gn::compress::Config config;
  std::string config_file;
  std::int64_t resume = 0;
  bool monodisperse = false;
  po::options_description general("compress options");
  general.add_options()("help,h", "show this help and exit")(
      "version", "show the version and exit")("db", po::value(&config.db)->default_value(config.db),
                                              "results database (SQLite)")(
      "config", po::value(&config_file), "read options from FILE (name = value lines)")(
      "resume", po::value(&resume), "resume the unfinished run RUN_ID with its stored parameters")(
      "monodisperse", po::bool_switch(&monodisperse), "equal grains (the same as --ratio 1)")(
      "progress-every", po::value(&config.progress_every)->default_value(config.progress_every),
      "seconds between progress lines on stderr")("quiet,q", po::bool_switch(&config.quiet),
                                                  "no progress lines");
  po::options_description model("run parameters");
  gn::compress::visit_run_params(config, [&](const char* name, auto& value, const char* help) {
    model.add_options()(name, po::value(&value)->default_value(value), help);
  });
  po::options_description all;
  all.add(general).add(model);

  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, all), vm);
  if (vm.count("help")) {
    fmt::print(
        "Usage: compress [--db FILE] [--n N] [--phi P1,P2,...] [--mode relaxed|continuous]\n"
        "                [options]\n"
        "Compresses a dilute random packing of disks (50:50 bidisperse, no gravity) in a\n"
        "periodic square box by slowly shrinking the box, stores a snapshot at each requested\n"
        "packing fraction (seq 1, 2, ... in ascending phi) and finds the jamming point phi_J.\n"
        "Running the same command again resumes an unfinished run; a finished run is not\n"
        "redone. docs/compress.md describes the protocol.\n\n");
    std::cout << all << '\n';
    return 0;
  }
  if (vm.count("version")) {
    fmt::print("compress {}\n", gn::code_version());
    return 0;
  }
  if (vm.count("config")) {
    config_file = vm["config"].as<std::string>();
    std::ifstream in(config_file);
    if (!in) gn::usage_error("cannot read config file '{}'", config_file);
    po::store(po::parse_config_file(in, all), vm);
  }
  po::notify(vm);
  if (monodisperse) {
    if (!vm["ratio"].defaulted() && config.ratio != 1.0)
      gn::usage_error("--monodisperse contradicts --ratio {}", config.ratio);
    config.ratio = 1.0;
  }
  if (vm.count("resume")) config.resume = resume;
  return gn::compress::run(config);
}

}  // namespace

int main(int argc, char** argv) {
  return gn::app::run_main("compress", [&] { return compress_main(argc, argv); });
}
