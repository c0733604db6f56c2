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
  std::string disks;
  std::string contacts;
  std::vector<double> periodic;
  std::string fstar = "0:3:0.1";
  po::options_description opts("netan file options");
  opts.add_options()("help,h", "show this help and exit")(
      "disks", po::value(&disks)->required(),
      "disks CSV: header with id,x,y,r ('-': standard input)")(
      "contacts", po::value(&contacts)->required(),
      "contacts CSV: header with i,j,fn[,ft]; j < 0 is a wall contact (not an edge) ('-': "
      "standard input)")("periodic", po::value(&periodic)->multitoken(),
                         "LX LY: periodic box sides (minimum-image edges, faces on the torus)")(
      "fstar", po::value(&fstar)->default_value(fstar),
      "force thresholds f*: START:STOP:STEP or a list a,b,c");
  po::variables_map vm;
  if (!parse_options(argc, argv, opts,
                     "Usage: netan file --disks D.csv --contacts C.csv [--periodic LX LY] "
                     "[--fstar SPEC]\n"
                     "Analyses one packing and prints one JSON object on stdout (see\n"
                     "docs/network.md). One of the two files may be '-', standard input.\n\n",
                     vm))
    return 0;

  std::optional<Vec2> box;
  if (vm.count("periodic")) {
    if (periodic.size() != 2) {
      usage_error("--periodic takes two values LX LY, got {}", periodic.size());
    }
    if (!(periodic[0] > 0.0 && periodic[1] > 0.0)) {
      usage_error("--periodic {} {}: box sides must be > 0", periodic[0], periodic[1]);
    }
    box = Vec2(periodic[0], periodic[1]);
  }
  network::AnalysisConfig config;
  config.fstars = network::parse_fstar_spec(fstar);
  if (app::is_std_stream(disks) && app::is_std_stream(contacts))
    usage_error("--disks - and --contacts -: standard input can hold only one of the two files");
  app::Input disks_in(disks), contacts_in(contacts);
  const network::CsvPacking packing = network::read_packing_csv(
      disks_in.stream(), disks_in.name(), contacts_in.stream(), contacts_in.name(), box);
  network::SnapshotAnalysis analysis(packing.packing, config);
  analysis.run();
  app::write_stdout(network::to_json(analysis.report()));
  return 0;
}

}  // namespace gn::netan
