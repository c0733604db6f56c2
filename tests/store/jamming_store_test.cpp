// jamming_probes and runs.phi_j: round trip, replacement of a redone probe, foreign keys.
#include "gn/store/jamming_store.hpp"

#include <gtest/gtest.h>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::TempDir;

JammingProbeRow probe(std::int64_t run, const char* kind, double phi, bool jammed) {
  JammingProbeRow p;
  p.run_id = run;
  p.kind = kind;
  p.phi = phi;
  p.pressure = jammed ? 12.5 : 1e-9;
  p.z = 3.9;
  p.z_backbone = jammed ? 4.1 : 0.0;
  p.n_rattlers = 17;
  p.percolates = jammed;
  p.jammed = jammed;
  p.relax_time = 8.25;
  p.capped = false;
  return p;
}

TEST(JammingStore, ProbesRoundTripAndARedoneProbeReplacesTheOld) {
  TempDir dir;
  Database db(dir.file("j.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("compress", 1, "test", {{"n", "8"}}, {});
  JammingStore store(db);
  store.write(probe(run, "grid", 0.84, true));
  store.write(probe(run, "grid", 0.83, false));
  store.write(probe(run, "bisect", 0.835, false));
  auto redo = probe(run, "grid", 0.84, true);
  redo.relax_time = 9.5;
  store.write(redo);
  const auto rows = store.list(run);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].kind, "bisect");
  EXPECT_EQ(rows[1].phi, 0.83);
  EXPECT_FALSE(rows[1].jammed);
  EXPECT_EQ(rows[2].phi, 0.84);
  EXPECT_TRUE(rows[2].jammed && rows[2].percolates);
  EXPECT_EQ(rows[2].relax_time, 9.5);
  EXPECT_EQ(rows[2].n_rattlers, 17);
}

TEST(JammingStore, PhiJIsNullUntilSetAndRefusesAnUnknownRun) {
  TempDir dir;
  Database db(dir.file("j.db"), OpenMode::ReadWrite);
  const auto run = RunStore(db).create("compress", 1, "test", {{"n", "8"}}, {});
  JammingStore store(db);
  EXPECT_FALSE(store.phi_j(run).has_value());
  store.set_phi_j(run, 0.8412);
  EXPECT_EQ(store.phi_j(run), 0.8412);
  EXPECT_THROW(store.set_phi_j(run + 1, 0.8), RuntimeError);
  EXPECT_THROW(store.write(probe(run + 1, "grid", 0.8, false)), RuntimeError);
}

}  // namespace
}  // namespace gn::store
