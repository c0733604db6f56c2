// Bounded, deterministic fuzzing of the CSV reader and the analysis after it: mutated disks and
// contacts files are either read and analysed or refused (gn::UsageError from the reader,
// gn::RuntimeError from a face walk on crossing edges), never a crash, a hang or another
// exception (run under ASan/UBSan in CI).
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "gn/core/error.hpp"
#include "gn/core/rng.hpp"
#include "gn/network/csv_packing.hpp"
#include "gn/network/snapshot_analysis.hpp"

namespace gn::network {
namespace {

/// Mutations per run: each costs well under a millisecond (ASan: a few).
constexpr int kIterations = 3000;

const std::string kDisks =
    "id,x,y,r\n0,0,0,0.5\n1,1,0,0.5\n2,0.5,0.866,0.5\n3,1.5,0.866,0.5\n4,2,0,0.5\n";
const std::string kContacts =
    "i,j,fn,ft\n0,1,1.5,0.1\n0,2,2,0\n1,2,0.5,0\n1,3,1,0\n2,3,3,0.2\n1,4,1,0\n3,4,2,0\n0,-1,4,0\n";

/// Fragments that probe the reader's edges: separators, signs, exponents, special values.
const char* const kFragments[] = {",",   "\n",  "-",     "e",    "9",
                                  "nan", "inf", "1e308", "-0",   "  ",
                                  "\r",  "1,5", "\t",    "0x10", "99999999999999999999",
                                  "\0",  "id",  "fn",    "-1"};

std::string mutate(std::string s, Rng& rng) {
  const int edits = 1 + static_cast<int>(rng.next() % 4);
  for (int k = 0; k < edits; ++k) {
    const std::size_t at = s.empty() ? 0 : rng.next() % (s.size() + 1);
    switch (rng.next() % 5) {
      case 0:  // flip a byte
        if (!s.empty()) s[at % s.size()] = static_cast<char>(rng.next() & 0xff);
        break;
      case 1: {  // insert a fragment
        const auto& f = kFragments[rng.next() % std::size(kFragments)];
        s.insert(at, std::string(f, f[0] == '\0' ? 1 : std::char_traits<char>::length(f)));
        break;
      }
      case 2:  // delete a short range
        s.erase(at, rng.next() % 8);
        break;
      case 3: {  // duplicate a line
        const auto begin = s.rfind('\n', at);
        const auto end = s.find('\n', at);
        const auto from = begin == std::string::npos ? 0 : begin + 1;
        s.insert(from,
                 s.substr(from, end == std::string::npos ? std::string::npos : end - from + 1));
        break;
      }
      default:  // truncate
        s.resize(at);
        break;
    }
  }
  return s;
}

TEST(CsvFuzz, MutatedFilesAreReadOrRefusedNeverCrash) {
  Rng rng(20261217);
  int read = 0, refused = 0;
  for (int k = 0; k < kIterations; ++k) {
    const bool disks_side = rng.next() % 2 == 0;
    const std::string disks = disks_side ? mutate(kDisks, rng) : kDisks;
    const std::string contacts = disks_side ? kContacts : mutate(kContacts, rng);
    std::istringstream d(disks), c(contacts);
    try {
      const CsvPacking p = read_packing_csv(d, "d.csv", c, "c.csv");
      SnapshotAnalysis analysis(p.packing, AnalysisConfig{});
      analysis.run();
      // A packing that was read has an edge count the analysis agrees with.
      EXPECT_LE(analysis.report().contact.n_edges, static_cast<int>(p.packing.contacts.size()));
      ++read;
    } catch (const UsageError& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    } catch (const RuntimeError& e) {
      // A packing that reads but cannot be analysed (moved centres make contact edges cross:
      // the planar-face walk refuses it).
      ++refused;
      EXPECT_NE(std::string(e.what()).find("planar faces"), std::string::npos) << e.what();
    }
  }
  // Both outcomes are exercised (a fuzzer that only ever hits one path tests nothing).
  EXPECT_GT(read, kIterations / 20);
  EXPECT_GT(refused, kIterations / 4);
  RecordProperty("read", read);
  RecordProperty("refused", refused);
}

}  // namespace
}  // namespace gn::network
