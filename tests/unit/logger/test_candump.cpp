// candump -l parsing: every frame kind, bad lines with line numbers, file order with duplicates
// and backward time stamps flagged, round trips, the chunked file reader.
#include <doctest/doctest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "auger/logger/can/candump.hpp"
#include "logger_test_util.hpp"

using namespace auger::logger;

namespace {

CanFrame parse_ok(const std::string& line) {
  CanFrame f;
  std::string_view ch;
  const char* why = "";
  INFO(line);
  REQUIRE(parse_candump_line(line, &f, &ch, &why));
  CHECK(ch == "can0");
  return f;
}

}  // namespace

TEST_CASE("classic, extended, remote, FD and error frames") {
  CanFrame f = parse_ok("(1436509052.249713) can0 123#DEADBEEF");
  CHECK(f.ts_s == doctest::Approx(1436509052.249713).epsilon(1e-15));
  CHECK(f.id == 0x123);
  CHECK(f.len == 4);
  CHECK(f.flags == 0);
  CHECK(f.data[0] == 0xDE);
  CHECK(f.data[3] == 0xEF);

  f = parse_ok("(1.5) can0 1ABCDEF0#0102");
  CHECK(f.id == 0x1ABCDEF0);
  CHECK(f.extended());
  CHECK(f.len == 2);
  CHECK(f.ts_s == 1.5);

  f = parse_ok("(0.000001) can0 123#R");
  CHECK(f.remote());
  CHECK(f.len == 0);
  f = parse_ok("(0.000001) can0 123#R5");
  CHECK(f.remote());
  CHECK(f.len == 5);

  f = parse_ok("(10.000000) can0 321##3112233445566778899AABBCC");
  CHECK(f.fd());
  CHECK((f.flags & kFrameBrs) != 0);
  CHECK((f.flags & kFrameEsi) != 0);
  CHECK(f.len == 12);
  CHECK(f.data[11] == 0xCC);

  f = parse_ok("(10.000000) can0 321##0");
  CHECK(f.fd());
  CHECK(f.len == 0);

  // Error frame: the CAN_ERR_FLAG (0x20000000) in an 8-digit id is not a 29-bit data frame.
  f = parse_ok("(10.000000) can0 20000040#0000000000000000");
  CHECK(f.error());
  CHECK_FALSE(f.extended());
  CHECK(f.id == 0x40);

  // Separators, raw DLC suffix, direction token, CRLF.
  f = parse_ok("(10.000000) can0 123#11.22.33");
  CHECK(f.len == 3);
  CHECK(f.data[2] == 0x33);
  f = parse_ok("(10.000000) can0 123#1122334455667788_C");
  CHECK(f.len == 8);
  f = parse_ok("(10.000000) can0 123#11 R");
  CHECK(f.len == 1);
  f = parse_ok("(10.000000) can0 123#\r");
  CHECK(f.len == 0);
}

TEST_CASE("bad lines are counted with their line numbers and never stop the file") {
  const std::vector<std::string> bad = {
      "garbage",
      "(1436509052.249713 can0 123#00",   // no ')'
      "(1436509052) can0 123#00",         // no fraction
      "(1.0) can0",                       // no frame
      "(1.0) can0 12#00",                 // 2-digit id
      "(1.0) can0 800#00",                // 11-bit above 0x7FF
      "(1.0) can0 123#0",                 // odd hex digit
      "(1.0) can0 123#001122334455667788",  // 9 bytes classic
      "(1.0) can0 123##1001122334455667788",  // 9 bytes FD: not a valid FD length
      "(1.0) can0 123##",                 // FD without flags
      "(1.0) can0 80000000#00",           // flag bits in a 29-bit id
      "(1.0) can0 123#00 extra words",
      "(1.0) can0 123#00_9",              // raw DLC on a short frame
      "(1.0) can0 123$00",
      "(99999999999999999999.0) can0 123#00",
  };
  std::string text = "(1.000000) can0 100#01\n# a comment\n\n";
  for (const std::string& b : bad) text += b + "\n";
  text += "(2.000000) can0 100#02\n";
  CandumpParser p;
  std::vector<CanFrame> frames;
  p.parse_buffer(text, [&](const CanFrame& f) { frames.push_back(f); });
  REQUIRE(frames.size() == 2);
  CHECK(frames[0].data[0] == 1);
  CHECK(frames[1].data[0] == 2);
  CHECK(p.stats().bad_lines == bad.size());
  CHECK(p.stats().skipped == 2);
  REQUIRE(p.stats().issues.size() == bad.size());
  for (std::size_t i = 0; i < bad.size(); ++i) {
    CHECK(p.stats().issues[i].line == i + 4);  // after the frame, the comment and the blank line
    CHECK_FALSE(p.stats().issues[i].reason.empty());
  }
}

TEST_CASE("file order is kept: duplicates and backward time stamps are flagged, not dropped") {
  const std::string text =
      "(5.000000) can0 100#01\n"
      "(5.000000) can0 100#01\n"   // duplicate
      "(4.000000) can0 100#02\n"   // backward
      "(6.000000) can1 100#01\n";
  CandumpParser p;
  std::vector<CanFrame> frames;
  p.parse_buffer(text, [&](const CanFrame& f) { frames.push_back(f); });
  REQUIRE(frames.size() == 4);
  CHECK(frames[0].marks == 0);
  CHECK(frames[1].marks == kMarkDuplicate);
  CHECK(frames[2].marks == kMarkBackward);
  CHECK(frames[2].ts_s == 4.0);
  CHECK(frames[3].marks == 0);
  CHECK(p.stats().duplicates == 1);
  CHECK(p.stats().backward == 1);
  CHECK(p.channels().size() == 2);
  CHECK(frames[3].channel == 1);
  REQUIRE(p.stats().issues.size() == 2);
  CHECK(p.stats().issues[0].line == 2);
  CHECK(p.stats().issues[1].line == 3);
}

TEST_CASE("format and parse round-trip random frames") {
  const unsigned seed = 12345u;
  MESSAGE("seed " << seed);
  std::mt19937 rng(seed);
  CandumpParser p;
  for (int i = 0; i < 5000; ++i) {
    CanFrame f;
    f.ts_s = 1.7e9 + static_cast<double>(i) * 0.001234;
    const unsigned kind = rng() % 5;
    if (kind == 0) {
      f.flags = kFrameExtended;
      f.id = rng() & 0x1FFFFFFF;
      f.len = static_cast<std::uint8_t>(rng() % 9);
    } else if (kind == 1) {
      f.flags = kFrameFd | ((rng() & 1) ? kFrameBrs : 0);
      f.id = rng() & 0x7FF;
      f.len = fd_dlc_to_len(static_cast<std::uint8_t>(rng() % 16));
    } else if (kind == 2) {
      f.flags = kFrameRemote;
      f.id = rng() & 0x7FF;
      f.len = static_cast<std::uint8_t>(rng() % 9);
    } else if (kind == 3) {
      f.flags = kFrameError;
      f.id = rng() & 0x3FF;
      f.len = 8;
    } else {
      f.id = rng() & 0x7FF;
      f.len = static_cast<std::uint8_t>(rng() % 9);
    }
    if (!f.remote()) {
      for (int b = 0; b < f.len; ++b) f.data[b] = static_cast<std::uint8_t>(rng());
    }
    const std::string line = format_candump_line(f, "can0");
    CanFrame g;
    INFO(line);
    REQUIRE(p.parse_line(line, &g));
    CHECK(g.id == f.id);
    CHECK(g.flags == f.flags);
    CHECK(g.len == f.len);
    CHECK(g.ts_s == doctest::Approx(f.ts_s).epsilon(1e-15));
    if (!f.remote()) CHECK(std::equal(f.data, f.data + f.len, g.data));
  }
  CHECK(p.stats().bad_lines == 0);
}

TEST_CASE("the file reader handles chunk boundaries and a last line without newline") {
  auger::logger::test::ScratchDir dir("candump");
  const std::string path = dir.file("big.log");
  std::string text;
  const int n = 60000;  // about 2.4 MB: crosses the 1 MiB chunks
  for (int i = 0; i < n; ++i) {
    CanFrame f;
    f.ts_s = 100.0 + i * 0.001;
    f.id = static_cast<std::uint32_t>(i % 0x7FF);
    f.len = 8;
    f.data[0] = static_cast<std::uint8_t>(i);
    text += format_candump_line(f, "can0");
    if (i + 1 < n) text += '\n';
  }
  auger::logger::test::write_text(path, text);
  CandumpFile file(path);
  CanFrame f;
  int count = 0;
  while (file.next(&f)) {
    CHECK(f.data[0] == static_cast<std::uint8_t>(count));
    ++count;
  }
  CHECK(count == n);
  CHECK(file.parser().stats().bad_lines == 0);
  CHECK_THROWS_WITH_AS(CandumpFile(dir.file("missing.log")),
                       doctest::Contains("missing.log"), std::runtime_error);
}
