#pragma once
/// Checkpoint files: a framed, checksummed binary payload, and the byte buffers that fill it.
///
/// File layout (little-endian on the machines that write it; the header records the order):
///   8 bytes  magic "AUGDEMCK"
///   u32      format version (kCheckpointVersion)
///   u32      byte-order mark 0x01020304 as written
///   u64      payload length, bytes
///   u32      CRC-32 (zlib) of the payload
///   payload
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

namespace auger::dem {

constexpr std::uint32_t kCheckpointVersion = 1;

/// Appends raw values to a byte string.
class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&v, sizeof(T));
  }
  /// The count (u64), then the elements.
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
  void append(const void* p, std::size_t n) {
    if (n != 0) buf_.append(static_cast<const char*>(p), n);
  }
};

/// Reads what a ByteWriter wrote; every read is bounds-checked and a short or inconsistent
/// buffer throws std::runtime_error (an InputError, errors.hpp) naming `name` (the file), the byte
/// offset and `what`.
class ByteReader {
 public:
  ByteReader(const std::string& bytes, std::string name) : buf_(bytes), name_(std::move(name)) {}
  template <class T>
  T get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  /// Reads a vector; its count must be `expect` when expect is not kAny.
  template <class T>
  void get_vector(std::vector<T>& out, const char* what, std::uint64_t expect = kAny) {
    const auto n = get<std::uint64_t>(what);
    if (expect != kAny && n != expect)
      fail(std::string(what) + ": " + std::to_string(n) + " entries where " + std::to_string(expect) + " belong");
    if (n > (buf_.size() - pos_) / sizeof(T)) fail(std::string(what) + ": count " + std::to_string(n) + " runs past the end");
    out.resize(static_cast<std::size_t>(n));
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not see
    std::memcpy(out.data(), buf_.data() + pos_, static_cast<std::size_t>(n) * sizeof(T));
    pos_ += static_cast<std::size_t>(n) * sizeof(T);
  }
  /// Reads the count of the records that follow, each at least `bytes_each` bytes: a count that
  /// the rest of the buffer cannot hold fails here, before anything is sized by it.
  std::uint64_t get_count(const char* what, std::size_t bytes_each) {
    const auto n = get<std::uint64_t>(what);
    if (n > (buf_.size() - pos_) / bytes_each)
      fail(std::string(what) + ": count " + std::to_string(n) + " needs more than the " + std::to_string(buf_.size() - pos_) +
           " bytes left");
    return n;
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint64_t>(what);
    need(n, what);
    std::string s = buf_.substr(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  bool at_end() const { return pos_ == buf_.size(); }
  const std::string& name() const { return name_; }
  /// Throws std::runtime_error "<name>: <what> (at payload byte <offset>)".
  [[noreturn]] void fail(const std::string& what) const;

  static constexpr std::uint64_t kAny = ~std::uint64_t{0};

 private:
  const std::string& buf_;
  std::string name_;
  std::size_t pos_ = 0;
  void need(std::uint64_t n, const char* what) const {
    if (n > buf_.size() - pos_) fail(std::string("truncated in ") + what);
  }
};

/// Writes `payload` framed as above to `path`, through a temporary file renamed into place (a
/// crash never leaves a half-written checkpoint under the name). Throws IoFailure (errors.hpp) on
/// I/O failure.
void write_checkpoint_file(const std::string& path, const std::string& payload);

/// Reads and checks a checkpoint file: magic, version, byte order, length and checksum.
/// Returns the payload. Throws std::runtime_error naming the file and the fault: IoFailure when it
/// cannot be opened, BadInput when it is not a checkpoint this build reads (errors.hpp).
std::string read_checkpoint_file(const std::string& path);

/// Opens a run's series file (a time-series CSV beside its checkpoints). A new run (`bytes`
/// 0) writes it anew and gets true: the caller writes the header. A restarted run cuts it back
/// to `bytes`, its length at the checkpoint, and appends (the rows written after the
/// checkpoint are written again) and gets false. Throws std::runtime_error naming the file:
/// IoFailure when it cannot be opened, BadInput when it is missing or shorter than `bytes` (not
/// this run's series; then nothing is changed).
bool open_series(std::ofstream& f, const std::string& path, std::uint64_t bytes);
/// The length of an open series file, flushed first: what its checkpoint records.
std::uint64_t series_bytes(std::ofstream& f, const std::string& path);

}  // namespace auger::dem
