// jamming_probes and runs.phi_j: what a compress run found while looking for phi_J.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gn/store/database.hpp"

namespace gn::store {

/// One row of `jamming_probes` (schemas/003_compress.sql has the meaning of each column).
struct JammingProbeRow {
  std::int64_t run_id = 0;
  std::string kind;  ///< "grid" or "bisect"
  double phi = 0.0;
  double pressure = 0.0;
  double z = 0.0;
  double z_backbone = 0.0;
  std::int64_t n_rattlers = 0;
  bool percolates = false;
  bool jammed = false;
  double relax_time = 0.0;
  bool capped = false;
};

class JammingStore {
 public:
  explicit JammingStore(Database& db) : db_(db) {}

  /// Writes a probe; a probe with the same (run, kind, phi) is replaced. A resumed run redoes
  /// the probes made after its last snapshot, and being deterministic writes the same values.
  void write(const JammingProbeRow& probe);
  /// The probes of a run by kind, then phi.
  [[nodiscard]] std::vector<JammingProbeRow> list(std::int64_t run_id);
  /// Stores phi_J of a run (runs.phi_j).
  void set_phi_j(std::int64_t run_id, double phi_j);
  [[nodiscard]] std::optional<double> phi_j(std::int64_t run_id);

 private:
  Database& db_;
};

}  // namespace gn::store
