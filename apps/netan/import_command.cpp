// netan import: packings from other simulators' files -> snapshots of an import run.
//
// Identity: a run's content_sha256 hashes the format and every file's SHA-256, in order (sorted
// for LAMMPS dumps, whose frames are matched by timestep); with
// the reading options (radius, pair_columns, box) it says which packings the run holds, so
// importing the same contents again adds nothing, whatever the files are called now. A crash
// leaves whole snapshots of a 'running' run; the next import of the same files continues it.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gn/core/error.hpp"
#include "gn/core/sha256.hpp"
#include "gn/core/version.hpp"
#include "gn/network/packing_import.hpp"
#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "imported_snapshot.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

constexpr const char* kTool = "import";

/// The command line of netan import.
struct ImportConfig {
  std::string db = "results.db";
  std::string format;  ///< lammps, extxyz or csv
  std::vector<std::string> files;
  std::optional<double> radius;  ///< --radius
  std::string pair_columns;      ///< --pair-columns, comma-separated
  std::string box;               ///< --box X0:X1:Y0:Y1
  bool periodic = false;         ///< --periodic
  bool quiet = false;

  network::ImportOptions options;  ///< set by validate()

  /// Checks every value and fills `options`; throws gn::UsageError naming the option.
  void validate() {
    if (format != "lammps" && format != "extxyz" && format != "csv")
      usage_error("--format '{}': expected lammps, extxyz or csv", format);
    if (files.empty()) usage_error("no input files given");
    if (radius && !(*radius > 0.0 && std::isfinite(*radius)))
      usage_error("--radius {}: must be a finite number > 0", *radius);
    options.radius = radius;
    std::stringstream cols(pair_columns);
    for (std::string w; std::getline(cols, w, ',');) options.pair_columns.push_back(w);
    if (!pair_columns.empty() && format != "lammps")
      usage_error("--pair-columns is for --format lammps (dump local columns)");
    if (periodic && box.empty()) usage_error("--periodic needs --box X0:X1:Y0:Y1");
    if (!box.empty()) {
      if (format == "lammps") usage_error("--box: LAMMPS dumps state their box");
      std::vector<double> v;
      std::stringstream ss(box);
      for (std::string part; std::getline(ss, part, ':');) {
        char* end = nullptr;
        const double x = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(x))
          usage_error("--box '{}': '{}' is not a finite number", box, part);
        v.push_back(x);
      }
      if (v.size() != 4 || !(v[0] < v[1] && v[2] < v[3]))
        usage_error("--box '{}': expected X0:X1:Y0:Y1 with X0 < X1 and Y0 < Y1", box);
      options.box = network::ImportBox{v[0], v[1], v[2], v[3], periodic};
    }
  }
};

std::vector<network::TextFile> read_files(const std::vector<std::string>& paths) {
  std::vector<network::TextFile> out;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) usage_error("{}: cannot open input file", path);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) runtime_error("{}: read error", path);
    out.push_back({path, std::move(text)});
  }
  return out;
}

/// The run parameters: what identifies the packings (format, contents, options) and the names.
store::Params import_params(const ImportConfig& c, const std::vector<network::TextFile>& files) {
  std::vector<std::string> hashes;
  for (const network::TextFile& f : files) hashes.push_back(sha256_hex(f.text));
  store::Params p;
  p["format"] = c.format;
  p["files"] = fmt::format("{}", fmt::join(c.files, ", "));
  p["file_sha256"] = fmt::format("{}", fmt::join(hashes, ", "));
  // The frames of LAMMPS dumps are matched by timestep, so their order does not matter.
  std::vector<std::string> content = hashes;
  if (c.format == "lammps") std::sort(content.begin(), content.end());
  p["content_sha256"] = sha256_hex(fmt::format("{}\n{}", c.format, fmt::join(content, "\n")));
  p["radius"] = c.radius ? fmt::format("{}", *c.radius) : "from file";
  p["pair_columns"] = c.pair_columns.empty() ? "from file" : c.pair_columns;
  p["box"] =
      c.box.empty() ? "from file" : fmt::format("{}{}", c.box, c.periodic ? " periodic" : "");
  return p;
}

/// The import run holding these packings, if any: same content and options, any file names.
std::optional<store::RunRecord> find_import(store::RunStore& runs, const store::Params& params) {
  auto identity = [](store::Params p) {
    p.erase("files");
    p.erase("file_sha256");  // in the order given; content_sha256 holds the contents
    return p;
  };
  for (const store::RunRecord& r :
       runs.find_by_param(kTool, "content_sha256", params.at("content_sha256"))) {
    if (identity(runs.params(r.run_id)) == identity(params)) return r;
  }
  return std::nullopt;
}

}  // namespace

int import_command(int argc, char** argv) {
  ImportConfig c;
  po::options_description opts("netan import options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&c.db)->default_value(c.db), "results database (created if missing)")(
      "format", po::value(&c.format)->required(), "lammps, extxyz or csv")(
      "radius", po::value<double>(), "radius of every grain, for files without radii")(
      "pair-columns", po::value(&c.pair_columns),
      "lammps: meaning of each dump local column: id1,id2,fx,fy,fn,ft,cx,cy or - (skip); fx/fy "
      "columns are summed (e.g. id1,id2,fx,fy,-,fx,fy,- for patom1 patom2 and pair/local "
      "fx fy fz p1 p2 p3 of a gran pair style)")(
      "box", po::value(&c.box),
      "csv, extxyz without Lattice: the box X0:X1:Y0:Y1 (walls at "
      "X0, X1, floor at Y0; default: the grains' bounding box)")(
      "periodic", "with --box: the box is periodic in x and y")("quiet,q", "no summary line")(
      "files", po::value(&c.files)->multitoken(), "input files");
  po::positional_options_description positional;
  positional.add("files", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(argc, argv).options(opts).positional(positional).run(), vm);
  if (vm.count("help")) {
    fmt::print(
        "Usage: netan import --db FILE --format lammps|extxyz|csv [options] FILES...\n"
        "Stores each packing (each timestep of a multi-frame file) as a snapshot of an import run\n"
        "(see docs/import.md); netan analyze then analyses it like tapsim's.\n"
        "  lammps: dump custom files of the grains (id x y radius ...) and dump local files of\n"
        "          the pair forces, frames matched by timestep\n"
        "  extxyz: extended XYZ files and one contacts CSV (i,j,fn[,ft,cx,cy]) per frame\n"
        "  csv:    pairs of files DISKS.csv CONTACTS.csv, as netan file reads them\n\n");
    std::cout << opts << '\n';
    return 0;
  }
  po::notify(vm);
  if (vm.count("radius")) c.radius = vm["radius"].as<double>();
  c.periodic = vm.count("periodic") > 0;
  c.quiet = vm.count("quiet") > 0;
  c.validate();

  // Everything is read and checked before the database is opened: bad input changes nothing.
  const std::vector<network::TextFile> files = read_files(c.files);
  const std::vector<network::ImportedFrame> frames =
      c.format == "lammps"   ? network::read_lammps_dumps(files, c.options)
      : c.format == "extxyz" ? network::read_extxyz(files, c.options)
                             : network::read_csv_pairs(files, c.options);
  const store::Params params = import_params(c, files);
  std::vector<store::Snapshot> snapshots;
  for (std::size_t k = 0; k < frames.size(); ++k)
    // seq counts from 1, as compress numbers its requested states (seq 0 means a deposit).
    snapshots.push_back(snapshot_from_frame(frames[k], 0, static_cast<std::int64_t>(k) + 1));

  store::Database db(c.db, store::OpenMode::ReadWrite);
  store::RunStore runs(db);
  store::SnapshotStore store(db);
  std::int64_t run_id = 0;
  std::size_t start = 0;
  if (const auto found = find_import(runs, params)) {
    run_id = found->run_id;
    if (found->status == "finished") {
      fmt::print(stderr, "nothing to do: these files are already run {} in '{}'\n", run_id, c.db);
      return 0;
    }
    runs.claim(run_id);
    if (const auto last = store.last(run_id)) start = static_cast<std::size_t>(last->meta.seq);
  } else {
    run_id = runs.create(kTool, 0, std::string(code_version()), params);
  }
  for (std::size_t k = start; k < snapshots.size(); ++k) {
    snapshots[k].meta.run_id = run_id;
    if (k + 1 == snapshots.size()) {
      store.write_final(snapshots[k]);
    } else {
      store.write(snapshots[k]);
    }
  }
  if (!c.quiet) {
    std::size_t dropped = 0, clipped = 0, merged = 0;
    for (const network::ImportedFrame& f : frames) {
      dropped += f.dropped_pairs;
      clipped += f.clipped_fn;
      merged += f.merged_duplicates;
    }
    fmt::print(stderr,
               "imported {} snapshots into run {} of '{}' ({} pair rows without overlap dropped, "
               "{} contacts with F_n < 0 stored as 0, {} duplicate rows merged)\n",
               snapshots.size() - start, run_id, c.db, dropped, clipped, merged);
  }
  return 0;
}

}  // namespace gn::netan
