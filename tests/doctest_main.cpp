// The doctest main of every test binary: doctest's own, except that a run in which a test
// called auger::test::skip() and nothing failed exits with kSkipExitCode (ctest: skipped).
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include "skip.hpp"

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int result = context.run();
  if (context.shouldExit()) return result;
  if (result == 0 && auger::test::skipped()) return auger::test::kSkipExitCode;
  return result;
}
