// candump -l lines (candump.hpp): a line parser that allocates nothing, the line formatter, the
// stateful parser's counts and issues, and the file reader in 1 MiB chunks.
#include "auger/logger/can/candump.hpp"

#include <linux/can.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace auger::logger {

namespace {

struct HexTable {
  std::int8_t v[256];
  constexpr HexTable() : v{} {
    for (int i = 0; i < 256; ++i) v[i] = -1;
    for (int i = 0; i < 10; ++i) v['0' + i] = static_cast<std::int8_t>(i);
    for (int i = 0; i < 6; ++i) {
      v['a' + i] = static_cast<std::int8_t>(10 + i);
      v['A' + i] = static_cast<std::int8_t>(10 + i);
    }
  }
};
constexpr HexTable kHex;

inline int hex(char c) { return kHex.v[static_cast<unsigned char>(c)]; }
inline bool is_space(char c) { return c == ' ' || c == '\t'; }

constexpr double kPow10Inv[10] = {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};

// Reads data bytes as hex pairs, with optional '.' separators, until a character that is not
// hex or '.'. Returns false on an odd digit or too many bytes.
inline bool read_bytes(const char*& p, const char* end, std::uint8_t* data, std::size_t max,
                       std::size_t* count, const char** why) {
  std::size_t n = 0;
  while (p < end) {
    if (*p == '.') {
      ++p;
      continue;
    }
    const int hi = hex(*p);
    if (hi < 0) break;
    if (p + 1 >= end || hex(p[1]) < 0) {
      *why = "odd number of hex digits in the data";
      return false;
    }
    if (n == max) {
      *why = max == 8 ? "more than 8 data bytes in a classic CAN frame"
                      : "more than 64 data bytes in a CAN FD frame";
      return false;
    }
    data[n++] = static_cast<std::uint8_t>((hi << 4) | hex(p[1]));
    p += 2;
  }
  *count = n;
  return true;
}

}  // namespace

bool parse_candump_line(std::string_view line, CanFrame* out, std::string_view* channel,
                        const char** why) {
  const char* p = line.data();
  const char* end = p + line.size();
  while (end > p && (end[-1] == '\r' || is_space(end[-1]))) --end;
  while (p < end && is_space(*p)) ++p;
  if (p == end || *p != '(') {
    *why = "line does not start with '(' and a time stamp";
    return false;
  }
  ++p;
  std::uint64_t sec = 0;
  int digits = 0;
  while (p < end && static_cast<unsigned>(*p - '0') < 10u) {
    if (++digits > 18) {
      *why = "time stamp has too many digits";
      return false;
    }
    sec = sec * 10 + static_cast<unsigned>(*p - '0');
    ++p;
  }
  if (digits == 0 || p == end || *p != '.') {
    *why = "time stamp is not seconds.fraction";
    return false;
  }
  ++p;
  std::uint64_t frac = 0;
  int frac_digits = 0;
  while (p < end && static_cast<unsigned>(*p - '0') < 10u) {
    if (frac_digits < 9) {
      frac = frac * 10 + static_cast<unsigned>(*p - '0');
      ++frac_digits;
    }
    ++p;
  }
  if (frac_digits == 0 || p == end || *p != ')') {
    *why = "time stamp is not seconds.fraction followed by ')'";
    return false;
  }
  ++p;
  out->ts_s = static_cast<double>(sec) + static_cast<double>(frac) * kPow10Inv[frac_digits];
  if (p == end || !is_space(*p)) {
    *why = "no interface name after the time stamp";
    return false;
  }
  while (p < end && is_space(*p)) ++p;
  const char* ch = p;
  while (p < end && !is_space(*p)) ++p;
  if (p == ch || p == end) {
    *why = "no frame after the interface name";
    return false;
  }
  *channel = std::string_view(ch, static_cast<std::size_t>(p - ch));
  while (p < end && is_space(*p)) ++p;

  // Identifier: 3 hex digits (11-bit) or 8 (29-bit, or an error frame with CAN_ERR_FLAG).
  const char* id_begin = p;
  std::uint32_t id = 0;
  while (p < end && hex(*p) >= 0) {
    if (p - id_begin >= 8) break;
    id = (id << 4) | static_cast<std::uint32_t>(hex(*p));
    ++p;
  }
  const std::ptrdiff_t id_len = p - id_begin;
  if (p == end || *p != '#') {
    *why = id_len == 0 ? "no hex identifier" : "identifier not followed by '#'";
    return false;
  }
  std::uint8_t flags = 0;
  if (id_len == 3) {
    if (id > CAN_SFF_MASK) {
      *why = "11-bit identifier above 0x7FF";
      return false;
    }
  } else if (id_len == 8) {
    if (id & (CAN_EFF_FLAG | CAN_RTR_FLAG)) {
      *why = "29-bit identifier with flag bits 31 or 30 set";
      return false;
    }
    if (id & CAN_ERR_FLAG) {
      flags |= kFrameError;
      id &= CAN_ERR_MASK;
    } else {
      flags |= kFrameExtended;
    }
  } else {
    *why = "identifier must have 3 (11-bit) or 8 (29-bit) hex digits";
    return false;
  }
  ++p;  // '#'
  std::size_t len = 0;
  if (p < end && *p == '#') {
    ++p;
    if (flags & kFrameError) {
      *why = "error frame written as CAN FD";
      return false;
    }
    const int fl = p < end ? hex(*p) : -1;
    if (fl < 0) {
      *why = "CAN FD frame without its flags nibble";
      return false;
    }
    ++p;
    flags |= kFrameFd;
    if (fl & CANFD_BRS) flags |= kFrameBrs;
    if (fl & CANFD_ESI) flags |= kFrameEsi;
    if (!read_bytes(p, end, out->data, 64, &len, why)) return false;
    if (!is_valid_fd_len(len)) {
      *why = "CAN FD payload length is not one of 0..8, 12, 16, 20, 24, 32, 48, 64";
      return false;
    }
  } else if (p < end && (*p == 'R' || *p == 'r')) {
    ++p;
    flags |= kFrameRemote;
    if (p < end && static_cast<unsigned>(*p - '0') <= 8u) {
      len = static_cast<std::size_t>(*p - '0');
      ++p;
    }
    if (p + 1 < end && *p == '_' && hex(p[1]) >= 0) p += 2;  // raw DLC 9..15
  } else {
    if (!read_bytes(p, end, out->data, 8, &len, why)) return false;
    if (p < end && *p == '_') {  // raw DLC 9..15 of an 8-byte classic frame
      if (len != 8 || p + 1 >= end || hex(p[1]) < 9) {
        *why = "raw DLC suffix '_X' needs 8 data bytes and X in 9..F";
        return false;
      }
      p += 2;
    }
  }
  if (p < end) {
    if (!is_space(*p)) {
      *why = "unexpected character in the frame";
      return false;
    }
    while (p < end && is_space(*p)) ++p;
    // candump -l may add the direction of the frame: R (received) or T (transmitted).
    if (p < end && (*p == 'R' || *p == 'T') && p + 1 == end) {
      ++p;
    } else if (p < end) {
      *why = "unexpected text after the frame";
      return false;
    }
  }
  out->id = id;
  out->len = static_cast<std::uint8_t>(len);
  out->flags = flags;
  return true;
}

std::string format_candump_line(const CanFrame& frame, std::string_view channel) {
  char buf[256];
  // Seconds and microseconds apart: a time far in the future must not overflow the integers.
  double t = frame.ts_s;
  if (!(t >= 0.0)) t = 0.0;           // NaN and negative times have no candump form
  if (t > 1e18) t = 1e18;             // the parser reads at most 18 digits of seconds
  double whole = std::floor(t);
  long long usec = std::llround((t - whole) * 1e6);
  if (usec >= 1000000) {
    whole += 1.0;
    usec -= 1000000;
  }
  const auto sec = static_cast<unsigned long long>(whole);
  int n = std::snprintf(buf, sizeof buf, "(%010llu.%06lld) %.*s ", sec, usec,
                        static_cast<int>(channel.size() > 32 ? 32 : channel.size()), channel.data());
  if (frame.error()) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%08X#",
                       (frame.id & CAN_ERR_MASK) | CAN_ERR_FLAG);
  } else if (frame.extended()) {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%08X#",
                       frame.id & CAN_EFF_MASK);
  } else {
    n += std::snprintf(buf + n, sizeof buf - static_cast<std::size_t>(n), "%03X#",
                       frame.id & CAN_SFF_MASK);
  }
  std::string text(buf, static_cast<std::size_t>(n));
  static const char* kDigits = "0123456789ABCDEF";
  if (frame.remote()) {
    text += 'R';
    if (frame.len > 0) text += static_cast<char>('0' + (frame.len > 8 ? 8 : frame.len));
    return text;
  }
  if (frame.fd()) {
    text += '#';
    text += kDigits[((frame.flags & kFrameBrs) ? CANFD_BRS : 0) | ((frame.flags & kFrameEsi) ? CANFD_ESI : 0)];
  }
  const std::size_t len = frame.len > kMaxFramePayload ? kMaxFramePayload : frame.len;
  for (std::size_t i = 0; i < len; ++i) {
    text += kDigits[frame.data[i] >> 4];
    text += kDigits[frame.data[i] & 0x0F];
  }
  return text;
}

void CandumpParser::issue(std::string reason) {
  if (stats_.issues.size() < CandumpStats::kMaxIssues) {
    stats_.issues.push_back(LineIssue{stats_.lines, std::move(reason)});
  }
}

std::uint8_t CandumpParser::intern(std::string_view channel) {
  if (!channels_.empty() && channels_[last_channel_] == channel) return last_channel_;
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    if (channels_[i] == channel) {
      last_channel_ = static_cast<std::uint8_t>(i);
      return last_channel_;
    }
  }
  if (channels_.size() >= 255) return 255;  // more interfaces than a log ever has: share the last
  channels_.emplace_back(channel);
  last_channel_ = static_cast<std::uint8_t>(channels_.size() - 1);
  return last_channel_;
}

bool CandumpParser::parse_line(std::string_view line, CanFrame* out) {
  ++stats_.lines;
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
  if (i == line.size() || line[i] == '#') {
    ++stats_.skipped;
    return false;
  }
  std::string_view channel;
  const char* why = "";
  if (!parse_candump_line(line, out, &channel, &why)) {
    ++stats_.bad_lines;
    issue(why);
    return false;
  }
  out->channel = intern(channel);
  const std::uint8_t marks = order_.mark(out);
  if (marks & kMarkBackward) {
    ++stats_.backward;
    issue("time stamp goes backward");
  } else if (marks & kMarkDuplicate) {
    ++stats_.duplicates;
    issue("duplicate of the frame before");
  }
  ++stats_.frames;
  if (out->error()) ++stats_.error_frames;
  if (out->fd()) ++stats_.fd_frames;
  return true;
}

CandumpFile::CandumpFile(const std::string& path) : path_(path), buffer_(1 << 20) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) {
    throw std::runtime_error(path + ": cannot open candump log: " + std::strerror(errno));
  }
}

CandumpFile::~CandumpFile() {
  if (file_ != nullptr) std::fclose(file_);
}

bool CandumpFile::fill() {
  if (eof_) return false;
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);  // a line longer than the buffer
  const std::size_t got = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
  if (got == 0) {
    if (std::ferror(file_)) throw std::runtime_error(path_ + ": read error");
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

bool CandumpFile::next(CanFrame* out) {
  for (;;) {
    const char* base = buffer_.data();
    const void* nl = std::memchr(base + begin_, '\n', end_ - begin_);
    if (nl == nullptr) {
      if (fill()) continue;
      if (begin_ == end_) return false;
      // Last line without a newline.
      std::string_view line(buffer_.data() + begin_, end_ - begin_);
      begin_ = end_;
      if (parser_.parse_line(line, out)) return true;
      return false;
    }
    const char* e = static_cast<const char*>(nl);
    std::string_view line(base + begin_, static_cast<std::size_t>(e - (base + begin_)));
    begin_ = static_cast<std::size_t>(e - base) + 1;
    if (parser_.parse_line(line, out)) return true;
  }
}

}  // namespace auger::logger
