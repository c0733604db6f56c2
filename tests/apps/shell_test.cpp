// The tools in real shell pipelines (bash -c): data on stdout, messages on stderr, "-" for
// streams, a broken pipe ending quietly, a full disk or a size limit failing with one line and
// no partial file. Every pipeline's numbers are checked against the database.
#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "gn/store/database.hpp"
#include "gn/store/snapshot_store.hpp"
#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using test::count_lines;
using test::ProcessResult;
using test::run_process;
using test::TempDir;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  return lines;
}

/// Runs `script` with bash (pipefail) in `dir`, with $tapsim, $netan and $bed (24 grains in a
/// 4.39 d box, the arguments of a small tapsim run) defined.
ProcessResult sh(const TempDir& dir, const std::string& script) {
  const std::string prelude =
      "set -o pipefail\ntapsim=$1 netan=$2 bed='--n 24 --width 4.39'\ncd \"$3\"\n";
  return run_process(
      {"/bin/bash", "-c", prelude + script, "bash", GN_TAPSIM, GN_NETAN, dir.file("")},
      dir.file("sh"));
}

/// Two tapped runs (Gamma 4 and 2, 3 taps each: 4 snapshots each), analysed.
class Shell : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shared_ = new TempDir;
    const auto r = sh(*shared_,
                      "$tapsim --db s.db $bed --gamma 4 --taps 3 -q && "
                      "$tapsim --db s.db $bed --gamma 2 --taps 3 -q && "
                      "$netan analyze --db s.db -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(r.out, "1\n2\n");
  }
  static void TearDownTestSuite() {
    delete shared_;
    shared_ = nullptr;
  }
  void SetUp() override { std::filesystem::copy_file(shared_->file("s.db"), dir_.file("s.db")); }
  static TempDir* shared_;
  TempDir dir_;
};
TempDir* Shell::shared_ = nullptr;

store::Snapshot stored(const TempDir& dir, std::int64_t snapshot_id) {
  store::Database db(dir.file("s.db"), store::OpenMode::ReadOnly);
  return store::SnapshotStore(db).read(snapshot_id);
}

TEST(ShellPipeline, TheRunIdOnStdoutFeedsNetanAnalyzeThroughXargs) {
  TempDir dir;
  const auto r = sh(dir,
                    "id=$($tapsim --db x.db $bed --gamma 4 --taps 3)\n"
                    "echo \"id=$id\"\n"
                    // Found finished: the same id again, fed to netan analyze.
                    "$tapsim --db x.db $bed --gamma 4 --taps 3 -q |"
                    "  xargs -I{} $netan analyze --db x.db --run {} -q\n"
                    "$tapsim --db x.db $bed --gamma 8 --taps 2 -q |"
                    "  xargs -I{} $netan analyze --db x.db --run {} -q\n"
                    "sqlite3 x.db 'SELECT s.run_id, count(*) FROM network_metrics"
                    "  JOIN snapshots s USING (snapshot_id) GROUP BY s.run_id'\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Run 1: the deposit and 3 taps, all analysed; run 2: 3 snapshots.
  EXPECT_EQ(r.out, "id=1\n1|4\n2|3\n");
  // Without -q the messages are on stderr: the first run's, and the second call's report that
  // run 1 is finished is silenced by -q.
  EXPECT_NE(r.err.find("run 1: finished, 4 snapshots in 'x.db'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("already finished"), std::string::npos) << r.err;
}

TEST_F(Shell, ExportedCsvOnStdoutHasTheStoredContacts) {
  const auto r = sh(dir_,
                    "$netan export --db s.db --snapshot 4 --format csv --table contacts -o - |"
                    "  awk -F, 'NR > 1 { n++; s += $3 } END { printf \"%d %.17g\\n\", n, s }'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // The same sum in the same order: the exported doubles read back exactly.
  const store::Snapshot s = stored(dir_, 4);
  double sum = 0.0;
  for (const store::ContactRow& c : s.contacts) sum += c.fn;
  ASSERT_GT(s.contacts.size(), 20u);
  EXPECT_EQ(r.out, fmt::format("{} {:.17g}\n", s.contacts.size(), sum));
}

TEST_F(Shell, NetanFileReadsEitherCsvFromStandardInput) {
  const auto r = sh(dir_,
                    "$netan export --db s.db --snapshot 4 --format csv -o s4 -q\n"
                    "$netan file --disks s4_disks.csv --contacts s4_contacts.csv > files.json\n"
                    "$netan file --disks - --contacts s4_contacts.csv < s4_disks.csv > d.json\n"
                    "$netan file --disks s4_disks.csv --contacts - < s4_contacts.csv > c.json\n"
                    "$netan export --db s.db --snapshot 4 --format csv --table disks -o - |"
                    "  $netan file --disks - --contacts s4_contacts.csv > piped.json\n"
                    "cmp files.json d.json && cmp files.json c.json && cmp files.json piped.json\n"
                    "grep -o '\"n_nodes\": [0-9]*' files.json\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "\"n_nodes\": 24\n");
  EXPECT_EQ(r.err, "");
  // Standard input holds one file.
  const auto both = sh(dir_, "$netan file --disks - --contacts - < /dev/null");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_EQ(count_lines(both.err), 1) << both.err;
}

TEST_F(Shell, SummaryCsvImportsIntoSqliteAndJsonAgreesWithIt) {
  // A transient of 1 tap: seq 2 and 3 of each run, two states of n = 2.
  const auto r =
      sh(dir_,
         "$netan transient --db s.db --discard 1\n"
         "$netan summary --db s.db --csv |"
         "  sqlite3 -csv :memory: '.import /dev/stdin s' 'SELECT count(*), sum(n) FROM s'\n"
         "$netan summary --db s.db --csv | sed -n 2p | cut -d, -f5,8,16\n"
         "$netan summary --db s.db --json | python3 -c '"
         "import json, sys; d = json.load(sys.stdin)\n"
         "print(\"%d,%d,%r\" % (d[0][\"state_run\"], d[0][\"n\"], d[0][\"phi_mean\"]))'\n"
         // n = 1: the CI is undefined, empty in CSV and null in JSON.
         "$netan transient --db s.db --discard 2\n"
         "$netan summary --db s.db --csv | sed -n 2p | cut -d, -f17\n"
         "$netan summary --db s.db --json | python3 -c '"
         "import json, sys; print(json.load(sys.stdin)[0][\"phi_ci\"])'\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 5u) << r.out;
  EXPECT_EQ(lines[0], "2,4");
  // The first state (states are listed by increasing Gamma): its phi mean, computed here from
  // the stored snapshots of the run with the lowest Gamma.
  store::Database db(dir_.file("s.db"), store::OpenMode::ReadOnly);
  store::Statement first(
      db, "SELECT run_id FROM snapshots WHERE seq > 0 ORDER BY gamma, run_id LIMIT 1");
  ASSERT_TRUE(first.step());
  const std::int64_t run = first.column_int(0);
  store::Statement st(db, "SELECT phi FROM snapshots WHERE run_id = ? AND seq > 1 ORDER BY seq");
  st.bind(1, run);
  double sum = 0.0;
  int n = 0;
  while (st.step()) {
    sum += st.column_double(0);
    ++n;
  }
  ASSERT_EQ(n, 2);
  EXPECT_EQ(lines[1], fmt::format("{},2,{}", run, sum / n));
  EXPECT_EQ(lines[2], lines[1]);  // Python's repr and ours: both the shortest round-trip form
  EXPECT_EQ(lines[3], "");
  EXPECT_EQ(lines[4], "None");
}

TEST_F(Shell, HeadEndsThePipelineWithoutAnErrorLine) {
  const auto r =
      sh(dir_,
         "$netan summary --db s.db --csv | head -1\n"
         "echo \"netan ${PIPESTATUS[0]}\"\n"
         "$netan export --db s.db --snapshot 4 --format extxyz --table disks -o - | head -1\n"
         "$netan render --db s.db --snapshot 4 -o - | grep -c '<circle'\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto header = r.out.substr(0, r.out.find('\n'));
  EXPECT_EQ(header.rfind("analysis_id,analysis_identity,state_kind,gamma,state_run,state_seq,"
                         "discard,n,runs,first_seq,last_seq,n_capped,sweep,role,model_identity,"
                         "phi_mean,"
                         "phi_ci,",
                         0),
            0u)
      << header;
  // netan may have written everything before head exited (0), or met the closed pipe (141).
  const auto status =
      r.out.substr(header.size() + 1, r.out.find('\n', header.size() + 1) - header.size() - 1);
  EXPECT_TRUE(status == "netan 0" || status == "netan 141") << status;
  EXPECT_NE(r.out.find("\n24\n"), std::string::npos) << r.out;  // extxyz line 1: N
  EXPECT_EQ(r.out.substr(r.out.size() - 3), "24\n");            // 24 grains drawn
}

/// Runs `argv` with standard output the write end of a pipe whose read end is already closed,
/// as when the reader of a pipeline has exited.
struct PipeEnd {
  bool killed_by_sigpipe = false;
  int exit_code = -1;
  std::string err;
};
PipeEnd run_into_closed_pipe(const std::vector<std::string>& argv, const TempDir& dir) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  close(fds[0]);
  const std::string err_path = dir.file("closed-pipe.err");
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 1);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(err, 2);
    signal(SIGPIPE, SIG_DFL);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  int status = 0;
  waitpid(pid, &status, 0);
  PipeEnd r;
  r.killed_by_sigpipe = WIFSIGNALED(status) && WTERMSIG(status) == SIGPIPE;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = test::read_bytes(err_path);
  return r;
}

TEST_F(Shell, AClosedPipeEndsEveryToolBySigpipeWithoutAMessage) {
  const std::string db = dir_.file("s.db");
  const std::vector<std::vector<std::string>> commands = {
      {GN_NETAN, "summary", "--db", db, "--csv"},
      {GN_NETAN, "summary", "--db", db},
      {GN_NETAN, "export", "--db", db, "--snapshot", "4", "--format", "extxyz", "--table", "disks",
       "-o", "-"},
      {GN_NETAN, "render", "--db", db, "--snapshot", "4", "-o", "-"},
      {GN_NETAN, "--help"},
      {GN_NETAN, "analyze", "--help"},
      {GN_TAPSIM, "--db", db, "--n", "24", "--width", "4.39", "--gamma", "4", "--taps", "3"},
      {GN_TAPSIM, "--version"}};
  for (const auto& argv : commands) {
    const PipeEnd r = run_into_closed_pipe(argv, dir_);
    EXPECT_TRUE(r.killed_by_sigpipe) << argv[1] << " exit " << r.exit_code << ": " << r.err;
    // tapsim's message that run 1 is finished is not an error line.
    EXPECT_EQ(r.err.find("error"), std::string::npos) << argv[1] << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir_.file("-")));
}

TEST_F(Shell, AFullDiskOnStdoutIsExitOneWithOneLine) {
  for (const char* command :
       {"$netan summary --db s.db --csv", "$netan summary --db s.db --json",
        "$netan export --db s.db --snapshot 4 --format extxyz --table disks -o -",
        "$netan render --db s.db --snapshot 4 -o -",
        "$netan file --disks s4_disks.csv --contacts s4_contacts.csv", "$netan --help",
        "$tapsim --db s.db $bed --gamma 4 --taps 3 -q", "$tapsim --version"}) {
    const auto r = sh(dir_, fmt::format("$netan export --db s.db --snapshot 4 --format csv -o s4 -q"
                                        " && {} > /dev/full",
                                        command));
    EXPECT_EQ(r.exit_code, 1) << command << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write standard output: No space left on device"),
              std::string::npos)
        << command << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << command << ": " << r.err;
  }
  const auto render = sh(dir_, "$netan render --db s.db --snapshot 4 -o /dev/full");
  EXPECT_EQ(render.exit_code, 1);
  EXPECT_EQ(render.err, "netan: error: cannot write '/dev/full': No space left on device\n");
}

TEST_F(Shell, AFailedRenderOrExportLeavesTheOldFilesAndNoTemporaryOne) {
  // A file size limit (SIGXFSZ ignored, so a write beyond it fails with EFBIG, as on a full
  // disk) that the disks CSV fits in and the contacts CSV and the SVG do not: in 512-byte blocks
  // (bash's POSIX mode), the disks file's size rounded up.
  const auto r = sh(dir_,
                    "csv() { $netan export --db s.db --snapshot 4 --format csv --table $1 -o -; }\n"
                    "disks=$(csv disks | wc -c) contacts=$(csv contacts | wc -c)\n"
                    "svg=$($netan render --db s.db --snapshot 4 -o - | wc -c)\n"
                    "blocks=$(( (disks + 511) / 512 ))\n"
                    "echo $(( blocks * 512 < contacts && blocks * 512 < svg ))\n"
                    // A reader of a WAL database writes its -shm file: read through a journal.
                    "sqlite3 s.db 'PRAGMA journal_mode = DELETE' > /dev/null\n"
                    "echo old > fig.svg\n"
                    "echo old > s4_disks.csv\n"
                    "limit() { (set -o posix; trap '' XFSZ; ulimit -f $blocks; \"$@\");"
                    " echo \"status $?\"; }\n"
                    "limit $netan render --db s.db --snapshot 4 -o fig.svg\n"
                    "limit $netan render --db s.db --snapshot 4 -o new.svg\n"
                    "limit $netan export --db s.db --snapshot 4 --format csv -o s4\n"
                    "cat fig.svg s4_disks.csv\n"
                    "ls -A | grep -v -x -e s.db -e s.db-wal -e s.db-shm -e sh.out -e sh.err"
                    " -e fig.svg -e s4_disks.csv\n"
                    "true\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 6u) << r.out;  // nothing left by ls: no new.svg, no temporary file
  EXPECT_EQ(lines[0], "1");              // the limit is between the sizes
  EXPECT_EQ(lines[1], "status 1");
  EXPECT_EQ(lines[2], "status 1");
  EXPECT_EQ(lines[3], "status 1");
  EXPECT_EQ(lines[4], "old");
  EXPECT_EQ(lines[5], "old");
  EXPECT_EQ(r.err,
            "netan: error: cannot write 'fig.svg': File too large\n"
            "netan: error: cannot write 'new.svg': File too large\n"
            "netan: error: cannot write 's4_contacts.csv': File too large\n");
}

TEST_F(Shell, TwoFileFormatsRefuseStdoutWithoutTableAndExplainWhy) {
  for (const char* format : {"csv", "lammps"}) {
    const auto r =
        sh(dir_, fmt::format("$netan export --db s.db --snapshot 4 --format {} -o -", format));
    EXPECT_EQ(r.exit_code, 2) << format;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("--table disks or --table contacts"), std::string::npos) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
  }
  const store::Snapshot s = stored(dir_, 4);
  std::size_t pairs = 0;
  for (const auto& c : s.contacts) pairs += c.j >= 0 ? 1 : 0;
  const auto r = sh(dir_,
                    "$netan export --db s.db --snapshot 4 --format lammps --table contacts -o - |"
                    "  wc -l\n"
                    "$netan export --db s.db --snapshot 4 --format lammps --table disks -o - |"
                    "  wc -l\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Nine header lines, then one entry per grain pair / one line per grain.
  EXPECT_EQ(r.out, fmt::format("{}\n{}\n", 9 + pairs, 9 + s.particles.size()));
  EXPECT_FALSE(std::filesystem::exists(dir_.file("-")));
}

}  // namespace
}  // namespace gn
