#pragma once
/// Vector BLF logs, the binary format CANalyzer and CANoe write (python-can reads and writes it).
/// All numbers little-endian:
///   file header  "LOGG", u32 header size (>= 72), ..., SYSTEMTIME start at byte 40 (8 x u16:
///                year, month, weekday, day, hour, minute, second, ms; local time; zeros: none)
///   object       "LOBJ", u16 header size, u16 header version, u32 object size, u32 type, then
///                version 1: u32 flags, u16 client, u16 object version, u64 time stamp
///                version 2: u32 flags, u8 status, u8 -, u16 object version, u64 time, u64 original
///                flags 1: the time stamp counts 10 us, 2: ns, since the start; then the body,
///                then object size % 4 bytes of padding
///   LOG_CONTAINER (10): u16 compression (0 none, 2 zlib), 6 -, u32 uncompressed size, 4 -, data:
///                the objects of the log, one stream over all containers (an object may go on
///                into the next container)
///   CAN_MESSAGE (1), CAN_MESSAGE2 (86): u16 channel (from 1), u8 flags (0x80 remote, 0x01 Tx),
///                u8 DLC, u32 id (bit 31: 29-bit), 8 data bytes
///   CAN_FD_MESSAGE (100): as above, then u32 frame length, u8 bit count, u8 FD flags (1 EDL,
///                2 BRS, 4 ESI), u8 valid bytes, 5 -, 64 data bytes
///   CAN_ERROR (2), CAN_ERROR_EXT (73): an error frame (no error classes); other types are read past.
/// Damage that leaves no way to the next object (a missing "LOBJ", an object size below its
/// header or above kMaxBlfObjectBytes, a container that does not inflate) is a BlfError naming
/// the byte offset. A CAN object that cannot be read, an unknown compression and a file that ends
/// inside an object (a log that was not closed) are counted with their byte offset, like a bad
/// line in a candump log; what came before is read.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "auger/logger/can/frame.hpp"
#include "auger/logger/can/log_formats.hpp"

namespace auger::logger {

class BlfError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most bytes one object, or one container's uncompressed data, may hold (Vector writes
/// containers of 128 KiB): anything larger is refused before it is allocated.
constexpr std::size_t kMaxBlfObjectBytes = 16u << 20;

class BlfReader : public FrameReader {
 public:
  /// Opens a file; throws std::runtime_error when it cannot be read, BlfError when its header
  /// is not a BLF header.
  explicit BlfReader(const std::string& path);
  /// Reads a BLF image in memory (tests, the fuzzer); `name` stands for the path in messages.
  BlfReader(std::string name, const std::uint8_t* data, std::size_t size);
  ~BlfReader() override;
  BlfReader(const BlfReader&) = delete;
  BlfReader& operator=(const BlfReader&) = delete;

  bool next(CanFrame* out) override;
  SourceStats stats() const override { return stats_; }

 private:
  std::size_t read(void* dst, std::size_t n);
  void read_header();
  bool read_top_object();
  void add_container(const std::uint8_t* body, std::size_t size, std::uint64_t at, bool truncated);
  bool parse_object(const std::uint8_t* p, std::size_t size, CanFrame* out, std::uint64_t u);
  void issue(std::uint64_t at, std::string reason);
  [[noreturn]] void fail(std::uint64_t at, const std::string& reason) const;

  std::string name_;
  std::FILE* file_ = nullptr;
  const std::uint8_t* mem_ = nullptr;
  std::size_t mem_size_ = 0;
  std::uint64_t pos_ = 0;          ///< bytes of the file read so far
  std::uint64_t file_size_ = 0;    ///< to tell a truncated object from one claiming too much
  std::int64_t start_ns_ = 0;      ///< the measurement's start, ns since the Unix epoch (0: unknown)
  std::vector<std::uint8_t> object_;  ///< the body of the current top-level object
  std::vector<std::uint8_t> inner_;   ///< uncompressed log data not yet parsed
  std::size_t inner_pos_ = 0;
  std::uint64_t inner_offset_ = 0;    ///< uncompressed bytes before inner_[0]
  std::uint64_t container_at_ = 0;    ///< file offset of the container that began the pending data
  bool ended_ = false;
  bool truncation_reported_ = false;  ///< one issue says where a truncated file ends
  SourceStats stats_;
  FrameOrder order_;
};

/// The log_formats() row: a file that starts with "LOGG".
bool sniff_blf(std::string_view head, const std::string& path);
std::unique_ptr<FrameReader> open_blf(const std::string& path);

}  // namespace auger::logger
