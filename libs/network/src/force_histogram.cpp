// Histogram of normalised normal forces.
#include "gn/network/force_histogram.hpp"

#include <cmath>

#include "gn/core/error.hpp"
#include "gn/network/force_networks.hpp"

namespace gn::network {

ForceHistogram::ForceHistogram(const Graph& graph, double bin_width) : graph_(graph) {
  if (!(bin_width > 0.0) || !std::isfinite(bin_width)) {
    usage_error("force histogram: bin width {} must be a finite number > 0", bin_width);
  }
  hist_.bin_width = bin_width;
}

void ForceHistogram::run() {
  hist_.counts.clear();
  hist_.n = 0;
  hist_.mean_fn = mean_normal_force(graph_);
  if (!(hist_.mean_fn > 0.0)) return;  // no contact, or all forces zero: f_n undefined
  for (const Edge& e : graph_.edges()) {
    const auto bin = static_cast<std::size_t>(std::floor(e.fn / hist_.mean_fn / hist_.bin_width));
    if (bin >= hist_.counts.size()) hist_.counts.resize(bin + 1, 0);
    ++hist_.counts[bin];
    ++hist_.n;
  }
}

}  // namespace gn::network
