// Tests of the polygon census: size classes, exact sizes, mean force per size.
#include "gn/network/polygon_census.hpp"

#include <gtest/gtest.h>

namespace gn::network {
namespace {

TEST(PolygonCensus, ClassesExactSizesAndMeanForce) {
  // Two triangles (mean F_n 1 and 2 -> 1.5), one square (4), one 8-gon (8) and one 11-gon (2):
  // class 8+ holds both large ones with mean (8 + 2)/2 = 5; exact sizes keep 8 and 11 apart.
  const std::vector<Polygon> polys = {
      {3, 0.4, 1.0}, {4, 1.0, 4.0}, {3, 0.4, 2.0}, {8, 5.0, 8.0}, {11, 9.0, 2.0}};
  PolygonCensus c(polys);
  c.run();
  const PolygonCounts& r = c.result();
  EXPECT_EQ(r.total, 5);
  EXPECT_EQ(r.of_class(3).count, 2);
  EXPECT_DOUBLE_EQ(r.of_class(3).mean_fn, 1.5);
  EXPECT_EQ(r.of_class(4).count, 1);
  EXPECT_EQ(r.of_class(5).count, 0);
  EXPECT_EQ(r.of_class(5).mean_fn, 0.0);
  EXPECT_EQ(r.of_class(8).count, 2);
  EXPECT_EQ(r.of_class(20).count, 2);  // 20 falls in 8+
  EXPECT_DOUBLE_EQ(r.of_class(8).mean_fn, 5.0);
  ASSERT_EQ(r.by_size.size(), 4U);
  EXPECT_EQ(r.by_size.at(8).count, 1);
  EXPECT_DOUBLE_EQ(r.by_size.at(11).mean_fn, 2.0);
}

TEST(PolygonCensus, ClassIndex) {
  EXPECT_EQ(PolygonCounts::class_of(3), 0);
  EXPECT_EQ(PolygonCounts::class_of(7), 4);
  EXPECT_EQ(PolygonCounts::class_of(8), 5);
  EXPECT_EQ(PolygonCounts::class_of(100), 5);
}

}  // namespace
}  // namespace gn::network
