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
  wall_touching_.assign(p_.size(), 0);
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
  box_ref_y_ = box_.y;
  // Grains within R + skin of a wall. Until the next rebuild no grain moves more than skin/2
  // and the box (floor) moves less than skin/2, so no other grain can reach a wall.
  wall_candidates_.clear();
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double reach = p_.r[k] + config_.skin;
    if (p_.y[k] - box_.y < reach || p_.x[k] < reach || config_.width - p_.x[k] < reach ||
        wall_touching_[k])
      wall_candidates_.push_back(static_cast<std::uint32_t>(k));
  }
  stale_lists_ = false;
  ++rebuilds_;
}

void World::wall_forces(std::size_t k) {
  // Floor at y = box.y (n = +y, t = -x), walls at x = 0 (n = +x, t = +y) and
  // x = width (n = -x, t = -y); all move with the box velocity (0, box.v). Each branch is
  // F = fn n + ft t written out for its n; torque on the grain -R ft.
  const double r = p_.r[k];
  const double dt = config_.dt;
  WallSpring* const s = &walls_[3 * k];
  const double x = p_.x[k], y = p_.y[k];
  const double spin = r * p_.omega[k];
  const double floor_overlap = r - (y - box_.y);
  if (floor_overlap > 0.0) {
    const ContactForce f =
        law_.evaluate({floor_overlap, p_.vy[k] - box_.v, -p_.vx[k] - spin}, dt, s[kFloor].xi);
    s[kFloor] = {s[kFloor].xi, f.fn, f.ft, true};
    p_.fx[k] -= f.ft;
    p_.fy[k] += f.fn;
    p_.torque[k] -= r * f.ft;
  } else if (s[kFloor].touching) {
    s[kFloor] = WallSpring{};
  }
  const double left_overlap = r - x;
  if (left_overlap > 0.0) {
    const ContactForce f =
        law_.evaluate({left_overlap, p_.vx[k], (p_.vy[k] - box_.v) - spin}, dt, s[kLeft].xi);
    s[kLeft] = {s[kLeft].xi, f.fn, f.ft, true};
    p_.fx[k] += f.fn;
    p_.fy[k] += f.ft;
    p_.torque[k] -= r * f.ft;
  } else if (s[kLeft].touching) {
    s[kLeft] = WallSpring{};
  }
  const double right_overlap = r - (config_.width - x);
  if (right_overlap > 0.0) {
    const ContactForce f =
        law_.evaluate({right_overlap, -p_.vx[k], -(p_.vy[k] - box_.v) - spin}, dt, s[kRight].xi);
    s[kRight] = {s[kRight].xi, f.fn, f.ft, true};
    p_.fx[k] -= f.fn;
    p_.fy[k] -= f.ft;
    p_.torque[k] -= r * f.ft;
  } else if (s[kRight].touching) {
    s[kRight] = WallSpring{};
  }
  wall_touching_[k] =
      static_cast<std::uint8_t>(s[kFloor].touching | s[kLeft].touching | s[kRight].touching);
}

void World::pair_forces() {
  // Local copies: the stores into the pair records below could otherwise alias the law's
  // parameters, which the compiler would then reload for every pair.
  const double dt = config_.dt;
  const ContactLaw law = law_;
  int coincident = 0;  // checked after the loop, so the loop needs no exception path
  double* __restrict const fx = p_.fx.data();
  double* __restrict const fy = p_.fy.data();
  double* __restrict const tq = p_.torque.data();
  const double* __restrict const x = p_.x.data();
  const double* __restrict const y = p_.y.data();
  const double* __restrict const vx = p_.vx.data();
  const double* __restrict const vy = p_.vy.data();
  const double* __restrict const w = p_.omega.data();
  const double* __restrict const rad = p_.r.data();
  for (Pair& c : pairs_) {
    const std::uint32_t i = c.i, j = c.j;
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double reach = rad[i] + rad[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 >= reach * reach) {
      if (c.touching) c = Pair{i, j, 0.0, 0.0, 0.0, false};
      continue;
    }
    coincident |= static_cast<int>(d2 == 0.0);
    const double d = std::sqrt(d2);
    const double inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const ContactKinematics kin{reach - d, dvx * nx + dvy * ny,
                                -dvx * ny + dvy * nx - (rad[i] * w[i] + rad[j] * w[j])};
    double xi = c.xi;
    const ContactForce f = law.evaluate(kin, dt, xi);
    c.xi = xi;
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
  if (coincident) {
    for (const Pair& c : pairs_) {
      const double dx = x[c.i] - x[c.j], dy = y[c.i] - y[c.j];
      if (dx * dx + dy * dy == 0.0)
        runtime_error("particles {} and {} have the same centre", c.i, c.j);
    }
  }
}

const std::vector<double>& World::weights() {
  if (!weights_valid_) {
    weight_.resize(p_.size());
    for (std::size_t k = 0; k < p_.size(); ++k) weight_[k] = config_.gravity / p_.inv_mass[k];
    weights_valid_ = true;
  }
  return weight_;
}

void World::wall_pass() {
  const double width = config_.width, floor_y = box_.y;
  for (const std::uint32_t k : wall_candidates_) {
    const double r = p_.r[k], x = p_.x[k];
    // (The same expressions as the overlaps in wall_forces, so no contact is ever skipped.)
    const bool near_wall =
        (r - (p_.y[k] - floor_y) > 0.0) | (r - x > 0.0) | (r - (width - x) > 0.0);
    if (near_wall || wall_touching_[k]) wall_forces(k);
  }
}

void World::compute_forces() {
  const std::vector<double>& weight = weights();
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_.fx[k] = 0.0;
    p_.fy[k] = -weight[k];
    p_.torque[k] = 0.0;
  }
  wall_pass();
  pair_forces();
}

namespace {

/// First half of a velocity-Verlet step for arrays of length n: v += F/m dt/2, x += v dt;
/// then the forces are reset to gravity alone (fused here to save a pass). Returns whether some
/// grain is now farther than sqrt(limit2) from its reference position.
bool kick_drift(std::size_t n, double dt, double* __restrict x, double* __restrict y,
                double* __restrict th, double* __restrict vx, double* __restrict vy,
                double* __restrict w, double* __restrict fx, double* __restrict fy,
                double* __restrict tq, const double* __restrict im, const double* __restrict ii,
                const double* __restrict weight, const double* __restrict xr,
                const double* __restrict yr, double limit2) {
  const double half = 0.5 * dt;
  double far = 0.0;  // count of grains beyond the limit, as a double to vectorise with the rest
  for (std::size_t k = 0; k < n; ++k) {
    vx[k] += half * fx[k] * im[k];
    vy[k] += half * fy[k] * im[k];
    w[k] += half * tq[k] * ii[k];
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    th[k] += dt * w[k];
    fx[k] = 0.0;
    fy[k] = -weight[k];
    tq[k] = 0.0;
    const double ddx = x[k] - xr[k], ddy = y[k] - yr[k];
    far += ddx * ddx + ddy * ddy > limit2 ? 1.0 : 0.0;
  }
  return far > 0.0;
}

/// Second half of a velocity-Verlet step: v += F/m dt/2.
void kick(std::size_t n, double dt, double* __restrict vx, double* __restrict vy,
          double* __restrict w, const double* __restrict fx, const double* __restrict fy,
          const double* __restrict tq, const double* __restrict im, const double* __restrict ii) {
  const double half = 0.5 * dt;
  for (std::size_t k = 0; k < n; ++k) {
    vx[k] += half * fx[k] * im[k];
    vy[k] += half * fy[k] * im[k];
    w[k] += half * tq[k] * ii[k];
  }
}

}  // namespace

void World::step(const BoxState& box_next) {
  Particles& p = p_;
  const std::size_t n = p.size();
  const double* const weight = weights().data();
  // Rebuild the pair list once some grain has moved more than skin/2 since the last build:
  // then no pair outside the list can have come into contact.
  const bool moved_far =
      kick_drift(n, config_.dt, p.x.data(), p.y.data(), p.theta.data(), p.vx.data(), p.vy.data(),
                 p.omega.data(), p.fx.data(), p.fy.data(), p.torque.data(), p.inv_mass.data(),
                 p.inv_inertia.data(), weight, x_ref_.data(), y_ref_.data(),
                 0.25 * config_.skin * config_.skin);
  box_ = box_next;
  const double box_moved = box_.y - box_ref_y_;
  if (moved_far || stale_lists_ || box_moved * box_moved > 0.25 * config_.skin * config_.skin)
    rebuild_pairs();
  wall_pass();
  pair_forces();
  kick(n, config_.dt, p.vx.data(), p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(),
       p.torque.data(), p.inv_mass.data(), p.inv_inertia.data());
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
  stale_lists_ = true;  // the wall candidates must include the restored wall contacts
  for (const ContactRecord& s : stored) {
    if (s.j < 0) {
      const int w = -1 - s.j;
      if (w > kRight || s.i < 0 || static_cast<std::size_t>(s.i) >= p_.size())
        runtime_error("stored contact ({}, {}) names no grain or wall", s.i, s.j);
      walls_[3 * static_cast<std::size_t>(s.i) + static_cast<std::size_t>(w)] =
          WallSpring{s.xi, s.fn, s.ft, true};
      wall_touching_[static_cast<std::size_t>(s.i)] = 1;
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
