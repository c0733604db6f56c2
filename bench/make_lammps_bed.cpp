// Writes the benchmark bed (settled_bed(): the 512-grain deposit, seed kBedSeed, settled with
// the default detector) as a LAMMPS data file for atom_style sphere, 2D, so bench/lammps/in.tap
// starts LAMMPS from the same packing as BM_TapCycle512.
//
// usage: make_lammps_bed FILE [NTAP NRELAX]
//
// With NTAP and NRELAX it also runs, on a copy of the bed, NTAP steps of the Gamma = 4 box
// motion (as dem::tap) and NRELAX steps with the box at rest, and prints "GN_TRACE step ke
// pair_contacts" at relaxation steps 0, 10000, 20000, ... and NRELAX: translational kinetic
// energy and twice the number of grain-grain contacts, the quantities in.tap's thermo prints
// (ke with thermo_modify norm no; the sum of compute contact/atom), for a side-by-side check.
//
// Units are the same in both codes (LAMMPS `units lj` with d = m = g = 1). The data file's
// density column is per volume (atom_style sphere computes mass = 4/3 pi r^3 density), so a disk
// of diameter 1 and mass 1 gets density 6/pi; in.tap also sets the mass to 1 explicitly.
// Positions, velocities and angular velocities are written; the tangential springs of the
// contacts cannot be (LAMMPS starts every contact history at 0).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>

#include "settled_bed.hpp"

namespace {

double translational_ke(const gn::dem::Particles& p) {
  double ke = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    ke += 0.5 * (p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k]) / p.inv_mass[k];
  return ke;
}

std::size_t pair_contacts(const gn::dem::World& world) {
  std::size_t n = 0;
  for (const auto& c : world.contacts()) n += c.j >= 0 ? 1 : 0;
  return n;
}

void trace(gn::dem::World world, std::uint64_t ntap, std::uint64_t nrelax) {
  gn::dem::TapParams tap;
  tap.gamma = 4.0;
  tap.nu = gn::dem::kLiteralPaperNu;  // the tap of lammps/in.tap (3183 steps of motion)
  const double dt = world.config().dt;
  const double a = tap.amplitude(world.config().gravity);
  const double w = 2.0 * std::numbers::pi * tap.nu;
  for (std::uint64_t k = 1; k <= ntap; ++k) {
    const double t = static_cast<double>(k) * dt;
    world.step(gn::dem::BoxState{a * std::sin(w * t), a * w * std::cos(w * t)});
  }
  std::cout << std::setprecision(8);
  for (std::uint64_t r = 0;; ++r) {
    if (r % 10000 == 0 || r == nrelax)
      std::cout << "GN_TRACE " << r << " " << translational_ke(world.particles()) << " "
                << 2 * pair_contacts(world) << "\n";
    if (r == nrelax) break;
    world.step(gn::dem::BoxState{0.0, 0.0});
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::cerr << "usage: make_lammps_bed FILE [NTAP NRELAX]\n";
    return 2;
  }
  gn::dem::RelaxResult relax;
  const gn::dem::World& bed = gn::bench::settled_bed(&relax);
  const gn::dem::Particles& p = bed.particles();
  const std::size_t n = p.size();

  double ytop = 0.0;
  for (std::size_t k = 0; k < n; ++k) ytop = std::max(ytop, p.y[k] + p.r[k]);

  std::ofstream out(argv[1]);
  if (!out) {
    std::cerr << "make_lammps_bed: cannot write " << argv[1] << "\n";
    return 1;
  }
  out << std::setprecision(17);
  out << "LAMMPS data file: granular-networks benchmark bed, " << n << " disks, seed "
      << gn::bench::kBedSeed << ", settled in " << relax.relax_time << " time units\n\n";
  out << n << " atoms\n1 atom types\n\n";
  out << 0.0 << " " << bed.config().width << " xlo xhi\n";
  out << -0.1 << " " << ytop + 2.0 << " ylo yhi\n";
  out << -0.5 << " " << 0.5 << " zlo zhi\n\n";
  out << "Atoms # sphere\n\n";
  for (std::size_t k = 0; k < n; ++k) {
    const double diameter = 2.0 * p.r[k];
    const double mass = 1.0 / p.inv_mass[k];
    const double volume = std::numbers::pi / 6.0 * diameter * diameter * diameter;
    out << k + 1 << " 1 " << diameter << " " << mass / volume << " " << p.x[k] << " " << p.y[k]
        << " 0\n";
  }
  out << "\nVelocities\n\n";
  for (std::size_t k = 0; k < n; ++k)
    out << k + 1 << " " << p.vx[k] << " " << p.vy[k] << " 0 0 0 " << p.omega[k] << "\n";
  out.close();
  if (!out) {
    std::cerr << "make_lammps_bed: error writing " << argv[1] << "\n";
    return 1;
  }
  std::cout << "wrote " << n << " grains to " << argv[1] << " (settling " << relax.relax_time
            << " time units, " << bed.contacts().size() << " contacts)\n";
  if (argc == 4) trace(bed, std::stoull(argv[2]), std::stoull(argv[3]));
  return 0;
}
