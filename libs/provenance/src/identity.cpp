// Reading identities and the version text; the identities themselves are generated at build
// time (CMakeLists.txt).
#include "gn/provenance/identity.hpp"

#include <fmt/format.h>

#include "gn/core/version.hpp"

namespace gn::provenance {
namespace {

bool measured(std::string_view s, std::string_view prefix) {
  if (s.size() != prefix.size() + kDigits || s.substr(0, prefix.size()) != prefix) return false;
  for (const char c : s.substr(prefix.size()))
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace

std::string code_version() {
  const std::string_view build = build_identity();
  if (build == kUnknown) return std::string(version());
  return fmt::format("{}+g{}", version(), build);
}

std::string version_lines() {
  return fmt::format("model {}\nanalysis {}\nbuild {}\n", model_identity(), analysis_identity(),
                     build_identity());
}

bool readable_model_identity(std::string_view s) {
  return s == kUnknown || s == kExternal || measured(s, kModelPrefix);
}

bool readable_analysis_identity(std::string_view s) {
  return s == kUnknown || measured(s, kAnalysisPrefix);
}

}  // namespace gn::provenance
