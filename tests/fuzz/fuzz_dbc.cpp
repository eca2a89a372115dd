// libFuzzer target: the DBC parser (errors must be DbcError with a line number) and the decoder
// of every message it yields, on a frame made from the input's last bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "auger/logger/dbc.hpp"
#include "auger/logger/decoder.hpp"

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
        std::uint8_t buf[64] = {};
        const std::uint64_t raw = auger::logger::physical_to_raw(s, s.maximum);
        if (auger::logger::insert_raw(s, raw, buf, sizeof buf)) {
          std::uint64_t back = 0;
          if (!auger::logger::extract_raw(s, buf, sizeof buf, &back)) std::abort();
        }
      }
    }
  } catch (const auger::logger::DbcError& e) {
    if (std::strncmp(e.what(), "fuzz.dbc:", 9) != 0) std::abort();
  }
  return 0;
}
