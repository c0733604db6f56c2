// Force moment tensor from contact forces and contact geometry (compression positive).
#include "gn/network/force_moment.hpp"

#include <cmath>

namespace gn::network {

namespace {

Vec2 minimum_image(Vec2 d, const std::optional<Vec2>& box) {
  if (box) {
    d.x() -= box->x() * std::nearbyint(d.x() / box->x());
    d.y() -= box->y() * std::nearbyint(d.y() / box->y());
  }
  return d;
}

Vec2 force_on_i(const PackingContact& c, const Vec2& n) {
  const Vec2 t(-n.y(), n.x());
  return c.fn * n + c.ft * t;
}

}  // namespace

void ForceMomentTensor::run() {
  validate(packing_);
  sigma_.setZero();
  n_contacts_ = 0;
  n_wall_skipped_ = 0;
  const Packing& p = packing_;
  const auto inside = [&](int g) { return region_.contains(p.x[g], p.y[g]); };
  for (const PackingContact& c : p.contacts) {
    const bool in_i = inside(c.i);
    const Vec2 xi(p.x[c.i], p.y[c.i]);
    if (c.j < 0) {
      if (!in_i) continue;
      if (!c.point) {
        ++n_wall_skipped_;
        continue;
      }
      const Vec2 r = minimum_image(*c.point - xi, p.periodic_box);
      const Vec2 n = -r.normalized();
      sigma_ -= r * force_on_i(c, n).transpose();
      ++n_contacts_;
      continue;
    }
    const bool in_j = inside(c.j);
    if (!in_i && !in_j) continue;
    const Vec2 d = centre_separation(p, c.i, c.j);  // from i to j
    const double dist = d.norm();
    const Vec2 n = -d / dist;
    const Vec2 ri =
        c.point ? minimum_image(*c.point - xi, p.periodic_box) : pair_contact_offset(p, c.i, c.j);
    const Vec2 f = force_on_i(c, n);
    if (in_i) sigma_ -= ri * f.transpose();
    if (in_j) sigma_ += (ri - d) * f.transpose();
    ++n_contacts_;
  }
}

}  // namespace gn::network
