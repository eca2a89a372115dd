// .augtab encoding and the in-place view: round trip, CRC against zlib, and every corruption
// the loader must name.
#include <zlib.h>

#include <cstring>
#include <limits>
#include <doctest/doctest.h>

#include "auger/estimator/limits.hpp"
#include "auger/estimator/table_view.hpp"
#include "table_fixtures.hpp"

using namespace auger;

namespace {

std::vector<std::uint8_t> sample_blob() {
  Table t = test::make_table({150, 200}, {60}, {100, 150, 200}, {20, 50, 80}, test::linear_model);
  return encode_augtab(t);
}

void write_u32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) { std::memcpy(&b[at], &v, 4); }

void refresh_crc(std::vector<std::uint8_t>& b) {
  write_u32(b, 40, 0);
  write_u32(b, 40, crc32_update(0, b.data(), b.size()));
}

}  // namespace

TEST_CASE("crc32_update matches zlib's crc32, also when fed in pieces") {
  const std::vector<std::uint8_t> blob = sample_blob();
  const auto zlib_crc = static_cast<std::uint32_t>(crc32(0L, blob.data(), static_cast<uInt>(blob.size())));
  CHECK(crc32_update(0, blob.data(), blob.size()) == zlib_crc);
  const std::uint32_t part = crc32_update(0, blob.data(), 100);
  CHECK(crc32_update(part, blob.data() + 100, blob.size() - 100) == zlib_crc);
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK(crc32_update(0, check, sizeof check) == 0xCBF43926u);  // the standard check value
}

TEST_CASE("a view over an encoded table gives back every axis, channel, value and metadata") {
  Table t = test::make_table({150, 200}, {60}, {100, 150, 200}, {20, 50, 80}, test::linear_model);
  t.set_meta("material", "cement");
  const auto blob = encode_augtab(t);
  TableView v;
  REQUIRE(v.open(blob.data(), blob.size()) == Status::kOk);
  CHECK(v.axis_count() == 4);
  CHECK(v.channel_count() == 2);
  CHECK(v.point_count() == 18);
  CHECK(std::string(v.axis_name(3)) == "n_rpm");
  CHECK(std::string(v.axis_unit(3)) == "rpm");
  CHECK(std::string(v.channel_name(1)) == "P_kW");
  CHECK(v.find_axis("s_mm") == 2);
  CHECK(v.find_channel("nope") == -1);
  CHECK(v.axis_value(2, 2) == 200.0);
  for (std::size_t p = 0; p < t.point_count(); ++p)
    for (std::size_t c = 0; c < 2; ++c) CHECK(v.value(p, c) == t.at(p, c));
  const char* value = nullptr;
  std::size_t len = 0;
  REQUIRE(v.metadata_value("material", &value, &len));
  CHECK(std::string(value, len) == "cement");
  CHECK_FALSE(v.metadata_value("materia", &value, &len));
  const Table back = table_from_view(v);
  CHECK(back.values == t.values);
  CHECK(back.meta("L_m") == "4");
}

TEST_CASE("the view reads in place: it points into the caller's bytes") {
  const auto blob = sample_blob();
  TableView v;
  REQUIRE(v.open(blob.data(), blob.size()) == Status::kOk);
  CHECK(v.blob() == blob.data());
  CHECK(reinterpret_cast<const std::uint8_t*>(v.axis_name(0)) >= blob.data());
  CHECK(reinterpret_cast<const std::uint8_t*>(v.axis_name(0)) < blob.data() + blob.size());
}

TEST_CASE("corrupt, truncated and foreign blobs are refused with the right status") {
  const auto good = sample_blob();
  TableView v;
  SUBCASE("a flipped bit in the values fails the CRC") {
    auto b = good;
    b[b.size() - 3] ^= 0x10;
    CHECK(v.open(b.data(), b.size()) == Status::kBadChecksum);
  }
  SUBCASE("truncated") {
    CHECK(v.open(good.data(), good.size() - 8) == Status::kTruncated);
    CHECK(v.open(good.data(), 10) == Status::kTruncated);
  }
  SUBCASE("wrong magic") {
    auto b = good;
    b[0] = 'X';
    CHECK(v.open(b.data(), b.size()) == Status::kBadMagic);
  }
  SUBCASE("wrong version") {
    auto b = good;
    write_u32(b, 8, 2);
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kBadVersion);
  }
  SUBCASE("inconsistent sizes even with a valid CRC") {
    auto b = good;
    write_u32(b, 16, 3);  // one axis fewer than described
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kBadLayout);
  }
  SUBCASE("NaN in the values even with a valid CRC") {
    auto b = good;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(&b[b.size() - 8], &nan, 8);
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kNonFinite);
  }
  CHECK_FALSE(v.is_open());
}

TEST_CASE("axes out of order, and axis or channel counts beyond the limits, are refused by name") {
  const auto good = sample_blob();
  TableView v;
  std::uint32_t header32 = 0;  // offset of the first axis point: the header's field at 12
  std::memcpy(&header32, &good[12], 4);
  const std::size_t header = header32;
  SUBCASE("an axis not strictly increasing") {
    auto b = good;
    // D's points 150, 200 swapped: the first axis's points start the data.
    double d0, d1;
    std::memcpy(&d0, &b[header], 8);
    std::memcpy(&d1, &b[header + 8], 8);
    CHECK(d0 == 150.0);
    CHECK(d1 == 200.0);
    std::memcpy(&b[header], &d1, 8);
    std::memcpy(&b[header + 8], &d0, 8);
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kNotMonotonic);
    // A repeated point is not strictly increasing either.
    std::memcpy(&b[header], &d1, 8);
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kNotMonotonic);
  }
  SUBCASE("more axes than kMaxAxes, or none") {
    auto b = good;
    write_u32(b, 16, static_cast<std::uint32_t>(kMaxAxes + 1));
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kTooManyAxes);
    write_u32(b, 16, 0);
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kTooManyAxes);
  }
  SUBCASE("more channels than kMaxChannels, or none") {
    auto b = good;
    write_u32(b, 20, static_cast<std::uint32_t>(kMaxChannels + 1));
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kTooManyChannels);
    write_u32(b, 20, 0);
    refresh_crc(b);
    CHECK(v.open(b.data(), b.size()) == Status::kTooManyChannels);
  }
  CHECK_FALSE(v.is_open());
}

// A NaN axis point is kNonFinite wherever it stands: for the first point of an axis the check of
// the next one (v > NaN is false) once overwrote it with kNotMonotonic.
TEST_CASE("a NaN axis point is named non-finite, also the first one") {
  const auto good = sample_blob();
  std::uint32_t header = 0;
  std::memcpy(&header, &good[12], 4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TableView v;
  auto b = good;
  std::memcpy(&b[header + 8], &nan, 8);  // D's last point (of 2)
  refresh_crc(b);
  CHECK(v.open(b.data(), b.size()) == Status::kNonFinite);
  b = good;
  std::memcpy(&b[header], &nan, 8);  // D's first point
  refresh_crc(b);
  CHECK(v.open(b.data(), b.size()) == Status::kNonFinite);
}

TEST_CASE("the .augtab file round trip through save_table and load_table keeps values exactly") {
  Table t = test::make_table({150}, {60}, {100}, {20, 30}, [](double, double, double, double n, double* Q, double* P) {
    *Q = 0.1 + n / 3.0;  // not representable in short decimal text
    *P = 1e-7 * n;
  });
  const std::string path = std::string(AUGER_BINARY_DIR) + "/roundtrip_test.augtab";
  save_table(t, path);
  const Table back = load_table(path);
  CHECK(back.values == t.values);
  std::remove(path.c_str());
}
