// netan's option structs: their command lines and their checks.
#include "command_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <sstream>
#include <thread>

#include "gn/app/command_line.hpp"
#include "gn/app/output.hpp"
#include "gn/app/validate.hpp"
#include "gn/core/error.hpp"
#include "gn/network/force_networks.hpp"
#include "gn/store/run_store.hpp"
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
                   std::string_view usage, po::variables_map& vm, const char* positional) {
  app::store_argv(argc, argv, opts, vm, positional);
  if (vm.count("help")) {
    std::ostringstream help;
    help << usage << opts << '\n';
    app::write_stdout(help.str());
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
      "csv", po::bool_switch(&csv), "CSV with a header instead of a table")(
      "json", po::bool_switch(&json),
      "a JSON array of one object per state (the CSV's columns as keys) instead of a table")(
      "sweep", strict_value("sweep", sweep), "only the states of this sweep (netan label)")(
      "role", strict_value("role", role),
      "only the states of this role: measurement, reference...");
  return opts;
}

void SummaryOptions::validate() const {
  if (analysis) app::require_within("--analysis", *analysis, 1, kMaxId);
  if (csv && json) usage_error("--csv and --json exclude each other");
  if (role) store::require_role("--role", *role);
}

po::options_description StatisticsOptions::options() {
  po::options_description opts("netan statistics options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db), "results database");
  return opts;
}

po::options_description ExportOptions::options() {
  po::options_description opts("netan export options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db), "results database")(
      "snapshot", strict_value("snapshot", snapshot)->required(), "snapshot id")(
      "format", po::value(&format)->required(), "csv, extxyz or lammps")(
      "output,o", po::value(&prefix),
      "output file prefix (default: snapshot_ID); '-': standard output")(
      "table", po::value(&table), "disks or contacts: write only that file of the format")(
      "quiet,q", po::bool_switch(&quiet), "no 'wrote FILE' messages on stderr");
  return opts;
}

void ExportOptions::validate() const {
  app::require_within("--snapshot", snapshot, 1, kMaxId);
  if (format != "csv" && format != "extxyz" && format != "lammps")
    usage_error("--format {}: expected csv, extxyz or lammps", gn::quoted(format));
  if (!table.empty() && table != "disks" && table != "contacts")
    usage_error("--table {}: expected disks or contacts", gn::quoted(table));
  // Every format is two files (disks and contacts).
  if (app::is_std_stream(prefix) && table.empty())
    usage_error(
        "-o -: --format {} is two files (disks and contacts); standard output holds one, "
        "so choose it with --table disks or --table contacts",
        format);
}

po::options_description RenderOptions::options() {
  po::options_description opts("netan render options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db), "results database")(
      "snapshot", strict_value("snapshot", snapshot)->required(), "snapshot id")(
      "fstar", strict_value("fstar", fstar), "also draw the force network F_n > f* <F_n>")(
      "output,o", po::value(&output), "SVG file (default: snapshot_ID.svg); '-': standard output")(
      "quiet,q", po::bool_switch(&quiet), "no 'wrote FILE' message on stderr");
  return opts;
}

void RenderOptions::validate() const {
  app::require_within("--snapshot", snapshot, 1, kMaxId);
  if (fstar) app::require_within("--fstar", *fstar, 0.0, kMaxFstar);
}

po::options_description FileOptions::options() {
  po::options_description opts("netan file options");
  opts.add_options()("help,h", "show this help and exit")(
      "disks", po::value(&disks)->required(),
      "disks CSV: header with id,x,y,r ('-': standard input)")(
      "contacts", po::value(&contacts)->required(),
      "contacts CSV: header with i,j,fn[,ft]; j < 0 is a wall contact (not an edge) ('-': "
      "standard input)")("periodic", app::strict_list("periodic", periodic),
                         "LX LY: periodic box sides (minimum-image edges, faces on the torus)")(
      "fstar", po::value(&fstar)->default_value(fstar),
      "force thresholds f*: START:STOP:STEP or a list a,b,c");
  return opts;
}

std::optional<std::pair<double, double>> FileOptions::periodic_box() const {
  if (periodic.empty()) return std::nullopt;
  if (periodic.size() != 2)
    usage_error("--periodic takes two values LX LY, got {}", periodic.size());
  for (const double side : periodic) app::require_positive("--periodic", side, app::kMaxLength);
  return std::pair{periodic[0], periodic[1]};
}

void FileOptions::validate() const {
  if (app::is_std_stream(disks) && app::is_std_stream(contacts))
    usage_error("--disks - and --contacts -: standard input can hold only one of the two files");
  (void)periodic_box();
  (void)network::parse_fstar_spec(fstar);
}

po::options_description RunRecordOptions::options(const char* caption, const char* discard_help,
                                                  bool discard_required, const char* run_help) {
  po::options_description opts(caption);
  auto* discard_value = strict_value("discard", discard);
  if (discard_required) discard_value->required();
  opts.add_options()("help,h", "show this help and exit")(
      "db", db_value(db), "results database (must exist)")("discard", discard_value, discard_help)(
      "run", app::strict_list("run", runs), run_help);
  return opts;
}

void RunRecordOptions::validate() const {
  for (const std::int64_t id : runs) app::require_within("--run", id, 1, kMaxId);
  if (discard) app::require_within("--discard", *discard, 0, kMaxId);
}

po::options_description TransientOptions::options() {
  return record.options("netan transient options",
                        "the first K taps of each run are its transient (the paper: 500)", true,
                        "tapsim run ids (default: every tapsim run)");
}

void TransientOptions::validate() const { record.validate(); }

po::options_description LabelOptions::options() {
  po::options_description opts = record.options(
      "netan label options",
      "tapsim runs only: their first K taps are the transient (unset: kept, else 500)", false,
      "run ids (anneal: in the order of the chain)");
  opts.add_options()("sweep", po::value(&sweep)->required(),
                     "the sweep the runs belong to (e.g. the preset)")(
      "role", po::value(&role)->required(), "anneal, measurement or reference")(
      "stage", strict_value("stage", stage),
      "anneal: the first run's stage (1: the first of the chain); the next runs follow it")(
      "replace", po::bool_switch(&replace),
      "the runs of this sweep and role that are not listed lose their label");
  return opts;
}

void LabelOptions::validate() const {
  record.validate();
  if (sweep.empty()) usage_error("--sweep must name the sweep");
  store::require_role("--role", role);
  // sweep_runs: an anneal run has a stage, no other run has one.
  if (role == "anneal" && !stage && !record.runs.empty())
    usage_error("--role anneal needs --stage (1: the chain's first)");
  if (role != "anneal" && stage) usage_error("--stage is for --role anneal only");
  if (stage) {
    const auto n = static_cast<std::int64_t>(record.runs.size());
    app::require_within("--stage", *stage, 1, kMaxId - n, "the last run's stage is STAGE + n - 1");
  }
  if (record.runs.empty() && !replace) usage_error("--run: give the runs to label");
}

po::options_description ImportCommandOptions::options() {
  po::options_description opts("netan import options");
  opts.add_options()("help,h", "show this help and exit")("db", db_value(db),
                                                          "results database (created if missing)")(
      "format", po::value(&format)->required(), "lammps, extxyz or csv")(
      "radius", strict_value("radius", radius), "radius of every grain, for files without radii")(
      "pair-columns", po::value(&pair_columns),
      "lammps: meaning of each dump local column: id1,id2,fx,fy,fn,ft,cx,cy or - (skip); fx/fy "
      "columns are summed (e.g. id1,id2,fx,fy,-,fx,fy,- for patom1 patom2 and pair/local "
      "fx fy fz p1 p2 p3 of a gran pair style)")(
      "box", po::value(&box),
      "csv, extxyz without Lattice: the box X0:X1:Y0:Y1 (walls at "
      "X0, X1, floor at Y0; default: the grains' bounding box)")(
      "periodic", po::bool_switch(&periodic), "with --box: the box is periodic in x and y")(
      "quiet,q", po::bool_switch(&quiet), "no summary line")(
      "files", po::value(&files)->multitoken(),
      "the input files (also the words after the options)");
  return opts;
}

network::ImportOptions ImportCommandOptions::reading() const {
  if (format != "lammps" && format != "extxyz" && format != "csv")
    usage_error("--format {}: expected lammps, extxyz or csv", gn::quoted(format));
  if (files.empty()) usage_error("no input files given");
  network::ImportOptions out;
  if (radius) app::require_positive("--radius", *radius, app::kMaxLength);
  out.radius = radius;
  if (!pair_columns.empty() && format != "lammps")
    usage_error("--pair-columns is for --format lammps (dump local columns)");
  std::string_view cols = pair_columns;
  while (!cols.empty()) {
    const auto comma = cols.find(',');
    out.pair_columns.emplace_back(cols.substr(0, comma));
    cols = comma == std::string_view::npos ? std::string_view() : cols.substr(comma + 1);
  }
  if (periodic && box.empty()) usage_error("--periodic needs --box X0:X1:Y0:Y1");
  if (!box.empty()) {
    if (format == "lammps") usage_error("--box: LAMMPS dumps state their box");
    std::vector<double> v;
    std::string_view rest = box;
    for (;;) {
      const auto colon = rest.find(':');
      const std::string_view part = rest.substr(0, colon);
      double x = 0.0;
      const std::string why = app::parse_text(part, x);
      if (!why.empty()) usage_error("--box {}: {} is {}", gn::quoted(box), gn::quoted(part), why);
      app::require_within("--box", x, -app::kMaxLength, app::kMaxLength);
      v.push_back(x);
      if (colon == std::string_view::npos) break;
      rest = rest.substr(colon + 1);
    }
    if (v.size() != 4 || !(v[0] < v[1] && v[2] < v[3]))
      usage_error("--box {}: expected X0:X1:Y0:Y1 with X0 < X1 and Y0 < Y1", gn::quoted(box));
    out.box = network::ImportBox{v[0], v[1], v[2], v[3], periodic};
  }
  return out;
}

void ImportCommandOptions::validate() const { (void)reading(); }

po::options_description MergeOptions::options() {
  po::options_description opts("netan merge options");
  opts.add_options()("help,h", "show this help and exit")(
      "into", po::value(&into)->required(), "target results database (created if missing)")(
      "journal", po::value(&journal)->default_value(journal),
      "journal of a new target: wal (a local disk) or rollback (a shared cluster folder, one "
      "writer); an existing target keeps its own")(
      "shard", po::value(&shards)->multitoken(),
      "a shard database (also the words after the options)")("quiet,q", po::bool_switch(&quiet),
                                                             "no progress lines");
  return opts;
}

void MergeOptions::validate() const {
  if (into.empty()) usage_error("--into must name the target database");
  if (journal != "wal" && journal != "rollback")
    usage_error("--journal {}: want wal or rollback", gn::quoted(journal));
}

}  // namespace gn::netan
