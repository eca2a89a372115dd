// CEMA 350 factor tables: values as the sources give them (reference notes sections 1.2-1.8)
// and the lookups around them.
#include <doctest/doctest.h>

#include "auger/estimator/cema_tables.hpp"

using namespace auger;

TEST_CASE("unit constants") {
  // 1 lb/ft3 = 0.45359237 kg / 0.028316847 m3 = 16.0184634 kg/m3; 1 hp = 550 ft lbf/s =
  // 550 * 0.3048 * 0.45359237 * 9.80665 W = 745.69987 W.
  CHECK(kKg_m3_per_lb_ft3 == doctest::Approx(16.0184634).epsilon(1e-8));
  CHECK(kW_per_hp == doctest::Approx(550.0 * 0.3048 * 0.45359237 * 9.80665).epsilon(1e-12));
  CHECK(kM3_per_ft3 == doctest::Approx(0.028316847).epsilon(1e-8));
}

TEST_CASE("Table L diameter factor: tabulated sizes, interpolation, clamping") {
  CHECK(cema_diameter_factor(6 * kM_per_in) == doctest::Approx(18));
  CHECK(cema_diameter_factor(12 * kM_per_in) == doctest::Approx(55));
  CHECK(cema_diameter_factor(24 * kM_per_in) == doctest::Approx(235));
  CHECK(cema_diameter_factor(60 * kM_per_in) == doctest::Approx(1500));
  // Half way between 9 in (31) and 10 in (37).
  CHECK(cema_diameter_factor(9.5 * kM_per_in) == doctest::Approx(34));
  CHECK(cema_diameter_factor(4 * kM_per_in) == doctest::Approx(18));
  CHECK(cema_diameter_factor(80 * kM_per_in) == doctest::Approx(1500));
  CHECK(cema_diameter_factor(0.0) == 0.0);
  // Monotonic over the whole range.
  double last = 0.0;
  for (double in = 6.0; in <= 60.0; in += 0.25) {
    const double f = cema_diameter_factor(in * kM_per_in);
    CHECK(f >= last);
    last = f;
  }
}

TEST_CASE("Table M bearing factor, Table K paddle factor, Table G1 drive efficiency") {
  CHECK(cema_bearing_factor(CemaBearing::kBall) == 1.0);
  CHECK(cema_bearing_factor(CemaBearing::kBronze) == 1.7);
  CHECK(cema_bearing_factor(CemaBearing::kPlastic) == 2.0);
  CHECK(cema_bearing_factor(CemaBearing::kHardIron) == 4.4);
  CHECK(cema_bearing_factor(CemaBearing::kCount) == 0.0);
  // Fp = 1 + 0.29 per paddle.
  for (int k = 0; k <= 4; ++k) CHECK(cema_paddle_factor(k) == doctest::Approx(1.0 + 0.29 * k));
  CHECK(cema_paddle_factor(5) == 0.0);
  CHECK(cema_paddle_factor(-1) == 0.0);
  CHECK(cema_drive_efficiency(CemaDrive::kScrewConveyorDrive) == 0.88);
  CHECK(cema_drive_efficiency(CemaDrive::kDirectCoupled) == 0.94);
  CHECK(cema_drive_efficiency(CemaDrive::kGearmotorChain) == 0.85);
}

TEST_CASE("Table J flight factor by trough loading") {
  CHECK(cema_flight_factor(CemaFlight::kStandard, 0.3) == 1.0);
  CHECK(cema_flight_factor(CemaFlight::kCut, 0.15) == 1.10);
  CHECK(cema_flight_factor(CemaFlight::kCut, 0.30) == 1.15);
  CHECK(cema_flight_factor(CemaFlight::kCut, 0.31) == 1.20);  // next column up: 45 %
  CHECK(cema_flight_factor(CemaFlight::kCut, 1.00) == 1.30);
  CHECK(cema_flight_factor(CemaFlight::kCutFolded, 0.15) == 0.0);  // not recommended
  CHECK(cema_flight_factor(CemaFlight::kRibbon, 0.95) == 0.0);     // not recommended
  CHECK(cema_flight_factor(CemaFlight::kRibbon, 0.45) == 1.20);
}

TEST_CASE("overload factor: the chart fit below 5.2 hp, 1 above") {
  // Reference notes 1.6, tabulated from 2.024 - 0.6115 ln(hp).
  CHECK(cema_overload_factor(0.1) == doctest::Approx(3.43).epsilon(1e-3));
  CHECK(cema_overload_factor(0.5) == doctest::Approx(2.45).epsilon(1e-3));
  CHECK(cema_overload_factor(1.0) == doctest::Approx(2.024));
  CHECK(cema_overload_factor(2.0) == doctest::Approx(1.60).epsilon(1e-3));
  CHECK(cema_overload_factor(5.0) == doctest::Approx(1.04).epsilon(1e-3));
  CHECK(cema_overload_factor(5.2) == 1.0);
  CHECK(cema_overload_factor(50.0) == 1.0);
  CHECK(cema_overload_factor(0.0) == 1.0);
}

TEST_CASE("Table D maximum speed") {
  // 6 in at 30B: 60 rpm (the paper's 160 mm screw counts as 6 in); 12 in at 45 %: 145 rpm.
  CHECK(cema_max_speed_rpm(0.160, CemaLoading::k30B) == 60.0);
  CHECK(cema_max_speed_rpm(12 * kM_per_in, CemaLoading::k45) == 145.0);
  CHECK(cema_max_speed_rpm(40 * kM_per_in, CemaLoading::k95) == 70.0);
  CHECK(cema_max_speed_rpm(0.0, CemaLoading::k30A) == 0.0);
}

TEST_CASE("names") {
  CemaBearing b;
  CemaFlight f;
  CemaDrive d;
  REQUIRE(cema_bearing_from_name("hard_iron", &b));
  CHECK(b == CemaBearing::kHardIron);
  REQUIRE(cema_flight_from_name("ribbon", &f));
  CHECK(f == CemaFlight::kRibbon);
  REQUIRE(cema_drive_from_name("direct", &d));
  CHECK(d == CemaDrive::kDirectCoupled);
  CHECK_FALSE(cema_bearing_from_name("teflon", &b));
  CHECK_FALSE(cema_flight_from_name(nullptr, &f));
}
