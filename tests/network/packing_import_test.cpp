// The import readers on small hand-written files: LAMMPS dumps (sign of the pair force, overlap
// filter, ids with holes, radius from an option, frames by timestep, boxes refused), extended XYZ
// and CSV pairs.
#include "gn/network/packing_import.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gn/core/error.hpp"

namespace gn::network {
namespace {

/// A dump custom snapshot; `rows` are "id x y radius" lines unless `columns` says otherwise.
std::string grains_dump(long timestep, const std::string& rows, int n,
                        const std::string& bounds = "ff ff pp\n0 4\n0 6\n-0.5 0.5",
                        const std::string& columns = "id type x y z radius") {
  return "ITEM: TIMESTEP\n" + std::to_string(timestep) + "\nITEM: NUMBER OF ATOMS\n" +
         std::to_string(n) + "\nITEM: BOX BOUNDS " + bounds + "\nITEM: ATOMS " + columns + "\n" +
         rows;
}

std::string pairs_dump(long timestep, const std::string& rows, int n,
                       const std::string& columns = "c_1[1] c_1[2] c_2[1] c_2[2] c_2[3]") {
  return "ITEM: TIMESTEP\n" + std::to_string(timestep) + "\nITEM: NUMBER OF ENTRIES\n" +
         std::to_string(n) + "\nITEM: BOX BOUNDS ff ff pp\n0 4\n0 6\n-0.5 0.5\nITEM: ENTRIES " +
         columns + "\n" + rows;
}

ImportOptions vector_columns() {
  ImportOptions o;
  o.pair_columns = {"id1", "id2", "fx", "fy", "-"};
  return o;
}

std::string error_of(const std::vector<TextFile>& files, const ImportOptions& options) {
  try {
    read_lammps_dumps(files, options);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "no error";
}

// Grain 7 at (1, 1) and grain 3 at (1.9, 1), radii 0.5: they overlap by 0.1 along x. Grain 10
// at (3, 3) touches nobody; its pair row with 7 is a neighbour-list entry, not a contact.
const std::string kGrains =
    "7 1 1 1 0 0.5\n"
    "3 1 1.9 1 0 0.5\n"
    "10 1 3 3 0 0.5\n";

TEST(LammpsDump, ProjectsTheForceOnTheFirstAtomOnTheLineOfCentres) {
  // Row "7 3": the force on 7 is (-2, 0.5): pushed away from 3 (repulsion 2) and up (0.5).
  // Sorted by id, grain 3 is index 0 and 7 index 1: the contact is (i=0, j=1), n from 7 to 3
  // = (+1, 0), t = (0, 1); the force on grain 3 is (2, -0.5), so F_n = 2, F_t = -0.5.
  const std::vector<TextFile> files = {
      {"g.dump", grains_dump(100, kGrains, 3)},
      {"p.dump", pairs_dump(100, "7 3 -2 0.5 0\n7 10 0 0 0\n", 2)}};
  const auto frames = read_lammps_dumps(files, vector_columns());
  ASSERT_EQ(frames.size(), 1u);
  const ImportedFrame& f = frames[0];
  EXPECT_EQ(f.timestep, 100);
  EXPECT_EQ(f.ids, (std::vector<std::int64_t>{3, 7, 10}));
  EXPECT_EQ(f.packing.x, (std::vector<double>{1.9, 1, 3}));
  ASSERT_EQ(f.packing.contacts.size(), 1u);
  const PackingContact& c = f.packing.contacts[0];
  EXPECT_EQ(c.i, 0);
  EXPECT_EQ(c.j, 1);
  EXPECT_DOUBLE_EQ(c.fn, 2.0);
  EXPECT_DOUBLE_EQ(c.ft, -0.5);
  // The contact point is in the middle of the overlap: x = 1.9 - (0.5 - 0.05) = 1.45.
  ASSERT_TRUE(c.point.has_value());
  EXPECT_DOUBLE_EQ(c.point->x(), 1.45);
  EXPECT_DOUBLE_EQ(c.point->y(), 1.0);
  EXPECT_EQ(f.dropped_pairs, 1u);
  EXPECT_FALSE(f.packing.periodic_box.has_value());
  EXPECT_EQ(f.box.x1, 4.0);
  EXPECT_EQ(f.box.y1, 6.0);
}

TEST(LammpsDump, TheSameContactFromTheOtherAtomIsMergedNotSummed) {
  // Row "3 7": the force on 3 is (2, -0.5), the same contact as above seen from grain 3.
  const std::vector<TextFile> files = {
      {"g.dump", grains_dump(0, kGrains, 3)},
      {"p.dump", pairs_dump(0, "3 7 2 -0.5 0\n7 3 -2 0.5 0\n", 2)}};
  const auto f = read_lammps_dumps(files, vector_columns()).at(0);
  ASSERT_EQ(f.packing.contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(f.packing.contacts[0].fn, 2.0);
  EXPECT_DOUBLE_EQ(f.packing.contacts[0].ft, -0.5);
  EXPECT_EQ(f.merged_duplicates, 1u);
}

TEST(LammpsDump, SumsRepeatedForceColumnsAndReadsNamedColumns) {
  // Normal part (fx fy) plus tangential part (p1 p2) of a gran pair style, each on atom 7.
  ImportOptions o;
  o.pair_columns = {"id1", "id2", "fx", "fy", "fx", "fy"};
  const std::vector<TextFile> files = {
      {"g.dump", grains_dump(0, kGrains, 3)},
      {"p.dump", pairs_dump(0, "7 3 -2 0 0 0.5\n", 1, "a b c d e f")}};
  const auto f = read_lammps_dumps(files, o).at(0);
  EXPECT_DOUBLE_EQ(f.packing.contacts.at(0).fn, 2.0);
  EXPECT_DOUBLE_EQ(f.packing.contacts.at(0).ft, -0.5);
  // Columns named as netan export names them need no option; fn, ft are taken as they are.
  const std::vector<TextFile> named = {
      {"g.dump", grains_dump(0, kGrains, 3)},
      {"p.dump", pairs_dump(0, "8 4 2 -0.5\n", 1, "id1 id2 fn ft")}};
  EXPECT_NE(error_of(named, {}).find("grain id 8"), std::string::npos) << error_of(named, {});
  const std::vector<TextFile> named_ok = {
      {"g.dump", grains_dump(0, kGrains, 3)},
      {"p.dump", pairs_dump(0, "7 3 2 -0.5\n", 1, "id1 id2 fn ft")}};
  const auto g = read_lammps_dumps(named_ok, {}).at(0);
  EXPECT_DOUBLE_EQ(g.packing.contacts.at(0).fn, 2.0);
  EXPECT_DOUBLE_EQ(g.packing.contacts.at(0).ft, -0.5);
}

TEST(LammpsDump, MatchesFramesByTimestepAcrossFiles) {
  // Two timesteps in one grains file; their pair forces in two files, in the other order.
  const std::string moved = "7 1 1 1 0 0.5\n3 1 2.5 1 0 0.5\n10 1 3 3 0 0.5\n";
  const std::vector<TextFile> files = {
      {"p2.dump", pairs_dump(200, "7 3 -1 0 0\n", 1)},
      {"g.dump", grains_dump(100, kGrains, 3) + grains_dump(200, moved, 3)},
      {"p1.dump", pairs_dump(100, "7 3 -2 0 0\n", 1)}};
  const auto frames = read_lammps_dumps(files, vector_columns());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].timestep, 100);
  EXPECT_EQ(frames[0].packing.contacts.size(), 1u);
  EXPECT_EQ(frames[1].timestep, 200);
  EXPECT_EQ(frames[1].packing.contacts.size(), 0u);  // 1.5 apart: no longer touching
  EXPECT_EQ(frames[1].dropped_pairs, 1u);
  // A timestep without its partner is an error, both ways round.
  const std::vector<TextFile> lonely = {{"g.dump", grains_dump(100, kGrains, 3)},
                                        {"p.dump", pairs_dump(200, "7 3 -1 0 0\n", 1)}};
  EXPECT_NE(error_of(lonely, vector_columns()).find("timestep 200 has pair forces but no grains"),
            std::string::npos);
}

TEST(LammpsDump, TakesRadiiFromDiameterOrTheOption) {
  const std::string rows = "1 1 1 1\n2 1 1.9 1\n";
  const std::vector<TextFile> files = {
      {"g.dump", grains_dump(0, rows, 2, "ff ff pp\n0 4\n0 6\n-0.5 0.5", "id type x y")},
      {"p.dump", pairs_dump(0, "1 2 -2 0 0\n", 1)}};
  EXPECT_NE(error_of(files, vector_columns()).find("no radius or diameter column"),
            std::string::npos);
  ImportOptions o = vector_columns();
  o.radius = 0.5;
  const auto f = read_lammps_dumps(files, o).at(0);
  EXPECT_EQ(f.packing.r, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(f.packing.contacts.size(), 1u);
  const std::vector<TextFile> diam = {
      {"g.dump", grains_dump(0, "1 1 1 1 1\n2 1 1.9 1 0.8\n", 2, "ff ff pp\n0 4\n0 6\n-0.5 0.5",
                             "id type x y diameter")},
      {"p.dump", pairs_dump(0, "1 2 -2 0 0\n", 1)}};
  EXPECT_EQ(read_lammps_dumps(diam, vector_columns()).at(0).packing.r,
            (std::vector<double>{0.5, 0.4}));
}

TEST(LammpsDump, UsesTheMinimumImageInAPeriodicBox) {
  // Grains at x = 0.2 and 3.9 in a box of side 4 touch across the boundary (distance 0.3).
  const std::vector<TextFile> files = {
      {"g.dump",
       grains_dump(0, "1 1 0.2 1 0 0.2\n2 1 3.9 1 0 0.2\n", 2, "pp pp pp\n0 4\n0 4\n-0.5 0.5")},
      {"p.dump", pairs_dump(0, "1 2 1 0 0\n", 1)}};
  const auto f = read_lammps_dumps(files, vector_columns()).at(0);
  ASSERT_TRUE(f.packing.periodic_box.has_value());
  ASSERT_EQ(f.packing.contacts.size(), 1u);
  // Grain 2 is at -0.1 seen from grain 1: n from 2 to 1 is +x, the force on 1 is +x.
  EXPECT_DOUBLE_EQ(f.packing.contacts[0].fn, 1.0);
}

TEST(LammpsDump, RefusesTriclinic3dAndHalfPeriodicBoxes) {
  const auto with_bounds = [](const std::string& bounds, const std::string& rows) {
    return std::vector<TextFile>{{"g.dump", grains_dump(0, rows, 2, bounds)},
                                 {"p.dump", pairs_dump(0, "1 2 -2 0 0\n", 1)}};
  };
  const std::string rows = "1 1 1 1 0 0.5\n2 1 1.9 1 0 0.5\n";
  EXPECT_NE(
      error_of(with_bounds("xy xz yz ff ff pp\n0 4 0.5\n0 6 0\n-0.5 0.5 0", rows), vector_columns())
          .find("g.dump:5: triclinic box"),
      std::string::npos);
  EXPECT_NE(error_of(with_bounds("pp ff pp\n0 4\n0 6\n-0.5 0.5", rows), vector_columns())
                .find("periodic in x but not in y"),
            std::string::npos);
  EXPECT_NE(error_of(with_bounds("ff ff ff\n0 4\n0 6\n0 4", "1 1 1 1 0 0.5\n2 1 1.9 1 1 0.5\n"),
                     vector_columns())
                .find("is 3D (z ranges from 0 to 1)"),
            std::string::npos);
  EXPECT_NE(error_of(with_bounds("ff ff pp\n0 4\n0 6\n-0.5 0.5", rows), {})
                .find("ENTRIES column 'c_1[1]' has no meaning"),
            std::string::npos);
}

TEST(Extxyz, ReadsFramesWithTheirContactFiles) {
  const std::string frame =
      "2\n"
      "Lattice=\"4 0 0 0 6 0 0 0 1\" Origin=\"-1 0 -0.5\" "
      "Properties=id:I:1:pos:R:3:radius:R:1 pbc=\"F F F\" gamma=4\n"
      "5 0 1 0 0.5\n"
      "9 0.9 1 0 0.5\n";
  const std::string contacts = "i,j,fn,ft\n9,5,2,-0.5\n";
  const std::vector<TextFile> files = {
      {"a.extxyz", frame + frame}, {"c0.csv", contacts}, {"c1.csv", "i,j,fn\n"}};
  const auto frames = read_extxyz(files, {});
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].ids, (std::vector<std::int64_t>{5, 9}));
  EXPECT_EQ(frames[0].box.x0, -1.0);
  EXPECT_EQ(frames[0].box.x1, 3.0);
  EXPECT_FALSE(frames[0].box.periodic);
  EXPECT_EQ(frames[0].info.at("gamma"), "4");
  ASSERT_EQ(frames[0].packing.contacts.size(), 1u);
  EXPECT_EQ(frames[0].packing.contacts[0].i, 0);  // turned round: i < j, F_n, F_t unchanged
  EXPECT_EQ(frames[0].packing.contacts[0].fn, 2.0);
  EXPECT_EQ(frames[0].packing.contacts[0].ft, -0.5);
  EXPECT_TRUE(frames[1].packing.contacts.empty());

  const auto error = [](const std::vector<TextFile>& f) -> std::string {
    try {
      read_extxyz(f, {});
    } catch (const UsageError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error({{"a.extxyz", frame}}).find("1 extended XYZ frames but 0 contacts"),
            std::string::npos);
  std::string tilted = frame;
  tilted.replace(tilted.find("4 0 0 0 6"), 9, "4 0 0 1 6");
  EXPECT_NE(error({{"a.extxyz", tilted}, {"c.csv", contacts}}).find("is triclinic"),
            std::string::npos);
  std::string half = frame;
  half.replace(half.find("F F F"), 5, "T F F");
  EXPECT_NE(error({{"a.extxyz", half}, {"c.csv", contacts}}).find("periodic in only one"),
            std::string::npos);
  std::string deep = frame;
  deep.replace(deep.find("9 0.9 1 0 0.5"), 13, "9 0.9 1 2 0.5");
  EXPECT_NE(error({{"a.extxyz", deep}, {"c.csv", contacts}}).find("is 3D"), std::string::npos);
}

TEST(CsvPairs, ReadsDisksAndContactsWithWallPoints) {
  const std::vector<TextFile> files = {
      {"d.csv", "id,x,y,r\n4,1,0.5,0.5\n2,1.9,0.5,0.5\n"},
      {"c.csv", "i,j,fn,ft,cx,cy\n4,2,3,0.25,1.45,0.5\n4,-1,1,0,1,0\n"}};
  ImportOptions o;
  o.box = ImportBox{0, 4, 0, 6, false};
  const auto frames = read_csv_pairs(files, o);
  ASSERT_EQ(frames.size(), 1u);
  const ImportedFrame& f = frames[0];
  EXPECT_EQ(f.ids, (std::vector<std::int64_t>{2, 4}));
  ASSERT_EQ(f.packing.contacts.size(), 2u);
  EXPECT_EQ(f.packing.contacts[0].i, 0);
  EXPECT_EQ(f.packing.contacts[0].j, 1);
  EXPECT_EQ(f.packing.contacts[1].i, 1);  // disk 4 on the floor
  EXPECT_EQ(f.packing.contacts[1].j, -1);
  EXPECT_EQ(f.box.x1, 4.0);
  // Without a box: the bounding box of the disks; a wall contact needs its point.
  ImportOptions none;
  EXPECT_EQ(read_csv_pairs(files, none).at(0).box.x1, 2.4);
  const std::vector<TextFile> no_point = {{"d.csv", "id,x,y,r\n4,1,0.5,0.5\n"},
                                          {"c.csv", "i,j,fn\n4,-1,1\n"}};
  EXPECT_THROW(read_csv_pairs(no_point, o), UsageError);
}

}  // namespace
}  // namespace gn::network
