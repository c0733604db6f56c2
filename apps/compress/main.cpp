// compress: isotropically compressed periodic packings through jamming, into the results
// database (one snapshot per requested packing fraction, and the jamming point phi_J).
#include <boost/program_options.hpp>

#include "compress_config.hpp"
#include "compress_run.hpp"
#include "gn/app/command_line.hpp"
#include "gn/app/main_wrapper.hpp"
#include "gn/core/error.hpp"

namespace po = boost::program_options;

namespace {

constexpr gn::app::ToolText kText{
    "compress",
    "Usage: compress [--db FILE] [--n N] [--phi P1,P2,...] [--mode relaxed|continuous]\n"
    "                [options]\n"
    "Compresses a dilute random packing of disks (50:50 bidisperse, no gravity) in a\n"
    "periodic square box by slowly shrinking the box, stores a snapshot at each requested\n"
    "packing fraction (seq 1, 2, ... in ascending phi) and finds the jamming point phi_J.\n"
    "Running the same command again resumes an unfinished run; a finished run is not\n"
    "redone. docs/compress.md describes the protocol.\n"
    "Output: once the run is finished (created, resumed or found finished), its id alone on\n"
    "stdout (one line), or with --json one JSON object; messages and progress on stderr\n"
    "(-q: only warnings and errors). Exit: 0 done, 1 runtime failure, 2 bad usage or input.\n"};

int compress_main(int argc, char** argv) {
  gn::compress::Config config;
  bool monodisperse = false;
  po::options_description extra;
  extra.add_options()("monodisperse", po::bool_switch(&monodisperse),
                      "equal grains (the same as --ratio 1)")(
      "json", po::bool_switch(&config.json),
      "print what the run found as JSON instead of its id: {\"run_id\", \"phi_j\" (null if not "
      "found), \"snapshots\": [{\"snapshot_id\", \"seq\", \"phi\", \"pressure\", \"z\", "
      "\"n_rattlers\"}]}");
  const auto params = gn::app::run_param_options("run parameters", config, [](auto& c, auto&& add) {
    gn::compress::visit_run_params(c, add);
  });
  po::variables_map vm;
  if (!gn::app::parse_command_line(argc, argv, kText,
                                   {config.db, config.progress_every, config.quiet, config.resume},
                                   extra, params, vm))
    return 0;
  if (monodisperse) {
    if (!vm["ratio"].defaulted() && config.ratio != 1.0)
      gn::usage_error("--monodisperse contradicts --ratio {}", config.ratio);
    config.ratio = 1.0;
  }
  return gn::compress::run(config);
}

}  // namespace

int main(int argc, char** argv) {
  return gn::app::run_main("compress", [&] { return compress_main(argc, argv); });
}
