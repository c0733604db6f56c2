// P(f_n): histogram of the normalised normal forces f_n = F_n / <F_n>.
#pragma once

#include <vector>

#include "gn/network/graph.hpp"

namespace gn::network {

/// Bin k holds k*w <= f_n < (k+1)*w; the last bin is the one holding the largest f_n.
struct Histogram {
  double bin_width = 0.0;
  double mean_fn = 0.0;     ///< the <F_n> used to normalise
  int n = 0;                ///< contacts counted
  std::vector<int> counts;  ///< per bin
  /// Probability density in bin k: counts[k] / (n * bin_width); 0 when n = 0.
  double density(std::size_t k) const { return n == 0 ? 0.0 : counts[k] / (n * bin_width); }
};

/// Histogram of f_n over the edges (grain-grain contacts) of a graph; <F_n> over the same edges.
class ForceHistogram {
 public:
  /// Throws gn::UsageError unless bin_width is finite and > 0.
  ForceHistogram(const Graph& graph, double bin_width);
  ForceHistogram(const Graph&&, double) = delete;  // keeps a reference: no temporaries
  void run();
  const Histogram& result() const { return hist_; }

 private:
  const Graph& graph_;
  Histogram hist_;
};

}  // namespace gn::network
