// Invariant failures abort with the failing expression and location.
#include "gn/core/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace gn::detail {

void assert_failed(const char* expr, const char* file, int line) {
  std::fprintf(stderr, "internal error: assertion '%s' failed at %s:%d\n", expr, file, line);
  std::abort();
}

}  // namespace gn::detail
