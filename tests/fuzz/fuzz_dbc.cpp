// libFuzzer target: the DBC parser (errors must be DbcError with a line number) and the decoder
// of every message it yields, on a frame made from the input's last bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "auger/logger/can/dbc.hpp"
#include "auger/logger/can/decoder.hpp"

// Inputs parsed without an error, and signals round-tripped: the seed test checks that the
// target does more than reject (tests/fuzz/fuzz_seed_test.cpp).
std::size_t auger_fuzz_accepted = 0;
std::size_t auger_fuzz_signals_round_tripped = 0;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auger::logger::DbcDatabase db = auger::logger::parse_dbc(text, "fuzz.dbc");
    auger::logger::CanFrame f;
    f.len = static_cast<std::uint8_t>(size % 65);
    for (std::size_t i = 0; i < f.len && i < size; ++i) f.data[i] = data[size - 1 - i];
    std::vector<auger::logger::DecodedSignal> out;
    for (const auto& m : db.messages) {
      f.id = m.id;
      auger::logger::decode_frame(m, f, &out);
      (void)auger::logger::decoded_to_json(f, m, out);
      for (const auto& s : m.signals) {
        // What is inserted is what is extracted: the signal's bits (sign-extended when signed) of
        // its maximum, its minimum, zero and a pattern from the input, in a payload of other bits.
        const std::uint64_t mask = s.length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << s.length) - 1;
        std::uint64_t pattern = 0;
        for (std::size_t i = 0; i < 8 && i < size; ++i) pattern = (pattern << 8) | data[i];
        const std::uint64_t raws[] = {auger::logger::physical_to_raw(s, s.maximum),
                                      auger::logger::physical_to_raw(s, s.minimum), 0, pattern};
        for (const std::uint64_t raw : raws) {
          std::uint8_t buf[64];
          std::memset(buf, size % 2 ? 0xA5 : 0x00, sizeof buf);
          if (!auger::logger::insert_raw(s, raw, buf, sizeof buf)) continue;
          std::uint64_t back = 0;
          if (!auger::logger::extract_raw(s, buf, sizeof buf, &back)) std::abort();
          std::uint64_t want = raw & mask;
          // Signed integers come back sign-extended; a float's bits (SIG_VALTYPE_) as they are.
          if (s.is_signed && s.type == auger::logger::ValueType::kInteger && s.length < 64 &&
              (want >> (s.length - 1)) & 1u)
            want |= ~mask;
          if (back != want) std::abort();
        }
        ++auger_fuzz_signals_round_tripped;
      }
    }
    ++auger_fuzz_accepted;
  } catch (const auger::logger::DbcError& e) {
    if (std::strncmp(e.what(), "fuzz.dbc:", 9) != 0) std::abort();
  }
  return 0;
}
