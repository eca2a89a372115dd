// The estimator: SI queries against tables in other units, channels found by name, effects
// from the metadata applied.
#include <cstring>
#include <functional>
#include <vector>
#include <doctest/doctest.h>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/table_view.hpp"
#include "auger/units.hpp"
#include "table_fixtures.hpp"

using namespace auger;

namespace {

struct Model {
  std::vector<std::uint8_t> blob;
  TableView view;
  Estimator est;
  Status status;
  explicit Model(const Table& t) : blob(encode_augtab(t)) {
    REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
    status = est.open(&view);
  }
};

Query paper_query(double n_rpm) {
  Query q;
  q.outer_diameter_m = 0.160;
  q.shaft_diameter_m = 0.070;
  q.pitch_m = 0.075;
  q.speed_rad_s = rpm_to_rad_s(n_rpm);
  return q;
}

Table speed_table() {
  return test::make_table({160}, {70}, {75}, {20, 70}, [](double, double, double, double n, double* Q, double* P) {
    *Q = 0.1 * n;
    *P = 0.005 * n;
  });
}

}  // namespace

TEST_CASE("SI in, SI out, against a table in mm, rpm, t/h and kW") {
  Model m(speed_table());
  REQUIRE(m.status == Status::kOk);
  Prediction p;
  REQUIRE(m.est.predict(paper_query(50), OutOfRange::kRefuse, &p) == Status::kOk);
  CHECK(p.flow_kg_s == doctest::Approx(tph_to_kg_s(5.0)));
  CHECK(p.power_W == doctest::Approx(250.0));
  CHECK(p.channels[0] == doctest::Approx(5.0));
  CHECK(m.est.min_speed_rad_s() == doctest::Approx(rpm_to_rad_s(20)));
  CHECK(m.est.predict(paper_query(75), OutOfRange::kRefuse, &p) == Status::kOutOfRange);
}

TEST_CASE("a table in SI units (D_m, n_rad_s, Q_kg_s, P_W) predicts the same") {
  Table t;
  t.axes = {{"D_m", "m", {0.16}}, {"d_m", "m", {0.07}}, {"s_m", "m", {0.075}},
            {"n_rad_s", "rad_s", {rpm_to_rad_s(20), rpm_to_rad_s(70)}}};
  t.channels = {{"Q_kg_s", "kg_s"}, {"P_W", "W"}, {"Q_tph", "tph"}, {"P_kW", "kW"}};
  t.values = {tph_to_kg_s(2), 100, 0, 0, tph_to_kg_s(7), 350, 0, 0};
  // encode_augtab insists on the interchange columns; the view and estimator do not, so the
  // SI table is written under those names and renamed in the blob.
  static const char* const kRequired[4] = {"D_mm", "d_mm", "s_mm", "n_rpm"};
  TableView v;
  std::vector<std::uint8_t> blob;
  {
    Table u = t;
    for (std::size_t a = 0; a < 4; ++a) u.axes[a].name = std::string(kRequired[a]);
    u.channels = {{"Q_tph", "tph"}, {"P_kW", "kW"}, {"Q_x", "tph"}, {"P_x", "kW"}};
    blob = encode_augtab(u);
    // Rename in place: same sizes, new names and units, then a fresh CRC.
    auto rename = [&](std::size_t at, const char* name, const char* unit) {
      std::memset(&blob[at], 0, kNameBytes + kUnitBytes);
      std::memcpy(&blob[at], name, std::strlen(name));
      std::memcpy(&blob[at + kNameBytes], unit, std::strlen(unit));
    };
    rename(64, "D_m", "m");
    rename(64 + 48, "d_m", "m");
    rename(64 + 96, "s_m", "m");
    rename(64 + 144, "n_rad_s", "rad_s");
    rename(64 + 4 * 48, "Q_kg_s", "kg_s");
    rename(64 + 4 * 48 + 40, "P_W", "W");
    std::memset(&blob[40], 0, 4);
    const std::uint32_t crc = crc32_update(0, blob.data(), blob.size());
    std::memcpy(&blob[40], &crc, 4);
  }
  REQUIRE(v.open(blob.data(), blob.size()) == Status::kOk);
  Estimator e;
  REQUIRE(e.open(&v) == Status::kOk);
  CHECK(e.flow_channel() == 0);
  Prediction p;
  REQUIRE(e.predict(paper_query(45), OutOfRange::kRefuse, &p) == Status::kOk);
  CHECK(p.flow_kg_s == doctest::Approx(tph_to_kg_s(4.5)));
  CHECK(p.power_W == doctest::Approx(225.0));
}

TEST_CASE("Q_std_tph is not taken for Q_tph, whatever the column order") {
  Table t = speed_table();
  t.channels = {{"Q_std_tph", "tph"}, {"P_kW", "kW"}, {"Q_tph", "tph"}};
  t.values = {0.01, 0.1, 2.0, 0.02, 0.35, 7.0};
  Model m(t);
  REQUIRE(m.status == Status::kOk);
  CHECK(m.est.flow_channel() == 2);
}

TEST_CASE("an extended model: effects in the metadata change the prediction") {
  Table t = speed_table();
  t.metadata.push_back({"effect", "inlet_limit n_c_rpm=40 beta=0.5"});
  t.metadata.push_back({"effect", "drive_losses eta=0.5 P0_kW=0.1 k_kW_per_rpm=0"});
  Model m(t);
  REQUIRE(m.status == Status::kOk);
  CHECK(m.est.effects().count == 2);
  Prediction p;
  REQUIRE(m.est.predict(paper_query(60), OutOfRange::kRefuse, &p) == Status::kOk);
  // Q = Q_m(40) + 0.5 (Q_m(60) - Q_m(40)) = 4 + 1 = 5 t/h; P = 0.3 * 5/6 / 0.5 + 0.1 = 0.6 kW.
  CHECK(kg_s_to_tph(p.flow_kg_s) == doctest::Approx(5.0));
  CHECK(W_to_kW(p.power_W) == doctest::Approx(0.6));
  CHECK(kg_s_to_tph(p.base_flow_kg_s) == doctest::Approx(6.0));
}

TEST_CASE("a model that cannot be read is refused at open") {
  Table t = speed_table();
  t.metadata.push_back({"effect", "fill_level q=2"});
  Model m(t);
  CHECK(m.status == Status::kBadEffect);
}

namespace {

// The base speed table's blob with `edit` applied to it and its CRC made valid again: the view
// opens, and the estimator's own checks answer.
Status open_edited(const std::function<void(std::vector<std::uint8_t>&)>& edit) {
  std::vector<std::uint8_t> b = encode_augtab(speed_table());
  edit(b);
  std::memset(&b[40], 0, 4);
  const std::uint32_t crc = crc32_update(0, b.data(), b.size());
  std::memcpy(&b[40], &crc, 4);
  TableView view;
  REQUIRE(view.open(b.data(), b.size()) == Status::kOk);
  Estimator est;
  return est.open(&view);
}

// Axis a's and channel c's descriptors (tables/schema.md): name[24], unit[16].
std::size_t axis_at(std::size_t a) { return kAugtabHeaderBytes + a * kAugtabAxisBytes; }
std::size_t channel_at(std::size_t c) { return kAugtabHeaderBytes + 4 * kAugtabAxisBytes + c * kAugtabChannelBytes; }

}  // namespace

TEST_CASE("a table without a speed axis, a power channel or a known unit is refused at open") {
  CHECK(open_edited([](std::vector<std::uint8_t>&) {}) == Status::kOk);
  CHECK(open_edited([](std::vector<std::uint8_t>& b) {
          REQUIRE(std::memcmp(&b[axis_at(3)], "n_rpm", 6) == 0);
          b[axis_at(3)] = 'x';  // x_rpm: no n axis
        }) == Status::kMissingAxis);
  CHECK(open_edited([](std::vector<std::uint8_t>& b) {
          REQUIRE(std::memcmp(&b[axis_at(0)], "D_mm", 5) == 0);
          std::memcpy(&b[axis_at(0)], "E_mm", 5);  // no D axis
        }) == Status::kMissingAxis);
  CHECK(open_edited([](std::vector<std::uint8_t>& b) {
          REQUIRE(std::memcmp(&b[channel_at(1)], "P_kW", 5) == 0);
          b[channel_at(1)] = 'X';  // X_kW: no P channel
        }) == Status::kMissingChannel);
  CHECK(open_edited([](std::vector<std::uint8_t>& b) {
          REQUIRE(std::memcmp(&b[channel_at(0)], "Q_tph", 6) == 0);
          b[channel_at(0)] = 'X';  // X_tph: no Q channel
        }) == Status::kMissingChannel);
  CHECK(open_edited([](std::vector<std::uint8_t>& b) {
          REQUIRE(std::memcmp(&b[axis_at(0) + 24], "mm", 3) == 0);
          std::memcpy(&b[axis_at(0) + 24], "zz", 3);  // D in a unit nobody converts
        }) == Status::kBadUnit);
}

TEST_CASE("volumetric efficiency and energy per tonne: from the prediction, with the table's relative errors") {
  // Q 0.1 n t/h, P 0.005 n kW: E = 0.05 kWh/t at every speed. Plug flow of the paper's screw at
  // 1000 kg/m3 and 50 rpm: 1000 pi/4 (0.16^2 - 0.07^2) 0.075 (50/60) kg/s = 3.6582 t/h by hand.
  Table t = speed_table();
  t.metadata.push_back({"bulk_density_kg_m3", "1000"});
  t.channels.push_back({"eta_v", ""});
  t.channels.push_back({"eta_v_std", ""});
  t.channels.push_back({"E_kWh_per_t", "kWh_per_t"});
  t.channels.push_back({"E_std_kWh_per_t", "kWh_per_t"});
  // Per speed point: Q, P, eta_v 1.0 (se 2 %), E 0.05 (se 0.002 at 20 rpm, 0.004 at 70 rpm).
  t.values = {2.0, 0.1, 1.0, 0.02, 0.05, 0.002, 7.0, 0.35, 1.0, 0.02, 0.05, 0.004};
  Model m(t);
  REQUIRE(m.status == Status::kOk);
  CHECK(m.est.bulk_density_kg_m3() == 1000.0);
  Prediction pr;
  REQUIRE(m.est.predict(paper_query(50), OutOfRange::kRefuse, &pr) == Status::kOk);
  const Efficiency p = m.est.efficiency(paper_query(50), pr);
  const double plug_tph = 1000.0 * 3.14159265358979323846 / 4.0 * (0.16 * 0.16 - 0.07 * 0.07) * 0.075 * (50.0 / 60.0) * 3.6;
  CHECK(plug_tph == doctest::Approx(3.6582).epsilon(1e-4));
  CHECK(p.eta_v == doctest::Approx(5.0 / plug_tph));
  CHECK(p.eta_v_std == doctest::Approx(0.02 * 5.0 / plug_tph));
  CHECK(p.specific_energy_J_per_kg == doctest::Approx(0.05 * 3600.0));
  // Relative error interpolated: 0.002/0.05 at 20 rpm, 0.004/0.05 at 70: 0.064 at 50 rpm.
  CHECK(p.specific_energy_std_J_per_kg == doctest::Approx(0.05 * 3600.0 * (0.002 + 0.6 * 0.002) / 0.05));

  // A fill_level effect halves flow and power: eta_v halves, E stays.
  t.metadata.push_back({"effect", "fill_level f=0.5"});
  Model half(t);
  REQUIRE(half.status == Status::kOk);
  Prediction hp;
  REQUIRE(half.est.predict(paper_query(50), OutOfRange::kRefuse, &hp) == Status::kOk);
  const Efficiency h = half.est.efficiency(paper_query(50), hp);
  CHECK(h.eta_v == doctest::Approx(0.5 * p.eta_v));
  CHECK(h.specific_energy_J_per_kg == doctest::Approx(p.specific_energy_J_per_kg));

  // A table without a bulk density or the channels cannot say: NaN.
  Model plain(speed_table());
  REQUIRE(plain.est.predict(paper_query(50), OutOfRange::kRefuse, &pr) == Status::kOk);
  const Efficiency none = plain.est.efficiency(paper_query(50), pr);
  CHECK(plain.est.bulk_density_kg_m3() == 0.0);
  CHECK(none.eta_v != none.eta_v);
  CHECK(none.eta_v_std != none.eta_v_std);
  CHECK(none.specific_energy_std_J_per_kg != none.specific_energy_std_J_per_kg);
  CHECK(none.specific_energy_J_per_kg == doctest::Approx(0.05 * 3600.0));
}

TEST_CASE("a bulk density that is not a number in range is refused at open") {
  for (const char* bad : {"abc", "0", "-5", "1e9", "1050 kg/m3"}) {
    Table t = speed_table();
    t.metadata.push_back({"bulk_density_kg_m3", bad});
    Model m(t);
    CHECK_MESSAGE(m.status == Status::kBadMetadata, bad);
  }
}
