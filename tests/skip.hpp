#pragma once
/// A test that cannot run here (no vcan, no gnuplot, no shared case, a long run not asked for)
/// says so to ctest instead of passing: skip() prints the reason and marks the run, and the
/// doctest main then exits with kSkipExitCode when nothing failed. Put such a test case in the
/// test suite "may_skip": auger_add_test(... MAY_SKIP) gives it a ctest entry of its own
/// (<name>_may_skip, SKIP_RETURN_CODE kSkipExitCode) and leaves it out of the main entry, so a
/// skip never hides the binary's other results.
#include <doctest/doctest.h>

#include <cstdio>
#include <string>

namespace auger::test {

constexpr int kSkipExitCode = 77;

inline bool& skipped() {
  static bool flag = false;
  return flag;
}

/// Marks this run skipped and prints why; the caller returns from the test case.
inline void skip(const std::string& reason) {
  skipped() = true;
  std::printf("SKIPPED: %s\n", reason.c_str());
  std::fflush(stdout);
}

}  // namespace auger::test
