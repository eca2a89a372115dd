#pragma once
/// Live CAN input: a SocketCAN raw socket (CAN and CAN FD, error frames on) read with recvmsg,
/// so that the kernel's time stamp (SO_TIMESTAMPNS, or SO_TIMESTAMPING's hardware stamp) and
/// the receive-queue drop counter (SO_RXQ_OVFL) come with every frame. One Boost.Asio
/// io_context waits on the socket, runs the commit timer and catches SIGINT/SIGTERM; a stop
/// drains the socket and commits, so a clean stop loses no frame. When the interface goes down
/// the logger records it, retries, and goes on when it comes back.
///
/// The descriptor code path is the same for any descriptor that carries struct can_frame /
/// canfd_frame datagrams: the tests use a socket pair.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "auger/logger/can/frame.hpp"

namespace boost::asio {
class io_context;
}

namespace auger::logger {

class Pipeline;
class Store;

class CanSourceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bytes of the kernel's frame structs.
constexpr std::size_t kCanMtu = 16;    ///< struct can_frame
constexpr std::size_t kCanFdMtu = 72;  ///< struct canfd_frame

/// Writes a frame as the kernel's struct can_frame (16 bytes) or, for CAN FD, canfd_frame
/// (72 bytes) into `buffer` (at least 72 bytes). Returns the size.
std::size_t pack_kernel_frame(const CanFrame& frame, std::uint8_t* buffer);
/// Reads a kernel frame struct of `size` bytes (16 or 72). False for any other size or a
/// length field out of range.
bool unpack_kernel_frame(const std::uint8_t* buffer, std::size_t size, CanFrame* out);

enum class ReadStatus { kFrame, kAgain, kClosed, kError, kBadFrame };

/// Non-blocking recvmsg of one frame from a descriptor, with the ancillary data.
struct FrameRead {
  ReadStatus status = ReadStatus::kAgain;
  int error = 0;                ///< errno for kError
  bool kernel_time = false;     ///< the time stamp came from the kernel (else the clock now)
  bool have_drops = false;      ///< a SO_RXQ_OVFL counter came with the frame
  std::uint32_t drops = 0;      ///< the socket's drop counter (cumulative)
};
FrameRead read_frame(int fd, CanFrame* out);

/// Turns the socket's cumulative SO_RXQ_OVFL counter into frames lost since the last frame
/// (32-bit wrap-around included). A new socket starts from zero again: call reset().
class DropCounter {
 public:
  /// Frames newly lost according to this frame's counter (0 when it came without one).
  std::uint32_t update(bool have_counter, std::uint32_t counter) {
    if (!have_counter) return 0;
    const std::uint32_t lost = have_ ? counter - last_ : counter;
    have_ = true;
    last_ = counter;
    return lost;
  }
  void reset() { have_ = false; }

 private:
  bool have_ = false;
  std::uint32_t last_ = 0;
};

/// Opens a raw CAN socket on `interface` with CAN FD frames, all error classes, kernel time
/// stamps and the drop counter enabled, non-blocking. Throws CanSourceError naming the
/// interface and the reason (no CAN support in the kernel, no such interface, ...).
int open_can_socket(const std::string& interface);

/// Enables SO_TIMESTAMPNS and SO_RXQ_OVFL where the descriptor supports them (best effort).
void enable_frame_metadata(int fd);

struct LiveOptions {
  double commit_interval_s = 1.0;  ///< timer for commits (the store also commits by size)
  double reopen_interval_s = 1.0;  ///< retry period while the interface is down
  std::size_t max_batch = 4096;    ///< frames read per wake-up before timers get a turn
  bool handle_signals = true;      ///< stop cleanly on SIGINT and SIGTERM
  std::size_t stop_after_frames = 0;  ///< >0: stop after this many frames (tests, benchmarks)
};

struct LiveCounters {
  std::uint64_t frames = 0;
  std::uint64_t kernel_drops = 0;    ///< frames the kernel dropped (SO_RXQ_OVFL increments)
  std::uint64_t bad_frames = 0;      ///< datagrams of the wrong size
  std::uint64_t reopens = 0;         ///< interface down and back up
  std::uint64_t kernel_stamped = 0;  ///< frames with a kernel time stamp
};

/// The live logger. `open` returns a new readable descriptor (the logger owns and closes it)
/// or -1 when the interface is not available now (then it retries every reopen_interval_s).
class LiveLogger {
 public:
  LiveLogger(std::function<int()> open, Pipeline* pipeline, Store* store, const LiveOptions& options);
  ~LiveLogger();
  LiveLogger(const LiveLogger&) = delete;
  LiveLogger& operator=(const LiveLogger&) = delete;

  /// Runs until a signal, stop() or stop_after_frames; drains the descriptor and commits before
  /// it returns. Throws CanSourceError when the first open fails and StoreError on I/O errors.
  void run();
  /// Asks run() to stop (thread-safe, also from a signal-free test thread).
  void stop();
  /// Sends a frame on the current descriptor (the suggestion frame). False when down or full.
  bool send(const CanFrame& frame);
  const LiveCounters& counters() const;
  /// The event loop that run() runs, for services that share it (the plant page's server).
  boost::asio::io_context& io_context();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auger::logger
