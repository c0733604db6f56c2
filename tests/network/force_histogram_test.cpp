// Tests of the P(f_n) histogram.
#include "gn/network/force_histogram.hpp"

#include <gtest/gtest.h>

#include "gn/core/error.hpp"
#include "test_packings.hpp"

namespace gn::network {
namespace {

TEST(ForceHistogram, BinsNormalisedForces) {
  // F_n = 1, 1, 2, 4: <F_n> = 2, f_n = 0.5, 0.5, 1, 2. Width 0.5: bins [0,.5) 0, [.5,1) 2,
  // [1,1.5) 1, [1.5,2) 0, [2,2.5) 1 (a value on a bin edge goes up). Density 2/(4*0.5) = 1.
  std::vector<Vec2> pts = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  const Graph g = test::graph_of(pts, {{0, 1}, {1, 2}, {2, 3}, {3, 4}}, {1, 1, 2, 4});
  ForceHistogram h(g, 0.5);
  h.run();
  const Histogram& r = h.result();
  EXPECT_EQ(r.mean_fn, 2.0);
  EXPECT_EQ(r.n, 4);
  EXPECT_EQ(r.counts, (std::vector<int>{0, 2, 1, 0, 1}));
  EXPECT_DOUBLE_EQ(r.density(1), 1.0);
  EXPECT_DOUBLE_EQ(r.density(4), 0.5);
}

TEST(ForceHistogram, EmptyGraphAndBadWidth) {
  const Graph g(3, {});
  ForceHistogram h(g, 0.1);
  h.run();
  EXPECT_EQ(h.result().n, 0);
  EXPECT_TRUE(h.result().counts.empty());
  EXPECT_THROW(ForceHistogram(g, 0.0), UsageError);
  EXPECT_THROW(ForceHistogram(g, -1.0), UsageError);
}

}  // namespace
}  // namespace gn::network
