// Every stored value of a results database in a canonical order, for bit-exact comparisons of
// a resumed run with an uninterrupted one.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "gn/store/database.hpp"

namespace gn::test {

struct Dump {
  std::vector<std::int64_t> ints;
  std::vector<double> reals;
};

/// Appends the rows of `sql`: the first `n_ints` columns as integers, the next `n_reals` as
/// doubles (NULL reads as 0).
inline void dump_rows(store::Database& db, const char* sql, int n_ints, int n_reals, Dump& d) {
  store::Statement st(db, sql);
  while (st.step()) {
    for (int c = 0; c < n_ints; ++c) d.ints.push_back(st.column_int(c));
    for (int c = n_ints; c < n_ints + n_reals; ++c) d.reals.push_back(st.column_double(c));
  }
}

/// Snapshots, particles, contacts and jamming probes of every run, and the runs' phi_J.
inline Dump dump(const std::string& path) {
  store::Database db(path, store::OpenMode::ReadOnly);
  Dump d;
  dump_rows(db,
            "SELECT run_id, seq, n_particles, n_contacts, n_rattlers, steps, flags, phi, "
            "relax_time, box_width, box_height, pressure, z FROM snapshots ORDER BY run_id, seq",
            7, 6, d);
  dump_rows(db,
            "SELECT s.run_id, s.seq, p.particle_id, x, y, r, theta, vx, vy, omega, fx, fy, torque"
            " FROM particles p JOIN snapshots s USING (snapshot_id)"
            " ORDER BY s.run_id, s.seq, p.particle_id",
            3, 10, d);
  dump_rows(db,
            "SELECT s.run_id, s.seq, i, j, fn, ft, xi, cx, cy FROM contacts c"
            " JOIN snapshots s USING (snapshot_id) ORDER BY s.run_id, s.seq, i, j",
            4, 5, d);
  dump_rows(db,
            "SELECT run_id, kind = 'grid', n_rattlers, percolates, jammed, capped, phi, pressure,"
            " z, z_backbone, relax_time FROM jamming_probes ORDER BY run_id, kind, phi",
            6, 5, d);
  dump_rows(db, "SELECT run_id, phi_j FROM runs ORDER BY run_id", 1, 1, d);
  return d;
}

inline void expect_identical(const Dump& a, const Dump& b) {
  ASSERT_EQ(a.ints, b.ints);
  ASSERT_EQ(a.reals.size(), b.reals.size());
  // Bit-for-bit, not within a tolerance: resume must reproduce the uninterrupted run exactly.
  EXPECT_EQ(std::memcmp(a.reals.data(), b.reals.data(), a.reals.size() * sizeof(double)), 0);
}

/// Number of stored snapshots (0 if the database does not exist yet).
inline std::int64_t stored_snapshots(const std::string& path) {
  try {
    store::Database db(path, store::OpenMode::ReadOnly);
    store::Statement st(db, "SELECT count(*) FROM snapshots");
    st.step();
    return st.column_int(0);
  } catch (...) {
    return 0;  // not created yet
  }
}

}  // namespace gn::test
