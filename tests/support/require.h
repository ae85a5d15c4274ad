// A test that needs a tool, a file or a solved run it does not have: skipped on a developer's
// machine, failed in CI (environment variable CI = "true"), where a silent skip would pass a
// suite that checked nothing. The Python twin is tests/support/require.py.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace erodem::test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::strcmp(ci, "true") == 0;
}

}  // namespace erodem::test

// ERODEM_REQUIRE(condition, message): returns from the test (or SetUp) when `condition` is
// false, as a skip locally and as a failure in CI; `message` (streamable) says what is missing
// and how to provide it.
#define ERODEM_REQUIRE(condition, message)                                              \
  do {                                                                                  \
    if (!(condition)) {                                                                 \
      if (::erodem::test::in_ci()) FAIL() << "required in CI (CI=true): " << message;   \
      else GTEST_SKIP() << message;                                                     \
    }                                                                                   \
  } while (0)
