#pragma once
/// The `candump -l` log format that can-utils writes and canplayer reads:
///   (1436509052.249713) can0 123#DEADBEEF        classic CAN, 11-bit id (3 hex digits)
///   (1436509052.249713) can0 12345678#00         29-bit id (8 hex digits)
///   (1436509052.249713) can0 123#R  / 123#R5      remote frame, optional DLC
///   (1436509052.249713) can0 123#1122334455667788_E  classic CAN with a raw DLC 9..15
///   (1436509052.249713) can0 123##1DEADBEEF      CAN FD, first nibble = flags (BRS 1, ESI 2)
///   (1436509052.249713) can0 20000004#0004000000000000   error frame (CAN_ERR_FLAG in the id)
/// Data bytes may be separated by '.'; a trailing direction token (" R" / " T") is accepted.
/// Lines that are empty or start with '#' are skipped. Every other line that cannot be read is
/// counted with its line number and a reason; one bad line never stops a file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "auger/logger/can/frame.hpp"

namespace auger::logger {

/// Parses one log line (without its newline) into `out`. On failure returns false and sets
/// `*why` to a static reason. Pure; does not set channel or marks. O(line length).
bool parse_candump_line(std::string_view line, CanFrame* out, std::string_view* channel,
                        const char** why);

/// Formats a frame as one `candump -l` line (without the newline) on interface `channel`.
std::string format_candump_line(const CanFrame& frame, std::string_view channel);

struct LineIssue {
  std::size_t line = 0;  ///< 1-based line number in the file
  std::string reason;
};

struct CandumpStats {
  std::size_t lines = 0;
  std::size_t frames = 0;
  std::size_t skipped = 0;     ///< blank lines and comments
  std::size_t bad_lines = 0;
  std::size_t error_frames = 0;
  std::size_t fd_frames = 0;
  std::size_t duplicates = 0;  ///< frames marked kMarkDuplicate
  std::size_t backward = 0;    ///< frames marked kMarkBackward
  std::vector<LineIssue> issues;  ///< bad lines, duplicates and backward steps, the first kMaxIssues
  static constexpr std::size_t kMaxIssues = 100;
};

/// Stateful line parser: counts lines, interns interface names, marks duplicates and backward
/// time stamps (file order is kept, nothing is sorted or dropped) and records issues.
class CandumpParser {
 public:
  /// Parses the next line of the file (without newline). True when `out` holds a frame.
  bool parse_line(std::string_view line, CanFrame* out);

  const CandumpStats& stats() const { return stats_; }
  /// Interface names in the order first seen; CanFrame::channel indexes this list.
  const std::vector<std::string>& channels() const { return channels_; }

  /// Parses a whole text buffer, calling `sink(const CanFrame&)` for every frame.
  template <class Sink>
  void parse_buffer(std::string_view text, Sink&& sink) {
    parse_text_lines(*this, text, sink);
  }

 private:
  void issue(std::string reason);
  std::uint8_t intern(std::string_view channel);

  CandumpStats stats_;
  std::vector<std::string> channels_;
  std::uint8_t last_channel_ = 0;
  FrameOrder order_;
};

/// Reads a candump log file in large chunks (constant memory, any file size).
class CandumpFile {
 public:
  /// Opens the file; throws std::runtime_error naming the path when it cannot be read.
  explicit CandumpFile(const std::string& path);
  ~CandumpFile();
  CandumpFile(const CandumpFile&) = delete;
  CandumpFile& operator=(const CandumpFile&) = delete;

  /// Next frame in file order; false at the end of the file.
  bool next(CanFrame* out);
  const CandumpParser& parser() const { return parser_; }
  const std::string& path() const { return path_; }

 private:
  bool fill();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  CandumpParser parser_;
};

}  // namespace auger::logger
