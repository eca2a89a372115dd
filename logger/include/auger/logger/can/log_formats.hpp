#pragma once
/// The recorded-traffic file formats, one row each: a name, a test on the file's first bytes and
/// a reader that yields its frames in file order. `replay`, `decode` and `web-bench` open every
/// log through this table; a new format is a reader file and its row in log_formats.cpp.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "auger/logger/can/candump.hpp"
#include "auger/logger/can/frame.hpp"

namespace auger::logger {

/// What a log file held besides its frames.
struct SourceStats {
  std::size_t frames = 0;
  /// Lines (text logs) or objects (binary logs) that could not be read; counted, never fatal.
  std::size_t bad_lines = 0, duplicates = 0, backward = 0;
  /// The first issues; LineIssue::line is a 1-based line number, or a byte offset in the file
  /// where `byte_offsets` is set (binary logs).
  std::vector<LineIssue> issues;
  bool byte_offsets = false;
  std::size_t bad_rows = 0;  ///< python-can databases
};

/// Nanoseconds since the epoch as seconds: whole seconds and fraction apart, and a fraction of
/// whole microseconds as the candump reader computes it, so that a time written to the
/// microsecond reads as the same double from every format.
inline double seconds_of_ns(std::int64_t ns) {
  const std::int64_t frac = ns % 1000000000;
  return static_cast<double>(ns / 1000000000) +
         (frac % 1000 == 0 ? static_cast<double>(frac / 1000) * 1e-6 : static_cast<double>(frac) * 1e-9);
}

/// Where an issue is: "line 3" or "byte 1234".
std::string issue_place(const SourceStats& stats, const LineIssue& issue);

/// One open log file.
class FrameReader {
 public:
  virtual ~FrameReader() = default;
  /// Next frame in file order (ts_s in s since the Unix epoch where the format says when it
  /// started, else since its start); false at the end. Throws on I/O errors and on damage the
  /// format cannot read past, naming the file and the line or byte offset.
  virtual bool next(CanFrame* out) = 0;
  /// What was read so far besides the frames.
  virtual SourceStats stats() const = 0;
};

struct LogFormat {
  const char* name;         ///< "candump", "sqlite", "asc", "blf"
  const char* description;  ///< for help texts: "candump -l log"
  /// True when the file is of this format, from its first bytes (up to kSniffBytes) and its path.
  bool (*sniff)(std::string_view head, const std::string& path);
  /// Opens the file; throws naming the path when it cannot be read.
  std::unique_ptr<FrameReader> (*open)(const std::string& path);
};

constexpr std::size_t kSniffBytes = 512;

/// The formats, in the order they are tried; the last (candump) takes any text.
const std::vector<LogFormat>& log_formats();

/// The format of a file by its first bytes; throws naming the path when it cannot be read.
const LogFormat& detect_log_format(const std::string& path);

/// Opens a log of any format in the table.
std::unique_ptr<FrameReader> open_log(const std::string& path);

/// "candump -l log, python-can SQLite .db, ...": the formats for help texts.
std::string log_format_list();

}  // namespace auger::logger
