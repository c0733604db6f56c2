// Benchmarks of gn::network: the full analysis of one 512-grain packing (contact network, 31
// force thresholds and the hexatic order), the work `netan analyze` does per snapshot, and the
// hexatic order alone.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "gn/core/rng.hpp"
#include "gn/dem/world.hpp"
#include "gn/network/graph.hpp"
#include "gn/network/hexatic_order.hpp"
#include "gn/network/packing.hpp"
#include "gn/network/shortest_paths.hpp"
#include "gn/network/snapshot_analysis.hpp"
#include "settled_bed.hpp"

namespace {

using gn::network::Packing;

// A dense disordered bed like a tapped snapshot: a triangular lattice 13 grains wide, 40 rows
// (512 grains), each centre jittered by up to +-0.06 d; a contact for every pair closer than
// 1.02 d (about two thirds of the lattice bonds, <k> near 4), F_n exponential with mean 1, F_t
// uniform in
// +-0.3 F_n. Bonds join lattice neighbours only, so the drawing is planar.
Packing synthetic_bed(std::uint64_t seed) {
  constexpr int kWidth = 13;
  constexpr int kGrains = 512;
  gn::Rng rng(seed);
  Packing p;
  for (int k = 0; k < kGrains; ++k) {
    const int row = k / kWidth;
    const int col = k % kWidth;
    p.x.push_back(0.5 + col + 0.5 * (row % 2) + rng.uniform(-0.06, 0.06));
    p.y.push_back(0.5 + row * std::sqrt(3.0) / 2.0 + rng.uniform(-0.06, 0.06));
    p.r.push_back(0.5);
  }
  for (int i = 0; i < kGrains; ++i) {
    for (int j = i + 1; j < kGrains; ++j) {
      const double dx = p.x[j] - p.x[i];
      const double dy = p.y[j] - p.y[i];
      if (dx * dx + dy * dy < 1.02 * 1.02) {
        const double fn = -std::log(1.0 - rng.uniform());
        p.contacts.push_back({i, j, fn, rng.uniform(-0.3, 0.3) * fn, std::nullopt});
      }
    }
  }
  return p;
}

void BM_AnalyzeWholeBed512(benchmark::State& state) {
  const Packing p = synthetic_bed(42);
  gn::network::AnalysisConfig cfg;  // whole packing, default 31-value f* grid
  for (auto _ : state) {
    gn::network::SnapshotAnalysis a(p, cfg);
    a.run();
    benchmark::DoNotOptimize(a.report().contact.paths.sum_dist);
  }
  state.counters["edges"] = static_cast<double>(gn::network::Graph::from_packing(p).n_edges());
  state.counters["snapshots/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AnalyzeWholeBed512)->Unit(benchmark::kMicrosecond);

// The same analysis as `netan analyze` with its defaults on a real tapped-bed packing: the
// paper's settled 512-grain deposit (every contact with its force, walls included), topology
// over the whole bed, force metrics over the force slab (10 d high, centred 10 d above the
// floor): the workload. BM_AnalyzeWholeBed512 is the harder case of a force region as
// large as the bed, on a synthetic lattice-like bed.
Packing settled_packing() {
  const gn::dem::World& bed = gn::bench::settled_bed();
  Packing p;
  p.x = bed.particles().x;
  p.y = bed.particles().y;
  p.r = bed.particles().r;
  for (const auto& c : bed.contacts())
    p.contacts.push_back({c.i, c.j, c.fn, c.ft, gn::Vec2(c.cx, c.cy)});
  return p;
}

void BM_AnalyzeSnapshot512(benchmark::State& state) {
  const Packing p = settled_packing();
  gn::network::AnalysisConfig cfg;
  cfg.force_region = gn::network::Region::slab(5.0, 15.0);
  for (auto _ : state) {
    gn::network::SnapshotAnalysis a(p, cfg);
    a.run();
    benchmark::DoNotOptimize(a.report().contact.paths.sum_dist);
  }
  state.counters["snapshots/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AnalyzeSnapshot512)->Unit(benchmark::kMicrosecond);

// The hexatic order of the same packing: the cell-list search and psi6 of every grain, the part
// of BM_AnalyzeSnapshot512 that the order adds.
void BM_HexaticOrder512(benchmark::State& state) {
  const Packing p = settled_packing();
  for (auto _ : state) {
    gn::network::HexaticOrder order(p);
    order.run();
    benchmark::DoNotOptimize(order.psi6().data());
  }
}
BENCHMARK(BM_HexaticOrder512)->Unit(benchmark::kMicrosecond);

// <l> and D alone on the same contact network, for comparison with igraph / NetworkX.
void BM_AllPairs512(benchmark::State& state) {
  const Packing p = synthetic_bed(42);
  const gn::network::Graph g = gn::network::Graph::from_packing(p);
  const auto method = state.range(0) == 0 ? gn::network::AllPairsShortestPaths::Method::BitParallel
                                          : gn::network::AllPairsShortestPaths::Method::Bfs;
  for (auto _ : state) {
    gn::network::AllPairsShortestPaths a(g, method);
    a.run();
    benchmark::DoNotOptimize(a.result().sum_dist);
  }
}
BENCHMARK(BM_AllPairs512)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
