// The read-only view of an .augtab blob (table_view.hpp): layout, CRC-32 and values checked once
// in open(), then names, axes, values and metadata read in place. No copy, no heap.
#include "auger/estimator/table_view.hpp"

#include <cmath>
#include <cstring>

namespace auger {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              ".augtab is read in place and needs a little-endian target");

std::uint32_t read_u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

std::uint64_t read_u64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

bool has_nul(const std::uint8_t* p, std::size_t n) { return std::memchr(p, 0, n) != nullptr; }

}  // namespace

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  // Bitwise form: no 1 KB lookup table, which matters on a small controller's flash.
  crc = ~crc;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

Status TableView::open(const std::uint8_t* blob, std::size_t size) {
  *this = TableView();
  if (blob == nullptr || size < kAugtabHeaderBytes) return Status::kTruncated;
  if (std::memcmp(blob, kAugtabMagic, sizeof kAugtabMagic) != 0) return Status::kBadMagic;
  if (read_u32(blob + 8) != kAugtabVersion) return Status::kBadVersion;
  const std::size_t header_bytes = read_u32(blob + 12);
  const std::size_t axes = read_u32(blob + 16);
  const std::size_t channels = read_u32(blob + 20);
  const std::size_t meta_bytes = read_u32(blob + 24);
  const std::size_t total = read_u32(blob + 28);
  const std::uint64_t value_count = read_u64(blob + 32);
  if (total > size) return Status::kTruncated;
  if (total < kAugtabHeaderBytes) return Status::kBadLayout;

  const std::uint8_t zero[4] = {0, 0, 0, 0};
  std::uint32_t crc = crc32_update(0, blob, 40);
  crc = crc32_update(crc, zero, 4);
  crc = crc32_update(crc, blob + 44, total - 44);
  if (crc != read_u32(blob + 40)) return Status::kBadChecksum;

  if (axes == 0 || axes > kMaxAxes) return Status::kTooManyAxes;
  if (channels == 0 || channels > kMaxChannels) return Status::kTooManyChannels;
  const std::size_t descriptors =
      kAugtabHeaderBytes + axes * kAugtabAxisBytes + channels * kAugtabChannelBytes;
  if (descriptors + meta_bytes != header_bytes || header_bytes % 8 != 0 || header_bytes > total)
    return Status::kBadLayout;

  std::size_t offset = header_bytes;
  std::size_t points = 1;
  for (std::size_t a = 0; a < axes; ++a) {
    const std::uint8_t* d = blob + kAugtabHeaderBytes + a * kAugtabAxisBytes;
    if (!has_nul(d, kNameBytes) || !has_nul(d + kNameBytes, kUnitBytes)) return Status::kBadLayout;
    const std::size_t n = read_u32(d + kNameBytes + kUnitBytes);
    if (n == 0 || n > (total - offset) / 8) return Status::kBadLayout;
    axis_size_[a] = n;
    axis_data_[a] = blob + offset;
    offset += n * 8;
    points *= n;
    if (points > total) return Status::kBadLayout;
  }
  for (std::size_t c = 0; c < channels; ++c) {
    const std::uint8_t* d =
        blob + kAugtabHeaderBytes + axes * kAugtabAxisBytes + c * kAugtabChannelBytes;
    if (!has_nul(d, kNameBytes) || !has_nul(d + kNameBytes, kUnitBytes)) return Status::kBadLayout;
  }
  if (value_count != static_cast<std::uint64_t>(points) * channels) return Status::kBadLayout;
  if (offset + value_count * 8 != total) return Status::kBadLayout;

  blob_ = blob;
  blob_size_ = total;
  axis_count_ = axes;
  channel_count_ = channels;
  point_count_ = points;
  values_ = blob + offset;
  metadata_ = reinterpret_cast<const char*>(blob + descriptors);
  metadata_size_ = meta_bytes;
  while (metadata_size_ > 0 && metadata_[metadata_size_ - 1] == '\0') --metadata_size_;

  std::size_t s = 1;
  for (std::size_t a = axes; a-- > 0;) {
    stride_[a] = s;
    s *= axis_size_[a];
  }
  Status status = Status::kOk;
  for (std::size_t a = 0; a < axes && status == Status::kOk; ++a) {
    for (std::size_t i = 0; i < axis_size_[a] && status == Status::kOk; ++i) {  // the first fault is named
      const double v = axis_value(a, i);
      if (!std::isfinite(v)) status = Status::kNonFinite;
      else if (i > 0 && !(v > axis_value(a, i - 1))) status = Status::kNotMonotonic;
    }
  }
  for (std::size_t i = 0; i < value_count && status == Status::kOk; ++i) {
    double v;
    std::memcpy(&v, values_ + i * 8, sizeof v);
    if (!std::isfinite(v)) status = Status::kNonFinite;
  }
  for (std::size_t a = 0; a < axes; ++a) {
    axis_low_[a] = axis_value(a, 0);
    axis_high_[a] = axis_value(a, axis_size_[a] - 1);
    const double span = axis_high_[a] - axis_low_[a];
    const double scale = axis_size_[a] > 1 ? span : (std::fabs(axis_low_[a]) > 1.0 ? std::fabs(axis_low_[a]) : 1.0);
    axis_tolerance_[a] = 1e-9 * scale;
  }
  if (status != Status::kOk) *this = TableView();
  return status;
}

const char* TableView::axis_name(std::size_t axis) const {
  return reinterpret_cast<const char*>(blob_ + kAugtabHeaderBytes + axis * kAugtabAxisBytes);
}

const char* TableView::axis_unit(std::size_t axis) const {
  return axis_name(axis) + kNameBytes;
}

const char* TableView::channel_name(std::size_t channel) const {
  return reinterpret_cast<const char*>(blob_ + kAugtabHeaderBytes +
                                       axis_count_ * kAugtabAxisBytes +
                                       channel * kAugtabChannelBytes);
}

const char* TableView::channel_unit(std::size_t channel) const {
  return channel_name(channel) + kNameBytes;
}

int TableView::find_axis(const char* name) const {
  for (std::size_t a = 0; a < axis_count_; ++a)
    if (std::strcmp(axis_name(a), name) == 0) return static_cast<int>(a);
  return -1;
}

int TableView::find_channel(const char* name) const {
  for (std::size_t c = 0; c < channel_count_; ++c)
    if (std::strcmp(channel_name(c), name) == 0) return static_cast<int>(c);
  return -1;
}

bool TableView::metadata_value(const char* key, const char** value, std::size_t* length) const {
  const std::size_t key_len = std::strlen(key);
  std::size_t pos = 0;
  while (pos < metadata_size_) {
    std::size_t end = pos;
    while (end < metadata_size_ && metadata_[end] != '\n') ++end;
    const char* line = metadata_ + pos;
    const std::size_t len = end - pos;
    if (len > key_len && std::memcmp(line, key, key_len) == 0 && line[key_len] == ':') {
      std::size_t b = key_len + 1, e = len;
      while (b < e && line[b] == ' ') ++b;
      while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\r')) --e;
      *value = line + b;
      *length = e - b;
      return true;
    }
    pos = end + 1;
  }
  return false;
}

}  // namespace auger
