// Field-by-field copies between dem::Particles / ContactRecord and store rows.
#include "gn/app/state_rows.hpp"

#include "gn/core/error.hpp"

namespace gn::app {

std::vector<store::ParticleRow> particle_rows(const dem::Particles& p) {
  std::vector<store::ParticleRow> rows;
  rows.reserve(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    rows.push_back({static_cast<std::int64_t>(k), p.x[k], p.y[k], p.r[k], p.theta[k], p.vx[k],
                    p.vy[k], p.omega[k], p.fx[k], p.fy[k], p.torque[k]});
  }
  return rows;
}

std::vector<store::ContactRow> contact_rows(const std::vector<dem::ContactRecord>& contacts) {
  std::vector<store::ContactRow> rows;
  rows.reserve(contacts.size());
  for (const auto& c : contacts) rows.push_back({c.i, c.j, c.fn, c.ft, c.xi, c.cx, c.cy});
  return rows;
}

dem::Particles particles_from_rows(const std::vector<store::ParticleRow>& rows, double density) {
  dem::Particles p;
  p.resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    if (row.id != static_cast<std::int64_t>(k))
      runtime_error("stored particle ids are not 0..{} (found {} at position {})", rows.size() - 1,
                    row.id, k);
    p.x[k] = row.x;
    p.y[k] = row.y;
    p.r[k] = row.r;
    p.theta[k] = row.theta;
    p.vx[k] = row.vx;
    p.vy[k] = row.vy;
    p.omega[k] = row.omega;
    p.fx[k] = row.fx;
    p.fy[k] = row.fy;
    p.torque[k] = row.torque;
  }
  p.set_masses(density);
  return p;
}

std::vector<dem::ContactRecord> contacts_from_rows(const std::vector<store::ContactRow>& rows) {
  std::vector<dem::ContactRecord> out;
  out.reserve(rows.size());
  for (const auto& r : rows)
    out.push_back({static_cast<std::int32_t>(r.i), static_cast<std::int32_t>(r.j), r.fn, r.ft, r.xi,
                   r.cx, r.cy});
  return out;
}

}  // namespace gn::app
