// The model probe: a fixed deterministic scene through the built gn::dem (both geometries of the
// tools), whose final states, bit for bit, make the model identity. Kept under a second in
// Release. The scenes are those of tests/dem/determinism_test.cpp and
// compression_determinism_test.cpp, so what they pin by a committed hash this identifies:
//   * tapsim's path: a seeded 64-grain deposit, relaxed (equilibrium detector), two taps at
//     Gamma = 4 with the default nu, the slab packing fraction of the result; a small
//     polydisperse deposit (the radii drawn);
//   * compress's path: 64 bidisperse grains in a periodic box compressed 0.45 -> 0.85, relaxed
//     with drag, decompressed to 0.80, the load-bearing backbone and the mean contact number.
#include <cstdint>
#include <string>

#include "gn/dem/compression.hpp"
#include "gn/dem/contact_summary.hpp"
#include "gn/dem/deposit.hpp"
#include "gn/dem/equilibrium.hpp"
#include "gn/dem/load_bearing.hpp"
#include "gn/dem/packing_fraction.hpp"
#include "gn/dem/periodic_world.hpp"
#include "gn/dem/random_periodic.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "probe_output.hpp"

namespace {

using gn::provenance::probe::append;

void append_particles(std::string& bytes, const gn::dem::Particles& p) {
  for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.theta, &p.omega, &p.fx, &p.fy, &p.torque, &p.r,
                        &p.inv_mass, &p.inv_inertia})
    for (const double d : *v) append(bytes, d);
}

template <typename AnyWorld>
void append_world(std::string& bytes, const AnyWorld& w) {
  append_particles(bytes, w.particles());
  for (const gn::dem::ContactRecord& c : w.contacts()) {
    append(bytes, c.i);
    append(bytes, c.j);
    for (const double d : {c.fn, c.ft, c.xi, c.cx, c.cy}) append(bytes, d);
  }
  append(bytes, static_cast<std::uint64_t>(w.steps()));
}

void tapped_scene(std::string& bytes) {
  using namespace gn::dem;
  WorldConfig config;
  config.width = 5.0;
  DepositParams d;
  d.n = 64;
  d.width = config.width;
  d.seed = 11;
  World w(config, random_column(d));
  EquilibriumParams settle;
  settle.max_relax = 10.0;
  EquilibriumDetector settle_detector(settle);
  const RelaxResult deposit = relax(w, settle_detector);
  append(bytes, deposit.relax_time);
  EquilibriumParams quick;
  quick.max_relax = 8.0;
  EquilibriumDetector tap_detector(quick);
  for (int k = 0; k < 2; ++k) append(bytes, tap(w, TapParams{4.0}, tap_detector).relax_time);
  append_world(bytes, w);
  const SlabFraction phi = slab_packing_fraction(w.particles(), config.width, w.box().y);
  for (const double v : {phi.phi, phi.column_height, phi.slab_lo, phi.slab_hi}) append(bytes, v);

  DepositParams poly = d;
  poly.n = 16;
  poly.polydispersity = 0.2;
  append_particles(bytes, random_column(poly));
}

void compressed_scene(std::string& bytes) {
  using namespace gn::dem;
  BidisperseParams grains;
  grains.n = 64;
  grains.seed = 11;
  const PeriodicState start = random_periodic(grains);
  PeriodicWorld w(PeriodicConfig{}, start.particles, start.side);
  change_phi(w, 0.85, 0.05);
  const RelaxOutcome relaxed = relax(w, RelaxParams{});
  append(bytes, static_cast<std::uint64_t>(relaxed.steps));
  change_phi(w, 0.80, 0.05);
  append_world(bytes, w);
  append(bytes, w.side());
  const Backbone backbone = load_bearing(w, 2);
  append(bytes, backbone.n_rattlers);
  append(bytes, backbone.z);
  append(bytes, mean_contact_number(w.contacts(), w.particles().size()));
}

}  // namespace

int main(int argc, char** argv) {
  std::string bytes;
  tapped_scene(bytes);
  compressed_scene(bytes);
  return gn::provenance::probe::finish(
      argc, argv, gn::provenance::kModelPrefix, "model_identity",
      "a tapped and a compressed scene of gn::dem (libs/provenance/probes/model_probe.cpp)", bytes);
}
