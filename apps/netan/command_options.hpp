// netan's subcommands' options: one plain struct per subcommand with its documented defaults,
// the command line that fills it, and one validate() that checks every value before anything
// is opened (bad input: exit 2, every file as it was).
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gn/network/packing_import.hpp"

namespace gn::netan {

/// Parses argv into vm: words that belong to no option go to the option named `positional` if
/// given (`netan import ... FILES...`), else they are refused. With --help prints `usage` (a few
/// lines ending in a blank line) and the options on stdout and returns false (the command then
/// exits 0); else notifies the options (UsageError on a bad word, exit 2) and returns true.
bool parse_options(int argc, char** argv, const boost::program_options::options_description& opts,
                   std::string_view usage, boost::program_options::variables_map& vm,
                   const char* positional = nullptr);

/// Largest number of analysis threads: each holds its own database connection and one snapshot.
inline constexpr std::int64_t kMaxJobs = 1024;
/// P(f_n) bin widths, in units of <F_n>: a bin narrower than 1e-3 gives more than 10^4 stored
/// rows per snapshot per unit of f_n (force_histograms grows by GBs over a sweep); wider than
/// 1e3 puts every contact of any packing in bin 0.
inline constexpr double kMinBinWidth = 1e-3, kMaxBinWidth = 1e3;
/// Largest f* of a drawn force network (f_n beyond 10^3 <F_n> means nothing is drawn).
inline constexpr double kMaxFstar = 1e3;

/// `netan analyze`.
struct AnalyzeOptions {
  std::string db = "results.db";
  std::optional<std::int64_t> run;  ///< analyse only this run
  std::string fstar = "0:3:0.1";    ///< f* grid: START:STOP:STEP or a,b,c
  double bin_width = 0.1;           ///< P(f_n) bin width [<F_n>]
  std::string contact_region = "whole";
  std::string force_region = "force-slab";
  std::int64_t jobs = 1;  ///< analysis threads (default: the hardware's)
  bool quiet = false;

  AnalyzeOptions();
  boost::program_options::options_description options();
  /// Throws UsageError naming the first bad value.
  void validate() const;
};

/// `netan summary`.
struct SummaryOptions {
  std::string db = "results.db";
  std::optional<std::int64_t> analysis;  ///< default: the most recent
  bool csv = false;                      ///< CSV instead of a table
  bool json = false;                     ///< a JSON array instead of a table
  std::optional<std::string> sweep;      ///< only the states of this sweep
  std::optional<std::string> role;       ///< only the states of this role (store::kRoles)

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan export`.
/// netan statistics: the database whose state statistics to recompute.
struct StatisticsOptions {
  std::string db = "results.db";
  boost::program_options::options_description options();
  void validate() const {}
};

struct ExportOptions {
  std::string db = "results.db";
  std::int64_t snapshot = 0;  ///< required
  std::string format;         ///< csv, extxyz or lammps (required)
  std::string prefix;         ///< default snapshot_ID; "-": standard output (needs `table`)
  std::string table;          ///< disks or contacts: only that file of the format; empty: both
  bool quiet = false;         ///< no "wrote FILE" messages

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan render`.
struct RenderOptions {
  std::string db = "results.db";
  std::int64_t snapshot = 0;    ///< required
  std::optional<double> fstar;  ///< also draw the force network F_n > f* <F_n>
  std::string output;           ///< default snapshot_ID.svg; "-": standard output
  bool quiet = false;           ///< no "wrote FILE" message

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan file`.
struct FileOptions {
  std::string disks, contacts;   ///< CSV files (required); one of them may be "-", stdin
  std::vector<double> periodic;  ///< LX LY; periodic_box() checks them
  std::string fstar = "0:3:0.1";

  boost::program_options::options_description options();
  void validate() const;
  /// The periodic box sides (validated): none, or {LX, LY}.
  [[nodiscard]] std::optional<std::pair<double, double>> periodic_box() const;
};

/// What `netan transient` and `netan label` share: the database, the runs and their transient.
struct RunRecordOptions {
  std::string db = "results.db";
  std::vector<std::int64_t> runs;       ///< run ids
  std::optional<std::int64_t> discard;  ///< the first K taps of each run are its transient

  /// --help, --db, --discard (required when `discard_required`) and --run, with these helps.
  boost::program_options::options_description options(const char* caption, const char* discard_help,
                                                      bool discard_required, const char* run_help);
  /// Run ids >= 1, --discard >= 0.
  void validate() const;
};

/// `netan transient`: --discard is required; no --run means every tapsim run.
struct TransientOptions {
  RunRecordOptions record;

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan label`.
struct LabelOptions {
  RunRecordOptions record;            ///< --discard optional; --run in the order of the chain
  std::string sweep;                  ///< required, not empty
  std::string role;                   ///< required, one of store::kRoles
  std::optional<std::int64_t> stage;  ///< the first run's stage: given exactly for an anneal
  bool replace = false;               ///< unlisted runs of this sweep and role lose the label

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan import` (the reading options it passes on are network::ImportOptions).
struct ImportCommandOptions {
  std::string db = "results.db";
  std::string format;              ///< lammps, extxyz or csv (required)
  std::vector<std::string> files;  ///< the input files (the words after the options)
  std::optional<double> radius;    ///< every grain's radius, for files without radii
  std::string pair_columns;        ///< lammps: the dump local columns, comma-separated
  std::string box;                 ///< X0:X1:Y0:Y1; empty: from the file
  bool periodic = false;           ///< with box: periodic in x and y
  bool quiet = false;              ///< no summary line

  boost::program_options::options_description options();
  void validate() const;
  /// The reading options (validated).
  [[nodiscard]] network::ImportOptions reading() const;
};

/// `netan merge`.
struct MergeOptions {
  std::string into;                 ///< the target database (required)
  std::string journal = "wal";      ///< of a new target: wal or rollback
  std::vector<std::string> shards;  ///< the shard databases (the words after the options)
  bool quiet = false;

  boost::program_options::options_description options();
  void validate() const;
};

}  // namespace gn::netan
