// Time stepping, wall and pair forces of the DEM world.
#include "gn/dem/world.hpp"

#include <algorithm>
#include <cmath>

#include "gn/core/error.hpp"

namespace gn::dem {
namespace {

constexpr int kFloor = 0, kLeft = 1, kRight = 2;

}  // namespace

World::World(const WorldConfig& config, Particles particles, BoxState box, bool forces_valid)
    : config_(config), law_{config.contact}, p_(std::move(particles)), box_(box) {
  walls_.assign(3 * p_.size(), WallSpring{});
  rebuild_pairs();
  if (!forces_valid) compute_forces();
}

void World::rebuild_pairs() {
  const auto fresh = cell_list_pairs(p_, config_.skin);
  std::vector<Pair> next;
  next.reserve(fresh.size());
  // Both lists are sorted by (i, j): carry the spring of every pair that survives.
  // A pair that drops out is farther apart than R_i + R_j + skin/2, so not touching.
  auto old = pairs_.begin();
  for (const auto& [i, j] : fresh) {
    while (old != pairs_.end() && (old->i < i || (old->i == i && old->j < j))) {
      GN_ASSERT(!old->touching);
      ++old;
    }
    if (old != pairs_.end() && old->i == i && old->j == j) {
      next.push_back(*old);
      ++old;
    } else {
      next.push_back(Pair{i, j, 0.0, 0.0, 0.0, false});
    }
  }
  pairs_ = std::move(next);
  x_ref_ = p_.x;
  y_ref_ = p_.y;
  ++rebuilds_;
}

bool World::needs_rebuild() const {
  const double half_skin2 = 0.25 * config_.skin * config_.skin;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double dx = p_.x[k] - x_ref_[k], dy = p_.y[k] - y_ref_[k];
    if (dx * dx + dy * dy > half_skin2) return true;
  }
  return false;
}

void World::wall_forces(std::size_t k) {
  const double r = p_.r[k];
  const double dt = config_.dt;
  // Floor at y = box.y (n = +y, t = -x), walls at x = 0 (n = +x, t = +y) and
  // x = width (n = -x, t = -y); all move with the box velocity (0, box.v).
  const double vy_rel = p_.vy[k] - box_.v;
  const double overlap[3] = {r - (p_.y[k] - box_.y), r - p_.x[k], r - (config_.width - p_.x[k])};
  const double vn[3] = {vy_rel, p_.vx[k], -p_.vx[k]};
  const double vt_lin[3] = {-p_.vx[k], vy_rel, -vy_rel};
  const double nx[3] = {0.0, 1.0, -1.0}, ny[3] = {1.0, 0.0, 0.0};
  for (int w = kFloor; w <= kRight; ++w) {
    WallSpring& s = walls_[3 * k + static_cast<std::size_t>(w)];
    if (overlap[w] <= 0.0) {
      s = WallSpring{};
      continue;
    }
    const ContactKinematics kin{overlap[w], vn[w], vt_lin[w] - r * p_.omega[k]};
    const ContactForce f = law_.evaluate(kin, dt, s.xi);
    s.fn = f.fn;
    s.ft = f.ft;
    s.touching = true;
    // F = fn n + ft t with t = (-n_y, n_x).
    p_.fx[k] += f.fn * nx[w] - f.ft * ny[w];
    p_.fy[k] += f.fn * ny[w] + f.ft * nx[w];
    p_.torque[k] -= r * f.ft;
  }
}

void World::pair_forces() {
  const double dt = config_.dt;
  double* const fx = p_.fx.data();
  double* const fy = p_.fy.data();
  double* const tq = p_.torque.data();
  const double* const x = p_.x.data();
  const double* const y = p_.y.data();
  const double* const vx = p_.vx.data();
  const double* const vy = p_.vy.data();
  const double* const w = p_.omega.data();
  const double* const rad = p_.r.data();
  for (Pair& c : pairs_) {
    const std::uint32_t i = c.i, j = c.j;
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double reach = rad[i] + rad[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) {
      if (c.touching) c = Pair{i, j, 0.0, 0.0, 0.0, false};
      continue;
    }
    if (d2 == 0.0) runtime_error("particles {} and {} have the same centre", i, j);
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const ContactKinematics kin{reach - d, dvx * nx + dvy * ny,
                                -dvx * ny + dvy * nx - (rad[i] * w[i] + rad[j] * w[j])};
    const ContactForce f = law_.evaluate(kin, dt, c.xi);
    c.fn = f.fn;
    c.ft = f.ft;
    c.touching = true;
    const double fxc = f.fn * nx - f.ft * ny;
    const double fyc = f.fn * ny + f.ft * nx;
    fx[i] += fxc;
    fy[i] += fyc;
    fx[j] -= fxc;
    fy[j] -= fyc;
    tq[i] -= rad[i] * f.ft;
    tq[j] -= rad[j] * f.ft;
  }
}

void World::compute_forces() {
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_.fx[k] = 0.0;
    p_.fy[k] = -config_.gravity / p_.inv_mass[k];
    p_.torque[k] = 0.0;
    wall_forces(k);
  }
  pair_forces();
}

void World::step(const BoxState& box_next) {
  const double dt = config_.dt, half = 0.5 * config_.dt;
  const std::size_t n = p_.size();
  for (std::size_t k = 0; k < n; ++k) {
    p_.vx[k] += half * p_.fx[k] * p_.inv_mass[k];
    p_.vy[k] += half * p_.fy[k] * p_.inv_mass[k];
    p_.omega[k] += half * p_.torque[k] * p_.inv_inertia[k];
    p_.x[k] += dt * p_.vx[k];
    p_.y[k] += dt * p_.vy[k];
    p_.theta[k] += dt * p_.omega[k];
  }
  box_ = box_next;
  if (needs_rebuild()) rebuild_pairs();
  compute_forces();
  for (std::size_t k = 0; k < n; ++k) {
    p_.vx[k] += half * p_.fx[k] * p_.inv_mass[k];
    p_.vy[k] += half * p_.fy[k] * p_.inv_mass[k];
    p_.omega[k] += half * p_.torque[k] * p_.inv_inertia[k];
  }
  ++steps_;
}

std::vector<ContactRecord> World::contacts() const {
  std::vector<ContactRecord> out;
  for (const Pair& c : pairs_) {
    if (!c.touching) continue;
    const double dx = p_.x[c.i] - p_.x[c.j], dy = p_.y[c.i] - p_.y[c.j];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double overlap = p_.r[c.i] + p_.r[c.j] - d;
    // Contact point: on the line of centres, in the middle of the overlap.
    const double a = (p_.r[c.i] - 0.5 * overlap) / d;
    out.push_back({static_cast<std::int32_t>(c.i), static_cast<std::int32_t>(c.j), c.fn, c.ft, c.xi,
                   p_.x[c.i] - a * dx, p_.y[c.i] - a * dy});
  }
  for (std::size_t k = 0; k < p_.size(); ++k) {
    for (int w = kFloor; w <= kRight; ++w) {
      const WallSpring& s = walls_[3 * k + static_cast<std::size_t>(w)];
      if (!s.touching) continue;
      const double r = p_.r[k];
      double cx = p_.x[k], cy = p_.y[k];
      if (w == kFloor) cy = 0.5 * (box_.y + p_.y[k] - r);
      if (w == kLeft) cx = 0.5 * (p_.x[k] - r);
      if (w == kRight) cx = 0.5 * (config_.width + p_.x[k] + r);
      out.push_back({static_cast<std::int32_t>(k), -1 - w, s.fn, s.ft, s.xi, cx, cy});
    }
  }
  return out;
}

std::vector<int> World::contact_counts() const {
  std::vector<int> count(p_.size(), 0);
  for (const Pair& c : pairs_) {
    if (!c.touching) continue;
    ++count[c.i];
    ++count[c.j];
  }
  for (std::size_t k = 0; k < p_.size(); ++k)
    for (int w = kFloor; w <= kRight; ++w)
      if (walls_[3 * k + static_cast<std::size_t>(w)].touching) ++count[k];
  return count;
}

void World::restore_springs(const std::vector<ContactRecord>& stored) {
  for (const ContactRecord& s : stored) {
    if (s.j < 0) {
      const int w = -1 - s.j;
      if (w > kRight || s.i < 0 || static_cast<std::size_t>(s.i) >= p_.size())
        runtime_error("stored contact ({}, {}) names no grain or wall", s.i, s.j);
      walls_[3 * static_cast<std::size_t>(s.i) + static_cast<std::size_t>(w)] =
          WallSpring{s.xi, s.fn, s.ft, true};
      continue;
    }
    const auto key = IndexPair(static_cast<std::uint32_t>(s.i), static_cast<std::uint32_t>(s.j));
    const auto it =
        std::lower_bound(pairs_.begin(), pairs_.end(), key, [](const Pair& c, const IndexPair& k) {
          return c.i < k.first || (c.i == k.first && c.j < k.second);
        });
    if (it == pairs_.end() || it->i != key.first || it->j != key.second)
      runtime_error("stored contact ({}, {}) is not between neighbouring grains", s.i, s.j);
    it->xi = s.xi;
    it->fn = s.fn;
    it->ft = s.ft;
    it->touching = true;
  }
}

double World::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    e += 0.5 * (p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k]) / p_.inv_mass[k];
    e += 0.5 * p_.omega[k] * p_.omega[k] / p_.inv_inertia[k];
  }
  return e;
}

}  // namespace gn::dem
