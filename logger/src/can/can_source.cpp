// Live SocketCAN input (can_source.hpp): kernel frame structs packed and unpacked, recvmsg with
// its time stamps and drop counter, the raw socket, and the io_context loop that reads, commits,
// reopens a lost interface and drains the socket before it stops.
#include "auger/logger/can/can_source.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <linux/errqueue.h>
#include <linux/net_tstamp.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <optional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>

#include "auger/logger/plant/replay.hpp"
#include "auger/logger/store/store.hpp"

#ifndef SO_RXQ_OVFL
#define SO_RXQ_OVFL 40
#endif

namespace auger::logger {

std::size_t pack_kernel_frame(const CanFrame& frame, std::uint8_t* buffer) {
  canid_t id = frame.id;
  if (frame.error()) {
    id = (id & CAN_ERR_MASK) | CAN_ERR_FLAG;
  } else if (frame.extended()) {
    id = (id & CAN_EFF_MASK) | CAN_EFF_FLAG;
  } else {
    id &= CAN_SFF_MASK;
  }
  if (frame.remote()) id |= CAN_RTR_FLAG;
  if (frame.fd()) {
    canfd_frame f{};
    f.can_id = id;
    f.len = frame.len > CANFD_MAX_DLEN ? CANFD_MAX_DLEN : frame.len;
    f.flags = static_cast<__u8>(((frame.flags & kFrameBrs) ? CANFD_BRS : 0) |
                                ((frame.flags & kFrameEsi) ? CANFD_ESI : 0) | CANFD_FDF);
    std::memcpy(f.data, frame.data, f.len);
    std::memcpy(buffer, &f, sizeof f);
    return sizeof f;
  }
  can_frame f{};
  f.can_id = id;
  f.can_dlc = frame.len > CAN_MAX_DLEN ? CAN_MAX_DLEN : frame.len;
  if (!frame.remote()) std::memcpy(f.data, frame.data, f.can_dlc);
  std::memcpy(buffer, &f, sizeof f);
  return sizeof f;
}

bool unpack_kernel_frame(const std::uint8_t* buffer, std::size_t size, CanFrame* out) {
  CanFrame f;
  canid_t id = 0;
  if (size == sizeof(can_frame)) {
    can_frame k;
    std::memcpy(&k, buffer, sizeof k);
    if (k.can_dlc > CAN_MAX_DLEN) return false;
    id = k.can_id;
    f.len = k.can_dlc;
    std::memcpy(f.data, k.data, k.can_dlc);
  } else if (size == sizeof(canfd_frame)) {
    canfd_frame k;
    std::memcpy(&k, buffer, sizeof k);
    if (k.len > CANFD_MAX_DLEN || !is_valid_fd_len(k.len)) return false;
    id = k.can_id;
    f.len = k.len;
    f.flags |= kFrameFd;
    if (k.flags & CANFD_BRS) f.flags |= kFrameBrs;
    if (k.flags & CANFD_ESI) f.flags |= kFrameEsi;
    std::memcpy(f.data, k.data, k.len);
  } else {
    return false;
  }
  if (id & CAN_ERR_FLAG) {
    f.flags |= kFrameError;
    f.id = id & CAN_ERR_MASK;
  } else if (id & CAN_EFF_FLAG) {
    f.flags |= kFrameExtended;
    f.id = id & CAN_EFF_MASK;
  } else {
    f.id = id & CAN_SFF_MASK;
  }
  if (id & CAN_RTR_FLAG) {
    f.flags |= kFrameRemote;
    std::memset(f.data, 0, sizeof f.data);
  }
  *out = f;
  return true;
}

FrameRead read_frame(int fd, CanFrame* out) {
  FrameRead r;
  alignas(canfd_frame) std::uint8_t buffer[sizeof(canfd_frame) + 8];
  alignas(cmsghdr) char control[CMSG_SPACE(3 * sizeof(timespec)) + CMSG_SPACE(sizeof(timespec)) +
                                CMSG_SPACE(sizeof(std::uint32_t)) + 64];
  iovec iov{buffer, sizeof buffer};
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd, &msg, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) {
      r.status = ReadStatus::kAgain;
    } else {
      r.status = ReadStatus::kError;
      r.error = errno;
    }
    return r;
  }
  if (n == 0) {
    r.status = ReadStatus::kClosed;
    return r;
  }
  if ((msg.msg_flags & MSG_TRUNC) != 0 || !unpack_kernel_frame(buffer, static_cast<std::size_t>(n), out)) {
    r.status = ReadStatus::kBadFrame;
    return r;
  }
  bool have_time = false;
  timespec ts{};
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {  // SCM_TIMESTAMPNS
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      have_time = true;
    } else if (c->cmsg_type == SO_TIMESTAMPING) {  // SCM_TIMESTAMPING: [0] software, [2] hardware
      timespec stamps[3];
      std::memcpy(stamps, CMSG_DATA(c), sizeof stamps);
      const timespec& best = (stamps[2].tv_sec != 0 || stamps[2].tv_nsec != 0) ? stamps[2] : stamps[0];
      if (best.tv_sec != 0 || best.tv_nsec != 0) {
        ts = best;
        have_time = true;
      }
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::memcpy(&r.drops, CMSG_DATA(c), sizeof r.drops);
      r.have_drops = true;
    }
  }
  if (!have_time) clock_gettime(CLOCK_REALTIME, &ts);
  r.kernel_time = have_time;
  out->ts_s = static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
  r.status = ReadStatus::kFrame;
  return r;
}

void enable_frame_metadata(int fd) {
  const int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one);
  setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);
}

int open_can_socket(const std::string& interface) {
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    throw CanSourceError(interface + ": cannot open a CAN socket (" + std::strerror(errno) +
                         "); does this kernel have SocketCAN (can, can_raw)?");
  }
  auto fail = [&](const std::string& what) {
    const int e = errno;
    close(fd);
    throw CanSourceError(interface + ": " + what + ": " + std::strerror(e));
  };
  if (interface.size() >= IFNAMSIZ) {
    close(fd);
    throw CanSourceError(interface + ": interface name too long");
  }
  const unsigned index = if_nametoindex(interface.c_str());
  if (index == 0) fail("no such CAN interface");
  const int one = 1;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &one, sizeof one) != 0) fail("cannot enable CAN FD frames");
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    fail("cannot enable error frames");
  }
  if (setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) != 0) fail("cannot enable time stamps");
  if (setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one) != 0) fail("cannot enable the drop counter");
  const int rcvbuf = 4 << 20;  // room for bursts while a commit runs
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) fail("cannot bind to the interface");
  return fd;
}

struct LiveLogger::Impl {
  boost::asio::io_context ctx;
  std::optional<boost::asio::posix::stream_descriptor> socket;
  boost::asio::signal_set signals{ctx};
  boost::asio::steady_timer commit_timer{ctx};
  boost::asio::steady_timer reopen_timer{ctx};
  std::function<int()> open;
  Pipeline* pipeline;
  Store* store;
  LiveOptions options;
  LiveCounters counters;
  DropCounter drops;
  bool stopping = false;
  bool down = false;

  Impl(std::function<int()> o, Pipeline* p, Store* s, const LiveOptions& opt)
      : open(std::move(o)), pipeline(p), store(s), options(opt) {}

  static double now_s() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
  }

  void attach(int fd) {
    enable_frame_metadata(fd);
    const int flags = fcntl(fd, F_GETFL);
    if (flags >= 0) fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    socket.emplace(ctx, fd);
    down = false;
    wait_readable();
  }

  void wait_readable() {
    if (!socket || stopping) return;
    socket->async_wait(boost::asio::posix::stream_descriptor::wait_read,
                       [this](const boost::system::error_code& ec) {
                         if (ec == boost::asio::error::operation_aborted || stopping) return;
                         if (ec) {
                           went_down(ec.message());
                           return;
                         }
                         read_some(options.max_batch);
                         if (!down && !stopping) wait_readable();
                       });
  }

  // Reads up to `limit` frames (0: until the descriptor is empty). False when it went down.
  bool read_some(std::size_t limit) {
    CanFrame frame;
    for (std::size_t i = 0; socket && (limit == 0 || i < limit); ++i) {
      const FrameRead r = read_frame(socket->native_handle(), &frame);
      switch (r.status) {
        case ReadStatus::kFrame:
          on_frame(frame, r);
          if (options.stop_after_frames > 0 && counters.frames >= options.stop_after_frames && !stopping) {
            boost::asio::post(ctx, [this] { finish(); });
            return true;
          }
          break;
        case ReadStatus::kAgain:
          return true;
        case ReadStatus::kBadFrame:
          ++counters.bad_frames;
          break;
        case ReadStatus::kClosed:
          went_down("descriptor closed");
          return false;
        case ReadStatus::kError:
          went_down(std::strerror(r.error));
          return false;
      }
    }
    return true;
  }

  void on_frame(const CanFrame& frame, const FrameRead& r) {
    ++counters.frames;
    if (r.kernel_time) ++counters.kernel_stamped;
    const std::uint32_t lost = drops.update(r.have_drops, r.drops);
    if (lost > 0) {
      counters.kernel_drops += lost;
      pipeline->event(frame.ts_s, "rx_overflow",
                      "the kernel dropped " + std::to_string(lost) + " frames (receive queue full)");
    }
    pipeline->on_frame(frame);
  }

  void went_down(const std::string& why) {
    if (down) return;
    down = true;
    if (socket) {
      boost::system::error_code ignored;
      socket->close(ignored);
      socket.reset();
    }
    pipeline->event(now_s(), "interface_down", "CAN input lost: " + why + "; retrying");
    store->commit();
    if (!stopping) schedule_reopen();
  }

  void schedule_reopen() {
    reopen_timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.reopen_interval_s)));
    reopen_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec || stopping) return;
      int fd = -1;
      try {
        fd = open();
      } catch (const CanSourceError&) {
        fd = -1;
      }
      if (fd < 0) {
        schedule_reopen();
        return;
      }
      ++counters.reopens;
      drops.reset();  // a new socket counts from zero
      pipeline->event(now_s(), "interface_up", "CAN input back");
      attach(fd);
    });
  }

  void schedule_commit() {
    commit_timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.commit_interval_s)));
    commit_timer.async_wait([this](const boost::system::error_code& ec) {
      if (ec || stopping) return;
      store->commit();
      schedule_commit();
    });
  }

  void finish() {
    if (stopping) return;
    // Everything the kernel holds for us goes to the store before the commit.
    if (socket) read_some(0);
    stopping = true;
    pipeline->event(now_s(), "stop", "logger stopped after " + std::to_string(counters.frames) + " frames");
    pipeline->flush();
    boost::system::error_code ignored;
    signals.cancel(ignored);
    commit_timer.cancel();
    reopen_timer.cancel();
    if (socket) {
      socket->cancel(ignored);
      socket->close(ignored);
      socket.reset();
    }
    ctx.stop();
  }
};

LiveLogger::LiveLogger(std::function<int()> open, Pipeline* pipeline, Store* store,
                       const LiveOptions& options)
    : impl_(std::make_unique<Impl>(std::move(open), pipeline, store, options)) {}

LiveLogger::~LiveLogger() = default;

void LiveLogger::run() {
  Impl& m = *impl_;
  const int fd = m.open();
  if (fd < 0) throw CanSourceError("cannot open the CAN input");
  m.pipeline->event(Impl::now_s(), "start", "logger started");
  m.attach(fd);
  if (m.options.handle_signals) {
    m.signals.add(SIGINT);
    m.signals.add(SIGTERM);
    m.signals.async_wait([&m](const boost::system::error_code& ec, int) {
      if (!ec) m.finish();
    });
  }
  m.schedule_commit();
  m.ctx.run();
  if (!m.stopping) m.finish();
}

void LiveLogger::stop() {
  boost::asio::post(impl_->ctx, [this] { impl_->finish(); });
}

bool LiveLogger::send(const CanFrame& frame) {
  if (!impl_->socket) return false;
  std::uint8_t buffer[sizeof(canfd_frame)];
  const std::size_t n = pack_kernel_frame(frame, buffer);
  return write(impl_->socket->native_handle(), buffer, n) == static_cast<ssize_t>(n);
}

const LiveCounters& LiveLogger::counters() const { return impl_->counters; }

boost::asio::io_context& LiveLogger::io_context() { return impl_->ctx; }

}  // namespace auger::logger
