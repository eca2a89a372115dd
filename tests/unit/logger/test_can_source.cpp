// The live path without CAN in the kernel: a socket pair carries the kernel's struct can_frame
// and canfd_frame through the same descriptor code (recvmsg, the io_context, the store).
// A vcan test runs where the kernel has vcan and says it was skipped where it has not.
#include <doctest/doctest.h>
#include <linux/can.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <thread>
#include <vector>

#include "skip.hpp"
#include "auger/logger/can/can_source.hpp"
#include "auger/logger/plant/replay.hpp"
#include "auger/logger/store/store.hpp"
#include "logger_test_util.hpp"

using namespace auger::logger;
using auger::logger::test::ScratchDir;

namespace {

CanFrame frame_number(std::uint32_t i) {
  CanFrame f;
  f.id = 0x100 + (i % 0x100);
  f.len = 8;
  std::memcpy(f.data, &i, sizeof i);
  if (i % 10 == 3) {
    f.flags = kFrameExtended;
    f.id = 0x18FF0000u | (i & 0xFFFF);
  }
  if (i % 10 == 7) {
    f.flags = kFrameFd | kFrameBrs;
    f.len = 64;
    std::memcpy(f.data + 60, &i, sizeof i);
  }
  return f;
}

void send_frame(int fd, const CanFrame& f) {
  std::uint8_t buf[kCanFdMtu];
  const std::size_t n = pack_kernel_frame(f, buf);
  REQUIRE(send(fd, buf, n, 0) == static_cast<ssize_t>(n));
}

struct Pair {
  int fd[2] = {-1, -1};
  Pair() {
    REQUIRE(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fd) == 0);
    const int big = 1 << 22;
    setsockopt(fd[0], SOL_SOCKET, SO_SNDBUF, &big, sizeof big);
    setsockopt(fd[1], SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
  }
};

std::uint64_t stored_frames(const std::string& path) { return summarize_store(path, 0, 0).frames; }

bool has_event(const std::string& path, const std::string& kind) {
  for (const Event& e : read_events(path)) {
    if (e.kind == kind) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("kernel frame structs pack and unpack") {
  for (std::uint32_t i = 0; i < 20; ++i) {
    CanFrame f = frame_number(i);
    if (i == 5) {
      f.flags = kFrameRemote;
      f.len = 3;
      std::memset(f.data, 0, sizeof f.data);
    }
    if (i == 6) {
      f.flags = kFrameError;
      f.id = 0x44;
    }
    std::uint8_t buf[kCanFdMtu];
    const std::size_t n = pack_kernel_frame(f, buf);
    CHECK(n == (f.fd() ? sizeof(canfd_frame) : sizeof(can_frame)));
    CanFrame g;
    REQUIRE(unpack_kernel_frame(buf, n, &g));
    CHECK(g.id == f.id);
    CHECK(g.flags == f.flags);
    CHECK(g.len == f.len);
    CHECK(std::memcmp(g.data, f.data, f.len) == 0);
  }
  std::uint8_t junk[20] = {};
  CanFrame g;
  CHECK_FALSE(unpack_kernel_frame(junk, 20, &g));
  junk[4] = 9;  // can_dlc 9
  CHECK_FALSE(unpack_kernel_frame(junk, 16, &g));
}

TEST_CASE("the kernel's drop counter becomes frames lost, across wrap-around and reopen") {
  DropCounter d;
  CHECK(d.update(false, 0) == 0);
  CHECK(d.update(true, 0) == 0);
  CHECK(d.update(true, 0) == 0);
  CHECK(d.update(true, 5) == 5);
  CHECK(d.update(true, 7) == 2);
  CHECK(d.update(false, 0) == 0);
  CHECK(d.update(true, 7) == 0);
  d.reset();
  CHECK(d.update(true, 3) == 3);  // drops before the first frame of a new socket
  DropCounter w;
  CHECK(w.update(true, 0xFFFFFFFEu) == 0xFFFFFFFEu);
  CHECK(w.update(true, 1u) == 3u);  // the counter wrapped
}

TEST_CASE("read_frame takes one datagram with recvmsg and reports a closed peer") {
  Pair p;
  send_frame(p.fd[0], frame_number(7));
  CanFrame f;
  FrameRead r = read_frame(p.fd[1], &f);
  REQUIRE(r.status == ReadStatus::kFrame);
  CHECK(f.fd());
  CHECK(f.len == 64);
  CHECK(f.ts_s > 1.6e9);  // a wall-clock time stamp, from the kernel or the clock
  MESSAGE("socket pair time stamps from the kernel: " << std::string(r.kernel_time ? "yes" : "no"));
  r = read_frame(p.fd[1], &f);
  CHECK(r.status == ReadStatus::kAgain);
  const std::uint8_t odd[5] = {1, 2, 3, 4, 5};
  REQUIRE(send(p.fd[0], odd, sizeof odd, 0) == 5);
  CHECK(read_frame(p.fd[1], &f).status == ReadStatus::kBadFrame);
  close(p.fd[0]);
  CHECK(read_frame(p.fd[1], &f).status == ReadStatus::kClosed);
  close(p.fd[1]);
}

TEST_CASE("a clean stop loses no frame: everything queued is drained and committed") {
  ScratchDir dir("live");
  const std::string db = dir.file("live.sqlite");
  Pair p;
  const std::uint32_t n = 20000;
  {
    Store store(db);
    Pipeline pipeline(&store, nullptr, PipelineOptions{});
    LiveOptions o;
    o.handle_signals = false;
    bool opened = false;
    LiveLogger logger([&]() -> int {
      if (opened) return -1;
      opened = true;
      return p.fd[1];
    }, &pipeline, &store, o);
    std::thread writer([&] {
      for (std::uint32_t i = 0; i < n; ++i) send_frame(p.fd[0], frame_number(i));
      CanFrame err;
      err.flags = kFrameError;
      err.id = 0x40;  // bus-off
      err.len = 8;
      send_frame(p.fd[0], err);
      logger.stop();  // frames may still be queued in the socket: stop must drain them
    });
    logger.run();
    writer.join();
    CHECK(logger.counters().frames == n + 1);
    store.close();
  }
  close(p.fd[0]);
  CHECK(stored_frames(db) == n + 1);
  CHECK(has_event(db, "bus_off"));
  CHECK(has_event(db, "stop"));
  // Frames are stored in the order they came, payloads intact.
  MessagesReader r(db);
  CanFrame f;
  std::uint32_t i = 0;
  bool in_order = true;
  while (r.next(&f) && i < n) {
    std::uint32_t v = 0;
    std::memcpy(&v, f.data, sizeof v);
    in_order = in_order && v == i && f.len == frame_number(i).len;
    ++i;
  }
  CHECK(in_order);
}

TEST_CASE("the interface going down and coming back is survived without a restart") {
  ScratchDir dir("live");
  const std::string db = dir.file("updown.sqlite");
  Pair first, second;
  std::atomic<int> opens{0};
  {
    Store store(db);
    Pipeline pipeline(&store, nullptr, PipelineOptions{});
    LiveOptions o;
    o.handle_signals = false;
    o.reopen_interval_s = 0.02;
    o.stop_after_frames = 200;
    LiveLogger logger([&]() -> int {
      const int k = opens++;
      if (k == 0) return first.fd[1];
      if (k == 1) return -1;  // still down at the first retry
      if (k == 2) return second.fd[1];
      return -1;
    }, &pipeline, &store, o);
    for (std::uint32_t i = 0; i < 100; ++i) send_frame(first.fd[0], frame_number(i));
    close(first.fd[0]);  // the interface goes away
    for (std::uint32_t i = 100; i < 200; ++i) send_frame(second.fd[0], frame_number(i));
    // The watchdog stops a run that hangs; the run must end by its frame count without it. It
    // waits on the run's end, not on a wall-clock guess of how long the run takes.
    std::mutex m;
    std::condition_variable ended;
    bool run_ended = false, watchdog_stopped = false;
    std::thread watchdog([&] {
      std::unique_lock<std::mutex> lock(m);
      if (!ended.wait_for(lock, std::chrono::seconds(20), [&] { return run_ended; })) {
        watchdog_stopped = true;
        logger.stop();
      }
    });
    logger.run();
    {
      std::lock_guard<std::mutex> lock(m);
      run_ended = true;
    }
    ended.notify_all();
    watchdog.join();
    CHECK_FALSE(watchdog_stopped);  // stopped by its frame count
    CHECK(logger.counters().reopens == 1);
    CHECK(logger.counters().frames == 200);
    store.close();
  }
  close(second.fd[0]);
  CHECK(opens >= 3);
  CHECK(stored_frames(db) == 200);
  CHECK(has_event(db, "interface_down"));
  CHECK(has_event(db, "interface_up"));
}

TEST_CASE("SIGTERM stops the logger cleanly with every frame stored") {
  ScratchDir dir("live");
  const std::string db = dir.file("sig.sqlite");
  Pair p;
  const std::uint32_t n = 5000;
  {
    Store store(db);
    Pipeline pipeline(&store, nullptr, PipelineOptions{});
    LiveOptions o;
    o.handle_signals = true;
    bool opened = false;
    LiveLogger logger([&]() -> int {
      if (opened) return -1;
      opened = true;
      return p.fd[1];
    }, &pipeline, &store, o);
    bool installed = false;
    std::thread writer([&] {
      for (std::uint32_t i = 0; i < n; ++i) send_frame(p.fd[0], frame_number(i));
      // Signal only once run() has installed its handler (SIGTERM's default would end the
      // process): wait on that condition itself.
      for (int k = 0; k < 60000 && !installed; ++k) {
        struct sigaction now {};
        installed = sigaction(SIGTERM, nullptr, &now) == 0 && now.sa_handler != SIG_DFL;
        if (!installed) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      if (installed) kill(getpid(), SIGTERM);
      else logger.stop();  // never installed: end the run, and the check below fails
    });
    logger.run();
    writer.join();
    CHECK(installed);
    store.close();
  }
  close(p.fd[0]);
  CHECK(stored_frames(db) == n);
}

TEST_CASE("vcan: a real SocketCAN interface with kernel time stamps" * doctest::test_suite("may_skip")) {
  int rx = -1;
  try {
    rx = open_can_socket("vcan0");
  } catch (const CanSourceError& e) {
    return auger::test::skip("no vcan0 here: " + std::string(e.what()));
  }
  const int tx = open_can_socket("vcan0");
  CanFrame f = frame_number(1);
  std::uint8_t buf[kCanFdMtu];
  const std::size_t n = pack_kernel_frame(f, buf);
  REQUIRE(write(tx, buf, n) == static_cast<ssize_t>(n));
  CanFrame g;
  FrameRead r;
  for (int k = 0; k < 100; ++k) {
    r = read_frame(rx, &g);
    if (r.status != ReadStatus::kAgain) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  REQUIRE(r.status == ReadStatus::kFrame);
  CHECK(r.kernel_time);
  CHECK(r.have_drops);
  CHECK(g.id == f.id);
  close(tx);
  close(rx);
}
