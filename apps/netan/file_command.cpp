// netan file: one packing from CSV (any simulator) -> the network analysis as JSON on stdout.
#include <fmt/format.h>

#include <boost/program_options.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/network/csv_packing.hpp"
#include "gn/network/force_networks.hpp"
#include "gn/network/json_report.hpp"
#include "gn/network/snapshot_analysis.hpp"

namespace po = boost::program_options;

namespace gn::netan {

int file_command(int argc, char** argv) {
  FileOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(argc, argv, opts,
                     "Usage: netan file --disks D.csv --contacts C.csv [--periodic LX LY] "
                     "[--fstar SPEC]\n"
                     "Analyses one packing and prints one JSON object on stdout (see\n"
                     "docs/network.md). One of the two files may be '-', standard input.\n\n",
                     vm))
    return 0;
  o.validate();
  std::optional<Vec2> box;
  if (const auto sides = o.periodic_box()) box = Vec2(sides->first, sides->second);
  network::AnalysisConfig config;
  config.fstars = network::parse_fstar_spec(o.fstar);
  app::Input disks_in(o.disks), contacts_in(o.contacts);
  const network::CsvPacking packing = network::read_packing_csv(
      disks_in.stream(), disks_in.name(), contacts_in.stream(), contacts_in.name(), box);
  network::SnapshotAnalysis analysis(packing.packing, config);
  analysis.run();
  app::write_stdout(network::to_json(analysis.report()));
  return 0;
}

}  // namespace gn::netan
