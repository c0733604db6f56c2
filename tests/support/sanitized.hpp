// Whether this test executable is the sanitizer build's (GN_SANITIZE: AddressSanitizer and
// UndefinedBehaviorSanitizer), for the few tests that skip themselves there.
//
// A test skips itself under the sanitizers only when all three hold: its point is a number the
// arithmetic gives (a physical value, a bit-identity), which the sanitizers do not check; every
// code path it runs is also run by a shorter test of the sanitizer suite; and it costs minutes
// there (the instrumented build runs the simulation 15-30 times slower than the Release build).
// The Release suite runs it as always.
#pragma once

namespace gn::test {

#ifdef GN_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace gn::test

/// Skips the current test in the sanitizer build, saying which shorter tests cover its code.
#define GN_SKIP_UNDER_SANITIZERS(covered_by)                                           \
  do {                                                                                 \
    if (::gn::test::kSanitized)                                                        \
      GTEST_SKIP() << "long under the sanitizers; its code runs there in " covered_by; \
  } while (false)
