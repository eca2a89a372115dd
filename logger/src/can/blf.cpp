// Vector BLF log reader (blf.hpp): the file header gives the start, the top-level objects are
// log containers whose (inflated) data form one stream of objects, parsed as it arrives so that
// memory stays at about one container. Every size is checked against kMaxBlfObjectBytes and the
// bytes left in the file before anything is allocated for it.
#include "auger/logger/can/blf.hpp"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace auger::logger {

namespace {

enum : std::uint32_t {
  kCanMessage = 1,
  kCanError = 2,
  kLogContainer = 10,
  kCanErrorExt = 73,
  kCanMessage2 = 86,
  kCanFdMessage = 100,
  kCanFdMessage64 = 101,
};

constexpr std::size_t kFileHeaderMin = 72;  // up to the end of the two SYSTEMTIMEs
constexpr std::size_t kBaseHeader = 16;     // "LOBJ", sizes, version, type
constexpr std::int64_t kNsPerS = 1000000000;
constexpr std::int64_t kMaxNs = 8000000000LL * kNsPerS;  // past 2200: stays inside int64

std::uint16_t u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }
std::uint32_t u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t u64(const std::uint8_t* p) { return u32(p) | static_cast<std::uint64_t>(u32(p + 4)) << 32; }

bool is_can_type(std::uint32_t type) {
  return type == kCanMessage || type == kCanMessage2 || type == kCanFdMessage || type == kCanFdMessage64 ||
         type == kCanError || type == kCanErrorExt;
}

// SYSTEMTIME (local time) -> ns since the epoch; false when it is not a date.
bool systemtime_ns(const std::uint8_t* p, std::int64_t* ns) {
  const int year = u16(p), month = u16(p + 2), day = u16(p + 6), hour = u16(p + 8), minute = u16(p + 10),
            second = u16(p + 12), ms = u16(p + 14);
  if (year < 1970 || year >= 2200 || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 ||
      second > 60 || ms > 999) {
    return false;
  }
  std::tm tm{};
  tm.tm_year = year - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = day;
  tm.tm_hour = hour;
  tm.tm_min = minute;
  tm.tm_sec = second;
  tm.tm_isdst = -1;
  const std::time_t t = std::mktime(&tm);
  if (t == static_cast<std::time_t>(-1) || t < 0) return false;
  *ns = static_cast<std::int64_t>(t) * kNsPerS + static_cast<std::int64_t>(ms) * 1000000;
  return true;
}

// Ends a zlib stream however the inflation leaves.
struct Inflater {
  z_stream zs{};
  bool open = false;
  ~Inflater() {
    if (open) inflateEnd(&zs);
  }
};

}  // namespace

BlfReader::BlfReader(const std::string& path) : name_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot open BLF log: " + std::strerror(errno));
  struct stat st {};
  if (fstat(fileno(file_), &st) == 0 && S_ISREG(st.st_mode)) file_size_ = static_cast<std::uint64_t>(st.st_size);
  try {
    read_header();
  } catch (...) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
}

BlfReader::BlfReader(std::string name, const std::uint8_t* data, std::size_t size)
    : name_(std::move(name)), mem_(data), mem_size_(size), file_size_(size) {
  read_header();
}

BlfReader::~BlfReader() {
  if (file_ != nullptr) std::fclose(file_);
}

std::size_t BlfReader::read(void* dst, std::size_t n) {
  std::size_t got;
  if (file_ != nullptr) {
    got = std::fread(dst, 1, n, file_);
    if (got < n && std::ferror(file_)) throw std::runtime_error(name_ + ": read error");
  } else {
    got = std::min<std::size_t>(n, mem_size_ - static_cast<std::size_t>(pos_));
    if (got > 0) std::memcpy(dst, mem_ + pos_, got);
  }
  pos_ += got;
  return got;
}

void BlfReader::fail(std::uint64_t at, const std::string& reason) const {
  throw BlfError(name_ + ": byte " + std::to_string(at) + ": " + reason);
}

void BlfReader::issue(std::uint64_t at, std::string reason) {
  if (reason.find("(truncated)") != std::string::npos) truncation_reported_ = true;
  ++stats_.bad_lines;
  if (stats_.issues.size() < CandumpStats::kMaxIssues) {
    stats_.issues.push_back(LineIssue{static_cast<std::size_t>(at), std::move(reason)});
  }
}

void BlfReader::read_header() {
  stats_.byte_offsets = true;
  std::uint8_t h[kFileHeaderMin] = {};
  const std::size_t got = read(h, 8);
  if (got < 4 || std::memcmp(h, "LOGG", 4) != 0) fail(0, "not a BLF log (no \"LOGG\" at the start)");
  if (got < 8) fail(got, "the file ends inside its header (truncated)");
  const std::uint32_t header_size = u32(h + 4);
  if (header_size < kFileHeaderMin || header_size > 65536) {
    fail(4, "file header size " + std::to_string(header_size) + " is not 72..65536 bytes");
  }
  if (read(h + 8, kFileHeaderMin - 8) < kFileHeaderMin - 8) fail(pos_, "the file ends inside its header (truncated)");
  std::vector<std::uint8_t> rest(header_size - kFileHeaderMin);
  if (read(rest.data(), rest.size()) < rest.size()) fail(pos_, "the file ends inside its header (truncated)");
  bool zero = true;
  for (std::size_t i = 40; i < 56; ++i) zero = zero && h[i] == 0;
  // python-can writes zeros when the time stamps are not Unix times: they count from 0.
  if (!zero && !systemtime_ns(h + 40, &start_ns_)) {
    start_ns_ = 0;
    issue(40, "the start time is not a date: time stamps count from 0");
  }
}

bool BlfReader::next(CanFrame* out) {
  for (;;) {
    while (inner_pos_ < inner_.size()) {
      if (inner_[inner_pos_] == 0) {  // padding after an object
        ++inner_pos_;
        continue;
      }
      const std::size_t avail = inner_.size() - inner_pos_;
      const std::uint8_t* p = inner_.data() + inner_pos_;
      const std::uint64_t u = inner_offset_ + inner_pos_;
      const auto where = [u] { return " (uncompressed byte " + std::to_string(u) + " of the log data)"; };
      if (std::memcmp(p, "LOBJ", std::min<std::size_t>(avail, 4)) != 0) {
        fail(container_at_, "no object signature \"LOBJ\"" + where());
      }
      if (avail < kBaseHeader) break;  // the header goes on in the next container
      const std::uint32_t size = u32(p + 8);
      if (size < kBaseHeader || size < u16(p + 4)) {
        fail(container_at_, "object of " + std::to_string(size) + " bytes is smaller than its header" + where());
      }
      if (size > kMaxBlfObjectBytes) {
        fail(container_at_, "object claims " + std::to_string(size) + " bytes, more than a BLF object may hold" + where());
      }
      if (avail < size) break;
      const bool got = parse_object(p, size, out, u);
      inner_pos_ += size;
      if (got) return true;
    }
    if (ended_ || !read_top_object()) {
      ended_ = true;
      for (std::size_t i = inner_pos_; i < inner_.size() && !truncation_reported_; ++i) {
        if (inner_[i] != 0) {
          issue(container_at_, "the file ends inside an object (truncated)");
          break;
        }
      }
      inner_.clear();
      inner_pos_ = 0;
      return false;
    }
  }
}

bool BlfReader::read_top_object() {
  const std::uint64_t at = pos_;
  std::uint8_t h[kBaseHeader];
  const std::size_t got = read(h, kBaseHeader);
  if (got == 0) return false;
  if (got < kBaseHeader) {
    issue(at, "the file ends inside an object header (truncated)");
    return false;
  }
  if (std::memcmp(h, "LOBJ", 4) != 0) fail(at, "no object signature \"LOBJ\"");
  const std::uint16_t header_size = u16(h + 4);
  const std::uint32_t size = u32(h + 8);
  const std::uint32_t type = u32(h + 12);
  if (size < kBaseHeader || size < header_size) {
    fail(at, "object of " + std::to_string(size) + " bytes is smaller than its header");
  }
  if (size > kMaxBlfObjectBytes) {
    fail(at, "object claims " + std::to_string(size) + " bytes, more than a BLF object may hold");
  }
  std::size_t body = size - kBaseHeader;
  bool truncated = false;
  if (file_size_ > 0 && pos_ + body > file_size_) {  // allocate only what the file holds
    body = static_cast<std::size_t>(file_size_ - pos_);
    truncated = true;
  }
  object_.resize(body);
  const std::size_t n = read(object_.data(), body);
  if (n < body || truncated) {
    object_.resize(n);
    truncated = true;
  } else {
    std::uint8_t pad[3];
    (void)read(pad, size % 4);
  }
  // Keep what is pending; what was parsed goes.
  if (inner_pos_ > 0) {
    inner_.erase(inner_.begin(), inner_.begin() + static_cast<std::ptrdiff_t>(inner_pos_));
    inner_offset_ += inner_pos_;
    inner_pos_ = 0;
  }
  if (inner_.empty()) container_at_ = at;
  if (type == kLogContainer) {
    const std::size_t skip = header_size > kBaseHeader ? header_size - kBaseHeader : 0;
    add_container(object_.data() + std::min(skip, object_.size()), object_.size() - std::min(skip, object_.size()), at,
                  truncated);
  } else if (truncated) {
    issue(at, "the file ends inside an object of " + std::to_string(size) + " bytes (truncated)");
  } else {
    // An object outside any container (older writers): it joins the stream as it is.
    inner_.insert(inner_.end(), h, h + kBaseHeader);
    inner_.insert(inner_.end(), object_.begin(), object_.end());
  }
  if (truncated) ended_ = true;
  return true;
}

void BlfReader::add_container(const std::uint8_t* c, std::size_t size, std::uint64_t at, bool truncated) {
  if (size < 16) {
    issue(at, truncated ? "the file ends inside a log container header (truncated)"
                        : "log container shorter than its 16-byte header");
    return;
  }
  const std::uint16_t method = u16(c);
  const std::uint32_t stated = u32(c + 8);
  const std::uint8_t* data = c + 16;
  const std::size_t data_size = size - 16;
  if (method == 0) {
    inner_.insert(inner_.end(), data, data + data_size);
  } else if (method == 2) {
    if (stated > kMaxBlfObjectBytes) {
      fail(at, "log container claims " + std::to_string(stated) + " uncompressed bytes, more than a container may hold");
    }
    Inflater z;
    if (inflateInit(&z.zs) != Z_OK) fail(at, "zlib cannot start");
    z.open = true;
    z.zs.next_in = const_cast<Bytef*>(data);
    z.zs.avail_in = static_cast<uInt>(data_size);
    const std::size_t old = inner_.size();
    std::size_t produced = 0;
    bool ended_early = false;
    for (;;) {
      // Grow by 64 KiB at a time: a container that claims much and holds little costs little.
      const std::size_t step = std::min<std::size_t>(stated - produced, 1u << 16);
      std::uint8_t probe = 0;
      if (step > 0) {
        inner_.resize(old + produced + step);
        z.zs.next_out = inner_.data() + old + produced;
      } else {
        z.zs.next_out = &probe;  // full: only the end of the stream may follow
      }
      z.zs.avail_out = step > 0 ? static_cast<uInt>(step) : 1u;
      const int rc = inflate(&z.zs, Z_NO_FLUSH);
      if (step == 0 && z.zs.avail_out == 0) {
        fail(at, "log container inflates to more than its stated " + std::to_string(stated) + " bytes");
      }
      if (step > 0) produced += step - z.zs.avail_out;
      if (rc == Z_STREAM_END) break;
      if (rc == Z_BUF_ERROR || (rc == Z_OK && z.zs.avail_in == 0 && z.zs.avail_out > 0)) {
        ended_early = true;  // the compressed data stop before the stream's end
        break;
      }
      if (rc != Z_OK) {
        fail(at, std::string("log container does not inflate: ") + (z.zs.msg != nullptr ? z.zs.msg : "zlib error"));
      }
    }
    inner_.resize(old + produced);
    if (ended_early && !truncated) fail(at, "log container's compressed data end before the zlib stream does");
  } else {
    issue(at, "log container with compression method " + std::to_string(method) +
                  " (0: none, 2: zlib are known): skipped");
  }
  if (truncated) issue(at, "the file ends inside this log container: its objects up to there are read (truncated)");
}

bool BlfReader::parse_object(const std::uint8_t* p, std::size_t size, CanFrame* out, std::uint64_t u) {
  const auto where = [u] { return " (uncompressed byte " + std::to_string(u) + " of the log data)"; };
  const std::uint32_t type = u32(p + 12);
  if (!is_can_type(type)) return false;  // markers, texts, other buses
  const std::size_t header_size = u16(p + 4);
  const std::uint16_t version = u16(p + 6);
  if (!((version == 1 && header_size >= 32) || (version == 2 && header_size >= 40))) {
    issue(container_at_, "CAN object with header version " + std::to_string(version) + " and size " +
                             std::to_string(header_size) + " (known: 1 of 32 bytes, 2 of 40)" + where());
    return false;
  }
  const std::uint32_t flags = u32(p + 16);
  const std::uint64_t stamp = u64(p + 24);
  const std::int64_t unit = flags == 1 ? 10000 : 1;  // 10 us or 1 ns
  if (stamp > static_cast<std::uint64_t>((kMaxNs - start_ns_) / unit)) {
    issue(container_at_, "time stamp beyond the year 2200" + where());
    return false;
  }
  const std::uint8_t* b = p + header_size;
  const std::size_t n = size - header_size;
  CanFrame f;
  f.ts_s = seconds_of_ns(start_ns_ + static_cast<std::int64_t>(stamp) * unit);
  if (type == kCanFdMessage64) {
    issue(container_at_, "CAN_FD_MESSAGE_64 objects are not read" + where());
    return false;
  }
  if (n < 2) {
    issue(container_at_, "CAN object without its body" + where());
    return false;
  }
  const std::uint16_t channel = u16(b);
  f.channel = static_cast<std::uint8_t>(channel == 0 ? 0 : channel > 256 ? 255 : channel - 1);
  if (type == kCanError || type == kCanErrorExt) {
    f.flags = kFrameError;  // BLF gives no error classes of SocketCAN's kind
  } else {
    const std::size_t data_at = type == kCanFdMessage ? 20 : 8;
    if (n < data_at) {
      issue(container_at_, "CAN message object shorter than its fields" + where());
      return false;
    }
    const std::uint8_t msg_flags = b[2], dlc = b[3];
    const std::uint32_t id = u32(b + 4);
    if (dlc > 15) {
      issue(container_at_, "DLC " + std::to_string(dlc) + " is not 0..15" + where());
      return false;
    }
    const bool ext = (id & 0x80000000u) != 0;
    f.id = id & 0x1FFFFFFFu;
    if ((id & 0x60000000u) != 0 || (!ext && f.id > 0x7FF)) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(id));
      issue(container_at_, std::string("identifier ") + hex + " is not an 11-bit or 29-bit id" + where());
      return false;
    }
    if (ext) f.flags |= kFrameExtended;
    const bool fd = type == kCanFdMessage && (b[13] & 0x01) != 0;
    std::size_t len = dlc > 8 ? 8 : dlc;
    if (fd) {
      f.flags |= kFrameFd;
      if (b[13] & 0x02) f.flags |= kFrameBrs;
      if (b[13] & 0x04) f.flags |= kFrameEsi;
      len = fd_dlc_to_len(dlc);
    } else if (msg_flags & 0x80) {
      f.flags |= kFrameRemote;
    }
    f.len = static_cast<std::uint8_t>(len);
    if (!f.remote()) {
      if (n < data_at + len) {
        issue(container_at_, "CAN message object shorter than its " + std::to_string(len) + " data bytes" + where());
        return false;
      }
      std::memcpy(f.data, b + data_at, len);
    }
  }
  const std::uint8_t marks = order_.mark(&f);
  if (marks & kMarkBackward) {
    ++stats_.backward;
    if (stats_.issues.size() < CandumpStats::kMaxIssues)
      stats_.issues.push_back(LineIssue{static_cast<std::size_t>(container_at_), "time stamp goes backward" + where()});
  } else if (marks & kMarkDuplicate) {
    ++stats_.duplicates;
    if (stats_.issues.size() < CandumpStats::kMaxIssues)
      stats_.issues.push_back(LineIssue{static_cast<std::size_t>(container_at_), "duplicate of the frame before" + where()});
  }
  ++stats_.frames;
  *out = f;
  return true;
}

bool sniff_blf(std::string_view head, const std::string&) { return head.substr(0, 4) == "LOGG"; }

std::unique_ptr<FrameReader> open_blf(const std::string& path) { return std::make_unique<BlfReader>(path); }

}  // namespace auger::logger
