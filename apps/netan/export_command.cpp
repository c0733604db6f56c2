// netan export: one stored snapshot for other tools.
//   csv     PREFIX_disks.csv (id,x,y,r) and PREFIX_contacts.csv (i,j,fn,ft,cx,cy), what netan
//           file and netan import read
//   extxyz  PREFIX.extxyz, extended XYZ (ASE, OVITO), and PREFIX_contacts.csv
//   lammps  PREFIX_grains.dump (dump custom) and PREFIX_contacts.dump (dump local), for OVITO
// Doubles are written in the shortest form that reads back to the same value.
#include <fmt/format.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/output.hpp"
#include "gn/core/error.hpp"
#include "gn/store/database.hpp"
#include "gn/store/snapshot_store.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

/// Height of the exported box: the periodic box, else the column (top of the highest grain).
double box_height(const store::Snapshot& s) {
  if (s.meta.box_height) return *s.meta.box_height;
  double top = 0.0;
  for (const store::ParticleRow& p : s.particles) top = std::max(top, p.y + p.r);
  return std::max(top, s.meta.column_height.value_or(0.0));
}

void write_csv_disks(const store::Snapshot& s, app::Output& out) {
  out.print("id,x,y,r\n");
  for (const store::ParticleRow& p : s.particles) out.print("{},{},{},{}\n", p.id, p.x, p.y, p.r);
}

/// Every contact with its contact point (netan import needs the points of wall contacts for
/// Sigma).
void write_csv_contacts(const store::Snapshot& s, app::Output& out) {
  out.print("i,j,fn,ft,cx,cy\n");
  for (const store::ContactRow& c : s.contacts)
    out.print("{},{},{},{},{},{}\n", c.i, c.j, c.fn, c.ft, c.cx, c.cy);
}

void write_extxyz(const store::Snapshot& s, app::Output& out) {
  // Positions have 3 components (z = 0) because ASE requires it; the lattice's third vector
  // is one grain diameter.
  const bool periodic = s.meta.box_height.has_value();
  out.print("{}\n", s.particles.size());
  out.print(
      "Lattice=\"{} 0 0 0 {} 0 0 0 1\" Origin=\"0 0 -0.5\" "
      "Properties=id:I:1:pos:R:3:radius:R:1:velo:R:3:force:R:3:omega:R:1 pbc=\"{} F\" "
      "snapshot_id={} run_id={} seq={} gamma={} phi={} time={}\n",
      s.meta.box_width, box_height(s), periodic ? "T T" : "F F", s.meta.snapshot_id, s.meta.run_id,
      s.meta.seq, s.meta.gamma, s.meta.phi, s.meta.sim_time);
  for (const store::ParticleRow& p : s.particles) {
    out.print("{} {} {} 0 {} {} {} 0 {} {} 0 {}\n", p.id, p.x, p.y, p.r, p.vx, p.vy, p.fx, p.fy,
              p.omega);
  }
}

std::string lammps_bounds(const store::Snapshot& s) {
  return fmt::format("ITEM: BOX BOUNDS {}\n0 {}\n0 {}\n-0.5 0.5\n",
                     s.meta.box_height ? "pp pp pp" : "ff ff pp", s.meta.box_width, box_height(s));
}

/// LAMMPS atom ids start at 1: id = particle_id + 1. Types number the distinct radii, smallest
/// first (monodisperse: every grain is type 1).
void write_lammps_grains(const store::Snapshot& s, app::Output& out) {
  std::map<double, int> type_of;
  for (const store::ParticleRow& p : s.particles) type_of[p.r] = 0;
  int next = 1;
  for (auto& [r, t] : type_of) t = next++;
  out.print("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n{}", s.meta.seq, s.particles.size(),
            lammps_bounds(s));
  out.print("ITEM: ATOMS id type x y z radius vx vy fx fy\n");
  for (const store::ParticleRow& p : s.particles) {
    out.print("{} {} {} {} 0 {} {} {} {} {}\n", p.id + 1, type_of[p.r], p.x, p.y, p.r, p.vx, p.vy,
              p.fx, p.fy);
  }
}

void write_lammps_contacts(const store::Snapshot& s, app::Output& out) {
  // dump local entries refer to two atoms: wall contacts (j < 0) have no second atom and are
  // left out.
  std::size_t n = 0;
  for (const store::ContactRow& c : s.contacts) n += c.j >= 0 ? 1 : 0;
  out.print("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ENTRIES\n{}\n{}", s.meta.seq, n, lammps_bounds(s));
  out.print("ITEM: ENTRIES id1 id2 fn ft\n");
  for (const store::ContactRow& c : s.contacts) {
    if (c.j >= 0) out.print("{} {} {} {}\n", c.i + 1, c.j + 1, c.fn, c.ft);
  }
}

/// One file of a format: which table it holds (for --table), its name after the prefix, and
/// its writer.
struct Part {
  std::string_view table;
  std::string_view suffix;
  void (*write)(const store::Snapshot&, app::Output&);
};

const std::map<std::string, std::vector<Part>, std::less<>> kFormats = {
    {"csv",
     {{"disks", "_disks.csv", write_csv_disks}, {"contacts", "_contacts.csv", write_csv_contacts}}},
    {"extxyz",
     {{"disks", ".extxyz", write_extxyz}, {"contacts", "_contacts.csv", write_csv_contacts}}},
    {"lammps",
     {{"disks", "_grains.dump", write_lammps_grains},
      {"contacts", "_contacts.dump", write_lammps_contacts}}}};

}  // namespace

int export_command(int argc, char** argv) {
  ExportOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan export --db FILE --snapshot ID --format csv|extxyz|lammps [-o PREFIX|-]\n"
          "                    [--table disks|contacts] [-q]\n"
          "  csv:    PREFIX_disks.csv (id,x,y,r), PREFIX_contacts.csv (i,j,fn,ft,cx,cy; j < 0 a\n"
          "          wall: -1 floor, -2 left, -3 right), readable by netan file and netan import\n"
          "  extxyz: PREFIX.extxyz (extended XYZ, z = 0) and PREFIX_contacts.csv\n"
          "  lammps: PREFIX_grains.dump (dump custom: id type x y z radius vx vy fx fy, ids from "
          "1)\n"
          "          and PREFIX_contacts.dump (dump local: i j fn ft, grain pairs only), e.g. for\n"
          "          OVITO's bond import\n"
          "  -o - writes one file on standard output, chosen with --table disks|contacts\n"
          "  (disks: the disks, grains or extxyz file); without --table every format is two\n"
          "  files and refuses -o - (exit 2). Files are replaced whole: a failed export leaves\n"
          "  no partial file.\n\n",
          vm))
    return 0;
  o.validate();
  std::vector<Part> parts = kFormats.at(o.format);
  if (!o.table.empty()) std::erase_if(parts, [&](const Part& p) { return p.table != o.table; });
  const bool to_stdout = app::is_std_stream(o.prefix);
  const std::string prefix = o.prefix.empty() ? fmt::format("snapshot_{}", o.snapshot) : o.prefix;

  // The outputs first: an unusable path is refused before the database is read. Every file is
  // complete on the disk before any replaces its old version: a failure leaves none changed.
  std::vector<app::Output> outputs;
  outputs.reserve(parts.size());
  for (const Part& part : parts)
    outputs.emplace_back(to_stdout ? prefix : fmt::format("{}{}", prefix, part.suffix));
  store::Database db(o.db, store::OpenMode::ReadOnly);
  const store::Snapshot s = store::SnapshotStore(db).read(o.snapshot);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    parts[k].write(s, outputs[k]);
    outputs[k].close();
  }
  for (app::Output& out : outputs) {
    out.commit();
    if (!o.quiet && !out.is_stdout()) fmt::print(stderr, "wrote {}\n", out.name());
  }
  return 0;
}

}  // namespace gn::netan
