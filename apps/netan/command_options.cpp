// netan's option structs: their command lines and their checks.
#include "command_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <thread>

#include "gn/app/command_line.hpp"
#include "gn/app/validate.hpp"
#include "gn/core/error.hpp"
#include "gn/network/force_networks.hpp"
#include "stored_packing.hpp"

namespace gn::netan {

namespace po = boost::program_options;
using app::strict_default;
using app::strict_value;

namespace {

constexpr std::int64_t kMaxId = std::numeric_limits<std::int64_t>::max();

/// --db: a text option with its default shown.
auto db_value(std::string& db) { return po::value(&db)->default_value(db); }

}  // namespace

bool parse_options(int argc, char** argv, const po::options_description& opts,
                   std::string_view usage, po::variables_map& vm) {
  app::store_argv(argc, argv, opts, vm);
  if (vm.count("help")) {
    fmt::print("{}", usage);
    std::cout << opts << '\n';
    return false;
  }
  po::notify(vm);
  return true;
}

AnalyzeOptions::AnalyzeOptions()
    : jobs(static_cast<std::int64_t>(std::max(1u, std::thread::hardware_concurrency()))) {}

po::options_description AnalyzeOptions::options() {
  po::options_description opts("netan analyze options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db),
                                                          "results database (must exist)")(
      "run", strict_value("run", run), "analyse only this run (default: every run)")(
      "fstar", po::value(&fstar)->default_value(fstar),
      "force thresholds f* (relative to <F_n>): START:STOP:STEP or a list a,b,c")(
      "bin-width", strict_default("bin-width", bin_width),
      "P(f_n) histogram bin width, in units of <F_n>")(
      "contact-region", po::value(&contact_region)->default_value(contact_region),
      "region of the contact-network metrics: whole, phi-slab, force-slab or Y0:Y1")(
      "force-region", po::value(&force_region)->default_value(force_region),
      "region of the force metrics (force networks, P(f_n), Sigma): as --contact-region; "
      "force-slab is 10 d high centred 10 d above the floor")(
      "jobs,j", strict_default("jobs", jobs), "analysis threads")(
      "quiet,q", po::bool_switch(&quiet), "no progress lines");
  return opts;
}

void AnalyzeOptions::validate() const {
  if (db.empty()) usage_error("--db must name a file");
  if (run) app::require_within("--run", *run, 1, kMaxId);
  (void)network::parse_fstar_spec(fstar);
  app::require_within("--bin-width", bin_width, kMinBinWidth, kMaxBinWidth);
  (void)RegionSpec::parse(contact_region, "--contact-region");
  (void)RegionSpec::parse(force_region, "--force-region");
  app::require_within("--jobs", jobs, 1, kMaxJobs);
}

po::options_description SummaryOptions::options() {
  po::options_description opts("netan summary options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db), "results database")(
      "analysis", strict_value("analysis", analysis), "analysis id (default: the most recent)")(
      "csv", po::bool_switch(&csv), "CSV with a header instead of a table");
  return opts;
}

void SummaryOptions::validate() const {
  if (analysis) app::require_within("--analysis", *analysis, 1, kMaxId);
}

po::options_description ExportOptions::options() {
  po::options_description opts("netan export options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db), "results database")(
      "snapshot", strict_value("snapshot", snapshot)->required(), "snapshot id")(
      "format", po::value(&format)->required(), "csv, extxyz or lammps")(
      "output,o", po::value(&prefix), "output file prefix (default: snapshot_ID)");
  return opts;
}

void ExportOptions::validate() const {
  app::require_within("--snapshot", snapshot, 1, kMaxId);
  if (format != "csv" && format != "extxyz" && format != "lammps")
    usage_error("--format {}: expected csv, extxyz or lammps", gn::quoted(format));
}

po::options_description RenderOptions::options() {
  po::options_description opts("netan render options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db), "results database")(
      "snapshot", strict_value("snapshot", snapshot)->required(), "snapshot id")(
      "fstar", strict_value("fstar", fstar), "also draw the force network F_n > f* <F_n>")(
      "output,o", po::value(&output), "SVG file (default: snapshot_ID.svg)");
  return opts;
}

void RenderOptions::validate() const {
  app::require_within("--snapshot", snapshot, 1, kMaxId);
  if (fstar) app::require_within("--fstar", *fstar, 0.0, kMaxFstar);
}

po::options_description FileOptions::options() {
  po::options_description opts("netan file options");
  opts.add_options()("help,h", "show this help and exit")("disks", po::value(&disks)->required(),
                                                          "disks CSV: header with id,x,y,r")(
      "contacts", po::value(&contacts)->required(),
      "contacts CSV: header with i,j,fn[,ft]; j < 0 is a wall contact (not an edge)")(
      "periodic", po::value(&periodic)->multitoken(),
      "LX LY: periodic box sides (minimum-image edges, faces on the torus)")(
      "fstar", po::value(&fstar)->default_value(fstar),
      "force thresholds f*: START:STOP:STEP or a list a,b,c");
  return opts;
}

std::optional<std::pair<double, double>> FileOptions::periodic_box() const {
  if (periodic.empty()) return std::nullopt;
  if (periodic.size() != 2)
    usage_error("--periodic takes two values LX LY, got {}", periodic.size());
  double side[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const std::string why = app::parse_text(periodic[k], side[k]);
    if (!why.empty()) usage_error("--periodic {} is {}", gn::quoted(periodic[k]), why);
    app::require_within("--periodic", side[k], 0.0, app::kMaxLength);
    if (!(side[k] > 0.0)) usage_error("--periodic {}: box sides must be > 0", side[k]);
  }
  return std::pair{side[0], side[1]};
}

void FileOptions::validate() const {
  (void)periodic_box();
  (void)network::parse_fstar_spec(fstar);
}

}  // namespace gn::netan
