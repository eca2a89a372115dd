// Vector BLF reading: the fixture (zlib and raw containers, an object across two containers,
// header versions 1 and 2, ns and 10 us stamps), damage refused with its byte offset, a huge
// size refused before allocating, a truncated file read up to where it ends and reported.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "auger/logger/can/blf.hpp"
#include "log_test_writers.hpp"
#include "logger_test_util.hpp"

using namespace auger::logger;
using namespace auger::logger::test;

namespace {

Bytes fixture() {
  std::FILE* f = std::fopen((std::string(AUGER_SOURCE_DIR) + "/tests/unit/logger/data/frames.blf").c_str(), "rb");
  REQUIRE(f != nullptr);
  Bytes b(4096);
  b.resize(std::fread(b.data(), 1, b.size(), f));
  std::fclose(f);
  return b;
}

std::vector<CanFrame> read_all(const Bytes& b, SourceStats* st = nullptr) {
  BlfReader r("test.blf", b.data(), b.size());
  std::vector<CanFrame> frames;
  CanFrame f;
  while (r.next(&f)) frames.push_back(f);
  if (st != nullptr) *st = r.stats();
  return frames;
}

Bytes cat(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("the fixture's frames: classic, 29-bit, remote, error, empty, short, CAN FD") {
  use_utc();
  SourceStats st;
  const auto f = read_all(fixture(), &st);
  REQUIRE(f.size() == 7);
  CHECK(st.bad_lines == 0);
  CHECK(st.byte_offsets);
  CHECK(f[0].ts_s == 1765000000.001234);
  CHECK(f[0].len == 8);
  CHECK(f[1].extended());
  CHECK(f[1].id == 0x1ABCDEF0);
  CHECK(f[1].len == 3);
  CHECK(f[2].remote());
  CHECK(f[2].len == 4);
  CHECK(f[2].ts_s == 1765000000.003);  // 300 x 10 us
  CHECK(f[3].error());
  CHECK(f[4].id == 0x7FF);  // header version 2
  CHECK(f[4].len == 0);
  CHECK(f[6].fd());
  CHECK(f[6].len == 12);
}

TEST_CASE("damage is refused with its byte offset; a huge size before anything is allocated") {
  use_utc();
  CanFrame one;
  one.id = 0x10;
  one.len = 1;
  const Bytes head = blf_header(1765000000);
  const Bytes good = cat(head, blf_container(blf_frame(one, 0)));
  CHECK(read_all(good).size() == 1);

  Bytes bad_sig = good;
  bad_sig[144] = 'X';
  CHECK_THROWS_WITH_AS(read_all(bad_sig), doctest::Contains("test.blf: byte 144: no object signature"), BlfError);

  Bytes huge = good;  // an object claiming 4 GiB
  huge[152] = huge[153] = huge[154] = huge[155] = 0xFF;
  CHECK_THROWS_WITH_AS(read_all(huge), doctest::Contains("byte 144: object claims 4294967295 bytes"), BlfError);

  Bytes inflates_huge = good;  // a container claiming 1 GiB uncompressed
  inflates_huge[144 + 16 + 8 + 3] = 0x40;
  CHECK_THROWS_WITH_AS(read_all(inflates_huge), doctest::Contains("uncompressed bytes, more than"), BlfError);

  Bytes inner_huge = blf_frame(one, 0);  // an object inside a container claiming 256 MiB
  inner_huge[11] = 0x10;
  CHECK_THROWS_WITH_AS(read_all(cat(head, blf_container(inner_huge))),
                       doctest::Contains("(uncompressed byte 0 of the log data)"), BlfError);

  Bytes damaged = blf_container(blf_frame(one, 0));
  damaged[40] ^= 0xFF;  // inside the zlib stream
  CHECK_THROWS_AS(read_all(cat(head, damaged)), BlfError);

  CHECK_THROWS_WITH_AS(read_all(Bytes{'L', 'O', 'G', 'X'}), doctest::Contains("not a BLF log"), BlfError);
  Bytes short_header = head;
  short_header.resize(100);
  CHECK_THROWS_WITH_AS(read_all(short_header), doctest::Contains("ends inside its header"), BlfError);
  CHECK_THROWS_WITH_AS(BlfReader("no/such.blf"), doctest::Contains("no/such.blf"), std::runtime_error);
}

TEST_CASE("objects that cannot be read and unknown compressions are counted with their offset") {
  CanFrame one;
  one.id = 0x10;
  one.len = 1;
  Bytes frame = blf_frame(one, 0);
  frame[32 + 3] = 20;  // DLC 20
  Bytes odd = blf_container(blf_frame(one, 0), 0);
  odd[16] = 7;  // compression method 7
  SourceStats st;
  const auto f = read_all(cat(cat(cat(blf_header(0), blf_container(frame)), odd), blf_container(blf_frame(one, 5))), &st);
  REQUIRE(f.size() == 1);
  CHECK(f[0].ts_s == doctest::Approx(5e-9));  // no start time: times count from 0
  CHECK(st.bad_lines == 2);
  REQUIRE(st.issues.size() == 2);
  CHECK(st.issues[0].line == 144);
  CHECK(st.issues[0].reason.find("DLC 20") != std::string::npos);
  CHECK(st.issues[1].reason.find("compression method 7") != std::string::npos);
  CHECK(issue_place(st, st.issues[0]) == "byte 144");
}

TEST_CASE("a truncated file gives the frames before the cut and says where it ends") {
  use_utc();
  std::vector<CanFrame> frames(300);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].ts_s = 1765000000.0 + 0.001 * static_cast<double>(i);
    frames[i].id = static_cast<std::uint32_t>(i);
    frames[i].len = 8;
  }
  const Bytes whole = blf_of(frames, 4096);  // several containers, objects across their ends
  const auto all = read_all(whole);
  REQUIRE(all.size() == frames.size());
  for (std::size_t cut = 150; cut < whole.size(); cut += 97) {
    Bytes part(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut));
    SourceStats st;
    const auto got = read_all(part, &st);
    INFO("cut at " << cut);
    CHECK(got.size() < all.size());
    for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i].id == all[i].id);
    REQUIRE(st.issues.size() == 1);
    CHECK(st.issues[0].reason.find("truncated") != std::string::npos);
  }
}
