// netan export: one stored snapshot for other tools.
//   csv     PREFIX_disks.csv (id,x,y,r) and PREFIX_contacts.csv (i,j,fn,ft,cx,cy), what netan
//           file and netan import read
//   extxyz  PREFIX.extxyz, extended XYZ (ASE, OVITO), and PREFIX_contacts.csv beside it
//   lammps  PREFIX_grains.dump (dump custom) and PREFIX_contacts.dump (dump local), for OVITO
// Doubles are written in the shortest form that reads back to the same value.
#include <fmt/format.h>
#include <fmt/os.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>
#include <map>
#include <string>

#include "command_options.hpp"
#include "commands.hpp"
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

/// An output file; errors name it.
fmt::ostream open_output(const std::string& path) {
  try {
    return fmt::output_file(path);
  } catch (const std::exception& e) {
    runtime_error("cannot write '{}': {}", path, e.what());
  }
}

/// PREFIX_contacts.csv: every contact with its contact point (netan import needs the points of
/// wall contacts for Sigma).
std::string write_contacts_csv(const store::Snapshot& s, const std::string& prefix) {
  const std::string contacts = prefix + "_contacts.csv";
  auto out = open_output(contacts);
  out.print("i,j,fn,ft,cx,cy\n");
  for (const store::ContactRow& c : s.contacts)
    out.print("{},{},{},{},{},{}\n", c.i, c.j, c.fn, c.ft, c.cx, c.cy);
  return contacts;
}

std::vector<std::string> write_csv(const store::Snapshot& s, const std::string& prefix) {
  const std::string disks = prefix + "_disks.csv";
  {
    auto out = open_output(disks);
    out.print("id,x,y,r\n");
    for (const store::ParticleRow& p : s.particles) out.print("{},{},{},{}\n", p.id, p.x, p.y, p.r);
  }
  return {disks, write_contacts_csv(s, prefix)};
}

std::vector<std::string> write_extxyz(const store::Snapshot& s, const std::string& prefix) {
  const std::string path = prefix + ".extxyz";
  auto out = open_output(path);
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
  return {path, write_contacts_csv(s, prefix)};
}

/// LAMMPS atom ids start at 1: id = particle_id + 1. Types number the distinct radii, smallest
/// first (monodisperse: every grain is type 1).
std::vector<std::string> write_lammps(const store::Snapshot& s, const std::string& prefix) {
  const std::string grains = prefix + "_grains.dump", contacts = prefix + "_contacts.dump";
  std::map<double, int> type_of;
  for (const store::ParticleRow& p : s.particles) type_of[p.r] = 0;
  int next = 1;
  for (auto& [r, t] : type_of) t = next++;
  const std::string bounds =
      fmt::format("ITEM: BOX BOUNDS {}\n0 {}\n0 {}\n-0.5 0.5\n",
                  s.meta.box_height ? "pp pp pp" : "ff ff pp", s.meta.box_width, box_height(s));
  {
    auto out = open_output(grains);
    out.print("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n{}", s.meta.seq, s.particles.size(),
              bounds);
    out.print("ITEM: ATOMS id type x y z radius vx vy fx fy\n");
    for (const store::ParticleRow& p : s.particles) {
      out.print("{} {} {} {} 0 {} {} {} {} {}\n", p.id + 1, type_of[p.r], p.x, p.y, p.r, p.vx, p.vy,
                p.fx, p.fy);
    }
  }
  {
    // dump local entries refer to two atoms: wall contacts (j < 0) have no second atom and are
    // left out.
    std::size_t n = 0;
    for (const store::ContactRow& c : s.contacts) n += c.j >= 0 ? 1 : 0;
    auto out = open_output(contacts);
    out.print("ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ENTRIES\n{}\n{}", s.meta.seq, n, bounds);
    out.print("ITEM: ENTRIES id1 id2 fn ft\n");
    for (const store::ContactRow& c : s.contacts) {
      if (c.j >= 0) out.print("{} {} {} {}\n", c.i + 1, c.j + 1, c.fn, c.ft);
    }
  }
  return {grains, contacts};
}

}  // namespace

int export_command(int argc, char** argv) {
  std::string db_path = "results.db";
  std::int64_t snapshot_id = 0;
  std::string format;
  std::string prefix;
  po::options_description opts("netan export options");
  opts.add_options()("help,h", "show this help and exit")(
      "db", po::value(&db_path)->default_value(db_path), "results database")(
      "snapshot", po::value(&snapshot_id)->required(), "snapshot id")(
      "format", po::value(&format)->required(), "csv, extxyz or lammps")(
      "output,o", po::value(&prefix), "output file prefix (default: snapshot_ID)");
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan export --db FILE --snapshot ID --format csv|extxyz|lammps [-o PREFIX]\n"
          "  csv:    PREFIX_disks.csv (id,x,y,r), PREFIX_contacts.csv (i,j,fn,ft,cx,cy; j < 0 a\n"
          "          wall: -1 floor, -2 left, -3 right), readable by netan file and netan import\n"
          "  extxyz: PREFIX.extxyz (extended XYZ, z = 0) and PREFIX_contacts.csv\n"
          "  lammps: PREFIX_grains.dump (dump custom: id type x y z radius vx vy fx fy, ids from "
          "1)\n"
          "          and PREFIX_contacts.dump (dump local: i j fn ft, grain pairs only), e.g. for\n"
          "          OVITO's bond import\n\n",
          vm))
    return 0;
  using Writer = std::vector<std::string> (*)(const store::Snapshot&, const std::string&);
  const std::map<std::string, Writer> writers = {
      {"csv", write_csv}, {"extxyz", write_extxyz}, {"lammps", write_lammps}};
  const auto writer = writers.find(format);
  if (writer == writers.end()) usage_error("--format '{}': expected csv, extxyz or lammps", format);
  if (prefix.empty()) prefix = fmt::format("snapshot_{}", snapshot_id);

  store::Database db(db_path, store::OpenMode::ReadOnly);
  const store::Snapshot s = store::SnapshotStore(db).read(snapshot_id);
  for (const std::string& path : writer->second(s, prefix)) fmt::print(stderr, "wrote {}\n", path);
  return 0;
}

}  // namespace gn::netan
