// snapshots / particles / contacts: transactional writes and reads.
#include "gn/store/snapshot_store.hpp"

#include <fmt/format.h>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"

namespace gn::store {
namespace {

constexpr const char* kMetaColumns =
    "snapshot_id, run_id, seq, gamma, phi, sim_time, steps, relax_time, n_particles, n_contacts,"
    " n_rattlers, flags, box_width, box_height, column_height, pressure, z";

SnapshotMeta read_meta(const Statement& st) {
  SnapshotMeta m;
  m.snapshot_id = st.column_int(0);
  m.run_id = st.column_int(1);
  m.seq = st.column_int(2);
  m.gamma = st.column_double(3);
  m.phi = st.column_double(4);
  m.sim_time = st.column_double(5);
  m.steps = st.column_int(6);
  m.relax_time = st.column_double(7);
  m.n_particles = st.column_int(8);
  m.n_contacts = st.column_int(9);
  m.n_rattlers = st.column_int(10);
  m.flags = st.column_int(11);
  m.box_width = st.column_double(12);
  m.box_height = st.column_optional_double(13);
  m.column_height = st.column_optional_double(14);
  m.pressure = st.column_optional_double(15);
  m.z = st.column_optional_double(16);
  return m;
}

}  // namespace

std::int64_t SnapshotStore::insert(const Snapshot& s) {
  const SnapshotMeta& m = s.meta;
  Statement meta(db_,
                 "INSERT INTO snapshots (run_id, seq, gamma, phi, sim_time, steps, relax_time,"
                 " n_particles, n_contacts, n_rattlers, flags, box_width, box_height,"
                 " column_height, pressure, z)"
                 " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  meta.bind(1, m.run_id).bind(2, m.seq).bind(3, m.gamma).bind(4, m.phi).bind(5, m.sim_time);
  meta.bind(6, m.steps).bind(7, m.relax_time).bind(8, m.n_particles).bind(9, m.n_contacts);
  meta.bind(10, m.n_rattlers).bind(11, m.flags).bind(12, m.box_width).bind(13, m.box_height);
  meta.bind(14, m.column_height).bind(15, m.pressure).bind(16, m.z);
  meta.run();
  const std::int64_t id = db_.last_insert_rowid();

  Statement part(db_,
                 "INSERT INTO particles (snapshot_id, particle_id, x, y, r, theta, vx, vy, omega,"
                 " fx, fy, torque) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const ParticleRow& p : s.particles) {
    part.bind(1, id).bind(2, p.id).bind(3, p.x).bind(4, p.y).bind(5, p.r).bind(6, p.theta);
    part.bind(7, p.vx).bind(8, p.vy).bind(9, p.omega).bind(10, p.fx).bind(11, p.fy);
    part.bind(12, p.torque);
    part.run();
  }
  Statement con(db_,
                "INSERT INTO contacts (snapshot_id, i, j, fn, ft, xi, cx, cy)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  for (const ContactRow& c : s.contacts) {
    con.bind(1, id).bind(2, c.i).bind(3, c.j).bind(4, c.fn).bind(5, c.ft).bind(6, c.xi);
    con.bind(7, c.cx).bind(8, c.cy);
    con.run();
  }
  return id;
}

std::int64_t SnapshotStore::write(const Snapshot& s) {
  Transaction tx(db_);
  const std::int64_t id = insert(s);
  tx.commit();
  return id;
}

std::int64_t SnapshotStore::write_final(const Snapshot& s) {
  Transaction tx(db_);
  const std::int64_t id = insert(s);
  RunStore(db_).mark_finished(s.meta.run_id);
  tx.commit();
  return id;
}

Snapshot SnapshotStore::read(std::int64_t snapshot_id) {
  Snapshot s;
  {
    Statement st(db_, fmt::format("SELECT {} FROM snapshots WHERE snapshot_id = ?", kMetaColumns));
    st.bind(1, snapshot_id);
    if (!st.step())
      usage_error("--snapshot {}: database '{}' has no snapshot {}", snapshot_id, db_.path(),
                  snapshot_id);
    s.meta = read_meta(st);
  }
  {
    Statement st(db_,
                 "SELECT particle_id, x, y, r, theta, vx, vy, omega, fx, fy, torque FROM particles"
                 " WHERE snapshot_id = ? ORDER BY particle_id");
    st.bind(1, snapshot_id);
    while (st.step()) {
      s.particles.push_back({st.column_int(0), st.column_double(1), st.column_double(2),
                             st.column_double(3), st.column_double(4), st.column_double(5),
                             st.column_double(6), st.column_double(7), st.column_double(8),
                             st.column_double(9), st.column_double(10)});
    }
  }
  {
    Statement st(db_,
                 "SELECT i, j, fn, ft, xi, cx, cy FROM contacts WHERE snapshot_id = ?"
                 " ORDER BY i, j");
    st.bind(1, snapshot_id);
    while (st.step()) {
      s.contacts.push_back({st.column_int(0), st.column_int(1), st.column_double(2),
                            st.column_double(3), st.column_double(4), st.column_double(5),
                            st.column_double(6)});
    }
  }
  if (static_cast<std::int64_t>(s.particles.size()) != s.meta.n_particles)
    runtime_error("database '{}': snapshot {} has {} particle rows, expected {}", db_.path(),
                  snapshot_id, s.particles.size(), s.meta.n_particles);
  return s;
}

std::optional<Snapshot> SnapshotStore::last(std::int64_t run_id) {
  Statement st(db_, "SELECT snapshot_id FROM snapshots WHERE run_id = ? ORDER BY seq DESC LIMIT 1");
  st.bind(1, run_id);
  if (!st.step()) return std::nullopt;
  const std::int64_t id = st.column_int(0);
  return read(id);
}

std::vector<SnapshotMeta> SnapshotStore::list(std::int64_t run_id) {
  Statement st(db_,
               fmt::format("SELECT {} FROM snapshots WHERE run_id = ? ORDER BY seq", kMetaColumns));
  st.bind(1, run_id);
  std::vector<SnapshotMeta> out;
  while (st.step()) out.push_back(read_meta(st));
  return out;
}

}  // namespace gn::store
