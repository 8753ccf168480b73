// A test that cannot run where it is started says why, as a skip. Where
// everything it needs must be there (CI: tools/test.sh installs it all and
// sets PPIPE_TESTS_MUST_RUN=1), the same condition fails the test instead,
// so that a missing package or privilege never passes as a green suite.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace ppipe::testing {

inline bool tests_must_run() {
  const char* value = std::getenv("PPIPE_TESTS_MUST_RUN");
  return value && std::strcmp(value, "1") == 0;
}

}  // namespace ppipe::testing

// Skips the current test with REASON, or fails it under
// PPIPE_TESTS_MUST_RUN=1. A statement: use it as `SKIP_OR_FAIL("...");`.
#define PPIPE_SKIP_OR_FAIL(reason)                                                  \
  do {                                                                              \
    if (::ppipe::testing::tests_must_run()) {                                       \
      FAIL() << "cannot run here, and PPIPE_TESTS_MUST_RUN=1: " << (reason);        \
    }                                                                               \
    GTEST_SKIP() << (reason);                                                       \
  } while (0)
