// All-pairs BFS: a bit-parallel multi-source version and a one-source reference.
#include "gn/network/shortest_paths.hpp"

#include <algorithm>
#include <vector>

#include "gn/core/error.hpp"
#include "gn/network/components.hpp"

namespace gn::network {

namespace {

// 128 sources per batch, two 64-bit words per node (the compiler pairs them into one SSE2
// operation). Measured on the 512-grain bench packing: 64 sources ~520 us, 128 ~370 us,
// 256 ~410 us (larger batches spread over more levels).
constexpr int kWords = 2;
constexpr int kBatch = 64 * kWords;
struct alignas(16) Bits {
  std::uint64_t w[kWords];
};

// Buffers of the bit-parallel search, kept per thread so that a sweep over many thresholds (and
// many snapshots) does not allocate and free them on every call: vectors only grow, and
// assign() within the capacity is a plain fill.
struct Workspace {
  std::vector<int> label;  // compact_batches: component BFS (as Components::bfs_order)
  std::vector<int> bfs;
  std::vector<std::uint8_t> taken;
  std::vector<int> order;
  std::vector<Bits> seen;
  std::vector<Bits> frontier;
  std::vector<Bits> next;
  std::vector<int> active;
  std::vector<int> touched;
  std::vector<int> reached;
};

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

// All nodes with an edge, ordered so that each run of `batch` consecutive nodes is a compact patch
// of the graph: a breadth-first ball grown from the first unassigned node (in breadth-first order)
// over the unassigned nodes. The closer a batch's sources are to each other, the fewer BFS levels
// each node stays in the frontier. (Plain breadth-first order was rejected: a stretch of one BFS
// layer can span the whole width of a tortuous sparse network, and the batch search then costs
// twice as much.) Writes ws.order.
void compact_batches(const Graph& g, int batch, Workspace& ws) {
  const int n = g.n_nodes();
  const auto off = g.offsets();
  const auto nb = g.neighbours();
  const std::size_t un = static_cast<std::size_t>(n);
  // Components, breadth-first from the smallest node of each (the order of
  // Components::bfs_order()); only the order is needed.
  std::vector<int>& label = ws.label;
  std::vector<int>& bfs = ws.bfs;
  label.assign(un, -1);
  bfs.clear();
  bfs.reserve(un);
  for (int s = 0; s < n; ++s) {
    if (label[s] >= 0) continue;
    const std::size_t head = bfs.size();
    label[s] = s;
    bfs.push_back(s);
    for (std::size_t q = head; q < bfs.size(); ++q) {
      const int v = bfs[q];
      for (int h = off[v]; h < off[v + 1]; ++h) {
        const int w = nb[h];
        if (label[w] < 0) {
          label[w] = s;
          bfs.push_back(w);
        }
      }
    }
  }
  std::vector<std::uint8_t>& taken = ws.taken;
  std::vector<int>& out = ws.order;
  taken.assign(un, 0);
  out.clear();
  out.reserve(un);
  for (const int seed : bfs) {
    if (taken[seed] != 0 || off[seed] == off[seed + 1]) continue;  // isolated: no pairs
    // A ball may stop short of `batch` nodes (its region is used up); the next ball then
    // continues in the same batch, so batches stay full.
    const std::size_t head = out.size();
    const std::size_t room =
        static_cast<std::size_t>(batch) - head % static_cast<std::size_t>(batch);
    out.push_back(seed);
    taken[seed] = 1;
    for (std::size_t q = head; q < out.size() && out.size() - head < room; ++q) {
      const int v = out[q];
      for (int h = off[v]; h < off[v + 1] && out.size() - head < room; ++h) {
        const int w = nb[h];
        if (taken[w] == 0) {
          taken[w] = 1;
          out.push_back(w);
        }
      }
    }
  }
}

// Population count without a library call: the default x86-64 target has no POPCNT
// instruction and std::popcount then calls libgcc (SWAR, Hacker's Delight 5-1).
inline std::uint64_t popcount64(std::uint64_t x) {
  x = x - ((x >> 1U) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2U) & 0x3333333333333333ULL);
  x = (x + (x >> 4U)) & 0x0F0F0F0F0F0F0F0FULL;
  return (x * 0x0101010101010101ULL) >> 56U;
}

}  // namespace

void AllPairsShortestPaths::run() {
  stats_ = {};
  if (method_ == Method::BitParallel) {
    run_bit_parallel();
  } else {
    run_bfs();
  }
}

void AllPairsShortestPaths::run_bit_parallel() {
  const int n = graph_.n_nodes();
  const auto off = graph_.offsets();
  const auto nb = graph_.neighbours();
  Workspace& ws = workspace();
  compact_batches(graph_, kBatch, ws);
  const std::vector<int>& order = ws.order;
  const int n_sources = static_cast<int>(order.size());

  // seen[v]: sources that have reached v; frontier[v]: sources that reached v at the last level
  // (read only for nodes in `active`); next[v]: union of the neighbours' frontiers (zero between
  // levels). The loops have no data-dependent branches: a touched node is appended
  // unconditionally and the count advanced by a 0/1 value, because the branch "is this
  // neighbour new?" is unpredictable and dominated the run time.
  const std::size_t un = static_cast<std::size_t>(n);
  std::vector<Bits>& seen = ws.seen;
  std::vector<Bits>& frontier = ws.frontier;
  std::vector<Bits>& next = ws.next;
  std::vector<int>& active = ws.active;
  std::vector<int>& touched = ws.touched;
  std::vector<int>& reached = ws.reached;  // nodes whose seen is non-zero in this batch
  seen.assign(un, Bits{});
  frontier.assign(un, Bits{});
  next.assign(un, Bits{});
  active.resize(un + 1);
  touched.resize(un + 1);
  reached.resize(un + 1);
  std::uint64_t ordered_sum = 0;
  std::uint64_t ordered_pairs = 0;
  int diameter = 0;

  for (int start = 0; start < n_sources; start += kBatch) {
    const int batch = std::min(kBatch, n_sources - start);
    std::size_t n_active = 0;
    std::size_t n_reached = 0;
    for (int k = 0; k < batch; ++k) {
      const int s = order[static_cast<std::size_t>(start + k)];
      seen[s].w[k / 64] = std::uint64_t{1} << (k % 64);
      frontier[s] = seen[s];
      active[n_active++] = s;
      reached[n_reached++] = s;
    }
    for (std::uint64_t level = 1; n_active > 0; ++level) {
      // Push: every neighbour of the frontier receives the frontier's sources.
      std::size_t n_touched = 0;
      for (std::size_t a = 0; a < n_active; ++a) {
        const int v = active[a];
        const Bits f = frontier[v];
        for (int h = off[v]; h < off[v + 1]; ++h) {
          const int w = nb[h];
          touched[n_touched] = w;
          n_touched += (next[w].w[0] | next[w].w[1]) == 0 ? 1U : 0U;  // f != 0: listed once
          next[w].w[0] |= f.w[0];
          next[w].w[1] |= f.w[1];
        }
      }
      // Settle: the sources not seen before reach w at this level.
      std::uint64_t count = 0;
      n_active = 0;
      for (std::size_t t = 0; t < n_touched; ++t) {
        const int w = touched[t];
        const Bits fresh{{next[w].w[0] & ~seen[w].w[0], next[w].w[1] & ~seen[w].w[1]}};
        const bool was_unseen = (seen[w].w[0] | seen[w].w[1]) == 0;
        const bool is_fresh = (fresh.w[0] | fresh.w[1]) != 0;
        next[w] = Bits{};
        seen[w].w[0] |= fresh.w[0];
        seen[w].w[1] |= fresh.w[1];
        frontier[w] = fresh;
        count += popcount64(fresh.w[0]) + popcount64(fresh.w[1]);
        reached[n_reached] = w;
        n_reached += was_unseen && is_fresh ? 1U : 0U;
        active[n_active] = w;
        n_active += is_fresh ? 1U : 0U;
      }
      ordered_sum += level * count;
      ordered_pairs += count;
      if (count > 0) diameter = std::max(diameter, static_cast<int>(level));
    }
    for (std::size_t k = 0; k < n_reached; ++k) seen[reached[k]] = Bits{};
  }
  // Every unordered pair was reached once from each end.
  GN_ASSERT(ordered_sum % 2 == 0 && ordered_pairs % 2 == 0);
  stats_ = {ordered_sum / 2, ordered_pairs / 2, diameter};
}

void AllPairsShortestPaths::run_bfs() {
  const int n = graph_.n_nodes();
  const auto off = graph_.offsets();
  const auto nb = graph_.neighbours();
  std::vector<int> dist(static_cast<std::size_t>(n), -1);
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(n));
  std::uint64_t ordered_sum = 0;
  std::uint64_t ordered_pairs = 0;
  int diameter = 0;
  for (int s = 0; s < n; ++s) {
    queue.clear();
    queue.push_back(s);
    dist[s] = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int v = queue[q];
      for (int h = off[v]; h < off[v + 1]; ++h) {
        const int w = nb[h];
        if (dist[w] < 0) {
          dist[w] = dist[v] + 1;
          queue.push_back(w);
          ordered_sum += static_cast<std::uint64_t>(dist[w]);
          diameter = std::max(diameter, dist[w]);
        }
      }
    }
    ordered_pairs += queue.size() - 1;
    for (const int v : queue) dist[v] = -1;
  }
  GN_ASSERT(ordered_sum % 2 == 0 && ordered_pairs % 2 == 0);
  stats_ = {ordered_sum / 2, ordered_pairs / 2, diameter};
}

}  // namespace gn::network
