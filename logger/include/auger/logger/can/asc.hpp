#pragma once
/// Vector ASC logs, the text format CANalyzer and CANoe write (python-can reads and writes it):
///   date Wed Jul 27 10:59:35.925 am 2022       the start of the measurement, local time
///   base hex  timestamps absolute               ids and data in hex (or dec); times since the start
///   Begin Triggerblock Wed Jul 27 10:59:35.925 am 2022   a later start, if it says one
///      0.001234 1  123             Rx   d 8 01 02 03 04 05 06 07 08   classic frame, channel 1
///      0.002000 1  1ABCDEF0x       Tx   d 3 01 02 03                  29-bit id ('x')
///      0.003000 1  123             Rx   r 4                           remote frame
///      0.004000 1  ErrorFrame                                         error frame (no classes)
///      0.005000 CANFD   1 Rx  123  1 0 d 12 <12 bytes> ...            CAN FD (brs, esi, dlc, length)
/// Comments (`//`), `internal events logged`, `End TriggerBlock` and other events with a time
/// (`Start of measurement`, statistics, chip status) are skipped. `timestamps relative` counts
/// each time from the event before. Text after a frame's data bytes (Length = ..., BitCount =
/// ...) is read past. Bad lines are counted with their line number and reason, as in candump logs;
/// one bad line never stops a file.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "auger/logger/can/frame.hpp"
#include "auger/logger/can/log_formats.hpp"

namespace auger::logger {

/// Stateful line parser (the header lines set the base and the start time).
class AscParser {
 public:
  /// Parses the next line of the file (without newline). True when `out` holds a frame.
  bool parse_line(std::string_view line, CanFrame* out);

  /// frames, bad lines (with issues), duplicates, backward time stamps.
  const SourceStats& stats() const { return stats_; }
  std::size_t lines() const { return lines_; }
  std::size_t skipped() const { return skipped_; }  ///< header, comments, events that are not frames

  /// Parses a whole text buffer, calling `sink(const CanFrame&)` for every frame.
  template <class Sink>
  void parse_buffer(std::string_view text, Sink&& sink) {
    parse_text_lines(*this, text, sink);
  }

 private:
  bool bad(const char* why);
  bool frame_line(std::int64_t t_ns, std::string_view rest, CanFrame* out, const char** why);

  SourceStats stats_;
  std::size_t lines_ = 0, skipped_ = 0;
  int base_ = 16;
  bool relative_ = false;      ///< `timestamps relative`: each time counts from the event before
  std::int64_t start_ns_ = 0;  ///< the measurement's start, ns since the Unix epoch (0: unknown)
  std::int64_t last_ns_ = 0;   ///< the event before, for relative times
  FrameOrder order_;
};

/// Reads an ASC file line by line (constant memory, any file size).
class AscFile : public FrameReader {
 public:
  /// Opens the file; throws std::runtime_error naming the path when it cannot be read.
  explicit AscFile(const std::string& path);
  ~AscFile() override;
  AscFile(const AscFile&) = delete;
  AscFile& operator=(const AscFile&) = delete;

  bool next(CanFrame* out) override;
  SourceStats stats() const override { return parser_.stats(); }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::string line_;
  AscParser parser_;
};

/// The log_formats() row: a file whose first line is an ASC header (`date`, `base`, `//`,
/// `Begin Triggerblock`), or named *.asc.
bool sniff_asc(std::string_view head, const std::string& path);
std::unique_ptr<FrameReader> open_asc(const std::string& path);

}  // namespace auger::logger
