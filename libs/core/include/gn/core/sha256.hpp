// SHA-256 (FIPS 180-4) of a byte string, for content identities (e.g. imported files).
#pragma once

#include <string>
#include <string_view>

namespace gn {

/// The SHA-256 digest of `bytes` as 64 lowercase hex digits (what `sha256sum` prints).
std::string sha256_hex(std::string_view bytes);

}  // namespace gn
