// The project version (the commit and the identities of the code: gn/provenance/identity.hpp).
#pragma once

#include <string_view>

namespace gn {

/// Project version, e.g. "0.1.0".
std::string_view version();

}  // namespace gn
