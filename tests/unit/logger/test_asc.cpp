// Vector ASC parsing: every frame kind of the fixture, the header lines (base, relative times,
// dates), events that are skipped, bad lines counted with their line numbers, a cut last line.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "auger/logger/can/asc.hpp"
#include "log_test_writers.hpp"
#include "logger_test_util.hpp"

using namespace auger::logger;

namespace {

std::vector<CanFrame> parse(const std::string& text, AscParser* parser) {
  std::vector<CanFrame> frames;
  parser->parse_buffer(text, [&](const CanFrame& f) { frames.push_back(f); });
  return frames;
}

}  // namespace

TEST_CASE("the fixture's frames: classic, 29-bit, remote, error, empty, short, CAN FD") {
  auger::logger::test::use_utc();
  AscFile file(std::string(AUGER_SOURCE_DIR) + "/tests/unit/logger/data/frames.asc");
  std::vector<CanFrame> f;
  CanFrame frame;
  while (file.next(&frame)) f.push_back(frame);
  REQUIRE(f.size() == 7);
  CHECK(file.stats().bad_lines == 0);
  CHECK(f[0].ts_s == 1765000000.001234);
  CHECK(f[0].id == 0x123);
  CHECK(f[0].len == 8);
  CHECK(f[0].data[7] == 8);
  CHECK(f[1].extended());
  CHECK(f[1].id == 0x1ABCDEF0);
  CHECK(f[1].len == 3);
  CHECK(f[2].remote());
  CHECK(f[2].len == 4);
  CHECK(f[3].error());
  CHECK(f[3].id == 0);
  CHECK(f[4].len == 0);
  CHECK(f[5].id == 0xAB);
  CHECK(f[5].data[1] == 0xAD);
  CHECK(f[6].fd());
  CHECK((f[6].flags & kFrameBrs) != 0);
  CHECK(f[6].len == 12);
  CHECK(f[6].data[11] == 0x0C);
}

TEST_CASE("bad lines are counted with their line numbers; events and headers are skipped") {
  auger::logger::test::use_utc();
  AscParser p;
  const auto f = parse("date Sat Dec 6 05:46:40.000 am 2025\n"          // 1
                       "base hex  timestamps absolute\n"                // 2
                       "no internal events logged\n"                    // 3
                       "   0.100000 1  12G             Rx   d 1 00\n"  // 4 bad id
                       "   0.200000 1  123             Rx   d 4 01 02\n"  // 5 fewer bytes
                       "   0.300000 1  123             Rx   d 2 01 XY\n"  // 6 bad byte
                       "   0.400000 1  Statistic: D 6 R 0 XD 0 XR 0\n"     // 7 skipped
                       "   0.500000 1  123             TxRq d 1 05\n"     // 8 a request: skipped
                       "   0.600000 CAN 1 Status:chip status error active\n"  // 9 skipped
                       "this is not an ASC line\n"                          // 10 bad
                       "   0.700000 1  800             Rx   d 1 05\n"     // 11 11-bit id above 7FF
                       "   0.800000 1  123             Rx   q 1 05\n"     // 12 bad type
                       "   0.900000 1  124             Rx   d 1 05\n"     // 13 good
                       "   0.950000 1  124             Rx   d 1 05",      // 14 cut last line, good
                       &p);
  REQUIRE(f.size() == 2);
  CHECK(f[0].id == 0x124);
  CHECK(f[0].ts_s == doctest::Approx(1765000000.9));
  CHECK(p.stats().bad_lines == 6);
  CHECK(p.lines() == 14);
  CHECK(p.stats().frames + p.stats().bad_lines + p.skipped() == p.lines());
  std::vector<std::size_t> lines;
  for (const LineIssue& i : p.stats().issues) lines.push_back(i.line);
  CHECK(lines == std::vector<std::size_t>{4, 5, 6, 10, 11, 12});
  CHECK(p.stats().issues[1].reason.find("fewer data bytes") != std::string::npos);
  // A line cut inside its data bytes (a log that was not closed) is a bad line too.
  AscParser q;
  CHECK(parse("   0.100000 1  123             Rx   d 8 01 02 03", &q).empty());
  CHECK(q.stats().bad_lines == 1);
  // A date that is not one.
  AscParser r;
  CHECK(parse("date Sat Foo 6 05:46:40.000 am 2025\n", &r).empty());
  CHECK(r.stats().bad_lines == 1);
}

TEST_CASE("decimal base, relative time stamps, a 12-hour clock and a Triggerblock start") {
  auger::logger::test::use_utc();
  AscParser p;
  const auto f = parse("date Sat Dec 6 05:46:40 pm 2025\n"
                       "base dec  timestamps relative\n"
                       "   1.000000 1  291             Rx   d 2 1 255\n"
                       "   0.500000 1  Start of measurement\n"
                       "   0.250000 1  291x            Rx   d 0\n",
                       &p);
  REQUIRE(f.size() == 2);
  CHECK(p.stats().bad_lines == 0);
  const double start = 1765000000.0 + 12 * 3600;
  CHECK(f[0].ts_s == start + 1.0);
  CHECK(f[0].id == 291);
  CHECK(f[0].data[1] == 255);
  CHECK(f[1].ts_s == start + 1.75);  // each time counts from the event before, skipped ones too
  CHECK(f[1].extended());
  AscParser q;
  const auto g = parse("date Sat Dec 6 05:46:40.000 am 2025\n"
                       "Begin Triggerblock Sat Dec 6 05:47:40.500 am 2025\n"
                       "   0.500000 1  7FF             Rx   r\n",
                       &q);
  REQUIRE(g.size() == 1);
  CHECK(g[0].ts_s == 1765000061.0);
  CHECK(g[0].remote());
  CHECK(g[0].len == 0);
}

TEST_CASE("duplicates and backward time stamps are flagged as in candump logs") {
  AscParser p;
  const auto f = parse("   0.200000 1  100 Rx d 1 01\n"
                       "   0.200000 1  100 Rx d 1 01\n"
                       "   0.100000 1  100 Rx d 1 01\n",
                       &p);
  REQUIRE(f.size() == 3);
  CHECK(f[1].marks == kMarkDuplicate);
  CHECK(f[2].marks == kMarkBackward);
  CHECK(p.stats().duplicates == 1);
  CHECK(p.stats().backward == 1);
  CHECK(f[0].ts_s == doctest::Approx(0.2));  // no date: times since the start
}

TEST_CASE("the file reader names a missing file") {
  auger::logger::test::ScratchDir dir("asc");
  CHECK_THROWS_WITH_AS(AscFile(dir.file("missing.asc")), doctest::Contains("missing.asc"), std::runtime_error);
  CHECK(sniff_asc("date Sat Dec 6 05:46:40.000 am 2025\n", "x.log"));
  CHECK(sniff_asc("\xEF\xBB\xBF" "base hex timestamps absolute\n", "x"));
  CHECK(sniff_asc("", "x.ASC"));
  CHECK_FALSE(sniff_asc("(1.0) can0 123#00\n", "x.log"));
}
