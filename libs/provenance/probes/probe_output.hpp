// What both probes do with their digest: print the identity, and write the source file that
// defines it only when its content changes (so that a change that leaves the numbers alone, e.g.
// a comment in libs/dem, relinks the probe but recompiles and relinks nothing else).
#pragma once

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>

#include "gn/core/sha256.hpp"
#include "gn/provenance/identity.hpp"

namespace gn::provenance::probe {

/// Appends the bytes of a value (a double bit for bit, an integer) to a digest input.
template <typename T>
void append(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
}

/// Usage: PROBE [OUTPUT.cpp]. Writes `function` returning the identity of `bytes` into
/// OUTPUT.cpp if its content differs, prints the identity on stdout, returns the exit code.
inline int finish(int argc, char** argv, std::string_view prefix, std::string_view function,
                  std::string_view scene, const std::string& bytes) {
  const std::string identity = make_identity(prefix, sha256_hex(bytes));
  fmt::print("{}\n", identity);
  if (argc < 2) return 0;
  const std::string content = fmt::format(
      "// Generated at build time: the digest of {}.\n"
      "#include \"gn/provenance/identity.hpp\"\n\n"
      "std::string_view gn::provenance::{}() {{ return \"{}\"; }}\n",
      scene, function, identity);
  std::string old;
  {
    std::ifstream in(argv[1]);
    old.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (old == content) return 0;
  std::ofstream out(argv[1], std::ios::trunc);
  out << content;
  out.close();
  if (!out) {
    fmt::print(stderr, "cannot write '{}'\n", argv[1]);
    return 1;
  }
  return 0;
}

}  // namespace gn::provenance::probe
