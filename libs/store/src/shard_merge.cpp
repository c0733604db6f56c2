// Shard merge: each shard is copied into temp staging tables of the target's connection, then
// merged into the target with set-based SQL that maps the shard's ids to the target's.
//
// Staging rather than ATTACH: the merge of all shards is one transaction, SQLite cannot DETACH
// inside a transaction and attaches at most 10 databases (a paper sweep has 26 shards).
#include "gn/store/shard_merge.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "gn/core/error.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/state_statistics.hpp"

namespace gn::store {
namespace {

/// How a table's rows are identified across databases, i.e. how the merge maps them.
enum class Role {
  Run,            ///< runs: by uuid; run_id is the target's
  RunChild,       ///< rows of a run (run_id), identified by their primary key
  Snapshot,       ///< snapshots: by (run, seq); snapshot_id is the target's
  SnapshotChild,  ///< rows of a snapshot (snapshot_id), copied with new snapshots only
  Analysis,       ///< analyses: by (params, analysis identity); analysis_id is the target's
  Metric,         ///< network_metrics: by (snapshot, analysis)
  MetricChild,    ///< rows of a (snapshot, analysis), copied with new metric rows only
};

struct Table {
  std::string_view name;
  Role role;
};

// Parents before children: the foreign keys hold after every statement.
constexpr Table kTables[] = {
    {"runs", Role::Run},
    {"run_params", Role::RunChild},
    {"jamming_probes", Role::RunChild},
    {"sweep_runs", Role::RunChild},
    {"snapshots", Role::Snapshot},
    {"particles", Role::SnapshotChild},
    {"contacts", Role::SnapshotChild},
    {"analyses", Role::Analysis},
    {"network_metrics", Role::Metric},
    {"polygon_counts", Role::MetricChild},
    {"force_networks", Role::MetricChild},
    {"force_histograms", Role::MetricChild},
};

struct Column {
  std::string name;
  bool primary_key;
};

std::vector<Column> columns(Database& db, std::string_view table) {
  Statement st(db, "SELECT name, pk FROM pragma_table_info(?, 'main') ORDER BY cid");
  st.bind(1, table);
  std::vector<Column> out;
  while (st.step()) out.push_back({st.column_text(0), st.column_int(1) > 0});
  GN_ASSERT(!out.empty());
  return out;
}

std::string staged(std::string_view table) { return fmt::format("temp.s_{}", table); }

/// `INSERT INTO main.T (columns but `skip`) SELECT <x.column or its replacement> FROM
/// temp.s_T x <tail>`: the shard's rows with the target's ids.
std::string insert_from_stage(Database& db, std::string_view table,
                              const std::map<std::string, std::string>& replace,
                              std::string_view skip, std::string_view tail) {
  std::string names, values;
  for (const auto& c : columns(db, table)) {
    if (c.name == skip) continue;
    if (!names.empty()) {
      names += ", ";
      values += ", ";
    }
    names += c.name;
    const auto r = replace.find(c.name);
    values += r != replace.end() ? r->second : "x." + c.name;
  }
  return fmt::format("INSERT INTO main.{} ({}) SELECT {} FROM {} x {}", table, names, values,
                     staged(table), tail);
}

/// `NOT EXISTS (a target row with the same primary key)`, with the mapped key values.
std::string absent_from_target(Database& db, std::string_view table,
                               const std::map<std::string, std::string>& replace) {
  std::string cond;
  for (const auto& c : columns(db, table)) {
    if (!c.primary_key) continue;
    if (!cond.empty()) cond += " AND ";
    const auto r = replace.find(c.name);
    cond += fmt::format("t.{} = {}", c.name, r != replace.end() ? r->second : "x." + c.name);
  }
  return fmt::format("NOT EXISTS (SELECT 1 FROM main.{} t WHERE {})", table, cond);
}

std::int64_t count(Database& db, const std::string& sql) {
  Statement st(db, sql);
  st.step();
  return st.column_int(0);
}

std::int64_t run_changes(Database& db, const std::string& sql) {
  db.exec(sql);
  return db.changes();
}

/// Copies every row of each table of `shard` into its staging table of `target`.
void stage(Database& shard, Database& target) {
  for (const auto& t : kTables) {
    std::string names, marks;
    for (const auto& c : columns(target, t.name)) {
      names += (names.empty() ? "" : ", ") + c.name;
      marks += marks.empty() ? "?" : ", ?";
    }
    Statement read(shard, fmt::format("SELECT {} FROM main.{}", names, t.name));
    Statement write(target,
                    fmt::format("INSERT INTO {} ({}) VALUES ({})", staged(t.name), names, marks));
    const int n = read.column_count();
    while (read.step()) {
      for (int k = 0; k < n; ++k) write.bind_column(k + 1, read, k);
      write.run();
    }
  }
}

void create_staging(Database& target) {
  for (const auto& t : kTables) {
    target.exec(fmt::format("CREATE TEMP TABLE s_{0} AS SELECT * FROM main.{0} WHERE 0", t.name));
  }
  // Shard id -> target id; fresh = 1 when the merge inserted the row (its children follow).
  target.exec(
      "CREATE TEMP TABLE m_run (old INTEGER PRIMARY KEY, new INTEGER NOT NULL, fresh INTEGER);"
      "CREATE TEMP TABLE m_snapshot (old INTEGER PRIMARY KEY, new INTEGER NOT NULL, fresh "
      "INTEGER);"
      "CREATE TEMP TABLE m_analysis (old INTEGER PRIMARY KEY, new INTEGER NOT NULL);"
      "CREATE TEMP TABLE m_metric (old_snapshot INTEGER, old_analysis INTEGER, new_snapshot "
      "INTEGER, new_analysis INTEGER, PRIMARY KEY (old_snapshot, old_analysis));");
}

void clear_staging(Database& target) {
  for (const auto& t : kTables) target.exec(fmt::format("DELETE FROM {}", staged(t.name)));
  target.exec(
      "DELETE FROM temp.m_run; DELETE FROM temp.m_snapshot; DELETE FROM temp.m_analysis; "
      "DELETE FROM temp.m_metric;");
}

/// Runs: new uuids inserted, every shard run mapped, init-run rewritten to the target's ids
/// (with the params_key it is part of), finished state carried over.
void merge_runs(Database& db, const std::string& shard, MergeCounts& counts) {
  const auto run_cols = columns(db, "runs");
  db.exec(
      "INSERT INTO temp.m_run SELECT x.run_id, 0, x.uuid NOT IN (SELECT uuid FROM main.runs)"
      " FROM temp.s_runs x");
  counts.runs += run_changes(db, insert_from_stage(db, "runs", {}, "run_id",
                                                   "WHERE x.uuid NOT IN (SELECT uuid FROM "
                                                   "main.runs) ORDER BY x.run_id"));
  db.exec(
      "UPDATE temp.m_run SET new = (SELECT r.run_id FROM main.runs r JOIN temp.s_runs x USING "
      "(uuid) WHERE x.run_id = m_run.old)");

  const auto dangling =
      count(db, fmt::format("SELECT count(*) FROM temp.s_run_params WHERE name = "
                            "'{}' AND CAST(value AS INTEGER) NOT IN (SELECT old FROM "
                            "temp.m_run)",
                            kInitRunParam));
  if (dangling > 0)
    usage_error("shard '{}': {} {} parameter(s) name a run that is not in the shard", shard,
                dangling, kInitRunParam);
  db.exec(fmt::format(
      "UPDATE temp.s_run_params SET value = (SELECT CAST(m.new AS TEXT) FROM temp.m_run m WHERE "
      "m.old = CAST(s_run_params.value AS INTEGER)) WHERE name = '{}'",
      kInitRunParam));
  {
    // Every run's key from its (rewritten) parameters, params_key() being its one definition:
    // the comparison below then sees any difference of parameters, not only of the stored key.
    Statement runs(db, "SELECT run_id FROM temp.s_runs");
    Statement params(db, "SELECT name, value FROM temp.s_run_params WHERE run_id = ?");
    Statement set_key(db, "UPDATE temp.s_runs SET params_key = ? WHERE run_id = ?");
    while (runs.step()) {
      Params p;
      params.bind(1, runs.column_int(0));
      while (params.step()) p[params.column_text(0)] = params.column_text(1);
      params.reset();
      set_key.bind(1, params_key(p)).bind(2, runs.column_int(0));
      set_key.run();
    }
  }
  db.exec(
      "UPDATE main.runs AS r SET params_key = x.params_key FROM temp.s_runs x JOIN temp.m_run m "
      "ON m.old = x.run_id WHERE m.fresh AND r.run_id = m.new");

  Statement conflict(db,
                     "SELECT x.uuid FROM temp.s_runs x JOIN main.runs r USING (uuid) WHERE "
                     "x.tool IS NOT r.tool OR x.seed IS NOT r.seed OR x.params_key IS NOT "
                     "r.params_key OR x.model_identity IS NOT r.model_identity LIMIT 1");
  if (conflict.step())
    usage_error(
        "shard '{}': run {} has other parameters or another model identity than the run of that "
        "uuid in '{}'",
        shard, conflict.column_text(0), db.path());

  // A run the target has as running and the shard as finished: the shard's row wins (status,
  // finished_at, phi_J, the host that finished it); run_id, uuid and params_key are the target's.
  std::string set;
  for (const auto& c : run_cols) {
    if (c.name == "run_id" || c.name == "uuid" || c.name == "params_key") continue;
    set += fmt::format("{}{} = x.{}", set.empty() ? "" : ", ", c.name, c.name);
  }
  counts.finished += run_changes(
      db, fmt::format("UPDATE main.runs AS r SET {} FROM temp.s_runs x WHERE x.uuid = r.uuid AND "
                      "r.status = 'running' AND x.status = 'finished'",
                      set));

  const std::map<std::string, std::string> run_id = {{"run_id", "m.new"}};
  for (const auto& t : kTables) {
    if (t.role != Role::RunChild) continue;
    db.exec(insert_from_stage(
        db, t.name, run_id, "",
        "JOIN temp.m_run m ON m.old = x.run_id WHERE " + absent_from_target(db, t.name, run_id)));
  }
}

/// Snapshots: (run, seq) already in the target must be equal in every column; new ones are
/// inserted with their grains and contacts.
void merge_snapshots(Database& db, const std::string& shard, MergeCounts& counts) {
  std::string differs;
  for (const auto& c : columns(db, "snapshots")) {
    if (c.name == "snapshot_id" || c.name == "run_id") continue;
    differs += fmt::format("{}x.{} IS NOT t.{}", differs.empty() ? "" : " OR ", c.name, c.name);
  }
  const std::string same_slot =
      "JOIN temp.m_run m ON m.old = x.run_id JOIN main.snapshots t ON t.run_id = m.new AND t.seq "
      "= x.seq";
  Statement conflict(db, fmt::format("SELECT m.new, x.seq FROM temp.s_snapshots x {} WHERE {} "
                                     "LIMIT 1",
                                     same_slot, differs));
  if (conflict.step())
    usage_error("shard '{}': snapshot seq {} of run {} differs from the one in '{}'", shard,
                conflict.column_int(1), conflict.column_int(0), db.path());
  db.exec(fmt::format(
      "INSERT INTO temp.m_snapshot SELECT x.snapshot_id, t.snapshot_id, 0 FROM temp.s_snapshots "
      "x {}",
      same_slot));
  counts.snapshots += run_changes(
      db, insert_from_stage(db, "snapshots", {{"run_id", "m.new"}}, "snapshot_id",
                            "JOIN temp.m_run m ON m.old = x.run_id WHERE x.snapshot_id NOT IN "
                            "(SELECT old FROM temp.m_snapshot) ORDER BY x.snapshot_id"));
  db.exec(fmt::format(
      "INSERT INTO temp.m_snapshot SELECT x.snapshot_id, t.snapshot_id, 1 FROM temp.s_snapshots "
      "x {} WHERE x.snapshot_id NOT IN (SELECT old FROM temp.m_snapshot)",
      same_slot));
  for (const auto& t : kTables) {
    if (t.role != Role::SnapshotChild) continue;
    db.exec(insert_from_stage(db, t.name, {{"snapshot_id", "m.new"}}, "",
                              "JOIN temp.m_snapshot m ON m.old = x.snapshot_id WHERE m.fresh"));
  }
}

/// Analyses by parameters and analysis identity (two analyses of one key made by different
/// code stay two), then the metric rows of (snapshot, analysis) pairs the target lacks.
void merge_metrics(Database& db, MergeCounts& counts) {
  counts.analyses += run_changes(
      db, insert_from_stage(db, "analyses", {}, "analysis_id",
                            "WHERE NOT EXISTS (SELECT 1 FROM main.analyses t WHERE t.params = "
                            "x.params AND t.analysis_identity = x.analysis_identity) ORDER BY "
                            "x.analysis_id"));
  db.exec(
      "INSERT INTO temp.m_analysis SELECT x.analysis_id, a.analysis_id FROM temp.s_analyses x "
      "JOIN main.analyses a USING (params, analysis_identity)");
  db.exec(
      "INSERT INTO temp.m_metric SELECT x.snapshot_id, x.analysis_id, s.new, a.new FROM "
      "temp.s_network_metrics x JOIN temp.m_snapshot s ON s.old = x.snapshot_id JOIN "
      "temp.m_analysis a ON a.old = x.analysis_id WHERE NOT EXISTS (SELECT 1 FROM "
      "main.network_metrics t WHERE t.snapshot_id = s.new AND t.analysis_id = a.new)");
  const std::map<std::string, std::string> ids = {{"snapshot_id", "m.new_snapshot"},
                                                  {"analysis_id", "m.new_analysis"}};
  const std::string pairs =
      "JOIN temp.m_metric m ON m.old_snapshot = x.snapshot_id AND m.old_analysis = x.analysis_id";
  for (const auto& t : kTables) {
    if (t.role != Role::Metric && t.role != Role::MetricChild) continue;
    const auto added = run_changes(db, insert_from_stage(db, t.name, ids, "", pairs));
    if (t.role == Role::Metric) counts.metrics += added;
  }
}

}  // namespace

const std::vector<std::string_view>& merged_tables() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> v;
    for (const auto& t : kTables) v.push_back(t.name);
    v.push_back("state_statistics");  // computed from the merged rows, not copied
    return v;
  }();
  return names;
}

void check_shard(const std::string& path) {
  Database shard(path, OpenMode::ReadOnly);
  Statement st(shard, "PRAGMA quick_check");
  std::string result;
  try {
    if (st.step()) result = st.column_text(0);
  } catch (const RuntimeError& e) {
    result = e.what();
  }
  if (result != "ok") usage_error("shard '{}' is corrupt: {}", path, result);
}

MergeCounts merge_shards(
    Database& target, const std::vector<std::string>& shards,
    const std::function<void(std::size_t, std::size_t, const std::string&)>& on_shard) {
  {
    Statement st(target,
                 "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE "
                 "'sqlite_%' ORDER BY name");
    const auto& known = merged_tables();
    while (st.step()) {
      const auto name = st.column_text(0);
      if (std::find(known.begin(), known.end(), name) == known.end())
        runtime_error("database '{}': the merge does not know table '{}'", target.path(), name);
    }
  }
  MergeCounts counts;
  Transaction tx(target);
  create_staging(target);
  for (std::size_t k = 0; k < shards.size(); ++k) {
    if (on_shard) on_shard(k + 1, shards.size(), shards[k]);
    Database shard(shards[k], OpenMode::ReadOnly);
    clear_staging(target);
    stage(shard, target);
    merge_runs(target, shards[k], counts);
    merge_snapshots(target, shards[k], counts);
    merge_metrics(target, counts);
  }
  for (const auto& t : kTables) target.exec(fmt::format("DROP TABLE {}", staged(t.name)));
  target.exec(
      "DROP TABLE temp.m_run; DROP TABLE temp.m_snapshot; DROP TABLE temp.m_analysis; DROP TABLE "
      "temp.m_metric");
  refresh_state_statistics(target);
  tx.commit();
  return counts;
}

}  // namespace gn::store
