// jamming_probes and runs.phi_j.
#include "gn/store/jamming_store.hpp"

#include "gn/core/error.hpp"

namespace gn::store {

void JammingStore::write(const JammingProbeRow& p) {
  Statement st(db_,
               "INSERT OR REPLACE INTO jamming_probes (run_id, kind, phi, pressure, z, z_backbone,"
               " n_rattlers, percolates, jammed, relax_time, capped)"
               " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  st.bind(1, p.run_id).bind(2, p.kind).bind(3, p.phi).bind(4, p.pressure).bind(5, p.z);
  st.bind(6, p.z_backbone).bind(7, p.n_rattlers).bind(8, static_cast<int>(p.percolates));
  st.bind(9, static_cast<int>(p.jammed)).bind(10, p.relax_time);
  st.bind(11, static_cast<int>(p.capped));
  st.run();
}

std::vector<JammingProbeRow> JammingStore::list(std::int64_t run_id) {
  Statement st(db_,
               "SELECT kind, phi, pressure, z, z_backbone, n_rattlers, percolates, jammed,"
               " relax_time, capped FROM jamming_probes WHERE run_id = ? ORDER BY kind, phi");
  st.bind(1, run_id);
  std::vector<JammingProbeRow> out;
  while (st.step()) {
    JammingProbeRow p;
    p.run_id = run_id;
    p.kind = st.column_text(0);
    p.phi = st.column_double(1);
    p.pressure = st.column_double(2);
    p.z = st.column_double(3);
    p.z_backbone = st.column_double(4);
    p.n_rattlers = st.column_int(5);
    p.percolates = st.column_int(6) != 0;
    p.jammed = st.column_int(7) != 0;
    p.relax_time = st.column_double(8);
    p.capped = st.column_int(9) != 0;
    out.push_back(std::move(p));
  }
  return out;
}

void JammingStore::set_phi_j(std::int64_t run_id, double phi_j) {
  Statement st(db_, "UPDATE runs SET phi_j = ? WHERE run_id = ?");
  st.bind(1, phi_j).bind(2, run_id);
  st.run();
  if (db_.changes() != 1) runtime_error("database '{}' has no run {}", db_.path(), run_id);
}

std::optional<double> JammingStore::phi_j(std::int64_t run_id) {
  Statement st(db_, "SELECT phi_j FROM runs WHERE run_id = ?");
  st.bind(1, run_id);
  if (!st.step()) runtime_error("database '{}' has no run {}", db_.path(), run_id);
  return st.column_optional_double(0);
}

}  // namespace gn::store
