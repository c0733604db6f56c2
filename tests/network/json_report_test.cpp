// Tests of the JSON report on the 7-disk wheel of tests/data/network.
#include "gn/network/json_report.hpp"

#include <gtest/gtest.h>

#include "gn/network/csv_packing.hpp"

namespace gn::network {
namespace {

TEST(JsonReport, WheelReportIsExact) {
  // Wheel: hub + 6 rim disks, 12 edges, 6 triangles. Distances: 6 spokes and 6 rim edges at 1,
  // the other 9 rim pairs at 2 (through the hub): sum 30 over 21 pairs, D = 2.
  // <F_n> = (6*1 + 3*2 + 3*3)/12 = 1.75 (rim 1, spokes 2 and 3; the duplicate spoke keeps 2).
  // f* = 1: threshold 1.75 keeps the 6 spokes (a star: 6 pairs at 1, 15 at 2: sum 36).
  // f* = 1.2: threshold 2.1 keeps the 3 spokes at 3 (a star of 4 nodes: sum 3 + 3*2 = 9 over 6).
  const CsvPacking p =
      read_packing_csv_files(GN_SOURCE_DIR "/tests/data/network/hexagon_disks.csv",
                             GN_SOURCE_DIR "/tests/data/network/hexagon_contacts.csv");
  AnalysisConfig cfg;
  cfg.fstars = {1.0, 1.2};
  SnapshotAnalysis a(p.packing, cfg);
  a.run();
  EXPECT_EQ(a.report().mean_fn, 1.75);
  const std::string expected =
      "{\"n_nodes\": 7, \"n_edges\": 12, \"mean_degree\": 3.4285714285714284, "
      "\"n_components\": 1, \"giant_size\": 7, \"sum_dist\": 30, \"n_pairs\": 21, "
      "\"mean_path\": 1.4285714285714286, \"diameter\": 2, "
      "\"polygons\": {\"3\": 6, \"4\": 0, \"5\": 0, \"6\": 0, \"7\": 0, \"8\": 0}, "
      "\"force_networks\": [\n"
      "  {\"fstar\": 1, \"n_edges\": 6, \"giant_size\": 7, \"n_clusters\": 1, "
      "\"mean_path\": 1.7142857142857142, \"diameter\": 2, "
      "\"polygons\": {\"3\": 0, \"4\": 0, \"5\": 0, \"6\": 0, \"7\": 0, \"8\": 0}},\n"
      "  {\"fstar\": 1.2, \"n_edges\": 3, \"giant_size\": 4, \"n_clusters\": 1, "
      "\"mean_path\": 1.5, \"diameter\": 2, "
      "\"polygons\": {\"3\": 0, \"4\": 0, \"5\": 0, \"6\": 0, \"7\": 0, \"8\": 0}}\n"
      "]}\n";
  EXPECT_EQ(to_json(a.report()), expected);
}

}  // namespace
}  // namespace gn::network
