// A tool given bad input, as the command-line suites check it: exit 2, one line on stderr that
// names what was wrong, and the database's bytes as they were.
#pragma once

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "process.hpp"
#include "temp_dir.hpp"

namespace gn::test {

struct BadInput {
  std::vector<std::string> args;  ///< the tool's arguments, as the suite reads them
  std::string mentions;           ///< the message must name the offending value or option
};

inline void PrintTo(const BadInput& b, std::ostream* os) {
  for (const auto& a : b.args) *os << a << ' ';
}

/// Expects `r` to be the refusal `bad` asks for, with the database at `db` still holding
/// `before`, its bytes before the tool ran.
inline void expect_refused(const ProcessResult& r, const BadInput& bad, const std::string& db,
                           const std::string& before) {
  expect_refusal(r, bad.mentions);
  EXPECT_EQ(read_bytes(db), before);
}

}  // namespace gn::test
