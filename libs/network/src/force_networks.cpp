// f* grids, <F_n>, and the per-threshold force-network metrics.
#include "gn/network/force_networks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "gn/core/error.hpp"
#include "gn/network/components.hpp"
#include "gn/network/planar_faces.hpp"

namespace gn::network {

namespace {

// A plain decimal "123.4500" as the integer 1234500 and its number of fractional digits.
struct Decimal {
  std::int64_t digits = 0;
  int scale = 0;
};

std::optional<Decimal> parse_decimal(std::string_view s) {
  Decimal d;
  bool any = false;
  bool point = false;
  for (const char ch : s) {
    if (ch == '.' && !point) {
      point = true;
    } else if (ch >= '0' && ch <= '9') {
      if (d.digits > 100'000'000'000'000) return std::nullopt;  // too many digits
      d.digits = d.digits * 10 + (ch - '0');
      if (point) ++d.scale;
      any = true;
    } else {
      return std::nullopt;
    }
  }
  if (!any || d.scale > 12) return std::nullopt;
  return d;
}

double parse_value(std::string_view item, std::string_view spec) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
  if (ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v) || v < 0.0) {
    usage_error("--fstar '{}': '{}' is not a finite number >= 0", spec, item);
  }
  return v;
}

std::int64_t pow10(int k) {
  std::int64_t p = 1;
  for (int i = 0; i < k; ++i) p *= 10;
  return p;
}

// The decimal on `scale` fractional digits, if it stays exactly representable in a double.
std::optional<std::int64_t> scaled(const std::optional<Decimal>& d, int scale) {
  constexpr std::int64_t kExact = std::int64_t{1} << 53;
  if (!d) return std::nullopt;
  const std::int64_t f = pow10(scale - d->scale);
  if (d->digits > kExact / f) return std::nullopt;
  return d->digits * f;
}

constexpr std::size_t kMaxGrid = 100'000;

std::vector<double> parse_range(std::string_view spec, std::string_view a, std::string_view b,
                                std::string_view c) {
  const double start = parse_value(a, spec);
  const double stop = parse_value(b, spec);
  const double step = parse_value(c, spec);
  if (!(step > 0.0)) usage_error("--fstar '{}': the step must be > 0", spec);
  if (stop < start) usage_error("--fstar '{}': stop {} is below start {}", spec, stop, start);
  std::vector<double> out;
  const auto da = parse_decimal(a);
  const auto db = parse_decimal(b);
  const auto dc = parse_decimal(c);
  const int scale = std::max({da ? da->scale : 0, db ? db->scale : 0, dc ? dc->scale : 0});
  const auto ia = scaled(da, scale);
  const auto ib = scaled(db, scale);
  const auto ic = scaled(dc, scale);
  if (ia && ib && ic && *ic > 0) {
    // Exact integer arithmetic on the common decimal scale; one rounding per value (the
    // integers stay below 2^53, so the conversion to double is exact).
    const std::int64_t n = (*ib - *ia) / *ic + 1;
    if (static_cast<std::size_t>(n) > kMaxGrid) usage_error("--fstar '{}': too many values", spec);
    const auto den = static_cast<double>(pow10(scale));
    for (std::int64_t k = 0; k < n; ++k) out.push_back(static_cast<double>(*ia + k * *ic) / den);
  } else {
    const double n = std::floor((stop - start) / step * (1.0 + 1e-12)) + 1.0;
    if (n > static_cast<double>(kMaxGrid)) usage_error("--fstar '{}': too many values", spec);
    for (int k = 0; k < static_cast<int>(n); ++k) out.push_back(start + k * step);
  }
  return out;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = s.find(sep, begin);
    std::string_view part = s.substr(begin, end == std::string_view::npos ? s.npos : end - begin);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    parts.push_back(part);
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  return parts;
}

int count_above(const Graph& g, double threshold) {
  int n = 0;
  for (const Edge& e : g.edges()) n += e.fn > threshold ? 1 : 0;
  return n;
}

}  // namespace

std::vector<double> parse_fstar_spec(std::string_view spec) {
  const auto colon = split(spec, ':');
  if (colon.size() == 3) return parse_range(spec, colon[0], colon[1], colon[2]);
  if (colon.size() != 1) {
    usage_error("--fstar '{}': expected START:STOP:STEP or a comma-separated list", spec);
  }
  std::vector<double> out;
  for (const std::string_view item : split(spec, ',')) out.push_back(parse_value(item, spec));
  return out;
}

std::vector<double> default_fstar_grid() { return parse_fstar_spec("0:3:0.1"); }

double mean_normal_force(const Graph& graph) {
  if (graph.n_edges() == 0) return 0.0;
  double sum = 0.0;
  for (const Edge& e : graph.edges()) sum += e.fn;
  if (std::isfinite(sum)) return sum / graph.n_edges();
  // Forces near the double range (F_n ~ 1e308): the sum overflows though the mean does not.
  // Summing F_n / n instead keeps every partial sum below the largest F_n (kept as the first
  // way otherwise: the same bits as before for every ordinary packing).
  const double n = graph.n_edges();
  double mean = 0.0;
  for (const Edge& e : graph.edges()) mean += e.fn / n;
  return mean;
}

ForceNetworkRow analyze_force_network(const Graph& graph, double fstar, double mean_fn) {
  ForceNetworkRow row;
  row.fstar = fstar;
  row.threshold = fstar * mean_fn;
  // Per-thread buffers reused from threshold to threshold (and snapshot to snapshot).
  thread_local std::vector<std::uint8_t> keep;
  thread_local Graph kept;
  keep.resize(static_cast<std::size_t>(graph.n_edges()));
  for (int e = 0; e < graph.n_edges(); ++e) {
    keep[e] = graph.edge(e).fn > row.threshold ? 1 : 0;
  }
  graph.filter_into(keep, kept);
  const Graph& g = kept;
  row.n_edges = g.n_edges();

  Components comp(g);
  comp.run();
  for (int v = 0; v < g.n_nodes(); ++v) row.n_nodes += g.degree(v) > 0 ? 1 : 0;
  row.n_clusters = comp.n_components_of_size_at_least(2);
  row.giant_size = g.n_edges() == 0 ? 0 : comp.giant_size();

  AllPairsShortestPaths paths(g);
  paths.run();
  row.paths = paths.result();

  PlanarFaces faces(g);
  faces.run();
  PolygonCensus census(faces.polygons());
  census.run();
  row.polygons = census.result();
  return row;
}

void ForceNetworkSweep::run() {
  mean_fn_ = mean_normal_force(graph_);
  rows_.clear();
  rows_.reserve(fstars_.size());
  for (const double f : fstars_) {
    // The kept sets are nested (F_n > t shrinks as t grows), so for non-decreasing thresholds
    // an equal edge count means the same network: reuse the previous row.
    const double t = f * mean_fn_;
    if (!rows_.empty() && t >= rows_.back().threshold &&
        count_above(graph_, t) == rows_.back().n_edges) {
      ForceNetworkRow row = rows_.back();
      row.fstar = f;
      row.threshold = t;
      rows_.push_back(std::move(row));
      continue;
    }
    rows_.push_back(analyze_force_network(graph_, f, mean_fn_));
  }
}

}  // namespace gn::network
