// Vector ASC log reader (asc.hpp): the header lines set the number base and the measurement's
// start; each frame line becomes a CanFrame with its time since the epoch. Times are kept in
// integer nanoseconds until the end, so that a frame reads back to the same double as in candump.
#include "auger/logger/can/asc.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace auger::logger {

namespace {

constexpr std::int64_t kNsPerS = 1000000000;
// Limits that keep every sum of nanoseconds inside int64: a start before 2200 plus 30 years.
constexpr std::int64_t kMaxStartS = 7258118400;  // 2200-01-01
constexpr std::int64_t kMaxOffsetNs = 999999999LL * kNsPerS;

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }
inline char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

// Splits off the next whitespace-separated token; empty at the end.
std::string_view token(std::string_view* rest) {
  std::size_t i = 0;
  while (i < rest->size() && is_space((*rest)[i])) ++i;
  std::size_t j = i;
  while (j < rest->size() && !is_space((*rest)[j])) ++j;
  const std::string_view t = rest->substr(i, j - i);
  *rest = rest->substr(j);
  return t;
}

bool all_digits(std::string_view t) {
  if (t.empty()) return false;
  for (char c : t)
    if (c < '0' || c > '9') return false;
  return true;
}

// An unsigned number in `base` (10 or 16) of at most `max_digits` digits.
bool number(std::string_view t, int base, int max_digits, std::uint32_t* out) {
  if (t.empty() || t.size() > static_cast<std::size_t>(max_digits)) return false;
  std::uint32_t v = 0;
  for (char c : t) {
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (base == 16 && lower(c) >= 'a' && lower(c) <= 'f') d = lower(c) - 'a' + 10;
    else return false;
    v = v * static_cast<std::uint32_t>(base) + static_cast<std::uint32_t>(d);
  }
  *out = v;
  return true;
}

// "12.345678" -> ns; at most 9 digits of seconds (30 years), the fraction cut at 9 digits.
bool seconds_ns(std::string_view t, std::int64_t* ns) {
  const std::size_t dot = t.find('.');
  const std::string_view whole = t.substr(0, dot);
  if (!all_digits(whole) || whole.size() > 9) return false;
  std::int64_t s = 0;
  for (char c : whole) s = s * 10 + (c - '0');
  std::int64_t frac = 0, scale = kNsPerS;
  if (dot != std::string_view::npos) {
    const std::string_view f = t.substr(dot + 1);
    if (!all_digits(f)) return false;
    for (char c : f) {
      if (scale == 1) break;
      scale /= 10;
      frac += (c - '0') * scale;
    }
  }
  *ns = s * kNsPerS + frac;
  return true;
}

int month_of(std::string_view t) {
  static const char* const kEnglish[12] = {"jan", "feb", "mar", "apr", "may", "jun",
                                           "jul", "aug", "sep", "oct", "nov", "dec"};
  if (t.size() < 3) return 0;
  const std::string_view m = t.substr(0, 3);
  for (int i = 0; i < 12; ++i)
    if (iequals(m, kEnglish[i])) return i + 1;
  // German CANalyzer installations write these (\xc3\xa4 is the UTF-8 a-umlaut of "Mär").
  if (iequals(m, "mrz") || (t.size() >= 4 && iequals(t.substr(0, 1), "m") && t.substr(1, 2) == "\xc3\xa4"))
    return 3;
  if (iequals(m, "mai")) return 5;
  if (iequals(m, "okt")) return 10;
  if (iequals(m, "dez")) return 12;
  return 0;
}

// "Wed Jul 27 10:59:35.925 am 2022" (weekday, 12- or 24-hour clock) -> ns since the epoch,
// read as the local time of this machine (TZ), as the tools that write it use local time.
bool parse_date(std::string_view text, std::int64_t* ns) {
  std::string_view t = token(&text);
  if (!t.empty() && !all_digits(t) && month_of(t) == 0) t = token(&text);  // the weekday
  const int month = month_of(t);
  std::uint32_t day = 0, year = 0, hh = 0, mm = 0, ss = 0;
  if (month == 0 || !number(token(&text), 10, 2, &day)) return false;
  std::string_view clock = token(&text);
  std::string_view next = token(&text);
  bool pm = false, twelve = false;
  if (iequals(next, "am") || iequals(next, "pm")) {
    twelve = true;
    pm = iequals(next, "pm");
    next = token(&text);
  }
  if (!number(next, 10, 4, &year) || !token(&text).empty()) return false;
  // hh:mm:ss[.fraction]
  const std::size_t c1 = clock.find(':'), c2 = clock.find(':', c1 == std::string_view::npos ? 0 : c1 + 1);
  if (c1 == std::string_view::npos || c2 == std::string_view::npos) return false;
  std::int64_t sec_ns = 0;
  if (!number(clock.substr(0, c1), 10, 2, &hh) || !number(clock.substr(c1 + 1, c2 - c1 - 1), 10, 2, &mm) ||
      !seconds_ns(clock.substr(c2 + 1), &sec_ns)) {
    return false;
  }
  ss = static_cast<std::uint32_t>(sec_ns / kNsPerS);
  if (twelve) {
    if (hh < 1 || hh > 12) return false;
    hh = hh % 12 + (pm ? 12 : 0);
  }
  if (day < 1 || day > 31 || hh > 23 || mm > 59 || ss > 60 || year < 1970 || year >= 2200) return false;
  std::tm tm{};
  tm.tm_year = static_cast<int>(year) - 1900;
  tm.tm_mon = month - 1;
  tm.tm_mday = static_cast<int>(day);
  tm.tm_hour = static_cast<int>(hh);
  tm.tm_min = static_cast<int>(mm);
  tm.tm_sec = static_cast<int>(ss);
  tm.tm_isdst = -1;
  const std::time_t when = std::mktime(&tm);
  if (when == static_cast<std::time_t>(-1) || when < 0 || when > kMaxStartS) return false;
  *ns = static_cast<std::int64_t>(when) * kNsPerS + sec_ns % kNsPerS;
  return true;
}

// An id: hex (or decimal) digits, a trailing 'x' for a 29-bit one.
bool parse_id(std::string_view t, int base, CanFrame* f) {
  bool ext = false;
  if (!t.empty() && lower(t.back()) == 'x') {
    ext = true;
    t.remove_suffix(1);
  }
  std::uint32_t id = 0;
  if (!number(t, base, base == 16 ? 8 : 9, &id) || id > (ext ? 0x1FFFFFFFu : 0x7FFu)) return false;
  f->id = id;
  f->flags = ext ? kFrameExtended : 0;
  return true;
}

// `n` data bytes, each 1-2 hex digits (or a decimal 0..255).
bool parse_data(std::string_view* rest, int base, std::size_t n, CanFrame* f, const char** why) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view b = token(rest);
    std::uint32_t v = 0;
    if (b.empty()) {
      *why = "fewer data bytes than the frame's length";
      return false;
    }
    if (!number(b, base, base == 16 ? 2 : 3, &v) || v > 255) {
      *why = "a data byte is not a number 00..FF";
      return false;
    }
    f->data[i] = static_cast<std::uint8_t>(v);
  }
  return true;
}

// TxRq (a transmit request, followed by its Tx line) is not a frame on the bus: not a direction.
bool is_direction(std::string_view t) { return t == "Rx" || t == "Tx" || t == "rx" || t == "tx"; }

}  // namespace

bool AscParser::bad(const char* why) {
  ++stats_.bad_lines;
  if (stats_.issues.size() < CandumpStats::kMaxIssues) stats_.issues.push_back(LineIssue{lines_, why});
  return false;
}

bool AscParser::parse_line(std::string_view line, CanFrame* out) {
  ++lines_;
  if (lines_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // a byte order mark
  std::string_view rest = line;
  const std::string_view first = token(&rest);
  if (first.empty() || first.substr(0, 2) == "//") {
    ++skipped_;
    return false;
  }
  if (first[0] >= '0' && first[0] <= '9') {
    std::int64_t t_ns = 0;
    if (!seconds_ns(first, &t_ns)) return bad("time stamp is not seconds.fraction");
    if (relative_) {
      if (last_ns_ > kMaxOffsetNs - t_ns) return bad("relative time stamps add up beyond 30 years");
      t_ns += last_ns_;
    }
    last_ns_ = t_ns;
    const char* why = "";
    if (frame_line(start_ns_ + t_ns, rest, out, &why)) {
      const std::uint8_t marks = order_.mark(out);
      if (marks & kMarkBackward) {
        ++stats_.backward;
        if (stats_.issues.size() < CandumpStats::kMaxIssues)
          stats_.issues.push_back(LineIssue{lines_, "time stamp goes backward"});
      } else if (marks & kMarkDuplicate) {
        ++stats_.duplicates;
        if (stats_.issues.size() < CandumpStats::kMaxIssues)
          stats_.issues.push_back(LineIssue{lines_, "duplicate of the frame before"});
      }
      ++stats_.frames;
      return true;
    }
    if (*why == '\0') {
      ++skipped_;  // an event that is not a frame
      return false;
    }
    return bad(why);
  }
  if (iequals(first, "date")) {
    std::int64_t ns = 0;
    if (!parse_date(rest, &ns)) return bad("date is not 'weekday month day hh:mm:ss[.fff] [am|pm] year'");
    start_ns_ = ns;
    ++skipped_;
    return false;
  }
  if (iequals(first, "base")) {
    const std::string_view b = token(&rest);
    if (iequals(b, "hex")) base_ = 16;
    else if (iequals(b, "dec")) base_ = 10;
    else return bad("base is neither hex nor dec");
    const std::string_view key = token(&rest);
    if (!key.empty()) {
      const std::string_view mode = token(&rest);
      if (!iequals(key, "timestamps") || !(iequals(mode, "absolute") || iequals(mode, "relative")))
        return bad("base line: expected 'timestamps absolute' or 'timestamps relative'");
      relative_ = iequals(mode, "relative");
    }
    ++skipped_;
    return false;
  }
  if (iequals(first, "begin")) {
    if (!iequals(token(&rest), "triggerblock")) return bad("'Begin' is not followed by 'Triggerblock'");
    std::int64_t ns = 0;
    const std::size_t from = rest.find_first_not_of(" \t\r");
    if (from != std::string_view::npos) {
      if (!parse_date(rest, &ns)) return bad("Triggerblock date is not 'weekday month day hh:mm:ss[.fff] [am|pm] year'");
      start_ns_ = ns;
    }
    last_ns_ = 0;
    ++skipped_;
    return false;
  }
  if (iequals(first, "end") || iequals(first, "internal") || iequals(first, "no")) {
    ++skipped_;  // End TriggerBlock, (no) internal events logged
    return false;
  }
  return bad("not an ASC line (a time stamp, a comment or a header keyword)");
}

// The rest of a line after its time stamp. False with `*why` empty: another event, skipped.
bool AscParser::frame_line(std::int64_t t_ns, std::string_view rest, CanFrame* f, const char** why) {
  const std::string_view ch = token(&rest);
  const bool fd = ch == "CANFD";
  std::string_view channel = fd ? token(&rest) : ch;
  if (!all_digits(channel) || channel.size() > 3) {
    if (fd) *why = "CANFD line without a channel number";
    return false;  // Start of measurement, CAN 1 Status, SV: ..., and other events
  }
  *f = CanFrame{};
  f->ts_s = seconds_of_ns(t_ns);
  std::uint32_t n = 0;
  (void)number(channel, 10, 3, &n);  // channels count from 1; CanFrame::channel from 0
  f->channel = static_cast<std::uint8_t>(n == 0 ? 0 : n > 256 ? 255 : n - 1);
  std::string_view t = token(&rest);
  if (fd) {
    if (!is_direction(t)) {
      *why = "CANFD line: no Rx or Tx after the channel";
      return false;
    }
    t = token(&rest);
  }
  if (iequals(t, "errorframe")) {
    f->flags = kFrameError;  // ASC gives no error classes
    return true;
  }
  if (!fd) {
    std::string_view look = rest;
    if (!is_direction(token(&look))) return false;  // statistics, J1939 and other events
    rest = look;
  }
  if (!parse_id(t, base_, f)) {
    *why = "identifier is not hex digits (with 'x' for 29 bits) within 0x7FF or 0x1FFFFFFF";
    return false;
  }
  if (fd) {
    // [symbolic name] brs esi dlc data-length data...
    std::string_view brs = token(&rest), esi = token(&rest);
    if (!(brs == "0" || brs == "1") || !(esi == "0" || esi == "1")) {
      brs = esi;
      esi = token(&rest);
    }
    std::uint32_t dlc = 0, len = 0;
    if (!(brs == "0" || brs == "1") || !(esi == "0" || esi == "1") || !number(token(&rest), 16, 1, &dlc) ||
        !number(token(&rest), 10, 2, &len)) {
      *why = "CANFD line: expected brs, esi, dlc and data length after the identifier";
      return false;
    }
    if (len == 0 && dlc > 0) {  // python-can writes a remote frame so
      f->flags |= kFrameRemote;
      f->len = static_cast<std::uint8_t>(dlc > 8 ? 8 : dlc);
      return true;
    }
    if (len != fd_dlc_to_len(static_cast<std::uint8_t>(dlc))) {
      *why = "CANFD line: data length does not match the DLC";
      return false;
    }
    f->flags |= kFrameFd;
    if (brs == "1") f->flags |= kFrameBrs;
    if (esi == "1") f->flags |= kFrameEsi;
    f->len = static_cast<std::uint8_t>(len);
    return parse_data(&rest, base_, len, f, why);
  }
  const std::string_view kind = token(&rest);
  std::uint32_t dlc = 0;
  if (kind == "r" || kind == "R") {
    f->flags |= kFrameRemote;
    const std::string_view d = token(&rest);
    if (!d.empty() && number(d, base_, 2, &dlc) && dlc <= 15) f->len = static_cast<std::uint8_t>(dlc > 8 ? 8 : dlc);
    return true;
  }
  if (kind != "d" && kind != "D") {
    *why = "frame type is neither 'd' (data) nor 'r' (remote)";
    return false;
  }
  if (!number(token(&rest), base_, 2, &dlc) || dlc > 15) {
    *why = "DLC is not 0..F";
    return false;
  }
  f->len = static_cast<std::uint8_t>(dlc > 8 ? 8 : dlc);  // a DLC of 9..15 still carries 8 bytes
  return parse_data(&rest, base_, f->len, f, why);
}

AscFile::AscFile(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw std::runtime_error(path + ": cannot open ASC log: " + std::strerror(errno));
}

AscFile::~AscFile() {
  if (file_ != nullptr) std::fclose(file_);
}

bool AscFile::next(CanFrame* out) {
  for (;;) {
    line_.clear();
    int c = 0;
    while ((c = getc_unlocked(file_)) != EOF && c != '\n') line_.push_back(static_cast<char>(c));
    if (c == EOF) {
      if (std::ferror(file_)) throw std::runtime_error(path_ + ": read error");
      if (line_.empty()) return false;  // a last line without newline is read like the others
    }
    if (parser_.parse_line(line_, out)) return true;
    if (c == EOF) return false;
  }
}

bool sniff_asc(std::string_view head, const std::string& path) {
  if (head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
  std::string_view rest = head;
  const std::string_view first = token(&rest);
  if (iequals(first, "date") || iequals(first, "base") || (iequals(first, "begin") && iequals(token(&rest), "triggerblock")))
    return true;
  const std::size_t dot = path.rfind('.');
  return dot != std::string::npos && iequals(std::string_view(path).substr(dot), ".asc");
}

std::unique_ptr<FrameReader> open_asc(const std::string& path) { return std::make_unique<AscFile>(path); }

}  // namespace auger::logger
