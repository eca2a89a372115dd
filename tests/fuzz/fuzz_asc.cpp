// libFuzzer target: the Vector ASC line parser over a whole buffer. Any input must parse or be
// counted as bad or skipped, never crash; every line is counted once and a frame is well formed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "auger/logger/can/asc.hpp"

// Inputs that gave at least one frame: the seed test checks that the target does more than
// reject (tests/fuzz/fuzz_seed_test.cpp).
std::size_t auger_fuzz_accepted = 0;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auger::logger::AscParser parser;
  std::size_t frames = 0;
  parser.parse_buffer(text, [&](const auger::logger::CanFrame& f) {
    ++frames;
    if (f.len > auger::logger::kMaxFramePayload) std::abort();
    if (!f.fd() && f.len > 8) std::abort();
    if (f.fd() && !auger::logger::is_valid_fd_len(f.len)) std::abort();
    if (f.id > (f.extended() ? 0x1FFFFFFFu : 0x7FFu)) std::abort();
    if (!(f.ts_s >= 0.0)) std::abort();
  });
  const auto& st = parser.stats();
  if (st.frames != frames || st.frames + st.bad_lines + parser.skipped() != parser.lines()) std::abort();
  if (frames > 0) ++auger_fuzz_accepted;
  return 0;
}
