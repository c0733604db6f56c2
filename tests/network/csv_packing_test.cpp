// Tests of the CSV packing reader: a valid file, its merging policy, and every error it reports.
#include "gn/network/csv_packing.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "gn/core/error.hpp"

namespace gn::network {
namespace {

CsvPacking read(const std::string& disks, const std::string& contacts) {
  std::istringstream d(disks);
  std::istringstream c(contacts);
  return read_packing_csv(d, "d.csv", c, "c.csv");
}

// The UsageError message of reading the two texts ("" if none).
std::string error_of(const std::string& disks, const std::string& contacts) {
  try {
    read(disks, contacts);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

const std::string kDisks = "id,x,y,r\n5,0,0,0.5\n7,1,0,0.5\n9,2,0,0.5\n";

TEST(CsvPacking, ReadsTheHexagonFile) {
  // Wheel of 7 disks: 12 distinct pairs, one listed twice ((10,16) and (16,10): merged, F_n
  // kept at the larger 2.0), one wall contact.
  const CsvPacking p =
      read_packing_csv_files(GN_SOURCE_DIR "/tests/data/network/hexagon_disks.csv",
                             GN_SOURCE_DIR "/tests/data/network/hexagon_contacts.csv");
  EXPECT_EQ(p.packing.size(), 7);
  EXPECT_EQ(p.ids[6], 16);
  EXPECT_EQ(p.merged_duplicates, 1U);
  EXPECT_EQ(p.wall_contacts, 1U);
  ASSERT_EQ(p.packing.contacts.size(), 13U);
  EXPECT_EQ(p.packing.contacts[6].fn, 2.0);
  EXPECT_EQ(p.packing.contacts[12].j, -1);
}

TEST(CsvPacking, ColumnsByNameOptionalFtBlankLinesAndCr) {
  const CsvPacking p =
      read("r, y ,id,x,extra\r\n0.5,0,5,0,a\r\n\r\n0.5,0,7,1,b\r\n", "fn,j,i\n2.5,7,5\n");
  ASSERT_EQ(p.packing.size(), 2);
  EXPECT_EQ(p.packing.x[1], 1.0);
  ASSERT_EQ(p.packing.contacts.size(), 1U);
  EXPECT_EQ(p.packing.contacts[0].i, 0);
  EXPECT_EQ(p.packing.contacts[0].j, 1);
  EXPECT_EQ(p.packing.contacts[0].fn, 2.5);
  EXPECT_EQ(p.packing.contacts[0].ft, 0.0);
}

TEST(CsvPacking, DuplicatePairsAreMergedKeepingTheLargerForce) {
  // (5,7) three times with F_n 1, 4, 2 -> one contact with F_n 4 (not 7: not summed).
  const CsvPacking p = read(kDisks, "i,j,fn\n5,7,1\n7,5,4\n5,7,2\n7,9,1\n");
  EXPECT_EQ(p.merged_duplicates, 2U);
  ASSERT_EQ(p.packing.contacts.size(), 2U);
  EXPECT_EQ(p.packing.contacts[0].fn, 4.0);
}

TEST(CsvPacking, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("id,x,r\n1,0,0.5\n", "i,j,fn\n"), "d.csv:1: missing column 'y' in header");
  EXPECT_EQ(error_of(kDisks, "i,fn\n"), "c.csv:1: missing column 'j' in header");
  EXPECT_EQ(error_of("", "i,j,fn\n"), "d.csv: empty file, expected a header line");
  EXPECT_EQ(error_of(kDisks, "i,j,fn\n5,7,1\n5,8,1\n"),
            "c.csv:3: contact refers to unknown disk id j = 8");
  EXPECT_EQ(error_of(kDisks, "i,j,fn\n4,7,1\n"),
            "c.csv:2: contact refers to unknown disk id i = 4");
  EXPECT_EQ(error_of("id,x,y,r\n1,0,zero,0.5\n", "i,j,fn\n"),
            "d.csv:2: y 'zero' is not a finite number");
  EXPECT_EQ(error_of("id,x,y,r\n1,0,0,nan\n", "i,j,fn\n"),
            "d.csv:2: r 'nan' is not a finite number");
  EXPECT_EQ(error_of("id,x,y,r\n1.5,0,0,0.5\n", "i,j,fn\n"), "d.csv:2: id '1.5' is not an integer");
  EXPECT_EQ(error_of("id,x,y,r\n1,0,0\n", "i,j,fn\n"),
            "d.csv:2: 3 fields, but the header has 4 (a stray or missing column, or a decimal "
            "comma?)");
  // A stray column or a decimal comma would shift fn into ft: refused, not read.
  EXPECT_EQ(error_of(kDisks, "i,j,fn,ft\n5,7,1,5,0.2\n"),
            "c.csv:2: 5 fields, but the header has 4 (a stray or missing column, or a decimal "
            "comma?)");
  EXPECT_EQ(error_of(kDisks, "i,j,fn\n5,7,1,5\n"),
            "c.csv:2: 4 fields, but the header has 3 (a stray or missing column, or a decimal "
            "comma?)");
  // Control bytes of a field are escaped and a long field is cut: one short line.
  EXPECT_EQ(error_of("id,x,y,r\n1,0,\x1b[2J,0.5\n", "i,j,fn\n"),
            "d.csv:2: y '\\x1b[2J' is not a finite number");
  EXPECT_EQ(error_of("id,x,y,r\n1,0," + std::string(1000, 'z') + ",0.5\n", "i,j,fn\n"),
            "d.csv:2: y '" + std::string(60, 'z') + "...' is not a finite number");
  EXPECT_EQ(error_of("id,x,y,r\n1,0,0,0.5\n1,1,0,0.5\n", "i,j,fn\n"),
            "d.csv:3: duplicate disk id 1");
  EXPECT_EQ(error_of("id,x,y,r\n1,0,0,0\n", "i,j,fn\n"), "d.csv:2: radius 0 of disk 1 must be > 0");
  EXPECT_EQ(error_of(kDisks, "i,j,fn\n\n7,7,1\n"), "c.csv:3: self-contact of disk 7");
  EXPECT_EQ(error_of(kDisks, "i,j,fn\n5,7,-1\n"), "c.csv:2: normal force fn = -1 is negative");
  EXPECT_EQ(error_of(kDisks, "i,j,fn,ft\n5,7,1,x\n"), "c.csv:2: ft 'x' is not a finite number");
}

TEST(CsvPacking, MissingFileIsAUsageError) {
  EXPECT_THROW(read_packing_csv_files("/nonexistent/d.csv", "/nonexistent/c.csv"), UsageError);
}

}  // namespace
}  // namespace gn::network
