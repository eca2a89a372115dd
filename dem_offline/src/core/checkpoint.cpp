// Checkpoint files on disk (checkpoint.hpp): the framed payload written with its CRC-32 and read
// back with every header field checked, and a run's series CSV cut back to its checkpointed length.
#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <zlib.h>

namespace auger::dem {

namespace {

constexpr char kMagic[8] = {'A', 'U', 'G', 'D', 'E', 'M', 'C', 'K'};
constexpr std::uint32_t kByteOrder = 0x01020304u;
constexpr std::size_t kHeader = 8 + 4 + 4 + 8 + 4;

std::uint32_t crc_of(const std::string& s) {
  uLong c = crc32(0L, Z_NULL, 0);
  std::size_t done = 0;
  while (done < s.size()) {  // crc32 takes a uInt length
    const std::size_t chunk = std::min<std::size_t>(s.size() - done, 1u << 30);
    c = crc32(c, reinterpret_cast<const Bytef*>(s.data() + done), static_cast<uInt>(chunk));
    done += chunk;
  }
  return static_cast<std::uint32_t>(c);
}

template <class T>
T read_at(const std::string& s, std::size_t off) {
  T v;
  std::memcpy(&v, s.data() + off, sizeof(T));
  return v;
}

}  // namespace

void ByteReader::fail(const std::string& what) const {
  throw BadInput<std::runtime_error>(name_ + ": " + what + " (at payload byte " + std::to_string(pos_) + ")");
}

void write_checkpoint_file(const std::string& path, const std::string& payload) {
  std::string head(kMagic, sizeof(kMagic));
  auto put = [&](const auto& v) { head.append(reinterpret_cast<const char*>(&v), sizeof(v)); };
  put(kCheckpointVersion);
  put(kByteOrder);
  put(static_cast<std::uint64_t>(payload.size()));
  put(crc_of(payload));
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoFailure(tmp + ": cannot open for writing");
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    out.flush();
    if (!out) throw IoFailure(tmp + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoFailure(path + ": cannot rename " + tmp + " into place");
  }
}

std::string read_checkpoint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoFailure(path + ": cannot open checkpoint");
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (all.size() < sizeof(kMagic) || all.compare(0, sizeof(kMagic), kMagic, sizeof(kMagic)) != 0)
    throw BadInput<std::runtime_error>(path + ": not an auger-dem checkpoint (bad magic)");
  if (all.size() < kHeader)
    throw BadInput<std::runtime_error>(path + ": truncated checkpoint header (" + std::to_string(all.size()) + " bytes)");
  const auto version = read_at<std::uint32_t>(all, 8);
  if (version != kCheckpointVersion)
    throw BadInput<std::runtime_error>(path + ": checkpoint format version " + std::to_string(version) + ", this build reads " +
                                       std::to_string(kCheckpointVersion));
  if (read_at<std::uint32_t>(all, 12) != kByteOrder)
    throw BadInput<std::runtime_error>(path + ": checkpoint written on a machine of another byte order");
  const auto len = read_at<std::uint64_t>(all, 16);
  const auto crc = read_at<std::uint32_t>(all, 24);
  if (all.size() - kHeader < len)
    throw BadInput<std::runtime_error>(path + ": truncated checkpoint: " + std::to_string(all.size() - kHeader) + " of " +
                                       std::to_string(len) + " payload bytes");
  if (all.size() - kHeader > len)
    throw BadInput<std::runtime_error>(path + ": " + std::to_string(all.size() - kHeader - len) +
                                       " bytes of trailing data after the checkpoint payload");
  std::string payload = all.substr(kHeader);
  if (crc_of(payload) != crc)
    throw BadInput<std::runtime_error>(path + ": checkpoint checksum mismatch (corrupt file)");
  return payload;
}

bool open_series(std::ofstream& f, const std::string& path, std::uint64_t bytes) {
  if (bytes > 0) {
    std::error_code ec;
    const auto have = std::filesystem::file_size(path, ec);
    if (ec || have < bytes)
      throw BadInput<std::runtime_error>(path + ": " + (ec ? std::string("missing") : std::to_string(have) + " bytes") +
                                         ", but it held " + std::to_string(bytes) +
                                         " bytes at the checkpoint: not this run's series (nothing was changed)");
    std::filesystem::resize_file(path, bytes);
    f.open(path, std::ios::out | std::ios::app);
  } else {
    f.open(path, std::ios::out | std::ios::trunc);
  }
  if (!f) throw IoFailure(path + ": cannot open for writing");
  return bytes == 0;
}

std::uint64_t series_bytes(std::ofstream& f, const std::string& path) {
  f.flush();
  if (!f) throw IoFailure(path + ": write failed (disk full?)");
  return std::filesystem::file_size(path);
}

}  // namespace auger::dem
