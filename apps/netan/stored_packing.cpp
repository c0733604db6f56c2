// Conversion of store rows to network::Packing and per-snapshot regions.
#include "stored_packing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "gn/app/state_rows.hpp"
#include "gn/core/error.hpp"
#include "gn/dem/packing_fraction.hpp"

namespace gn::netan {
namespace {

double parse_double(std::string_view text, std::string_view option, std::string_view whole) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    usage_error("{} '{}': '{}' is not a finite number", option, whole, text);
  return v;
}

}  // namespace

RegionSpec RegionSpec::parse(std::string_view text, std::string_view option) {
  RegionSpec r;
  if (text == "whole") return r;
  if (text == "phi-slab") {
    r.kind = Kind::PhiSlab;
    return r;
  }
  if (text == "force-slab") {
    r.kind = Kind::ForceSlab;
    return r;
  }
  const auto colon = text.find(':');
  if (colon == std::string_view::npos)
    usage_error("{} '{}': expected whole, phi-slab, force-slab or Y0:Y1", option, text);
  r.kind = Kind::Slab;
  r.y0 = parse_double(text.substr(0, colon), option, text);
  r.y1 = parse_double(text.substr(colon + 1), option, text);
  if (!(r.y0 < r.y1)) usage_error("{} '{}': Y0 must be below Y1", option, text);
  return r;
}

std::string RegionSpec::key() const {
  switch (kind) {
    case Kind::Whole:
      return "whole";
    case Kind::PhiSlab:
      return "phi-slab";
    case Kind::ForceSlab:
      return "force-slab";
    case Kind::Slab:
      break;
  }
  return fmt::format("{}:{}", y0, y1);
}

network::Region RegionSpec::resolve(const store::Snapshot& snapshot) const {
  if (snapshot.meta.box_height) return network::Region::whole();
  switch (kind) {
    case Kind::Whole:
      return network::Region::whole();
    case Kind::PhiSlab:
      return phi_slab(snapshot);
    case Kind::ForceSlab:
      return network::Region::slab(kForceSlabLo, kForceSlabHi);
    case Kind::Slab:
      break;
  }
  return network::Region::slab(y0, y1);
}

network::Region phi_slab(const store::Snapshot& snapshot) {
  if (snapshot.particles.empty()) return network::Region::whole();
  // The slab's one definition is the DEM's (the one tapsim stores phi with): equal densities, so
  // kUnitDensity gives the same centre of mass as the run's own masses.
  const dem::Particles grains = app::particles_from_rows(snapshot.particles, dem::kUnitDensity);
  const dem::SlabFraction slab = dem::slab_packing_fraction(grains, snapshot.meta.box_width, 0.0);
  return network::Region::slab(slab.slab_lo, slab.slab_hi);
}

network::Packing packing_from_snapshot(const store::Snapshot& snapshot) {
  network::Packing p;
  const std::size_t n = snapshot.particles.size();
  p.x.reserve(n);
  p.y.reserve(n);
  p.r.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const store::ParticleRow& row = snapshot.particles[k];
    if (row.id != static_cast<std::int64_t>(k))
      runtime_error("snapshot {}: particle ids are not 0..{} (found {} at position {})",
                    snapshot.meta.snapshot_id, n - 1, row.id, k);
    p.x.push_back(row.x);
    p.y.push_back(row.y);
    p.r.push_back(row.r);
  }
  p.contacts.reserve(snapshot.contacts.size());
  for (const store::ContactRow& c : snapshot.contacts) {
    p.contacts.push_back(
        {static_cast<int>(c.i), static_cast<int>(c.j), c.fn, c.ft, Vec2(c.cx, c.cy)});
  }
  if (snapshot.meta.box_height)
    p.periodic_box = Vec2(snapshot.meta.box_width, *snapshot.meta.box_height);
  return p;
}

}  // namespace gn::netan
