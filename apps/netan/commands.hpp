// netan's subcommands: each parses its own options and returns an exit code.
#pragma once

#include <span>
#include <string_view>

namespace gn::netan {

/// A subcommand: `netan NAME ARGS...`. `run` receives the arguments after NAME (argv[0] is
/// "netan NAME", for messages) and throws gn::UsageError or Boost.Program_options errors on bad
/// usage; main maps exceptions to exit codes.
struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(int argc, char** argv);
};

/// `netan file`: analyse one packing given as CSV files, print JSON (file_command.cpp).
int file_command(int argc, char** argv);
/// `netan analyze`: analyse stored snapshots into the metric tables (analyze_command.cpp).
int analyze_command(int argc, char** argv);
/// `netan summary`: per-state means and 95% confidence intervals (summary_command.cpp).
int summary_command(int argc, char** argv);
/// `netan statistics`: recomputes every state's statistics (summary_command.cpp).
int statistics_command(int argc, char** argv);
/// `netan transient`: records the transient of tapsim runs (label_command.cpp).
int transient_command(int argc, char** argv);
/// `netan label`: records the sweep and role of runs, and a transient (label_command.cpp).
int label_command(int argc, char** argv);
/// `netan export`: one stored snapshot as CSV, extended XYZ or LAMMPS dumps (export_command.cpp).
int export_command(int argc, char** argv);
/// `netan render`: one stored snapshot as an SVG picture of its networks (render_command.cpp).
int render_command(int argc, char** argv);
/// `netan import`: packings from other simulators' files into a results database
/// (import_command.cpp).
int import_command(int argc, char** argv);
/// `netan merge`: merge shard databases into one results database (merge_command.cpp).
int merge_command(int argc, char** argv);

/// Every subcommand, in the order `netan --help` lists them. To add one, declare its function
/// above and append it here.
inline constexpr Command kCommands[] = {
    {"analyze", "analyse the stored snapshots of a results database into its metric tables",
     analyze_command},
    {"summary", "per-state means and 95% confidence intervals (paper's and correlation-aware)",
     summary_command},
    {"statistics", "recompute every state's statistics (after editing the database by hand)",
     statistics_command},
    {"transient", "record how many taps of each tapsim run are its transient", transient_command},
    {"label", "record the sweep and role of runs (anneal, measurement, reference)", label_command},
    {"export", "write one stored snapshot as CSV, extended XYZ or LAMMPS dump files",
     export_command},
    {"render", "draw one stored snapshot (grains, contact and force networks, polygons) as SVG",
     render_command},
    {"file", "analyse one packing from CSV files (disks, contacts) and print JSON", file_command},
    {"import", "store packings from LAMMPS dumps, extended XYZ or CSV files as snapshots",
     import_command},
    {"merge", "merge shard databases (cluster tasks) into one results database", merge_command},
};

}  // namespace gn::netan
