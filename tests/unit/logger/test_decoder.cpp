// Signal decoding against bit patterns worked out by hand (Intel and Motorola numbering),
// round trips of every signal placement, multiplexed pages, cut-off signals, JSON lines.
#include <doctest/doctest.h>

#include <cstring>
#include <nlohmann/json.hpp>
#include <random>

#include "auger/logger/can/decoder.hpp"

using namespace auger::logger;

namespace {

DbcSignal make(std::uint16_t start, std::uint16_t length, ByteOrder order, bool is_signed) {
  // Let the parser compute bytes_needed the same way as for a file.
  std::string text = "BO_ 1 M: 64 A\n SG_ S : " + std::to_string(start) + "|" + std::to_string(length) + "@" +
                     (order == ByteOrder::kIntel ? "1" : "0") + (is_signed ? "-" : "+") +
                     " (1,0) [0|0] \"\" A\n";
  return parse_dbc(text, "t.dbc").messages[0].signals[0];
}

}  // namespace

TEST_CASE("bits worked out by hand") {
  const std::uint8_t data[8] = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0xF0};
  std::uint64_t raw = 0;
  // Intel 16 bits from bit 0: byte 0 is the low byte.
  REQUIRE(extract_raw(make(0, 16, ByteOrder::kIntel, false), data, 8, &raw));
  CHECK(raw == 0x3412);
  // Motorola 16 bits from bit 7 (the MSB of byte 0): byte 0 is the high byte.
  REQUIRE(extract_raw(make(7, 16, ByteOrder::kMotorola, false), data, 8, &raw));
  CHECK(raw == 0x1234);
  // Intel 12 bits from bit 4: high nibble of byte 0, then byte 1.
  REQUIRE(extract_raw(make(4, 12, ByteOrder::kIntel, false), data, 8, &raw));
  CHECK(raw == (0x1u | (0x34u << 4)));
  // Motorola 12 bits from bit 3: low nibble of byte 0 (MSBs), then byte 1.
  REQUIRE(extract_raw(make(3, 12, ByteOrder::kMotorola, false), data, 8, &raw));
  CHECK(raw == 0x234);
  // Motorola 4 bits from bit 13: bits 13..10 of byte 1 (0x34 = 0011 0100 -> bits 5..2 = 1101).
  REQUIRE(extract_raw(make(13, 4, ByteOrder::kMotorola, false), data, 8, &raw));
  CHECK(raw == 0xD);
  // Intel 64 bits: the whole payload little-endian.
  REQUIRE(extract_raw(make(0, 64, ByteOrder::kIntel, false), data, 8, &raw));
  CHECK(raw == 0xF0DEBC9A78563412ull);
  // Signed: 0xF0 in 8 bits is -16.
  const DbcSignal s8 = make(56, 8, ByteOrder::kIntel, true);
  REQUIRE(extract_raw(s8, data, 8, &raw));
  CHECK(raw_to_physical(s8, raw) == -16.0);
}

TEST_CASE("factor, offset, floats and encoding") {
  DbcSignal s = make(0, 8, ByteOrder::kIntel, true);
  s.factor = 0.5;
  s.offset = 10.0;
  const std::uint8_t ff[1] = {0xFF};
  std::uint64_t raw = 0;
  REQUIRE(extract_raw(s, ff, 1, &raw));
  CHECK(raw_to_physical(s, raw) == 9.5);  // -1 * 0.5 + 10
  CHECK(physical_to_raw(s, 9.5) == 0xFF);
  CHECK(physical_to_raw(s, 1e9) == 0x7F);   // clamped to the signal's range
  CHECK(physical_to_raw(s, -1e9) == 0x80);

  DbcSignal f = make(0, 32, ByteOrder::kIntel, false);
  f.type = ValueType::kFloat32;
  std::uint8_t buf[4];
  const float v = 1.5f;
  std::memcpy(buf, &v, 4);  // little-endian host
  REQUIRE(extract_raw(f, buf, 4, &raw));
  CHECK(raw_to_physical(f, raw) == 1.5);
}

TEST_CASE("insert and extract round-trip every placement in 8 bytes") {
  const unsigned seed = 777u;
  MESSAGE("seed " << seed);
  std::mt19937_64 rng(seed);
  int checked = 0;
  for (int order = 0; order < 2; ++order) {
    for (std::uint16_t start = 0; start < 64; ++start) {
      for (std::uint16_t len = 1; len <= 64; ++len) {
        const ByteOrder o = order ? ByteOrder::kMotorola : ByteOrder::kIntel;
        if (o == ByteOrder::kIntel && start + len > 64) continue;
        DbcSignal s;
        try {
          s = make(start, len, o, false);
        } catch (const DbcError&) {
          continue;
        }
        if (s.bytes_needed > 8) continue;
        std::uint8_t data[8];
        for (auto& b : data) b = static_cast<std::uint8_t>(rng());
        std::uint8_t before[8];
        std::memcpy(before, data, 8);
        const std::uint64_t mask = len == 64 ? ~0ull : ((1ull << len) - 1);
        const std::uint64_t value = rng() & mask;
        REQUIRE(insert_raw(s, value, data, 8));
        std::uint64_t back = 0;
        REQUIRE(extract_raw(s, data, 8, &back));
        CHECK(back == value);
        // Exactly `len` bits may change.
        int changed_or_kept = 0;
        for (int i = 0; i < 8; ++i) changed_or_kept += __builtin_popcount(static_cast<unsigned>(data[i] ^ before[i]));
        CHECK(changed_or_kept <= len);
        ++checked;
      }
    }
  }
  CHECK(checked > 3000);
}

TEST_CASE("multiplexed pages and cut-off signals") {
  const DbcDatabase db = parse_dbc(
      "BO_ 769 Hopper: 8 A\n"
      " SG_ Page M : 0|8@1+ (1,0) [0|1] \"\" A\n"
      " SG_ Level m0 : 8|16@1+ (0.1,0) [0|100] \"%\" A\n"
      " SG_ Hours m1 : 8|32@1+ (0.01,0) [0|1e7] \"h\" A\n"
      " SG_ Tail : 56|8@1+ (1,0) [0|255] \"\" A\n"
      "VAL_ 769 Page 0 \"level\" 1 \"hours\" ;\n",
      "m.dbc");
  const DbcMessage& m = db.messages[0];
  CanFrame f;
  f.id = 769;
  f.len = 8;
  f.data[0] = 1;
  f.data[1] = 0x10;
  f.data[2] = 0x27;  // 10000 -> 100.00 h
  std::vector<DecodedSignal> out;
  DecodeCounts c = decode_frame(m, f, &out);
  REQUIRE(out.size() == 3);
  CHECK(out[1].signal->name == "Hours");
  CHECK(out[1].physical == doctest::Approx(100.0));
  CHECK(c.inactive_page == 1);

  f.data[0] = 0;
  c = decode_frame(m, f, &out);
  REQUIRE(out.size() == 3);
  CHECK(out[1].signal->name == "Level");
  CHECK(out[1].physical == doctest::Approx(1000.0));  // 10000 * 0.1: out of [0, 100] but decoded

  f.len = 3;  // Tail (byte 7) is cut off
  c = decode_frame(m, f, &out);
  CHECK(c.cut_off == 1);
  const auto j = nlohmann::json::parse(decoded_to_json(f, m, out));
  CHECK(j["ts"] == 0.0);
  CHECK(j["id"] == 769);
  CHECK(j["ext"] == false);
  CHECK(j["msg"] == "Hopper");
  CHECK(j["phys"].contains("Level"));
  CHECK_FALSE(j["phys"].contains("Hours"));
  CHECK_FALSE(j["phys"].contains("Tail"));
  CHECK(j["text"]["Page"] == "level");
  // Page 7 is nobody's: only the multiplexor and the plain signal.
  f.len = 8;
  f.data[0] = 7;
  decode_frame(m, f, &out);
  CHECK(out.size() == 2);
  // Remote and error frames carry no signals.
  f.flags = kFrameRemote;
  decode_frame(m, f, &out);
  CHECK(out.empty());
}
