// Snapshots: one stored packing with its grains and contacts, written in one transaction.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "gn/store/database.hpp"

namespace gn::store {

/// One row of `particles` (see schemas/001_initial.sql for units and meaning).
struct ParticleRow {
  std::int64_t id;
  double x, y, r, theta, vx, vy, omega, fx, fy, torque;
};

/// One row of `contacts`: j >= 0 a grain, j < 0 a wall (-1 floor, -2 left, -3 right).
struct ContactRow {
  std::int64_t i, j;
  double fn, ft, xi, cx, cy;
};

/// Metadata of one snapshot (the `snapshots` row).
struct SnapshotMeta {
  std::int64_t snapshot_id = 0;  ///< set by write()
  std::int64_t run_id = 0;
  std::int64_t seq = 0;
  double gamma = 0.0;
  double phi = 0.0;
  double sim_time = 0.0;
  std::int64_t steps = 0;
  double relax_time = 0.0;
  std::int64_t n_particles = 0;
  std::int64_t n_contacts = 0;
  std::int64_t n_rattlers = 0;
  std::int64_t flags = 0;
  double box_width = 0.0;
  std::optional<double> box_height;
  std::optional<double> column_height;
  std::optional<double> pressure;  ///< compress: P = Tr(sigma) / 2 [m g / d]
  std::optional<double> z;         ///< 2 E / N over grain-grain contacts
};

/// Bits of SnapshotMeta::flags.
inline constexpr std::int64_t kFlagRelaxCapped = 1;

struct Snapshot {
  SnapshotMeta meta;
  std::vector<ParticleRow> particles;
  std::vector<ContactRow> contacts;
};

class SnapshotStore {
 public:
  explicit SnapshotStore(Database& db) : db_(db) {}

  /// Writes the snapshot, its particles and contacts in one transaction; returns its id.
  /// A crash leaves either the whole snapshot or none of it.
  std::int64_t write(const Snapshot& snapshot);
  /// Writes the snapshot and marks the run finished, atomically.
  std::int64_t write_final(const Snapshot& snapshot);

  [[nodiscard]] Snapshot read(std::int64_t snapshot_id);
  /// The snapshot of `run_id` with the highest seq, if any.
  [[nodiscard]] std::optional<Snapshot> last(std::int64_t run_id);
  /// Metadata of every snapshot of a run, by seq.
  [[nodiscard]] std::vector<SnapshotMeta> list(std::int64_t run_id);

 private:
  std::int64_t insert(const Snapshot& snapshot);
  Database& db_;
};

}  // namespace gn::store
