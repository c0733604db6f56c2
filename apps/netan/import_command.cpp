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
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/run_choice.hpp"
#include "gn/core/error.hpp"
#include "gn/core/sha256.hpp"
#include "gn/network/packing_import.hpp"
#include "gn/store/database.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "imported_snapshot.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

constexpr const char* kTool = "import";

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
store::Params import_params(const ImportCommandOptions& c,
                            const std::vector<network::TextFile>& files) {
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
  ImportCommandOptions c;
  const po::options_description opts = c.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan import --db FILE --format lammps|extxyz|csv [options] FILES...\n"
          "Stores each packing (each timestep of a multi-frame file) as a snapshot of an\n"
          "import run (see docs/import.md); netan analyze then analyses it like tapsim's.\n"
          "  lammps: dump custom files of the grains (id x y radius ...) and dump local files of\n"
          "          the pair forces, frames matched by timestep\n"
          "  extxyz: extended XYZ files and one contacts CSV (i,j,fn[,ft,cx,cy]) per frame\n"
          "  csv:    pairs of files DISKS.csv CONTACTS.csv, as netan file reads them\n\n",
          vm, "files"))
    return 0;
  c.validate();
  const network::ImportOptions reading = c.reading();

  // Everything is read and checked before the database is opened: bad input changes nothing.
  const std::vector<network::TextFile> files = read_files(c.files);
  const std::vector<network::ImportedFrame> frames =
      c.format == "lammps"   ? network::read_lammps_dumps(files, reading)
      : c.format == "extxyz" ? network::read_extxyz(files, reading)
                             : network::read_csv_pairs(files, reading);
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
  bool created = false;
  if (const auto found = find_import(runs, params)) {
    run_id = found->run_id;
    if (found->status == "finished") {
      fmt::print(stderr, "nothing to do: these files are already run {} in '{}'\n", run_id, c.db);
      return 0;
    }
    db.require_intact();  // before the claim, the first write
    if (!runs.claim(run_id)) {
      fmt::print(stderr, "nothing to do: run {} of these files was finished meanwhile in '{}'\n",
                 run_id, c.db);
      return 0;
    }
    // Read after the claim: the process that owned the run may have stored more before it ended.
    if (const auto last = store.last(run_id)) start = static_cast<std::size_t>(last->meta.seq);
  } else {
    // Another simulator made these packings: no model of ours to identify (the files' SHA-256
    // in the parameters are what identifies them).
    run_id = runs.create(
        kTool, 0, provenance::code_version(), params,
        {std::string(provenance::kExternal), std::string(provenance::build_identity())});
    created = true;
  }
  app::remove_empty_run_on_failure(runs, run_id, created, [&] {
    for (std::size_t k = start; k < snapshots.size(); ++k) {
      snapshots[k].meta.run_id = run_id;
      if (k + 1 == snapshots.size()) {
        store.write_final(snapshots[k]);
      } else {
        store.write(snapshots[k]);
      }
    }
  });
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
