// Every numeric option of every tool, given the values that break naive parsing and physics
// (nan, inf, -inf, 0, -1, 2^31, 2^64 + 1, 1e400, a trailing word): refused with exit 2 and one
// line on stderr, before any database is created or changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "process.hpp"
#include "temp_dir.hpp"

namespace gn {
namespace {

using test::run_process;
using test::TempDir;

/// The probes. 2^31 wraps a 32-bit int; 2^64 + 1 wraps a 64-bit unsigned; 1e400 is beyond a
/// double; "4x" and "1,5" are numbers followed by junk.
const std::vector<std::string> kProbes = {
    "nan", "inf", "-inf", "0", "-1", "2147483648", "18446744073709551617", "1e400", "4x", "1,5"};

/// An option of a tool with the probes that are valid values for it (so not refused).
struct NumericOption {
  std::string name;
  std::set<std::string> valid;
};

struct Case {
  std::string tool;  ///< "tapsim", "compress" or "netan SUBCOMMAND"
  std::string option;
  std::string value;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.tool << " --" << c.option << ' ' << c.value;
}

// Valid probes per option: a zero Gamma, taps or seed is a real request; 2^31 taps, steps or
// seconds are large but meaningful (and never run here: every case has a bad value).
const std::vector<NumericOption> kTapsimOptions = {{"gamma", {"0"}},
                                                   {"taps", {"0", "2147483648"}},
                                                   {"n", {}},
                                                   {"width", {}},
                                                   {"radius", {}},
                                                   {"seed", {"0", "2147483648"}},
                                                   {"nu", {}},
                                                   {"kn", {}},
                                                   {"gamma-n", {"0"}},
                                                   {"ks", {}},
                                                   {"gamma-s", {"0"}},
                                                   {"mu", {"0"}},
                                                   {"dt", {}},
                                                   {"gravity", {}},
                                                   {"skin", {}},
                                                   {"check-every", {"2147483648"}},
                                                   {"stable-steps", {"0", "2147483648"}},
                                                   {"v-tol", {}},
                                                   {"max-relax", {"2147483648"}},
                                                   {"deposit-fraction", {}},
                                                   {"polydispersity", {"0"}},
                                                   {"init-run", {"0"}},
                                                   {"resume", {}},
                                                   {"progress-every", {"0"}}};

const std::vector<NumericOption> kCompressOptions = {{"n", {}},
                                                     {"ratio", {}},
                                                     {"seed", {"0", "2147483648"}},
                                                     {"phi-start", {}},
                                                     {"phi-max", {}},
                                                     {"rate", {}},
                                                     {"mu", {"0"}},
                                                     {"kn", {}},
                                                     {"gamma-n", {"0"}},
                                                     {"ks", {}},
                                                     {"gamma-s", {"0"}},
                                                     {"dt", {}},
                                                     {"skin", {}},
                                                     {"drag", {}},
                                                     {"check-every", {"2147483648"}},
                                                     {"stable-steps", {"0", "2147483648"}},
                                                     {"v-tol", {}},
                                                     {"max-relax", {"2147483648"}},
                                                     {"p-tol", {}},
                                                     {"probe-from", {}},
                                                     {"probe-step", {}},
                                                     {"phi-j-tol", {}},
                                                     {"resume", {}},
                                                     {"progress-every", {"0"}}};

const std::map<std::string, std::vector<NumericOption>> kNetanOptions = {
    {"analyze", {{"run", {}}, {"bin-width", {}}, {"jobs", {}}}},
    {"summary", {{"analysis", {}}}},
    {"export", {{"snapshot", {}}}},
    {"render", {{"snapshot", {}}, {"fstar", {"0"}}}},
    {"file", {}},
    // A transient of 0 or 2^31 taps is a real request.
    {"transient", {{"discard", {"0", "2147483648"}}, {"run", {}}}},
    {"label", {{"discard", {"0", "2147483648"}}, {"run", {}}, {"stage", {"2147483648"}}}},
    {"import", {{"radius", {}}}}};

std::vector<Case> cases_of(const std::string& tool, const std::vector<NumericOption>& options) {
  std::vector<Case> out;
  for (const auto& o : options)
    for (const auto& v : kProbes)
      if (!o.valid.count(v)) out.push_back({tool, o.name, v});
  return out;
}

std::vector<Case> all_sim_cases() {
  auto out = cases_of("tapsim", kTapsimOptions);
  const auto c = cases_of("compress", kCompressOptions);
  out.insert(out.end(), c.begin(), c.end());
  return out;
}

std::vector<Case> all_netan_cases() {
  std::vector<Case> out;
  for (const auto& [command, options] : kNetanOptions) {
    const auto c = cases_of("netan " + command, options);
    out.insert(out.end(), c.begin(), c.end());
  }
  // netan file --periodic LX LY, each side probed.
  for (const auto& v : kProbes) out.push_back({"netan file", "periodic", v});
  return out;
}

/// The tool's command line with its cheapest valid arguments, then the probed option.
std::vector<std::string> command(const Case& c, const std::string& db, const TempDir& dir) {
  std::vector<std::string> argv;
  if (c.tool == "tapsim") {
    argv = {GN_TAPSIM, "--db", db, "--n", "16", "--width", "4.39", "--taps", "1", "-q"};
  } else if (c.tool == "compress") {
    argv = {GN_COMPRESS, "--db", db, "--n", "64", "--phi", "0.8", "-q"};
  } else {
    const std::string sub = c.tool.substr(6);
    argv = {GN_NETAN, sub};
    if (sub == "file") {
      argv.insert(argv.end(), {"--disks", dir.file("d.csv"), "--contacts", dir.file("c.csv")});
    } else if (sub == "import") {
      argv.insert(argv.end(),
                  {"--db", db, "--format", "csv", "-q", dir.file("d.csv"), dir.file("c.csv")});
    } else {
      argv.insert(argv.end(), {"--db", db});
      if (sub == "export") argv.insert(argv.end(), {"--format", "csv", "-o", dir.file("x")});
      if (sub == "render") argv.insert(argv.end(), {"-o", dir.file("x.svg")});
      if ((sub == "export" || sub == "render") && c.option != "snapshot")
        argv.insert(argv.end(), {"--snapshot", "1"});
      if (sub == "label") argv.insert(argv.end(), {"--sweep", "s", "--role", "anneal"});
      if (sub == "label" && c.option != "stage") argv.insert(argv.end(), {"--stage", "1"});
      if (sub == "transient" && c.option != "discard") argv.insert(argv.end(), {"--discard", "1"});
      if ((sub == "label" || sub == "transient") && c.option != "run")
        argv.insert(argv.end(), {"--run", "1"});
    }
  }
  argv.push_back("--" + c.option);
  argv.push_back(c.value);
  if (c.option == "periodic") argv.push_back("5");
  return argv;
}

/// A shared results database with one finished tapsim run of 2 taps, analysed.
class BadNumbers : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    const std::string db = dir_->file("r.db");
    ASSERT_EQ(run_process({GN_TAPSIM, "--db", db, "--n", "16", "--width", "4.39", "--gamma", "2",
                           "--taps", "2", "-q"},
                          dir_->file("setup"))
                  .exit_code,
              0);
    ASSERT_EQ(run_process({GN_NETAN, "analyze", "--db", db, "-q"}, dir_->file("setup")).exit_code,
              0);
    gn::test::write_bytes(dir_->file("d.csv"), "id,x,y,r\n0,0,0,0.5\n1,1,0,0.5\n");
    gn::test::write_bytes(dir_->file("c.csv"), "i,j,fn\n0,1,1\n");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static TempDir* dir_;
};
TempDir* BadNumbers::dir_ = nullptr;

void expect_refused(const Case& c, const test::ProcessResult& r) {
  test::expect_refusal(r, "--" + c.option);
}

TEST_P(BadNumbers, RefusedWithOneLineAndTheDatabaseUnchanged) {
  const Case& c = GetParam();
  const std::string db = dir_->file("r.db");
  const std::string before = gn::test::read_bytes(db);
  const auto r = run_process(command(c, db, *dir_), dir_->file("case"));
  expect_refused(c, r);
  EXPECT_TRUE(gn::test::read_bytes(db) == before) << "the database changed";
  EXPECT_FALSE(std::filesystem::exists(dir_->file("x_disks.csv")));
  EXPECT_FALSE(std::filesystem::exists(dir_->file("x.svg")));
}

TEST_P(BadNumbers, RefusedWithoutCreatingADatabase) {
  const Case& c = GetParam();
  // Of netan's subcommands only import creates a database (the others need one or only read:
  // database_rule_cli_test).
  if (c.tool.rfind("netan", 0) == 0 && c.tool != "netan import")
    GTEST_SKIP() << c.tool << " never creates a database";
  static int serial = 0;  // a path per case: one wrongly created file must not fail the rest
  const std::string db = dir_->file("absent" + std::to_string(++serial) + ".db");
  const auto r = run_process(command(c, db, *dir_), dir_->file("case"));
  expect_refused(c, r);
  EXPECT_FALSE(std::filesystem::exists(db));
}

INSTANTIATE_TEST_SUITE_P(Simulators, BadNumbers, ::testing::ValuesIn(all_sim_cases()));
INSTANTIATE_TEST_SUITE_P(Netan, BadNumbers, ::testing::ValuesIn(all_netan_cases()));

}  // namespace
}  // namespace gn
