// libFuzzer target: the Vector BLF reader over an image in memory. Any input must give frames,
// counted issues or a BlfError, never crash or allocate beyond kMaxBlfObjectBytes per object.
// Each input is also tried with its log containers' zlib data made valid (the input's bytes
// after the file header compressed into one container), so that mutations reach the objects.
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "auger/logger/can/blf.hpp"

// Inputs that gave at least one frame: the seed test checks that the target does more than reject.
std::size_t auger_fuzz_accepted = 0;

namespace {

bool run(const std::uint8_t* data, std::size_t size) {
  std::size_t frames = 0;
  try {
    auger::logger::BlfReader reader("fuzz.blf", data, size);
    auger::logger::CanFrame f;
    while (reader.next(&f)) {
      ++frames;
      if (f.len > auger::logger::kMaxFramePayload || (!f.fd() && f.len > 8)) std::abort();
      if (f.id > (f.extended() ? 0x1FFFFFFFu : 0x7FFu)) std::abort();
    }
    if (reader.stats().frames != frames) std::abort();
  } catch (const auger::logger::BlfError&) {
  }
  return frames > 0;
}

void put32(std::vector<std::uint8_t>* b, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b->push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bool accepted = run(data, size);
  // The bytes after a 144-byte header as the uncompressed data of one zlib container.
  if (size > 144 && size < (1u << 20)) {
    std::vector<std::uint8_t> z(compressBound(static_cast<uLong>(size - 144)));
    uLongf n = static_cast<uLongf>(z.size());
    if (compress(z.data(), &n, data + 144, static_cast<uLong>(size - 144)) == Z_OK) {
      std::vector<std::uint8_t> img(data, data + 144);
      img.insert(img.end(), {'L', 'O', 'B', 'J', 16, 0, 1, 0});
      put32(&img, static_cast<std::uint32_t>(32 + n));
      put32(&img, 10);
      img.insert(img.end(), {2, 0, 0, 0, 0, 0, 0, 0});
      put32(&img, static_cast<std::uint32_t>(size - 144));
      put32(&img, 0);
      img.insert(img.end(), z.begin(), z.begin() + static_cast<std::ptrdiff_t>(n));
      accepted = run(img.data(), img.size()) || accepted;
    }
  }
  if (accepted) ++auger_fuzz_accepted;
  return 0;
}
