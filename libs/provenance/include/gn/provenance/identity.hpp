// The identities of the code a result was made with (docs/ARCHITECTURE.md, "Provenance"): the
// model (what shapes a trajectory), the analysis (what shapes a metric) and the build (commit
// and dirty mark). The first two are measured at build time by the probes of probes/, which run
// a fixed scene through the built libraries and hash what comes out; the third is read from git
// at build time.
#pragma once

#include <string>
#include <string_view>

namespace gn::provenance {

/// The identity of rows made before identities were recorded (schemas/008_provenance.sql), and
/// the build outside a git checkout. It matches no identity, not even itself: such rows are
/// never reused or resumed.
inline constexpr std::string_view kUnknown = "unknown";
/// The model identity of runs that no model of ours made (netan import).
inline constexpr std::string_view kExternal = "external";
/// Prefixes of the two measured identities; each is followed by kDigits lowercase hex digits of
/// the SHA-256 of what the probe scene produced, e.g. "dem-1a2b3c4d5e6f".
inline constexpr std::string_view kModelPrefix = "dem-";
inline constexpr std::string_view kAnalysisPrefix = "net-";
inline constexpr std::size_t kDigits = 12;

/// `prefix` and the first kDigits digits of `sha256_hex` (what the probes print).
inline std::string make_identity(std::string_view prefix, std::string_view sha256_hex) {
  return std::string(prefix) + std::string(sha256_hex.substr(0, kDigits));
}

/// Of the gn::dem this binary is linked with (tapsim, compress: runs.model_identity).
std::string_view model_identity();
/// Of the gn::network this binary is linked with (netan analyze: analyses.analysis_identity).
std::string_view analysis_identity();
/// The commit (12 hex digits) the binary was built from, with "+dirty" when the work tree
/// differed from it at build time; kUnknown outside a git checkout.
std::string_view build_identity();
/// The project version and the build, e.g. "0.1.0+g1a2b3c4d5e6f+dirty" (runs.code_version).
std::string code_version();
/// What --version prints after the tool's name and code version: one line each for the model,
/// the analysis and the build.
std::string version_lines();

/// Whether `s` is a model identity (kModelPrefix and kDigits hex digits), kUnknown or
/// kExternal: what a database may hold in runs.model_identity.
bool readable_model_identity(std::string_view s);
/// Whether `s` is an analysis identity (kAnalysisPrefix and kDigits hex digits) or kUnknown.
bool readable_analysis_identity(std::string_view s);

}  // namespace gn::provenance
