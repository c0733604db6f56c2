// Imported frames as snapshot rows: the shift to the store's box, phi, the counts.
#include "imported_snapshot.hpp"

#include <cmath>
#include <numbers>

#include "gn/core/error.hpp"
#include "gn/dem/packing_fraction.hpp"
#include "gn/dem/particles.hpp"
#include "gn/network/packing_import.hpp"

namespace gn::netan {
namespace {

/// x - x0, wrapped into [0, side) for a periodic box.
double to_box(double x, double x0, double side, bool periodic) {
  const double s = x - x0;
  if (!periodic) return s;
  const double w = s - side * std::floor(s / side);
  return w < side ? w : 0.0;  // s slightly below 0 can round up to side
}

}  // namespace

store::Snapshot snapshot_from_frame(const network::ImportedFrame& frame, std::int64_t run_id,
                                    std::int64_t seq) {
  const network::Packing& p = frame.packing;
  const network::ImportBox& b = frame.box;
  if (p.size() == 0) usage_error("frame {} has no grains", frame.timestep);
  const double width = b.x1 - b.x0, height = b.y1 - b.y0;
  store::Snapshot s;
  const auto at = [](const std::vector<double>& v, int k) {
    return v.empty() ? 0.0 : v[static_cast<std::size_t>(k)];
  };
  dem::Particles grains;  // for phi, measured as dem measures it
  for (int k = 0; k < p.size(); ++k) {
    const double x = to_box(p.x[k], b.x0, width, b.periodic);
    const double y = to_box(p.y[k], b.y0, height, b.periodic);
    grains.add(x, y, p.r[k], dem::kUnitDensity);
    s.particles.push_back({k, x, y, p.r[k], 0.0, at(frame.motion.vx, k), at(frame.motion.vy, k),
                           at(frame.motion.omega, k), at(frame.motion.fx, k),
                           at(frame.motion.fy, k), 0.0});
  }
  std::int64_t pairs = 0;
  std::vector<int> grain_contacts(static_cast<std::size_t>(p.size()), 0),
      floor_contacts = grain_contacts;
  for (const network::PackingContact& c : p.contacts) {
    if (c.j < -3)
      usage_error(
          "frame {}: wall id j = {} of grain {}: the store knows -1 (floor), -2 (left) "
          "and -3 (right)",
          frame.timestep, c.j, frame.ids[static_cast<std::size_t>(c.i)]);
    GN_ASSERT(c.point.has_value());
    s.contacts.push_back({c.i, c.j, c.fn, c.ft, 0.0, to_box(c.point->x(), b.x0, width, b.periodic),
                          to_box(c.point->y(), b.y0, height, b.periodic)});
    if (c.j >= 0) {
      ++pairs;
      ++grain_contacts[static_cast<std::size_t>(c.j)];
    }
    ++(c.j == -1 ? floor_contacts : grain_contacts)[static_cast<std::size_t>(c.i)];
  }
  store::SnapshotMeta& m = s.meta;
  m.run_id = run_id;
  m.seq = seq;
  if (const auto g = frame.info.find("gamma"); g != frame.info.end()) {
    char* end = nullptr;
    const double v = std::strtod(g->second.c_str(), &end);
    if (end != g->second.c_str() && *end == '\0' && std::isfinite(v)) m.gamma = v;
  }
  m.sim_time = frame.time.value_or(0.0);
  m.steps = frame.timestep;
  m.n_particles = p.size();
  m.n_contacts = static_cast<std::int64_t>(p.contacts.size());
  for (std::size_t k = 0; k < grain_contacts.size(); ++k)
    m.n_rattlers += grain_contacts[k] == 0 && floor_contacts[k] == 1 ? 1 : 0;
  m.box_width = width;
  if (b.periodic) {
    double area = 0.0;  // the cell's packing fraction, as compress states it
    for (const double r : p.r) area += std::numbers::pi * r * r;
    m.phi = area / (width * height);
    m.box_height = height;
  } else {
    const dem::SlabFraction f = dem::slab_packing_fraction(grains, width, 0.0);
    m.phi = f.phi;
    m.column_height = f.column_height;
  }
  m.z = 2.0 * static_cast<double>(pairs) / static_cast<double>(p.size());
  return s;
}

}  // namespace gn::netan
