// Packing validation, duplicate-contact merging and minimum-image separations.
#include "gn/network/packing.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "gn/core/error.hpp"

namespace gn::network {

void validate(const Packing& p) {
  const std::size_t n = p.x.size();
  if (p.y.size() != n || p.r.size() != n) {
    usage_error("packing: {} x, {} y and {} r values; the arrays must have the same length", n,
                p.y.size(), p.r.size());
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(p.x[k]) || !std::isfinite(p.y[k])) {
      usage_error("packing: grain {} has a non-finite position ({}, {})", k, p.x[k], p.y[k]);
    }
    if (!(p.r[k] > 0.0) || !std::isfinite(p.r[k])) {
      usage_error("packing: grain {} has radius {}; radii must be positive", k, p.r[k]);
    }
  }
  if (p.periodic_box &&
      !(p.periodic_box->x() > 0.0 && p.periodic_box->y() > 0.0 &&
        std::isfinite(p.periodic_box->x()) && std::isfinite(p.periodic_box->y()))) {
    usage_error("packing: periodic box {} x {} must have positive finite sides",
                p.periodic_box->x(), p.periodic_box->y());
  }
  const int ni = static_cast<int>(n);
  for (std::size_t k = 0; k < p.contacts.size(); ++k) {
    const PackingContact& c = p.contacts[k];
    if (c.i < 0 || c.i >= ni || c.j >= ni) {
      usage_error("packing: contact {} ({}, {}) refers to a grain outside 0..{}", k, c.i, c.j,
                  ni - 1);
    }
    if (c.i == c.j) usage_error("packing: contact {} is a self-contact of grain {}", k, c.i);
    if (!(c.fn >= 0.0) || !std::isfinite(c.fn) || !std::isfinite(c.ft)) {
      usage_error(
          "packing: contact {} ({}, {}) has forces F_n = {}, F_t = {}; need finite F_n >= 0", k,
          c.i, c.j, c.fn, c.ft);
    }
  }
}

std::size_t canonicalize_contacts(Packing& p) {
  // Key: unordered grain pair (lo, hi), or (grain, wall id) for walls; a wall id, cast to
  // 32 unsigned bits, is >= 2^31 and so never collides with a grain index.
  const auto key = [](const PackingContact& c) {
    const int a = c.j >= 0 && c.j < c.i ? c.j : c.i;
    const int b = c.j >= 0 && c.j < c.i ? c.i : c.j;
    return (std::uint64_t{static_cast<std::uint32_t>(a)} << 32U) |
           std::uint64_t{static_cast<std::uint32_t>(b)};
  };
  std::unordered_map<std::uint64_t, std::size_t> kept;
  kept.reserve(p.contacts.size());
  std::vector<PackingContact> out;
  out.reserve(p.contacts.size());
  for (const PackingContact& c : p.contacts) {
    const auto [it, inserted] = kept.try_emplace(key(c), out.size());
    if (inserted) {
      out.push_back(c);
    } else if (c.fn > out[it->second].fn) {
      out[it->second] = c;
    }
  }
  const std::size_t removed = p.contacts.size() - out.size();
  p.contacts = std::move(out);
  return removed;
}

Vec2 centre_separation(const Packing& p, int a, int b) {
  Vec2 d(p.x[b] - p.x[a], p.y[b] - p.y[a]);
  if (p.periodic_box) {
    const Vec2& box = *p.periodic_box;
    d.x() -= box.x() * std::nearbyint(d.x() / box.x());
    d.y() -= box.y() * std::nearbyint(d.y() / box.y());
  }
  return d;
}

Vec2 pair_contact_offset(const Packing& p, int i, int j) {
  const Vec2 d = centre_separation(p, i, j);
  const double dist = d.norm();
  const Vec2 n = -d / dist;
  return Vec2(-(p.r[i] - 0.5 * (p.r[i] + p.r[j] - dist)) * n);
}

}  // namespace gn::network
