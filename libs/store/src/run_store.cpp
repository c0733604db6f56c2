// runs / run_params: create, find by parameters, claim after a crash, finish.
#include "gn/store/run_store.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <fstream>
#include <random>

#include "gn/core/error.hpp"

namespace gn::store {

std::string params_key(const Params& params) {
  std::string key;
  for (const auto& [name, value] : params) {
    if (!key.empty()) key += ';';
    key += name;
    key += '=';
    key += value;
  }
  return key;
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string make_uuid() {
  std::random_device rd;
  std::uint8_t b[16];
  for (auto& byte : b) byte = static_cast<std::uint8_t>(rd() & 0xffu);
  b[6] = static_cast<std::uint8_t>((b[6] & 0x0fu) | 0x40u);
  b[8] = static_cast<std::uint8_t>((b[8] & 0x3fu) | 0x80u);
  return fmt::format(
      "{:02x}{:02x}{:02x}{:02x}-{:02x}{:02x}-{:02x}{:02x}-{:02x}{:02x}-"
      "{:02x}{:02x}{:02x}{:02x}{:02x}{:02x}",
      b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14],
      b[15]);
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

namespace {

constexpr const char* kRunColumns =
    "run_id, tool, uuid, seed, code_version, created_at, finished_at, status, params_key, host, "
    "pid, model_identity, build";

RunRecord read_run(const Statement& st) {
  RunRecord r;
  r.run_id = st.column_int(0);
  r.tool = st.column_text(1);
  r.uuid = st.column_text(2);
  r.seed = st.column_int(3);
  r.code_version = st.column_text(4);
  r.created_at = st.column_text(5);
  if (!st.column_is_null(6)) r.finished_at = st.column_text(6);
  r.status = st.column_text(7);
  r.params_key = st.column_text(8);
  r.host = st.column_text(9);
  r.pid = st.column_int(10);
  r.model_identity = st.column_text(11);
  r.build = st.column_text(12);
  return r;
}

bool process_alive(std::int64_t pid) {
  if (pid <= 0 || pid == getpid()) return false;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

std::int64_t RunStore::create(const std::string& tool, std::int64_t seed,
                              const std::string& code_version, const Params& params,
                              const CodeIdentity& code) {
  Transaction tx(db_);
  // Under the write lock: a twin command that chose "new run" at the same moment finds this
  // one (or this one finds the twin's) instead of both starting the same run.
  if (const auto twin = find(tool, params, code.identity))
    runtime_error(
        "run {} with the same parameters was started meanwhile (process {} on {}, "
        "status '{}'); not starting it twice",
        twin->run_id, twin->pid, twin->host, twin->status);
  Statement ins(
      db_,
      "INSERT INTO runs (tool, uuid, seed, code_version, created_at, status, params_key,"
      " host, pid, model_identity, build) VALUES (?, ?, ?, ?, ?, 'running', ?, ?, ?, ?, ?)");
  ins.bind(1, tool).bind(2, make_uuid()).bind(3, seed).bind(4, code_version).bind(5, utc_now());
  ins.bind(6, params_key(params)).bind(7, host_name()).bind(8, static_cast<std::int64_t>(getpid()));
  ins.bind(9, code.identity).bind(10, code.build);
  ins.run();
  const std::int64_t id = db_.last_insert_rowid();
  Statement par(db_, "INSERT INTO run_params (run_id, name, value) VALUES (?, ?, ?)");
  for (const auto& [name, value] : params) {
    par.bind(1, id).bind(2, name).bind(3, value);
    par.run();
  }
  tx.commit();
  return id;
}

std::optional<RunRecord> RunStore::find(const std::string& tool, const Params& params,
                                        const std::string& model_identity) {
  Statement st(db_, fmt::format("SELECT {} FROM runs WHERE tool = ? AND params_key = ? AND "
                                "model_identity = ? AND model_identity <> 'unknown' "
                                "ORDER BY run_id DESC LIMIT 1",
                                kRunColumns));
  st.bind(1, tool).bind(2, params_key(params)).bind(3, model_identity);
  if (!st.step()) return std::nullopt;
  return read_run(st);
}

std::vector<RunRecord> RunStore::find_all(const std::string& tool, const Params& params) {
  Statement st(db_, fmt::format("SELECT {} FROM runs WHERE tool = ? AND params_key = ? "
                                "ORDER BY run_id DESC",
                                kRunColumns));
  st.bind(1, tool).bind(2, params_key(params));
  std::vector<RunRecord> out;
  while (st.step()) out.push_back(read_run(st));
  return out;
}

std::vector<RunRecord> RunStore::find_by_param(const std::string& tool, const std::string& name,
                                               const std::string& value) {
  Statement st(db_, fmt::format("SELECT {} FROM runs WHERE tool = ? AND run_id IN "
                                "(SELECT run_id FROM run_params WHERE name = ? AND value = ?) "
                                "ORDER BY run_id",
                                kRunColumns));
  st.bind(1, tool).bind(2, name).bind(3, value);
  std::vector<RunRecord> out;
  while (st.step()) out.push_back(read_run(st));
  return out;
}

std::optional<RunRecord> RunStore::get(std::int64_t run_id) {
  Statement st(db_, fmt::format("SELECT {} FROM runs WHERE run_id = ?", kRunColumns));
  st.bind(1, run_id);
  if (!st.step()) return std::nullopt;
  return read_run(st);
}

Params RunStore::params(std::int64_t run_id) {
  Statement st(db_, "SELECT name, value FROM run_params WHERE run_id = ?");
  st.bind(1, run_id);
  Params out;
  while (st.step()) out[st.column_text(0)] = st.column_text(1);
  return out;
}

void RunStore::set_transient(std::int64_t run_id, std::int64_t discard) {
  Statement st(db_,
               "INSERT INTO sweep_runs (run_id, discard) VALUES (?, ?)"
               " ON CONFLICT (run_id) DO UPDATE SET discard = excluded.discard");
  st.bind(1, run_id).bind(2, discard);
  st.run();
}

std::int64_t RunStore::transient(std::int64_t run_id) {
  Statement st(db_, "SELECT discard FROM state_runs WHERE run_id = ?");
  st.bind(1, run_id);
  if (!st.step()) usage_error("'{}' has no run {}", db_.path(), run_id);
  return st.column_int(0);
}

bool is_role(std::string_view role) {
  return std::find(std::begin(kRoles), std::end(kRoles), role) != std::end(kRoles);
}

void require_role(std::string_view what, std::string_view role) {
  if (is_role(role)) return;
  std::string roles;
  for (const std::string_view r : kRoles) roles += (roles.empty() ? "" : ", ") + std::string(r);
  usage_error("{} {}: must be one of {}", what, gn::quoted(role), roles);
}

namespace {

void check_sweep_role(const std::string& sweep, const std::string& role) {
  require_role("role", role);
  if (sweep.empty()) usage_error("the sweep name must not be empty");
}

}  // namespace

void RunStore::clear_labels(const std::string& sweep, const std::string& role) {
  check_sweep_role(sweep, role);
  Statement st(db_,
               "UPDATE sweep_runs SET sweep = NULL, role = NULL, stage = NULL"
               " WHERE sweep = ? AND role = ?");
  st.bind(1, sweep).bind(2, role);
  st.run();
}

void RunStore::set_label(std::int64_t run_id, const std::string& sweep, const std::string& role,
                         std::optional<std::int64_t> stage) {
  check_sweep_role(sweep, role);
  if (role == "anneal" && (!stage || *stage < 1))
    usage_error("an anneal run needs its stage (>= 1)");
  if (role != "anneal" && stage) usage_error("only an anneal run has a stage ({} given)", *stage);
  Statement st(db_,
               "INSERT INTO sweep_runs (run_id, sweep, role, stage) VALUES (?, ?, ?, ?)"
               " ON CONFLICT (run_id) DO UPDATE SET sweep = excluded.sweep,"
               " role = excluded.role, stage = excluded.stage");
  st.bind(1, run_id).bind(2, sweep).bind(3, role);
  if (stage)
    st.bind(4, *stage);
  else
    st.bind(4, std::nullopt);
  st.run();
}

bool RunStore::claim(std::int64_t run_id) {
  Transaction tx(db_);
  const auto run = get(run_id);
  if (!run) usage_error("database '{}' has no run {}", db_.path(), run_id);
  if (run->host == host_name() && process_alive(run->pid))
    runtime_error("run {} in '{}' is still being written by process {} on this host", run_id,
                  db_.path(), run->pid);
  // Read under the write lock: the owner may have finished the run and exited since the caller
  // found it 'running'. Taking it over then would write its snapshots a second time.
  if (run->status == "finished") return false;
  Statement up(db_, "UPDATE runs SET host = ?, pid = ? WHERE run_id = ?");
  up.bind(1, host_name()).bind(2, static_cast<std::int64_t>(getpid())).bind(3, run_id);
  up.run();
  tx.commit();
  return true;
}

bool RunStore::remove_if_empty(std::int64_t run_id) {
  Transaction tx(db_);
  Statement used(db_,
                 "SELECT EXISTS (SELECT 1 FROM snapshots WHERE run_id = ?1) OR EXISTS (SELECT 1"
                 " FROM jamming_probes WHERE run_id = ?1)");
  used.bind(1, run_id);
  if (!used.step() || used.column_int(0) != 0) return false;
  Statement params(db_, "DELETE FROM run_params WHERE run_id = ?");
  params.bind(1, run_id);
  params.run();
  Statement run(db_, "DELETE FROM runs WHERE run_id = ?");
  run.bind(1, run_id);
  run.run();
  tx.commit();
  return true;
}

void RunStore::mark_finished(std::int64_t run_id) {
  Statement up(db_, "UPDATE runs SET status = 'finished', finished_at = ? WHERE run_id = ?");
  up.bind(1, utc_now()).bind(2, run_id);
  up.run();
}

}  // namespace gn::store
