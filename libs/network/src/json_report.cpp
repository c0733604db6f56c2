// JSON writer for a snapshot report (no JSON library: the document is small and fixed).
#include "gn/network/json_report.hpp"

#include <fmt/format.h>

#include <iterator>

namespace gn::network {

namespace {

void write_polygons(std::string& out, const PolygonCounts& counts) {
  out += '{';
  for (int c = 0; c < PolygonCounts::kClasses; ++c) {
    fmt::format_to(std::back_inserter(out), "{}\"{}\": {}", c == 0 ? "" : ", ", c + 3,
                   counts.by_class[c].count);
  }
  out += '}';
}

}  // namespace

std::string to_json(const SnapshotReport& report) {
  const NetworkMetrics& m = report.contact;
  std::string out;
  auto it = std::back_inserter(out);
  fmt::format_to(it,
                 "{{\"n_nodes\": {}, \"n_edges\": {}, \"mean_degree\": {}, \"n_components\": {}, "
                 "\"giant_size\": {}, \"sum_dist\": {}, \"n_pairs\": {}, \"mean_path\": {}, "
                 "\"diameter\": {}, \"polygons\": ",
                 m.n_nodes, m.n_edges, m.mean_degree, m.n_components, m.giant_size,
                 m.paths.sum_dist, m.paths.n_pairs, m.paths.mean_path(), m.paths.diameter);
  write_polygons(out, report.polygons);
  out += ", \"force_networks\": [";
  for (std::size_t k = 0; k < report.force_networks.size(); ++k) {
    const ForceNetworkRow& r = report.force_networks[k];
    fmt::format_to(
        it,
        "{}\n  {{\"fstar\": {}, \"n_edges\": {}, \"giant_size\": {}, \"n_clusters\": {}, "
        "\"mean_path\": {}, \"diameter\": {}, \"polygons\": ",
        k == 0 ? "" : ",", r.fstar, r.n_edges, r.giant_size, r.n_clusters, r.paths.mean_path(),
        r.paths.diameter);
    write_polygons(out, r.polygons);
    out += '}';
  }
  out += report.force_networks.empty() ? "]}\n" : "\n]}\n";
  return out;
}

}  // namespace gn::network
