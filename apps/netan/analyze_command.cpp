// netan analyze: every stored snapshot not yet analysed with these parameters and this analysis
// identity -> metric tables.
//
// Parallelism (gn::app::ordered_parallel): each worker thread has its own read-only connection
// (WAL lets readers run beside the writer) and takes the next snapshot as it becomes free; the
// main thread writes the results strictly in snapshot-id order, several finished snapshots per
// transaction, so the rows (and which snapshots are stored when an error
// stops the run) do not depend on the number of jobs. Rejected: one transaction per snapshot
// (an fsync each, ~1000/s at best) and reading everything first (memory grows with the run).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "command_options.hpp"
#include "commands.hpp"
#include "gn/app/ordered_parallel.hpp"
#include "gn/app/progress.hpp"
#include "gn/core/error.hpp"
#include "gn/network/force_networks.hpp"
#include "gn/network/snapshot_analysis.hpp"
#include "gn/provenance/identity.hpp"
#include "gn/store/metric_store.hpp"
#include "gn/store/run_store.hpp"
#include "gn/store/snapshot_store.hpp"
#include "gn/store/state_statistics.hpp"
#include "stored_packing.hpp"

namespace po = boost::program_options;

namespace gn::netan {
namespace {

/// What identifies an analysis: regions, f* grid and histogram bin width.
struct AnalysisParams {
  RegionSpec contact;
  RegionSpec force;
  std::vector<double> fstars;  ///< sorted, distinct
  double bin_width = 0.1;

  /// "bin_width=W;contact_region=R;force_region=R;fstar=a,b,..." (shortest round-trip doubles),
  /// so two spellings of one grid ("0:1:0.5", "0,0.5,1") are one analysis.
  [[nodiscard]] std::string key() const {
    return fmt::format("bin_width={};contact_region={};force_region={};fstar={}", bin_width,
                       contact.key(), force.key(), fmt::join(fstars, ","));
  }

  /// The regions resolved for one snapshot; the hexatic order always over the phi slab (and the
  /// whole packing), whatever the options: it is no parameter of an analysis.
  [[nodiscard]] network::AnalysisConfig config_for(const store::Snapshot& s) const {
    network::AnalysisConfig c;
    c.contact_region = contact.resolve(s);
    c.force_region = force.resolve(s);
    c.order_region = RegionSpec{.kind = RegionSpec::Kind::PhiSlab}.resolve(s);
    c.fstars = fstars;
    c.histogram_bin_width = bin_width;
    return c;
  }
};

void append_polygons(std::vector<store::PolygonCountRow>& out, double fstar,
                     const network::PolygonCounts& counts) {
  for (const auto& [sides, stat] : counts.by_size) {
    if (stat.count > 0) out.push_back({fstar, sides, stat.count, stat.mean_fn});
  }
}

store::SnapshotMetrics to_rows(const network::SnapshotReport& r, std::int64_t snapshot_id,
                               std::int64_t analysis_id) {
  store::SnapshotMetrics m;
  m.snapshot_id = snapshot_id;
  m.analysis_id = analysis_id;
  const network::NetworkMetrics& c = r.contact;
  m.network = {c.n_nodes,
               c.n_edges,
               c.mean_degree,
               c.n_components,
               c.giant_size,
               static_cast<std::int64_t>(c.paths.sum_dist),
               static_cast<std::int64_t>(c.paths.n_pairs),
               c.paths.mean_path(),
               c.paths.diameter,
               r.mean_fn,
               r.sigma(0, 0),
               r.sigma(0, 1),
               r.sigma(1, 0),
               r.sigma(1, 1),
               r.sigma.trace(),
               r.order.mean_psi6,
               r.order.crystalline_fraction,
               r.order_whole.mean_psi6,
               r.order_whole.crystalline_fraction};
  append_polygons(m.polygons, store::kContactNetworkFstar, r.polygons);
  for (const network::ForceNetworkRow& f : r.force_networks) {
    append_polygons(m.polygons, f.fstar, f.polygons);
    m.force_networks.push_back({f.fstar, f.threshold, f.n_edges, f.n_nodes, f.giant_size,
                                f.n_clusters, static_cast<std::int64_t>(f.paths.sum_dist),
                                static_cast<std::int64_t>(f.paths.n_pairs), f.paths.mean_path(),
                                f.paths.diameter});
  }
  const network::Histogram& h = r.fn_histogram;
  for (std::size_t k = 0; k < h.counts.size(); ++k) {
    const double kd = static_cast<double>(k);
    m.histogram.push_back({static_cast<std::int64_t>(k), kd * h.bin_width, (kd + 1.0) * h.bin_width,
                           h.counts[k], h.density(k)});
  }
  return m;
}

/// Analyses `ids` with `jobs` threads and writes them in id order; throws RuntimeError naming
/// the first snapshot that fails (the snapshots before it stay stored). Returns the count written.
std::size_t analyze_all(store::Database& db, const std::vector<std::int64_t>& ids,
                        const AnalysisParams& params, std::int64_t analysis_id, int jobs,
                        bool quiet) {
  // Connections are opened here so that an open failure is reported by the main thread.
  std::vector<std::unique_ptr<store::Database>> readers;
  for (int t = 0; t < jobs; ++t)
    readers.push_back(std::make_unique<store::Database>(db.path(), store::OpenMode::ReadOnly));

  /// The analysis of a snapshot failed (told apart from a failure to write the results).
  struct Failed {
    std::string what;
  };
  const auto analyse = [&](std::size_t k, int worker) {
    try {
      const store::Snapshot s = store::SnapshotStore(*readers[worker]).read(ids[k]);
      const network::Packing packing = packing_from_snapshot(s);
      network::SnapshotAnalysis analysis(packing, params.config_for(s));
      analysis.run();
      return to_rows(analysis.report(), ids[k], analysis_id);
    } catch (const std::exception& e) {
      throw Failed{e.what()};
    }
  };
  store::MetricStore metrics(db);
  app::Progress progress("snapshots", 0, static_cast<std::int64_t>(ids.size()), 2.0, quiet);
  std::size_t written = 0;
  const auto write = [&](std::size_t first, std::vector<store::SnapshotMetrics>& batch) {
    metrics.write(batch);
    written = first + batch.size();
    progress.update(static_cast<std::int64_t>(written),
                    fmt::format("(last snapshot {})", ids[written - 1]));
  };
  try {
    app::ordered_parallel(ids.size(), jobs, analyse, write);
  } catch (const Failed& f) {  // ids[written] is the failed snapshot
    runtime_error("snapshot {}: {} ({} earlier snapshots of this call are stored)", ids[written],
                  f.what, written);
  }
  return written;
}

}  // namespace

int analyze_command(int argc, char** argv) {
  AnalyzeOptions o;
  const po::options_description opts = o.options();
  po::variables_map vm;
  if (!parse_options(
          argc, argv, opts,
          "Usage: netan analyze --db FILE [--run ID] [--fstar SPEC] [--bin-width W]\n"
          "                     [--contact-region R] [--force-region R] [--jobs N]\n"
          "Analyses every stored snapshot not yet analysed with these parameters and this netan's\n"
          "analysis identity (netan --identity) and writes the metric tables (see\n"
          "docs/network.md). Periodic snapshots always use the whole box. The hexatic order\n"
          "is measured over the phi slab and the whole bed, whatever the regions.\n"
          "Nothing on stdout; progress and messages on stderr (-q: only errors).\n\n",
          vm))
    return 0;

  // Everything is checked before the database is opened: bad input leaves it untouched.
  o.validate();
  AnalysisParams params;
  params.contact = RegionSpec::parse(o.contact_region, "--contact-region");
  params.force = RegionSpec::parse(o.force_region, "--force-region");
  params.fstars = network::parse_fstar_spec(o.fstar);
  std::sort(params.fstars.begin(), params.fstars.end());
  params.fstars.erase(std::unique(params.fstars.begin(), params.fstars.end()), params.fstars.end());
  params.bin_width = o.bin_width;
  const std::string& db_path = o.db;
  const int jobs = static_cast<int>(o.jobs);
  const bool quiet = o.quiet;

  store::Database db(db_path, store::OpenMode::Update);
  const std::optional<std::int64_t> run = o.run;
  if (run && !store::RunStore(db).get(*run))
    usage_error("--run {}: database '{}' has no run {}", *run, db_path, *run);
  store::MetricStore metrics(db);
  const std::string key = params.key();
  // An analysis is its parameters and the analysis identity of the code: the results of
  // another (or of an 'unknown' one, made before identities were recorded) are never reused;
  // they stay beside a new analysis of every snapshot.
  const std::string identity(provenance::analysis_identity());
  const std::vector<store::AnalysisRecord> same_params = metrics.find_all_analyses(key);
  for (const store::AnalysisRecord& a : same_params) {
    if (!provenance::readable_analysis_identity(a.analysis_identity))
      usage_error(
          "analysis {} in '{}' has the analysis identity {}, which is not one this netan reads "
          "('{}' and {} hex digits, or '{}'); restore it or use another --db",
          a.analysis_id, db_path, gn::quoted(a.analysis_identity), provenance::kAnalysisPrefix,
          provenance::kDigits, provenance::kUnknown);
  }
  std::optional<store::AnalysisRecord> analysis = metrics.find_analysis(key, identity);
  // A new analysis is recorded only when there is something to analyse.
  const std::vector<std::int64_t> pending =
      metrics.pending_snapshots(analysis ? analysis->analysis_id : 0, run);
  // The states' statistics follow every change of the metrics; recomputed also when nothing is
  // new, so that an analysis interrupted between its writes and this step is completed.
  const auto refresh_statistics = [&db] {
    store::Transaction tx(db);
    store::refresh_state_statistics(db);
    tx.commit();
  };
  if (pending.empty()) {
    refresh_statistics();
    if (quiet) return 0;
    if (analysis) {
      fmt::print(stderr, "nothing to do: every snapshot{} already has analysis {} ({})\n",
                 run ? fmt::format(" of run {}", *run) : "", analysis->analysis_id, key);
    } else {
      fmt::print(stderr, "nothing to do: no snapshots{}\n",
                 run ? fmt::format(" in run {}", *run) : "");
    }
    return 0;
  }
  if (!analysis) {
    if (!same_params.empty())  // a warning: printed even with -q
      fmt::print(stderr,
                 "netan analyze: warning: analysis {} with these parameters was made by analysis "
                 "code {}, this netan is {}: making a new analysis beside it\n",
                 same_params.front().analysis_id, same_params.front().analysis_identity, identity);
    analysis = metrics.ensure_analysis(key, provenance::code_version(),
                                       {identity, std::string(provenance::build_identity())});
  }
  if (!quiet) {
    fmt::print(stderr, "analysis {} ({}): {} snapshots to analyse with {} jobs\n",
               analysis->analysis_id, key, pending.size(), jobs);
  }
  const auto start = std::chrono::steady_clock::now();
  const int threads = static_cast<int>(std::min<std::size_t>(jobs, pending.size()));
  const std::size_t done = analyze_all(db, pending, params, analysis->analysis_id, threads, quiet);
  refresh_statistics();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!quiet) {
    fmt::print(stderr, "analysed {} snapshots in {:.3g} s ({:.4g} snapshots/s), analysis {}\n",
               done, seconds, seconds > 0 ? static_cast<double>(done) / seconds : 0.0,
               analysis->analysis_id);
  }
  return 0;
}

}  // namespace gn::netan
