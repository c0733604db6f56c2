// Time stepping, wall and pair forces of the DEM world.
#include "gn/dem/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "gn/core/error.hpp"
#include "integrator.hpp"
#include "pair_forces.hpp"
#include "simd.hpp"

namespace gn::dem {
namespace {

constexpr int kFloor = 0, kLeft = 1, kRight = 2;

// The skin of the next lists, from how many steps the last ones lasted, between widest / 4
// and widest. While grains fly and rain down a wide skin makes lists last (a rebuild costs as
// much as several steps of a dilute bed); in a bed at rest, where lists last thousands of
// steps, a narrow one tracks fewer pairs that do not touch (at skin 0.1 d more than half of
// them), and each costs the force loop a distance test. Measured on one tap of the 512-grain
// bed against the fixed skin: 6.5% less time at Gamma = 1, 2.8% at Gamma = 4, no loss at
// Gamma = 30 (docs/studies/tap-time.md).
// Which pairs the lists hold beyond the touching ones changes no force, so the skin changes
// when the lists are rebuilt, never a trajectory.
double next_skin(double skin, std::uint64_t lasted, double widest) {
  constexpr std::uint64_t kLong = 1000, kShort = 300;
  if (lasted >= kLong) return std::max(0.25 * widest, 0.5 * skin);
  if (lasted < kShort) return std::min(widest, 2.0 * skin);
  return skin;
}

}  // namespace

World::World(const WorldConfig& config, Particles particles, BoxState box, bool forces_valid)
    : config_(config),
      law_{config.contact},
      p_(std::move(particles)),
      box_(box),
      skin_(config.skin) {
  walls_.assign(3 * p_.size(), WallSpring{});
  rebuild_pairs();
  if (!forces_valid) compute_forces();
}

void World::rebuild_pairs() {
  skin_ = next_skin(skin_, lists_age_, config_.skin);
  lists_age_ = 0;
  // A pair that drops out is farther apart than R_i + R_j + skin_, so not touching.
  pairs_ = carry_springs(pairs_, cell_list_pairs(p_, skin_));
  x_ref_ = p_.x;
  y_ref_ = p_.y;
  box_ref_y_ = box_.y;
  // Per wall, the grains within R + skin of it or touching it. Until the next rebuild no grain
  // moves more than skin/2 and the box (floor) moves less than skin/2, so no other grain can
  // reach the wall.
  for (std::vector<std::uint32_t>& list : wall_candidates_) list.clear();
  constexpr double kFar = std::numeric_limits<double>::infinity();
  floor_gap_ = left_gap_ = right_gap_ = kFar;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double reach = p_.r[k] + skin_;
    const WallSpring* const s = &walls_[3 * k];
    const auto id = static_cast<std::uint32_t>(k);
    const double to_floor = p_.y[k] - box_.y, to_right = config_.width - p_.x[k];
    if (to_floor < reach || s[kFloor].touching)
      wall_candidates_[kFloor].push_back(id);
    else
      floor_gap_ = std::min(floor_gap_, to_floor - p_.r[k]);
    if (p_.x[k] < reach || s[kLeft].touching)
      wall_candidates_[kLeft].push_back(id);
    else
      left_gap_ = std::min(left_gap_, p_.x[k] - p_.r[k]);
    if (to_right < reach || s[kRight].touching)
      wall_candidates_[kRight].push_back(id);
    else
      right_gap_ = std::min(right_gap_, to_right - p_.r[k]);
  }
  shift_x_ = shift_y_ = 0.0;
  stale_lists_ = false;
  ++rebuilds_;
}

// When the lists hold. Every grain k is within h = skin/2 of its reference position shifted by
// the common displacement u = (shift_x_, shift_y_): x_k = x_ref_k + u + e_k, |e_k| <= h.
// * Pairs: a pair not in the list was at least R_i + R_j + skin apart at the rebuild; the
//   common part u cancels in r_i - r_j, so it is still at least R_i + R_j + skin - |e_i| - |e_j|
//   >= R_i + R_j apart: not touching. (With u = 0 this is the usual Verlet-list rule.)
// * Walls: a grain that is no candidate of the floor had y - y_box - R >= floor_gap_ at the
//   rebuild; now y - y_box - R >= floor_gap_ + u_y - h - (y_box - box_ref_y_), so it cannot touch
//   the floor while that bound is >= 0; likewise x - R >= left_gap_ + u_x - h for the left wall
//   and (width - x) - R >= right_gap_ - u_x - h for the right one.
// A bed thrown up by a tap (and the bed riding on the moving box) moves as a whole, several
// skins between rebuilds; following u, the lists last until the grains move apart or near a
// wall. Which non-touching pairs the list holds does not change any force (only touching pairs
// contribute, in (i, j) order), so this changes when the lists are rebuilt, never a trajectory.
GN_DEM_AVX2_CLONES bool World::lists_hold(bool moved_far) {
  const double h = 0.5 * skin_;
  const auto walls_hold = [this, h] {
    const double box_moved = box_.y - box_ref_y_;
    return floor_gap_ + shift_y_ - h - box_moved >= 0.0 && left_gap_ + shift_x_ - h >= 0.0 &&
           right_gap_ - shift_x_ - h >= 0.0;
  };
  if (!moved_far && walls_hold()) return true;
  // Some grain left its shifted reference, or u is out of date for a wall: centre u on the
  // displacements since the rebuild (the middle of their range per axis) and keep the lists if
  // every grain is within h of it and the walls hold with it.
  const Particles& p = p_;
  const std::size_t n = p.size();
  if (n == 0) return walls_hold();
  const detail::DisplacementRange r =
      detail::displacement_range(n, p.x.data(), p.y.data(), x_ref_.data(), y_ref_.data());
  const double ux = 0.5 * (r.lo_x + r.hi_x), uy = 0.5 * (r.lo_y + r.hi_y);
  if (detail::any_beyond(n, p.x.data(), p.y.data(), x_ref_.data(), y_ref_.data(), h * h, ux, uy))
    return false;
  shift_x_ = ux;
  shift_y_ = uy;
  return walls_hold();
}

template <int W>
void World::wall_forces() {
  // Floor at y = box.y (n = +y, t = -x), walls at x = 0 (n = +x, t = +y) and
  // x = width (n = -x, t = -y); all move with the box velocity (0, box.v). Each wall's
  // F = fn n + ft t is written out for its n; torque on the grain -R ft. The walls take turns
  // (floor, left, right), so each grain still adds its wall forces in that order.
  const double dt = config_.dt, floor_y = box_.y, box_v = box_.v, width = config_.width;
  for (const std::uint32_t k : wall_candidates_[W]) {
    const double r = p_.r[k];
    WallSpring& s = walls_[3 * k + W];
    double overlap;
    if constexpr (W == kFloor) {
      overlap = r - (p_.y[k] - floor_y);
    } else if constexpr (W == kLeft) {
      overlap = r - p_.x[k];
    } else {
      overlap = r - (width - p_.x[k]);
    }
    if (!(overlap > 0.0)) {
      if (s.touching) s = WallSpring{};
      continue;
    }
    const double spin = r * p_.omega[k];
    ContactKinematics kin{};
    if constexpr (W == kFloor) {
      kin = {overlap, p_.vy[k] - box_v, -p_.vx[k] - spin};
    } else if constexpr (W == kLeft) {
      kin = {overlap, p_.vx[k], (p_.vy[k] - box_v) - spin};
    } else {
      kin = {overlap, -p_.vx[k], -(p_.vy[k] - box_v) - spin};
    }
    const ContactForce f = law_.evaluate(kin, dt, s.xi);
    s = {s.xi, f.fn, f.ft, true};
    if constexpr (W == kFloor) {
      p_.fx[k] -= f.ft;
      p_.fy[k] += f.fn;
    } else if constexpr (W == kLeft) {
      p_.fx[k] += f.fn;
      p_.fy[k] += f.ft;
    } else {
      p_.fx[k] -= f.fn;
      p_.fy[k] -= f.ft;
    }
    p_.torque[k] -= r * f.ft;
  }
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
  wall_forces<kFloor>();
  wall_forces<kLeft>();
  wall_forces<kRight>();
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

void World::step(const BoxState& box_next) {
  open_step(box_next);
  close_step();
}

GN_DEM_AVX2_CLONES void World::open_step(const BoxState& box_next) {
  Particles& p = p_;
  const std::size_t n = p.size();
  const double* const weight = weights().data();
  const auto kick_drift = [&](auto kick_first) {
    return detail::kick_drift<decltype(kick_first)::value>(
        n, config_.dt, p.x.data(), p.y.data(), p.theta.data(), p.vx.data(), p.vy.data(),
        p.omega.data(), p.fx.data(), p.fy.data(), p.torque.data(), p.inv_mass.data(),
        p.inv_inertia.data(), weight, x_ref_.data(), y_ref_.data(), 0.25 * skin_ * skin_, shift_x_,
        shift_y_);
  };
  // Rebuild the pair list once some grain has moved more than skin/2 since the last build:
  // then no pair outside the list can have come into contact.
  const bool moved_far =
      kick_pending_ ? kick_drift(std::true_type{}) : kick_drift(std::false_type{});
  kick_pending_ = false;  // a step that throws below leaves the world as step() would
  box_ = box_next;
  ++lists_age_;
  if (stale_lists_ || !lists_hold(moved_far)) rebuild_pairs();
  wall_pass();
  pair_forces();
  kick_pending_ = true;
  ++steps_;
}

GN_DEM_AVX2_CLONES void World::close_step() {
  if (!kick_pending_) return;
  Particles& p = p_;
  detail::kick(p.size(), config_.dt, p.vx.data(), p.vy.data(), p.omega.data(), p.fx.data(),
               p.fy.data(), p.torque.data(), p.inv_mass.data(), p.inv_inertia.data());
  kick_pending_ = false;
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
      continue;
    }
    detail::restore_pair_spring(pairs_, s);
  }
}

double World::kinetic_energy() const { return dem::kinetic_energy(particles()); }

}  // namespace gn::dem
