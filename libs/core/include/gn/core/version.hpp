// Code version recorded with every run.
#pragma once

#include <string_view>

namespace gn {

/// Project version, e.g. "0.1.0".
std::string_view version();
/// Version plus the git commit the binary was built from, e.g. "0.1.0+g1a2b3c4".
std::string_view code_version();

}  // namespace gn
