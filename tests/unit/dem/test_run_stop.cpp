// The stop request of a long run: one SIGTERM sent twice (as `timeout` sends it, to the process
// and then to its group) is one request and leaves the process alive to write its checkpoint; a
// second signal more than a second later ends it.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>

#include "auger/dem/core/run_stop.hpp"

using namespace auger::dem;

namespace {

// Runs body in a child process and returns its wait status: a signal that ends the process
// must not end the test runner.
template <class Body>
int in_child(Body body) {
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    body();
    std::_Exit(0);
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

}  // namespace

TEST_CASE("a signal repeated at once is one stop request") {
  const int status = in_child([] {
    install_stop_signals();
    std::raise(SIGTERM);  // the handler runs before raise returns
    if (!stop_requested()) std::_Exit(2);
    std::raise(SIGTERM);
    std::raise(SIGINT);
    std::_Exit(stop_requested() ? 0 : 3);
  });
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("a second signal over a second after the first ends the process") {
  const int status = in_child([] {
    install_stop_signals();
    std::raise(SIGTERM);
    sleep(2);
    std::raise(SIGTERM);
    std::_Exit(0);  // not reached
  });
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
}

TEST_CASE("clear_stop forgets a request") {
  request_stop();
  CHECK(stop_requested());
  clear_stop();
  CHECK_FALSE(stop_requested());
}
