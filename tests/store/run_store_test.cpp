// Labels: the roles the library accepts are exactly the ones the schema's CHECK accepts.
#include "gn/store/run_store.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gn/core/error.hpp"
#include "temp_dir.hpp"

namespace gn::store {
namespace {

using gn::test::TempDir;

/// Writes a label with plain SQL, past RunStore's checks, so that only the schema judges it.
void insert_label(Database& db, std::int64_t run_id, std::string_view role) {
  Statement st(db, "INSERT INTO sweep_runs (run_id, sweep, role, stage) VALUES (?, 's', ?, ?)");
  st.bind(1, run_id).bind(2, role);
  if (role == "anneal")
    st.bind(3, 1);  // an anneal row needs its stage (the other CHECK of sweep_runs)
  else
    st.bind(3, std::nullopt);
  st.run();
}

TEST(Labels, TheSchemaAcceptsEveryRoleTheLibraryKnows) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  for (const std::string_view role : kRoles) {
    const auto run = runs.create("tapsim", 1, "test", {{"role", std::string(role)}}, {});
    EXPECT_NO_THROW(insert_label(db, run, role)) << role;
    EXPECT_TRUE(is_role(role));
  }
}

TEST(Labels, TheSchemaAndTheLibraryRefuseTheSameOtherRoles) {
  TempDir dir;
  Database db(dir.file("r.db"), OpenMode::ReadWrite);
  RunStore runs(db);
  const auto run = runs.create("tapsim", 1, "test", {}, {});
  // Near misses of the real roles as well as a plain stranger: case, plural, a prefix.
  for (const std::string_view role : {"warmup", "Anneal", "measurements", "ref", ""}) {
    EXPECT_FALSE(is_role(role)) << role;
    EXPECT_THROW(insert_label(db, run, role), RuntimeError) << role;  // the CHECK
    EXPECT_THROW(runs.set_label(run, "s", std::string(role), std::nullopt), UsageError) << role;
  }
}

TEST(Labels, TheRefusalNamesTheRoleAndEveryRoleThereIs) {
  try {
    require_role("--role", "warmup");
    FAIL() << "warmup accepted";
  } catch (const UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--role"), std::string::npos) << what;
    EXPECT_NE(what.find("warmup"), std::string::npos) << what;
    for (const std::string_view role : kRoles)
      EXPECT_NE(what.find(role), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gn::store
