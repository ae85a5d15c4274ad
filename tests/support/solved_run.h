// The solved default U-bend the slow tests read: the run named by ERODEM_SOLVED_RUN, else the
// one the ctest fixture `slow.solved_ubend` (tests/support/make_solved_run.sh) makes under the
// build tree, ERODEM_DEFAULT_SOLVED_RUN (a compile definition set by tests/CMakeLists.txt).
#pragma once

#include <cstdlib>
#include <string>

namespace erodem::test {

inline std::string solved_run() {
  const char* env = std::getenv("ERODEM_SOLVED_RUN");
  return (env != nullptr && *env != '\0') ? env : ERODEM_DEFAULT_SOLVED_RUN;
}

}  // namespace erodem::test
