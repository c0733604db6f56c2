// Time stepping, wall and pair forces of the DEM world.
#include "gn/dem/world.hpp"

#include <algorithm>
#include <cmath>

#include "gn/core/error.hpp"
#include "integrator.hpp"
#include "pair_forces.hpp"
#include "simd.hpp"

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
  // A pair that drops out is farther apart than R_i + R_j + skin/2, so not touching.
  pairs_ = carry_springs(pairs_, cell_list_pairs(p_, config_.skin));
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
  detail::add_pair_forces(pairs_, p_, law_, config_.dt, detail::PlainSeparation{}, pair_scratch_);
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

GN_DEM_AVX2_CLONES void World::step(const BoxState& box_next) {
  Particles& p = p_;
  const std::size_t n = p.size();
  const double* const weight = weights().data();
  // Rebuild the pair list once some grain has moved more than skin/2 since the last build:
  // then no pair outside the list can have come into contact.
  const bool moved_far =
      detail::kick_drift(n, config_.dt, p.x.data(), p.y.data(), p.theta.data(), p.vx.data(),
                         p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(), p.torque.data(),
                         p.inv_mass.data(), p.inv_inertia.data(), weight, x_ref_.data(),
                         y_ref_.data(), 0.25 * config_.skin * config_.skin);
  box_ = box_next;
  const double box_moved = box_.y - box_ref_y_;
  if (moved_far || stale_lists_ || box_moved * box_moved > 0.25 * config_.skin * config_.skin)
    rebuild_pairs();
  wall_pass();
  pair_forces();
  detail::kick(n, config_.dt, p.vx.data(), p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(),
               p.torque.data(), p.inv_mass.data(), p.inv_inertia.data());
  ++steps_;
}

std::vector<ContactRecord> World::contacts() const {
  std::vector<ContactRecord> out;
  detail::append_pair_contacts(pairs_, p_, detail::PlainSeparation{}, out);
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
  add_contact_counts(pairs_, count);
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
    detail::restore_pair_spring(pairs_, s);
  }
}

double World::kinetic_energy() const { return dem::kinetic_energy(p_); }

}  // namespace gn::dem
