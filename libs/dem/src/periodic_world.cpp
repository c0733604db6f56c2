// Time stepping, affine box changes and measurements of the periodic world.
#include "gn/dem/periodic_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gn/core/error.hpp"
#include "integrator.hpp"
#include "pair_forces.hpp"
#include "separation.hpp"
#include "simd.hpp"

namespace gn::dem {
namespace {

/// Any coordinate brought into [0, side).
double wrap_coordinate(double x, double side) {
  if (x >= 0.0 && x < side) return x;
  x -= side * std::floor(x / side);
  if (x >= side) x -= side;  // rounding of the line above
  return x < 0.0 ? 0.0 : x;
}

/// Centres at most one side outside [0, side) scaled by `scale` (1 when the box is not
/// changing) and brought back into [0, side), their reference positions scaled and shifted
/// alike (so the displacements x - ref are unchanged). When x + side rounds to side (x a hair
/// below 0) the second pass takes it to 0, a rounding away from its value. Two passes of
/// branch-free selects: GCC vectorises each (not one loop with both, nor `x >= side`, whose
/// select it keeps as a branch under -ftrapping-math; `x - side >= 0` is the same test, as
/// the difference of two distinct doubles never rounds to 0).
GN_DEM_AVX2_CLONES void scale_and_wrap(std::size_t n, double scale, double side,
                                       double* __restrict x, double* __restrict xr,
                                       double* __restrict y, double* __restrict yr) {
  for (std::size_t k = 0; k < n; ++k) {
    const double vx = x[k] * scale, vy = y[k] * scale;
    const double ux = vx < 0.0 ? side : 0.0;
    const double uy = vy < 0.0 ? side : 0.0;
    x[k] = vx + ux;
    xr[k] = xr[k] * scale + ux;
    y[k] = vy + uy;
    yr[k] = yr[k] * scale + uy;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = x[k] - side >= 0.0 ? side : 0.0;
    const double dy = y[k] - side >= 0.0 ? side : 0.0;
    x[k] -= dx;
    xr[k] -= dx;
    y[k] -= dy;
    yr[k] -= dy;
  }
}

}  // namespace

PeriodicWorld::PeriodicWorld(const PeriodicConfig& config, Particles particles, double side,
                             bool forces_valid)
    : config_(config), law_{config.contact}, p_(std::move(particles)), side_(side) {
  if (p_.size() == 0) usage_error("a periodic world needs at least one grain");
  r_max_ = *std::max_element(p_.r.begin(), p_.r.end());
  check_side(side);
  if (!(config_.drag >= 0.0)) usage_error("drag must be >= 0, got {}", config_.drag);
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_.x[k] = wrap_coordinate(p_.x[k], side_);
    p_.y[k] = wrap_coordinate(p_.y[k], side_);
    grain_area_ += std::numbers::pi * p_.r[k] * p_.r[k];
  }
  no_weight_.assign(p_.size(), 0.0);
  rebuild_pairs();
  if (!forces_valid) evaluate_forces();
}

void PeriodicWorld::check_side(double side) const {
  // Cells of the neighbour search must hold a pair's only image within reach.
  const double min_side = 2.0 * (2.0 * r_max_ + config_.skin);
  if (!(side > min_side))
    usage_error("periodic box side {} is too small: it must exceed {} (2 (2 R_max + skin))", side,
                min_side);
}

void PeriodicWorld::rebuild_pairs() {
  pairs_ = carry_springs(pairs_, periodic_cell_list_pairs(p_, side_, config_.skin));
  x_ref_ = p_.x;
  y_ref_ = p_.y;
  side_ref_ = side_;
  ++rebuilds_;
}

double PeriodicWorld::displacement_limit(double side) const {
  // A pair left out at the rebuild was at least a + skin apart (a = R_i + R_j <= 2 R_max).
  // The affine map scales that by s = side/side_ref and grain displacements u from the
  // (mapped) reference positions are added, so the pair is at least s (a + skin) - 2|u|
  // apart: it cannot touch while |u| <= (s (a + skin) - a)/2. For s < 1 the worst case is
  // a = 2 R_max; a growing box (s >= 1) only separates pairs, so skin/2 holds.
  const double s = side / side_ref_;
  if (s >= 1.0) return 0.5 * config_.skin;
  return 0.5 * (s * config_.skin - (1.0 - s) * 2.0 * r_max_);
}

bool PeriodicWorld::moved_beyond(double limit) const {
  if (limit <= 0.0) return true;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double dx = p_.x[k] - x_ref_[k], dy = p_.y[k] - y_ref_[k];
    if (dx * dx + dy * dy > limit * limit) return true;
  }
  return false;
}

void PeriodicWorld::remap(double side) {
  const double scale = side / side_;
  scale_and_wrap(p_.size(), scale, side, p_.x.data(), x_ref_.data(), p_.y.data(), y_ref_.data());
  side_ = side;
}

void PeriodicWorld::add_drag() {
  const double c = config_.drag;
  if (c == 0.0) return;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_.fx[k] -= c * p_.vx[k] / p_.inv_mass[k];
    p_.fy[k] -= c * p_.vy[k] / p_.inv_mass[k];
    p_.torque[k] -= c * p_.omega[k] / p_.inv_inertia[k];
  }
}

void PeriodicWorld::evaluate_forces() {
  std::fill(p_.fx.begin(), p_.fx.end(), 0.0);
  std::fill(p_.fy.begin(), p_.fy.end(), 0.0);
  std::fill(p_.torque.begin(), p_.torque.end(), 0.0);
  add_drag();
  // dt = 0: the springs keep their length (no time passes), only the Coulomb cap applies.
  detail::add_pair_forces(pairs_, p_, law_, 0.0, detail::MinimumImage(side_), pair_scratch_);
}

void PeriodicWorld::step() { step(side_); }

GN_DEM_AVX2_CLONES void PeriodicWorld::step(double side_next) {
  if (side_next != side_) check_side(side_next);
  Particles& p = p_;
  const std::size_t n = p.size();
  // The displacement test runs before the affine map of this step, which scales the
  // displacements by side_next/side: allow for it when the box grows.
  const double scale = side_next / side_;
  double limit = displacement_limit(side_next);
  if (scale > 1.0) limit /= scale;
  const double limit2 = limit > 0.0 ? limit * limit : -1.0;  // -1: rebuild whatever moved
  const bool moved_far = detail::kick_drift(
      n, config_.dt, p.x.data(), p.y.data(), p.theta.data(), p.vx.data(), p.vy.data(),
      p.omega.data(), p.fx.data(), p.fy.data(), p.torque.data(), p.inv_mass.data(),
      p.inv_inertia.data(), no_weight_.data(), x_ref_.data(), y_ref_.data(), limit2);
  remap(side_next);  // (scale 1 when the side stays: the centres are only wrapped)
  if (moved_far) rebuild_pairs();
  add_drag();
  detail::add_pair_forces(pairs_, p_, law_, config_.dt, detail::MinimumImage(side_), pair_scratch_);
  detail::kick(n, config_.dt, p.vx.data(), p.vy.data(), p.omega.data(), p.fx.data(), p.fy.data(),
               p.torque.data(), p.inv_mass.data(), p.inv_inertia.data());
  ++steps_;
}

void PeriodicWorld::set_side(double side) {
  check_side(side);
  remap(side);
  if (moved_beyond(displacement_limit(side_))) rebuild_pairs();
  evaluate_forces();
}

void PeriodicWorld::set_drag(double drag) {
  if (!(drag >= 0.0)) usage_error("drag must be >= 0, got {}", drag);
  config_.drag = drag;
}

const Particles& PeriodicWorld::particles() const { return p_; }
const PeriodicConfig& PeriodicWorld::config() const { return config_; }
std::uint64_t PeriodicWorld::steps() const { return steps_; }
void PeriodicWorld::set_steps(std::uint64_t steps) { steps_ = steps; }

double PeriodicWorld::phi() const { return grain_area_ / (side_ * side_); }

std::vector<ContactRecord> PeriodicWorld::contacts() const {
  std::vector<ContactRecord> out;
  detail::append_pair_contacts(pairs_, p_, detail::MinimumImage(side_), out);
  for (ContactRecord& c : out) {
    c.cx = wrap_coordinate(c.cx, side_);
    c.cy = wrap_coordinate(c.cy, side_);
  }
  return out;
}

std::vector<int> PeriodicWorld::contact_counts() const {
  std::vector<int> count(p_.size(), 0);
  add_contact_counts(pairs_, count);
  return count;
}

void PeriodicWorld::restore_springs(const std::vector<ContactRecord>& stored) {
  for (const ContactRecord& s : stored) {
    if (s.j < 0)
      runtime_error("stored contact ({}, {}) is with a wall: a periodic box has none", s.i, s.j);
    detail::restore_pair_spring(pairs_, s);
  }
}

Stress PeriodicWorld::stress() const {
  Stress s;
  const detail::MinimumImage image(side_);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (!pairs_.touching[k]) continue;
    const std::uint32_t i = pairs_.i[k], j = pairs_.j[k];
    double lx = p_.x[i] - p_.x[j], ly = p_.y[i] - p_.y[j];
    image(lx, ly);
    const double d = std::sqrt(lx * lx + ly * ly);
    const double nx = lx / d, ny = ly / d;
    const double fn = pairs_.fn[k], ft = pairs_.ft[k];
    const double fx = fn * nx - ft * ny, fy = fn * ny + ft * nx;
    s.xx += lx * fx;
    s.xy += lx * fy;
    s.yx += ly * fx;
    s.yy += ly * fy;
  }
  const double area = side_ * side_;
  s.xx /= area;
  s.xy /= area;
  s.yx /= area;
  s.yy /= area;
  return s;
}

double PeriodicWorld::kinetic_energy() const { return dem::kinetic_energy(p_); }

double PeriodicWorld::max_speed() const {
  double v2 = 0.0;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const double spin = p_.r[k] * p_.omega[k];
    v2 = std::max({v2, p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k], spin * spin});
  }
  return std::sqrt(v2);
}

Vec2 PeriodicWorld::momentum() const {
  double px = 0.0, py = 0.0;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    px += p_.vx[k] / p_.inv_mass[k];
    py += p_.vy[k] / p_.inv_mass[k];
  }
  return Vec2(px, py);
}

}  // namespace gn::dem
