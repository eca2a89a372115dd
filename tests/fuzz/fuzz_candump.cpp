// libFuzzer target: the candump -l line parser and the stateful parser over a whole buffer.
// Any input must parse or be counted as bad, never crash, and a parsed frame must format and
// parse back to the same frame.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "auger/logger/can/candump.hpp"

// Inputs that gave at least one frame: the seed test checks that the target does more than
// reject (tests/fuzz/fuzz_seed_test.cpp).
std::size_t auger_fuzz_accepted = 0;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auger::logger::CandumpParser parser;
  std::size_t frames = 0;
  parser.parse_buffer(text, [&](const auger::logger::CanFrame& f) {
    ++frames;
    if (f.len > auger::logger::kMaxFramePayload) std::abort();
    const std::string line = auger::logger::format_candump_line(f, "can0");
    auger::logger::CanFrame g;
    std::string_view channel;
    const char* why = "";
    if (!auger::logger::parse_candump_line(line, &g, &channel, &why)) std::abort();
    if (g.id != f.id || g.flags != f.flags || g.len != f.len) std::abort();
  });
  const auto& st = parser.stats();
  if (st.frames != frames || st.frames + st.bad_lines + st.skipped != st.lines) std::abort();
  if (frames > 0) ++auger_fuzz_accepted;
  return 0;
}
