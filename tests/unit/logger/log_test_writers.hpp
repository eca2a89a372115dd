#pragma once
// Test-only writers of Vector ASC and BLF logs, so that the tests can turn any frames (the sample
// conveyor's log) into those formats, and build damaged BLF files object by object. Times are
// written as UTC: the tests set TZ=UTC, as the readers read the formats' local times.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/logger/can/frame.hpp"

namespace auger::logger::test {

using Bytes = std::vector<std::uint8_t>;

inline void put16(Bytes* b, unsigned v) {
  b->push_back(static_cast<std::uint8_t>(v));
  b->push_back(static_cast<std::uint8_t>(v >> 8));
}
inline void put32(Bytes* b, std::uint32_t v) {
  put16(b, v & 0xFFFF);
  put16(b, v >> 16);
}
inline void put64(Bytes* b, std::uint64_t v) {
  put32(b, static_cast<std::uint32_t>(v));
  put32(b, static_cast<std::uint32_t>(v >> 32));
}

/// Makes every reader read local times as UTC.
inline void use_utc() {
  setenv("TZ", "UTC", 1);
  tzset();
}

/// Microseconds of a frame time after `start_s` (whole seconds).
inline long long micros_after(double ts_s, long long start_s) {
  return std::llround((ts_s - static_cast<double>(start_s)) * 1e6);
}

/// The CAN FD DLC of a payload length.
inline unsigned fd_dlc_of(unsigned len) {
  unsigned dlc = 0;
  while (dlc < 15 && fd_dlc_to_len(static_cast<std::uint8_t>(dlc)) != len) ++dlc;
  return dlc;
}

/// An ASC log of `frames`, the measurement starting at the whole second before the first.
inline std::string asc_of(const std::vector<CanFrame>& frames) {
  const long long start = frames.empty() ? 0 : static_cast<long long>(std::floor(frames.front().ts_s));
  const std::time_t t = static_cast<std::time_t>(start);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char date[64];
  std::strftime(date, sizeof date, "%a %b %d %H:%M:%S.000 %Y", &tm);
  std::string text = std::string("date ") + date + "\nbase hex  timestamps absolute\ninternal events logged\n";
  text += std::string("Begin Triggerblock ") + date + "\n   0.000000 Start of measurement\n";
  char line[512];
  for (const CanFrame& f : frames) {
    const long long us = micros_after(f.ts_s, start);
    int n = std::snprintf(line, sizeof line, "%4lld.%06lld ", us / 1000000, us % 1000000);
    if (f.error()) {
      std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "%u  ErrorFrame\n", f.channel + 1u);
    } else if (f.fd()) {
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "CANFD %3u Rx %8X%s %d %d %X %2u",
                         f.channel + 1u, f.id, f.extended() ? "x" : "", (f.flags & kFrameBrs) ? 1 : 0,
                         (f.flags & kFrameEsi) ? 1 : 0, fd_dlc_of(f.len), f.len);
      for (unsigned i = 0; i < f.len; ++i)
        n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " %02X", f.data[i]);
      std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "        0    0     3000\n");
    } else {
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "%u  %X%s  Rx   %s %X", f.channel + 1u,
                         f.id, f.extended() ? "x" : "", f.remote() ? "r" : "d", f.len);
      if (!f.remote())
        for (unsigned i = 0; i < f.len; ++i)
          n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " %02X", f.data[i]);
      std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), "\n");
    }
    text += line;
  }
  return text + "End TriggerBlock\n";
}

/// One BLF object: base header, a version 1 header (flags 2: ns, or 1: 10 us), the body, padding.
inline Bytes blf_object(std::uint32_t type, const Bytes& body, std::uint64_t stamp, std::uint32_t unit = 2) {
  Bytes b = {'L', 'O', 'B', 'J'};
  const std::uint32_t size = static_cast<std::uint32_t>(32 + body.size());
  put16(&b, 32);
  put16(&b, 1);
  put32(&b, size);
  put32(&b, type);
  put32(&b, unit);
  put16(&b, 0);
  put16(&b, 0);
  put64(&b, stamp);
  b.insert(b.end(), body.begin(), body.end());
  b.resize(b.size() + size % 4, 0);
  return b;
}

/// The object of one frame: CAN_MESSAGE, CAN_FD_MESSAGE or CAN_ERROR_EXT.
inline Bytes blf_frame(const CanFrame& f, std::uint64_t stamp_ns) {
  Bytes b;
  put16(&b, f.channel + 1u);
  if (f.error()) {
    put16(&b, 0);
    put32(&b, 0);
    b.resize(b.size() + 20, 0);
    return blf_object(73, b, stamp_ns);
  }
  b.push_back(f.remote() ? 0x80 : 0);
  const unsigned dlc = f.fd() ? fd_dlc_of(f.len) : f.len;
  b.push_back(static_cast<std::uint8_t>(dlc));
  put32(&b, f.id | (f.extended() ? 0x80000000u : 0u));
  if (f.fd()) {
    put32(&b, 0);
    b.push_back(0);
    b.push_back(static_cast<std::uint8_t>(1 | ((f.flags & kFrameBrs) ? 2 : 0) | ((f.flags & kFrameEsi) ? 4 : 0)));
    b.push_back(f.len);
    b.resize(b.size() + 5, 0);
    b.insert(b.end(), f.data, f.data + 64);
    return blf_object(100, b, stamp_ns);
  }
  b.insert(b.end(), f.data, f.data + 8);
  return blf_object(1, b, stamp_ns);
}

/// A LOG_CONTAINER of `data`, zlib-compressed (method 2) or raw (0).
inline Bytes blf_container(const Bytes& data, unsigned method = 2) {
  Bytes payload = data;
  if (method == 2) {
    uLongf n = compressBound(static_cast<uLong>(data.size()));
    payload.resize(n);
    if (compress(payload.data(), &n, data.data(), static_cast<uLong>(data.size())) != Z_OK)
      throw std::runtime_error("compress failed");
    payload.resize(n);
  }
  Bytes b = {'L', 'O', 'B', 'J'};
  const std::uint32_t size = static_cast<std::uint32_t>(32 + payload.size());
  put16(&b, 16);
  put16(&b, 1);
  put32(&b, size);
  put32(&b, 10);
  put16(&b, method);
  b.resize(b.size() + 6, 0);
  put32(&b, static_cast<std::uint32_t>(data.size()));
  b.resize(b.size() + 4, 0);
  b.insert(b.end(), payload.begin(), payload.end());
  b.resize(b.size() + size % 4, 0);
  return b;
}

/// The 144-byte file header, the start at `start_s` (UTC) or none (0).
inline Bytes blf_header(long long start_s) {
  Bytes b = {'L', 'O', 'G', 'G'};
  put32(&b, 144);
  b.resize(40, 0);
  for (int k = 0; k < 2; ++k) {
    if (start_s == 0) {
      b.resize(b.size() + 16, 0);
      continue;
    }
    const std::time_t t = static_cast<std::time_t>(start_s);
    std::tm tm{};
    gmtime_r(&t, &tm);
    for (int v : {tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_wday, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, 0})
      put16(&b, static_cast<unsigned>(v));
  }
  b.resize(144, 0);
  return b;
}

/// A BLF log of `frames` as python-can writes one: containers of at most `chunk` uncompressed
/// bytes, objects going on from one container into the next.
inline Bytes blf_of(const std::vector<CanFrame>& frames, std::size_t chunk = 128 * 1024) {
  const long long start = frames.empty() ? 0 : static_cast<long long>(std::floor(frames.front().ts_s));
  Bytes stream;
  for (const CanFrame& f : frames) {
    const Bytes o = blf_frame(f, static_cast<std::uint64_t>(micros_after(f.ts_s, start)) * 1000u);
    stream.insert(stream.end(), o.begin(), o.end());
  }
  Bytes file = blf_header(start);
  for (std::size_t at = 0; at < stream.size(); at += chunk) {
    const Bytes part(stream.begin() + static_cast<std::ptrdiff_t>(at),
                     stream.begin() + static_cast<std::ptrdiff_t>(std::min(stream.size(), at + chunk)));
    const Bytes c = blf_container(part);
    file.insert(file.end(), c.begin(), c.end());
  }
  return file;
}

}  // namespace auger::logger::test
