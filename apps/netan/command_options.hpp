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

namespace gn::netan {

/// Parses argv into vm (words that belong to no option are refused). With --help prints
/// `usage` (a few lines ending in a blank line) and the options on stdout and returns false (the
/// command then exits 0); else notifies the options (UsageError on a bad word, exit 2) and
/// returns true.
bool parse_options(int argc, char** argv, const boost::program_options::options_description& opts,
                   std::string_view usage, boost::program_options::variables_map& vm);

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
  bool csv = false;

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan export`.
struct ExportOptions {
  std::string db = "results.db";
  std::int64_t snapshot = 0;  ///< required
  std::string format;         ///< csv, extxyz or lammps (required)
  std::string prefix;         ///< default snapshot_ID

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan render`.
struct RenderOptions {
  std::string db = "results.db";
  std::int64_t snapshot = 0;    ///< required
  std::optional<double> fstar;  ///< also draw the force network F_n > f* <F_n>
  std::string output;           ///< default snapshot_ID.svg

  boost::program_options::options_description options();
  void validate() const;
};

/// `netan file`.
struct FileOptions {
  std::string disks, contacts;        ///< CSV files (required)
  std::vector<std::string> periodic;  ///< LX LY as given; periodic_box() parses them
  std::string fstar = "0:3:0.1";

  boost::program_options::options_description options();
  void validate() const;
  /// The periodic box sides (validated): none, or {LX, LY}.
  [[nodiscard]] std::optional<std::pair<double, double>> periodic_box() const;
};

}  // namespace gn::netan
