// The JSON document `netan file` prints for one analysed packing.
#pragma once

#include <string>

#include "gn/network/snapshot_analysis.hpp"

namespace gn::network {

/// One JSON object (see docs/network.md for the schema):
///   {"n_nodes", "n_edges", "mean_degree", "n_components", "giant_size", "sum_dist",
///    "n_pairs", "mean_path", "diameter", "polygons": {"3": c, ..., "8": c (8 = 8 and more)},
///    "force_networks": [{"fstar", "n_edges", "giant_size", "n_clusters", "mean_path",
///                        "diameter", "polygons": {...}}, ...]}
/// Doubles are printed in the shortest form that reads back to the same value.
std::string to_json(const SnapshotReport& report);

}  // namespace gn::network
