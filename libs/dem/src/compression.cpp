// Random periodic start, affine compression, relaxation, load-bearing backbone and the
// bracketing of the jamming point.
#include "gn/dem/compression.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include "gn/core/error.hpp"
#include "gn/core/rng.hpp"
#include "separation.hpp"

namespace gn::dem {
namespace {

/// Steps between calls of a PhiProgress.
constexpr std::uint64_t kProgressEvery = 10000;

/// Shift (-1, 0 or +1) that makes b - a the minimum image on a torus of the given side, for
/// coordinates in [0, side).
int image_shift(double a, double b, double side) {
  const double d = b - a;
  if (d > 0.5 * side) return -1;
  if (d < -0.5 * side) return 1;
  return 0;
}

/// Touching pairs (i, j) of a world, the signature of its contact set.
std::vector<std::pair<std::int32_t, std::int32_t>> contact_set(const PeriodicWorld& world) {
  std::vector<std::pair<std::int32_t, std::int32_t>> out;
  for (const ContactRecord& c : world.contacts()) out.emplace_back(c.i, c.j);
  return out;
}

void check_relax_params(const RelaxParams& q) {
  if (!(q.drag > 0.0)) usage_error("relaxation drag must be positive, got {}", q.drag);
  if (q.check_every == 0) usage_error("relaxation check_every must be positive");
  if (!(q.v_tol > 0.0)) usage_error("relaxation v_tol must be positive, got {}", q.v_tol);
  if (!(q.max_relax > 0.0)) usage_error("max_relax must be positive, got {}", q.max_relax);
}

}  // namespace

PeriodicState random_periodic(const BidisperseParams& q) {
  if (q.n < 2) usage_error("number of grains must be at least 2, got {}", q.n);
  if (!(q.ratio >= 1.0)) usage_error("diameter ratio must be >= 1, got {}", q.ratio);
  // Random sequential addition jams near 0.55 (monodisperse disks); well below that it is fast.
  if (!(q.phi_start > 0.0 && q.phi_start <= 0.5))
    usage_error("starting packing fraction must be in (0, 0.5], got {}", q.phi_start);
  const auto n = static_cast<std::size_t>(q.n);
  const double r_small = 0.5, r_large = 0.5 * q.ratio;

  // Sizes by index: n/2 small, the rest large, in a random order (Fisher-Yates).
  Rng rng(q.seed);
  std::vector<double> radius(n, r_large);
  std::fill(radius.begin(), radius.begin() + static_cast<std::ptrdiff_t>(n / 2), r_small);
  for (std::size_t k = n - 1; k > 0; --k) {
    const auto m =
        std::min(k, static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1)));
    std::swap(radius[k], radius[m]);
  }
  double area = 0.0;
  for (const double r : radius) area += std::numbers::pi * r * r;
  const double side = std::sqrt(area / q.phi_start);

  // Placement: large grains first, each at a uniform random point until it overlaps no
  // placed grain (minimum image). Placed grains are binned in cells at least 2 r_large wide,
  // so only the 3x3 wrapped block around a point can hold an overlapping grain.
  const int nc = std::max(1, static_cast<int>(std::floor(side / (2.0 * r_large))));
  const double w = side / nc;
  std::vector<std::vector<std::size_t>> cell(static_cast<std::size_t>(nc) * nc);
  const auto cell_index = [&](double x, double y) {
    const int cx = std::min(nc - 1, static_cast<int>(x / w));
    const int cy = std::min(nc - 1, static_cast<int>(y / w));
    return std::pair{cx, cy};
  };
  std::vector<double> px(n), py(n);
  const detail::MinimumImage image(side);
  const auto free_at = [&](double x, double y, double r) {
    const auto [cx, cy] = cell_index(x, y);
    const int reach = nc < 3 ? 0 : 1;  // with fewer than 3 cells, cell 0 is the whole box
    for (int oy = -reach; oy <= reach; ++oy) {
      for (int ox = -reach; ox <= reach; ++ox) {
        const int gx = nc < 3 ? 0 : (cx + ox + nc) % nc, gy = nc < 3 ? 0 : (cy + oy + nc) % nc;
        for (const std::size_t k : cell[static_cast<std::size_t>(gy * nc + gx)]) {
          double dx = x - px[k], dy = y - py[k];
          image(dx, dy);
          const double reach_r = r + radius[k];
          if (dx * dx + dy * dy < reach_r * reach_r) return false;
        }
      }
    }
    return true;
  };
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
  const long max_attempts = 100000L * q.n;
  long attempts = 0;
  for (const std::size_t k : order) {
    while (true) {
      if (++attempts > max_attempts)
        runtime_error("could not place {} grains without overlap at packing fraction {}", q.n,
                      q.phi_start);
      const double x = rng.uniform(0.0, side), y = rng.uniform(0.0, side);
      if (!free_at(x, y, radius[k])) continue;
      px[k] = x;
      py[k] = y;
      const auto [cx, cy] = cell_index(x, y);
      cell[static_cast<std::size_t>(nc < 3 ? 0 : cy * nc + cx)].push_back(k);
      break;
    }
  }
  PeriodicState state;
  state.side = side;
  for (std::size_t k = 0; k < n; ++k) state.particles.add(px[k], py[k], radius[k], kUnitDensity);
  return state;
}

RelaxOutcome relax(PeriodicWorld& world, const RelaxParams& q) {
  check_relax_params(q);
  const double drag_before = world.config().drag;
  world.set_drag(q.drag);
  const double dt = world.config().dt;
  const auto max_steps = static_cast<std::uint64_t>(std::ceil(q.max_relax / dt));
  const std::uint64_t start = world.steps();
  std::uint64_t stable_since = start;
  auto signature = contact_set(world);
  RelaxOutcome out;
  while (true) {
    const std::uint64_t done = world.steps() - start;
    if (done > 0 && done % q.check_every == 0) {
      auto now = contact_set(world);
      if (now != signature) {
        signature = std::move(now);
        stable_since = world.steps();
      } else if (world.steps() - stable_since >= q.stable_steps && world.max_speed() < q.v_tol) {
        break;
      }
    }
    if (done >= max_steps) {
      out.capped = true;
      break;
    }
    world.step();
  }
  world.set_drag(drag_before);
  out.steps = world.steps() - start;
  out.relax_time = static_cast<double>(out.steps) * dt;
  return out;
}

void change_phi(PeriodicWorld& world, double phi_target, double rate, const PhiProgress& progress) {
  if (!(phi_target > 0.0 && phi_target < 1.0))
    usage_error("target packing fraction must be in (0, 1), got {}", phi_target);
  const double dt = world.config().dt;
  if (!(rate > 0.0 && rate * dt < 0.5))
    usage_error("compression rate must be in (0, {}), got {}", 0.5 / dt, rate);
  // phi = A / L^2 with A the grains' area: the side that gives phi_target.
  const double area = world.phi() * world.side() * world.side();
  const double target = std::sqrt(area / phi_target);
  const bool shrink = target < world.side();
  const double factor = shrink ? 1.0 - rate * dt : 1.0 + rate * dt;
  while (world.side() != target) {
    double next = world.side() * factor;
    if (shrink ? next < target : next > target) next = target;  // the last step lands on it
    world.step(next);
    if (progress && world.steps() % kProgressEvery == 0) progress(world.phi());
  }
}

Backbone load_bearing(const PeriodicWorld& world, int min_contacts) {
  if (min_contacts < 1) usage_error("min_contacts must be positive, got {}", min_contacts);
  const Particles& p = world.particles();
  const std::size_t n = p.size();
  const double side = world.side();

  // Contacts that carry load (F_n > 0), as an adjacency list (CSR, neighbours in (i, j) order).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bonds;
  for (const ContactRecord& c : world.contacts())
    if (c.fn > 0.0)
      bonds.emplace_back(static_cast<std::uint32_t>(c.i), static_cast<std::uint32_t>(c.j));
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const auto& [i, j] : bonds) {
    ++offset[i + 1];
    ++offset[j + 1];
  }
  for (std::size_t k = 0; k < n; ++k) offset[k + 1] += offset[k];
  std::vector<std::uint32_t> neighbour(offset[n]);
  {
    std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
    for (const auto& [i, j] : bonds) {
      neighbour[fill[i]++] = j;
      neighbour[fill[j]++] = i;
    }
  }

  // Rattlers: grains with fewer than min_contacts load-bearing contacts, removed repeatedly
  // (removing one can leave a neighbour short of contacts).
  std::vector<int> degree(n);
  std::vector<char> removed(n, 0);
  std::vector<std::uint32_t> queue;
  for (std::size_t k = 0; k < n; ++k) {
    degree[k] = static_cast<int>(offset[k + 1] - offset[k]);
    if (degree[k] < min_contacts) {
      removed[k] = 1;
      queue.push_back(static_cast<std::uint32_t>(k));
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t k = queue[head];
    for (std::uint32_t e = offset[k]; e < offset[k + 1]; ++e) {
      const std::uint32_t m = neighbour[e];
      if (!removed[m] && --degree[m] < min_contacts) {
        removed[m] = 1;
        queue.push_back(m);
      }
    }
  }
  Backbone out;
  out.n_rattlers = static_cast<int>(queue.size());
  const std::size_t kept = n - queue.size();
  std::size_t kept_bonds = 0;
  for (const auto& [i, j] : bonds) kept_bonds += (!removed[i] && !removed[j]) ? 1 : 0;
  out.z = kept > 0 ? 2.0 * static_cast<double>(kept_bonds) / static_cast<double>(kept) : 0.0;

  // Percolation: walk each backbone cluster breadth-first, giving every grain the periodic
  // image it is reached in (integer box offsets along minimum-image bonds). A bond that
  // reaches a visited grain in another image closes a loop that winds around the torus.
  constexpr int kUnseen = 1 << 30;
  std::vector<std::array<int, 2>> image(n, {kUnseen, kUnseen});
  std::vector<std::uint32_t> frontier;
  for (std::size_t root = 0; root < n && !out.percolates; ++root) {
    if (removed[root] || image[root][0] != kUnseen) continue;
    image[root] = {0, 0};
    frontier.assign(1, static_cast<std::uint32_t>(root));
    for (std::size_t head = 0; head < frontier.size() && !out.percolates; ++head) {
      const std::uint32_t a = frontier[head];
      for (std::uint32_t e = offset[a]; e < offset[a + 1]; ++e) {
        const std::uint32_t b = neighbour[e];
        if (removed[b]) continue;
        const std::array<int, 2> reached = {image[a][0] + image_shift(p.x[a], p.x[b], side),
                                            image[a][1] + image_shift(p.y[a], p.y[b], side)};
        if (image[b][0] == kUnseen) {
          image[b] = reached;
          frontier.push_back(b);
        } else if (image[b] != reached) {
          out.percolates = true;
          break;
        }
      }
    }
  }
  return out;
}

Probe relax_and_test(PeriodicWorld& world, const CompressionParams& params) {
  Probe probe;
  probe.phi = world.phi();
  probe.relax = relax(world, params.relax);
  probe.pressure = world.stress().pressure();
  const std::vector<int> count = world.contact_counts();
  double ends = 0.0;
  for (const int c : count) ends += c;
  probe.z = ends / static_cast<double>(count.size());
  probe.backbone = load_bearing(world, world.config().contact.mu > 0.0 ? 2 : 3);
  probe.jammed =
      probe.pressure > params.p_tol * world.config().contact.kn && probe.backbone.percolates;
  return probe;
}

JammingPoint bisect_jamming(PeriodicWorld jammed, double phi_lo, double phi_hi,
                            const CompressionParams& params) {
  if (!(phi_lo < phi_hi)) usage_error("jamming bracket [{}, {}] is empty", phi_lo, phi_hi);
  if (!(params.phi_j_tol > 0.0))
    usage_error("phi_J tolerance must be positive, got {}", params.phi_j_tol);
  JammingPoint out;
  out.phi_lo = phi_lo;
  out.phi_hi = phi_hi;
  while (out.phi_hi - out.phi_lo > params.phi_j_tol) {
    const double mid = 0.5 * (out.phi_lo + out.phi_hi);
    change_phi(jammed, mid, params.rate);
    const Probe probe = relax_and_test(jammed, params);
    (probe.jammed ? out.phi_hi : out.phi_lo) = mid;
    out.probes.push_back(probe);
  }
  return out;
}

JammingScan scan_jamming(PeriodicWorld& world, double phi_max, const CompressionParams& params,
                         const PhiProgress& progress) {
  if (!(params.probe_step > 0.0))
    usage_error("probe grid step must be positive, got {}", params.probe_step);
  JammingScan scan;
  double previous = world.phi();  // the bracket's low end if the first probe is jammed
  for (int k = 0;; ++k) {
    const double phi = params.probe_from + k * params.probe_step;
    if (phi > phi_max) break;
    if (phi <= world.phi()) continue;
    change_phi(world, phi, params.rate, progress);
    PeriodicWorld probed = world;
    scan.grid.push_back(relax_and_test(probed, params));
    if (scan.grid.back().jammed) {
      scan.point = bisect_jamming(std::move(probed), previous, phi, params);
      break;
    }
    previous = phi;
  }
  if (phi_max > world.phi()) change_phi(world, phi_max, params.rate, progress);
  return scan;
}

}  // namespace gn::dem
