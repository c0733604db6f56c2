// tap_sample: taps of a stored annealed 512-grain bed at given Gamma, timed.
//
//   tap_sample anneal OUT            make the stored bed: the bench's settled deposit, then the
//                                    quick preset's anneal (Gamma:taps 16:5 10:5 6:5 4:10 2:5)
//   tap_sample phases BED GAMMA K    K taps at GAMMA, a chain from BED: per tap, where the steps
//                                    and the wall time go (box motion, flight, landing and
//                                    settling, the detector's wait), see below
//   tap_sample sample BED K GAMMA... K taps at each GAMMA, each chain from BED: one CSV line
//                                    per tap (bench/project-paper reads them)
//   tap_sample trace BED GAMMA K     K taps at GAMMA, a chain from BED: one CSV line per check of
//                                    the relaxation (what the contact set and the speeds do on the
//                                    way to the verdict; docs/studies/tap-time.md)
//
// Every tap is what tapsim does per snapshot with the pipeline's parameters: the paper's contact
// law and dt, nu = dem::kPaperNu (tapsim's default, which the presets use), the default detector
// (EquilibriumParams, as tapsim's defaults), box width 13.39.
//
// Phases of a tap (`phases`): `motion` the steps with the box moving (and the step that brings
// it to rest); `flight` from then until some grain touches the floor (overlap with the floor
// > 0, the wall law's test); `settle` from the landing to the last change of the contact set
// the detector saw (its signature at a check differs from the one before); `wait` from that
// check to the verdict (stable_steps at least, longer while a load-bearing grain is faster than
// v_tol). The detector is timed apart from World::step (its checks run every check_every steps
// of the relaxation). The phase bookkeeping (floor test per step, a contact list per check) is
// outside the timed calls. It looks at the world after every step, so it steps with
// World::step, one at a time: the same trajectory as dem::tap's runs (World::advance), about 6%
// more time per step.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gn/dem/equilibrium.hpp"
#include "gn/dem/particles.hpp"
#include "gn/dem/tap_protocol.hpp"
#include "gn/dem/world.hpp"
#include "settled_bed.hpp"

namespace {

namespace dem = gn::dem;
using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

dem::TapParams tap_params(double gamma) {
  dem::TapParams tap;
  tap.gamma = gamma;
  // tap.nu stays dem::kPaperNu, tapsim's default and the presets' (they pass no --nu).
  return tap;
}

// ---- the stored bed: every grain's state and every contact's spring, as text that reads
// back bit-exactly (%.17g), so a stored bed continues as the world that wrote it.

void write_bed(const dem::World& world, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + path);
  const dem::Particles& p = world.particles();
  const std::vector<dem::ContactRecord> contacts = world.contacts();
  std::fprintf(f, "gn-bed 1 %zu %.17g %llu %zu\n", p.size(), world.config().width,
               static_cast<unsigned long long>(world.steps()), contacts.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    std::fprintf(f, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", p.x[k], p.y[k],
                 p.r[k], p.theta[k], p.vx[k], p.vy[k], p.omega[k], p.fx[k], p.fy[k], p.torque[k]);
  for (const dem::ContactRecord& c : contacts)
    std::fprintf(f, "%d %d %.17g %.17g %.17g %.17g %.17g\n", c.i, c.j, c.fn, c.ft, c.xi, c.cx,
                 c.cy);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

dem::World read_bed(const std::string& path) {
  std::ifstream in(path);
  std::string magic;
  int version = 0;
  std::size_t n = 0, n_contacts = 0;
  double width = 0.0;
  unsigned long long steps = 0;
  if (!(in >> magic >> version >> n >> width >> steps >> n_contacts) || magic != "gn-bed" ||
      version != 1)
    throw std::runtime_error(path + " is not a bed written by tap_sample anneal");
  dem::Particles p;
  p.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    in >> p.x[k] >> p.y[k] >> p.r[k] >> p.theta[k] >> p.vx[k] >> p.vy[k] >> p.omega[k] >> p.fx[k] >>
        p.fy[k] >> p.torque[k];
  p.set_masses(dem::kUnitDensity);
  std::vector<dem::ContactRecord> contacts(n_contacts);
  for (dem::ContactRecord& c : contacts) in >> c.i >> c.j >> c.fn >> c.ft >> c.xi >> c.cx >> c.cy;
  if (!in) throw std::runtime_error(path + " is truncated");
  dem::WorldConfig config;
  config.width = width;
  dem::World world(config, std::move(p), dem::BoxState{}, true);
  world.restore_springs(contacts);
  world.set_steps(steps);
  return world;
}

int anneal(const std::string& out) {
  dem::World world = gn::bench::settled_bed();
  const std::pair<double, int> stages[] = {{16, 5}, {10, 5}, {6, 5}, {4, 10}, {2, 5}};
  dem::EquilibriumDetector detector(dem::EquilibriumParams{});
  for (const auto& [gamma, taps] : stages)
    for (int t = 0; t < taps; ++t) {
      const dem::RelaxResult r = dem::tap(world, tap_params(gamma), detector);
      std::fprintf(stderr, "anneal Gamma %g tap %d: %llu steps, relax %.2f%s\n", gamma, t + 1,
                   static_cast<unsigned long long>(r.steps), r.relax_time,
                   r.capped ? " (capped)" : "");
    }
  write_bed(world, out);
  return 0;
}

// ---- phases

struct Phase {
  std::uint64_t steps = 0, rebuilds = 0, checks = 0;
  double pair_sum = 0.0;  // tracked pairs, summed over the steps
  double step_s = 0.0, detector_s = 0.0;

  void add(const Phase& o) {
    steps += o.steps;
    rebuilds += o.rebuilds;
    checks += o.checks;
    pair_sum += o.pair_sum;
    step_s += o.step_s;
    detector_s += o.detector_s;
  }
};

/// Grain-grain and grain-wall contacts as the detector keys them, in its order.
/// One key per contact (i, j), j < 0 naming a wall; key_grains inverts it.
std::int64_t contact_key(std::int32_t i, std::int32_t j) {
  return (static_cast<std::int64_t>(i) << 32) + (j + 8);
}

std::vector<std::int64_t> contact_keys(const dem::World& world) {
  std::vector<std::int64_t> keys;
  for (const dem::ContactRecord& c : world.contacts()) keys.push_back(contact_key(c.i, c.j));
  return keys;
}

bool touches_floor(const dem::World& world) {
  const dem::Particles& p = world.particles();
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.r[k] - (p.y[k] - world.box().y) > 0.0) return true;
  return false;
}

/// One timed step (and its rebuilds, pairs) into `ph`.
void timed_step(dem::World& world, const dem::BoxState& box, Phase& ph) {
  const std::uint64_t r0 = world.rebuilds();
  const auto t0 = Clock::now();
  world.step(box);
  const auto t1 = Clock::now();
  ph.step_s += seconds_between(t0, t1);
  ph.rebuilds += world.rebuilds() - r0;
  ph.pair_sum += static_cast<double>(world.tracked_pairs());
  ++ph.steps;
}

void print_phase(const char* name, const Phase& ph, double n, double total_s) {
  const double s = ph.step_s + ph.detector_s;
  std::printf(
      "  %-7s %8llu %8.3f %6.1f%% %7.2f %7.2f %7.2f %6llu %8.1f\n", name,
      static_cast<unsigned long long>(ph.steps), s, 100.0 * s / total_s,
      ph.steps ? 1e9 * ph.step_s / (static_cast<double>(ph.steps) * n) : 0.0,
      ph.steps ? ph.pair_sum / (static_cast<double>(ph.steps) * n) : 0.0,
      ph.steps ? 1000.0 * static_cast<double>(ph.rebuilds) / static_cast<double>(ph.steps) : 0.0,
      static_cast<unsigned long long>(ph.checks),
      ph.checks ? 1e6 * ph.detector_s / static_cast<double>(ph.checks) : 0.0);
}

int phases(const std::string& bed, double gamma, int taps) {
  dem::World world = read_bed(bed);
  const dem::EquilibriumParams eq{};
  dem::EquilibriumDetector detector(eq);
  const dem::TapParams tp = tap_params(gamma);
  const double dt = world.config().dt;
  const double n = static_cast<double>(world.particles().size());
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(eq.max_relax / dt));
  std::printf("Gamma %g, nu %g, %d taps from %s\n", gamma, tp.nu, taps, bed.c_str());
  for (int t = 1; t <= taps; ++t) {
    Phase motion, flight, settle, pending;
    // The tap: as dem::tap, step by step.
    dem::for_each_tap_step(tp, dt, world.config().gravity,
                           [&](const dem::BoxState& box) { timed_step(world, box, motion); });
    // The relaxation: as dem::relax.
    const std::uint64_t start = world.steps();
    detector.reset(start);
    bool landed = touches_floor(world);
    std::vector<std::int64_t> last_keys;
    bool have_keys = false, capped = false;
    while (true) {
      Phase& ph = landed ? pending : flight;
      const auto t0 = Clock::now();
      const bool done = detector.update(world);
      const auto t1 = Clock::now();
      ph.detector_s += seconds_between(t0, t1);
      if ((world.steps() - start) % eq.check_every == 0) {
        ++ph.checks;
        std::vector<std::int64_t> keys = contact_keys(world);
        if (!have_keys || keys != last_keys) {
          // The contact set changed at this check: what came before it was settling.
          if (landed) {
            settle.add(pending);
            pending = Phase{};
          }
          last_keys = std::move(keys);
          have_keys = true;
        }
      }
      if (done) break;
      if (world.steps() - start >= max_steps) {
        capped = true;
        break;
      }
      timed_step(world, dem::BoxState{0.0, 0.0}, landed ? pending : flight);
      if (!landed) landed = touches_floor(world);
    }
    const Phase& wait = pending;
    Phase all;
    for (const Phase* ph : {&motion, &flight, &settle, &pending}) all.add(*ph);
    const double total_s = all.step_s + all.detector_s;
    std::printf("tap %d: %llu steps, relax %.2f time units%s, %.3f s (detector %.1f%%)\n", t,
                static_cast<unsigned long long>(all.steps),
                static_cast<double>(world.steps() - start) * dt, capped ? " CAPPED" : "", total_s,
                100.0 * all.detector_s / total_s);
    std::printf("  %-7s %8s %8s %7s %7s %7s %7s %6s %8s\n", "phase", "steps", "seconds", "share",
                "ns/p-s", "pairs/g", "rb/1000", "checks", "us/check");
    print_phase("motion", motion, n, total_s);
    print_phase("flight", flight, n, total_s);
    print_phase("settle", settle, n, total_s);
    print_phase("wait", wait, n, total_s);
    print_phase("all", all, n, total_s);
    std::fflush(stdout);
  }
  return 0;
}

// ---- trace

/// Per grain: contacts (walls included), from the live contacts; and the keys of the contact set.
void contact_state(const dem::World& world, std::vector<int>& count,
                   std::vector<std::int64_t>& keys) {
  count.assign(world.particles().size(), 0);
  keys.clear();
  world.for_each_contact([&](std::int32_t i, std::int32_t j) {
    keys.push_back(contact_key(i, j));
    ++count[static_cast<std::size_t>(i)];
    if (j >= 0) ++count[static_cast<std::size_t>(j)];
  });
  std::sort(keys.begin(), keys.end());
}

/// The grains a contact_key names (j < 0: a wall, none).
std::pair<std::int32_t, std::int32_t> key_grains(std::int64_t key) {
  const auto i = static_cast<std::int32_t>(key >> 32);
  const auto j = static_cast<std::int32_t>(key - (static_cast<std::int64_t>(i) << 32) - 8);
  return {i, j};
}

int trace(const std::string& bed, double gamma, int taps) {
  dem::World world = read_bed(bed);
  const dem::EquilibriumParams eq{};
  dem::EquilibriumDetector detector(eq);
  const dem::TapParams tp = tap_params(gamma);
  const double dt = world.config().dt;
  const std::size_t n = world.particles().size();
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(eq.max_relax / dt));
  // Per check: contacts; changed contacts since the last check (symmetric difference); of
  // those, the ones between two grains that have at least 2 contacts now and at the last check
  // (neither a rattler: "backbone" changes); the largest speed (|v|, R|omega|) of the grains
  // with at least 2 contacts and of all grains; kinetic energy per grain [m g d]; grains
  // without contact; the detector's verdict.
  std::printf(
      "gamma,tap,time,contacts,changes,backbone_changes,vmax_backbone,vmax_all,"
      "ke_per_grain,untouched,verdict\n");
  std::vector<int> count, last_count;
  std::vector<std::int64_t> keys, last_keys, diff;
  for (int t = 1; t <= taps; ++t) {
    // The tap: the box motion as dem::tap does it.
    dem::for_each_tap_step(tp, dt, world.config().gravity,
                           [&world](const dem::BoxState& box) { world.step(box); });
    const std::uint64_t start = world.steps();
    detector.reset(start);
    last_keys.clear();
    last_count.assign(n, 0);
    while (true) {
      const bool done = detector.update(world);
      if ((world.steps() - start) % eq.check_every == 0) {
        contact_state(world, count, keys);
        diff.clear();
        std::set_symmetric_difference(keys.begin(), keys.end(), last_keys.begin(), last_keys.end(),
                                      std::back_inserter(diff));
        int backbone = 0;
        for (const std::int64_t key : diff) {
          const auto [i, j] = key_grains(key);
          const auto held = [&](std::int32_t g) {
            return g < 0 || (count[static_cast<std::size_t>(g)] >= 2 &&
                             last_count[static_cast<std::size_t>(g)] >= 2);
          };
          if (held(i) && held(j)) ++backbone;
        }
        const dem::Particles& p = world.particles();
        double vb = 0.0, va = 0.0, ke = 0.0;
        int untouched = 0;
        for (std::size_t k = 0; k < n; ++k) {
          const double v2 = p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k];
          const double spin = p.r[k] * p.omega[k];
          const double v = std::sqrt(std::max(v2, spin * spin));
          va = std::max(va, v);
          if (count[k] >= 2) vb = std::max(vb, v);
          if (count[k] == 0) ++untouched;
          ke += 0.5 * v2 / p.inv_mass[k] + 0.5 * p.omega[k] * p.omega[k] / p.inv_inertia[k];
        }
        std::printf("%g,%d,%.4f,%zu,%zu,%d,%.3e,%.3e,%.3e,%d,%d\n", gamma, t,
                    static_cast<double>(world.steps() - start) * dt, keys.size(), diff.size(),
                    backbone, vb, va, ke / static_cast<double>(n), untouched, done ? 1 : 0);
        std::swap(keys, last_keys);
        std::swap(count, last_count);
      }
      if (done || world.steps() - start >= max_steps) break;
      world.step(dem::BoxState{0.0, 0.0});
    }
    std::fflush(stdout);
  }
  return 0;
}

// ---- sample

int sample(const std::string& bed_path, int taps, const std::vector<double>& gammas) {
  const dem::World bed = read_bed(bed_path);
  std::printf("gamma,tap,steps,motion_steps,relax_time,capped,seconds\n");
  for (const double gamma : gammas) {
    dem::World world = bed;
    dem::EquilibriumDetector detector(dem::EquilibriumParams{});
    for (int t = 1; t <= taps; ++t) {
      const std::uint64_t s0 = world.steps();
      const auto t0 = Clock::now();
      const dem::RelaxResult r = dem::tap(world, tap_params(gamma), detector);
      const auto t1 = Clock::now();
      const std::uint64_t relax_steps =
          static_cast<std::uint64_t>(std::llround(r.relax_time / world.config().dt));
      std::printf("%g,%d,%llu,%llu,%.4f,%d,%.4f\n", gamma, t,
                  static_cast<unsigned long long>(world.steps() - s0),
                  static_cast<unsigned long long>(r.steps - relax_steps), r.relax_time,
                  r.capped ? 1 : 0, seconds_between(t0, t1));
      std::fflush(stdout);
    }
  }
  return 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: tap_sample anneal OUT | phases BED GAMMA TAPS | trace BED GAMMA TAPS | "
               "sample BED TAPS GAMMA...\n");
  return 2;
}

bool parse(const char* s, double& out) {
  char* end = nullptr;
  out = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(out) && out >= 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string_view mode = argc > 1 ? argv[1] : "";
    if (mode == "anneal" && argc == 3) return anneal(argv[2]);
    double gamma = 0.0, taps = 0.0;
    if (mode == "phases" && argc == 5 && parse(argv[3], gamma) && parse(argv[4], taps) && taps >= 1)
      return phases(argv[2], gamma, static_cast<int>(taps));
    if (mode == "trace" && argc == 5 && parse(argv[3], gamma) && parse(argv[4], taps) && taps >= 1)
      return trace(argv[2], gamma, static_cast<int>(taps));
    if (mode == "sample" && argc >= 5 && parse(argv[3], taps) && taps >= 1) {
      std::vector<double> gammas;
      for (int k = 4; k < argc; ++k) {
        if (!parse(argv[k], gamma)) return usage();
        gammas.push_back(gamma);
      }
      return sample(argv[2], static_cast<int>(taps), gammas);
    }
    return usage();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tap_sample: %s\n", e.what());
    return 1;
  }
}
