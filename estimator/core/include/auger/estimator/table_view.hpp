#pragma once
/// Read-only view of an .augtab blob, validated once and then read in place: no copy, no heap.
///
/// Layout (all integers and floats little-endian; see tables/schema.md):
///   0   magic "AUGTAB" 0x1A 0x0A
///   8   u32 format version (kAugtabVersion)
///   12  u32 header bytes: offset of the first axis point
///   16  u32 axis count      20  u32 channel count
///   24  u32 metadata bytes (text, "key: value\n" lines, NUL-padded to 8)
///   28  u32 total bytes of the blob
///   32  u64 value count (points x channels)
///   40  u32 CRC-32 (IEEE) of the whole blob with this field read as zero
///   44  20 bytes reserved, zero
///   64  axis descriptors, 48 bytes each: name[24], unit[16], u32 points, u32 reserved
///   ..  channel descriptors, 40 bytes each: name[24], unit[16]
///   ..  metadata text
///   ..  axis points (f64), axis after axis
///   ..  values (f64), row-major over the axes in order, channels innermost
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "auger/estimator/limits.hpp"
#include "auger/status.hpp"

namespace auger {

constexpr std::uint32_t kAugtabVersion = 1;
constexpr std::size_t kAugtabHeaderBytes = 64;
constexpr std::size_t kAugtabAxisBytes = 48;
constexpr std::size_t kAugtabChannelBytes = 40;
constexpr std::uint8_t kAugtabMagic[8] = {'A', 'U', 'G', 'T', 'A', 'B', 0x1A, 0x0A};

/// CRC-32 (IEEE 802.3, as zlib) of `size` bytes, continuing from `crc` (0 to start).
std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

class TableView {
 public:
  /// Validates the blob (magic, version, sizes, CRC, monotonic axes, finite values) and keeps a
  /// pointer to it. The blob must outlive the view. O(size).
  Status open(const std::uint8_t* blob, std::size_t size);

  bool is_open() const { return blob_ != nullptr; }
  std::size_t axis_count() const { return axis_count_; }
  std::size_t channel_count() const { return channel_count_; }
  std::size_t point_count() const { return point_count_; }

  const char* axis_name(std::size_t axis) const;
  const char* axis_unit(std::size_t axis) const;
  std::size_t axis_size(std::size_t axis) const { return axis_size_[axis]; }
  double axis_value(std::size_t axis, std::size_t index) const {
    return read_f64(axis_data_[axis] + index * 8);
  }
  const char* channel_name(std::size_t channel) const;
  const char* channel_unit(std::size_t channel) const;

  /// Index of the axis or channel with this exact name, or -1.
  int find_axis(const char* name) const;
  int find_channel(const char* name) const;

  /// Value of a channel at a grid point given by its flat (row-major) index. Inline: the
  /// interpolation reads 2^axes of these per query.
  double value(std::size_t flat_point, std::size_t channel) const {
    return read_f64(values_ + (flat_point * channel_count_ + channel) * 8);
  }

  /// Metadata text ("key: value" lines) and the value of one key, without copying.
  const char* metadata() const { return metadata_; }
  std::size_t metadata_size() const { return metadata_size_; }
  /// Finds the first line "key: value"; sets *value/*length to the value (trimmed).
  bool metadata_value(const char* key, const char** value, std::size_t* length) const;

  /// The channel values of one grid point, channel after channel (f64, maybe unaligned).
  const std::uint8_t* value_row(std::size_t flat_point) const {
    return values_ + flat_point * channel_count_ * 8;
  }
  /// Lowest and highest value of an axis, and how far outside them a coordinate still counts as
  /// on the grid (1e-9 of the span, so that values read back from text land inside).
  double axis_low(std::size_t axis) const { return axis_low_[axis]; }
  double axis_high(std::size_t axis) const { return axis_high_[axis]; }
  double axis_tolerance(std::size_t axis) const { return axis_tolerance_[axis]; }
  static double read_value(const std::uint8_t* p) { return read_f64(p); }

  /// Row-major stride of an axis, in points.
  std::size_t stride(std::size_t axis) const { return stride_[axis]; }

  const std::uint8_t* blob() const { return blob_; }
  std::size_t blob_size() const { return blob_size_; }

 private:
  // The blob need not be 8-byte aligned: memcpy is the portable unaligned load, and compiles
  // to a plain load where the target allows it.
  static double read_f64(const std::uint8_t* p) {
    double v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }

  const std::uint8_t* blob_ = nullptr;
  const std::uint8_t* axis_data_[kMaxAxes] = {};
  const std::uint8_t* values_ = nullptr;
  std::size_t blob_size_ = 0;
  std::size_t axis_count_ = 0;
  std::size_t channel_count_ = 0;
  std::size_t point_count_ = 0;
  std::size_t axis_size_[kMaxAxes] = {};
  std::size_t stride_[kMaxAxes] = {};
  double axis_low_[kMaxAxes] = {};
  double axis_high_[kMaxAxes] = {};
  double axis_tolerance_[kMaxAxes] = {};
  const char* metadata_ = nullptr;
  std::size_t metadata_size_ = 0;
};

}  // namespace auger
