// Speed suggestion on tables built in code whose optimum is known in closed form.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "auger/estimator/suggest.hpp"
#include "auger/estimator/table.hpp"
#include "auger/units.hpp"

using namespace auger;

namespace {

// Counting global allocator: suggest_speed must not touch the heap.
std::atomic<long> g_allocations{0};

}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

// One construction (D 150, d 60, s 100 mm) over 10..100 rpm in steps of 5:
//   Q = a n (t/h), P = P0 + b n + c n^2 (kW).
// P/Q = P0/(a n) + b/a + c n/a has its minimum where P0/n^2 = c, i.e. n* = sqrt(P0/c) = 50 rpm
// for P0 = 0.25, c = 1e-4. Between grid speeds Q and P are interpolated linearly, so P/Q is
// monotonic in each cell and the table's optimum is the grid speed 50 rpm.
constexpr double a = 0.1, P0 = 0.25, b = 0.01, c = 1e-4;

Table quadratic_table(const char* effect = nullptr, bool proportional = false) {
  Table t;
  t.axes.push_back({"D_mm", "mm", {150}});
  t.axes.push_back({"d_mm", "mm", {60}});
  t.axes.push_back({"s_mm", "mm", {100}});
  TableAxis n{"n_rpm", "rpm", {}};
  for (int k = 10; k <= 100; k += 5) n.values.push_back(k);
  t.axes.push_back(n);
  t.channels = {{"Q_tph", "tph"}, {"P_kW", "kW"}};
  for (double v : t.axes[3].values) {
    t.values.push_back(a * v);
    t.values.push_back(proportional ? 0.02 * v : P0 + b * v + c * v * v);
  }
  t.set_meta("L_m", "4");
  if (effect != nullptr) t.set_meta("effect", effect);
  return t;
}

struct Model {
  std::vector<std::uint8_t> blob;
  TableView view;
  Estimator est;
  explicit Model(const Table& t) : blob(encode_augtab(t)) {
    REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
    REQUIRE(est.open(&view) == Status::kOk);
  }
};

Query geometry() {
  Query q;
  q.outer_diameter_m = 0.150;
  q.shaft_diameter_m = 0.060;
  q.pitch_m = 0.100;
  return q;
}

SpeedSuggestion run(const Model& m, double Q_tph, double n_min, double n_max, Status expect = Status::kOk) {
  SpeedSuggestion s;
  CHECK(suggest_speed(m.est, geometry(), tph_to_kg_s(Q_tph), rpm_to_rad_s(n_min), rpm_to_rad_s(n_max), &s) ==
        expect);
  return s;
}

}  // namespace

TEST_CASE("the least specific energy: the interior optimum n* = sqrt(P0/c) = 50 rpm") {
  const Model m(quadratic_table());
  const SpeedSuggestion s = run(m, 1.0, 0, 1000);
  // Q(50) = 5 t/h, P(50) = 0.25 + 0.5 + 0.25 = 1.0 kW, P/Q = 0.2 kWh/t.
  CHECK(rad_s_to_rpm(s.speed_rad_s) == doctest::Approx(50.0).epsilon(1e-7));
  CHECK(kg_s_to_tph(s.flow_kg_s) == doctest::Approx(5.0).epsilon(1e-7));
  CHECK(W_to_kW(s.power_W) == doctest::Approx(1.0).epsilon(1e-7));
  CHECK(J_per_kg_to_kWh_per_t(s.specific_energy_J_per_kg) == doctest::Approx(0.2).epsilon(1e-7));
  // The most it delivers within the limits: 10 t/h at 100 rpm (the table's end).
  CHECK(kg_s_to_tph(s.max_flow_kg_s) == doctest::Approx(10.0));
  CHECK(rad_s_to_rpm(s.max_flow_speed_rad_s) == doctest::Approx(100.0));
}

TEST_CASE("a requirement above the optimum's flow: the speed where Q meets it") {
  const Model m(quadratic_table());
  // 6.3 t/h needs n >= 63 rpm; P/Q rises above 50 rpm, so n = 63. P(63) interpolates between
  // P(60) = 1.21 and P(65) = 1.3225: 1.21 + 0.6 * 0.1125 = 1.2775 kW; 1.2775 / 6.3 kWh/t.
  const SpeedSuggestion s = run(m, 6.3, 20, 90);
  CHECK(rad_s_to_rpm(s.speed_rad_s) == doctest::Approx(63.0).epsilon(1e-7));
  CHECK(kg_s_to_tph(s.flow_kg_s) == doctest::Approx(6.3).epsilon(1e-7));
  CHECK(W_to_kW(s.power_W) == doctest::Approx(1.2775).epsilon(1e-7));
  CHECK(J_per_kg_to_kWh_per_t(s.specific_energy_J_per_kg) == doctest::Approx(1.2775 / 6.3).epsilon(1e-7));
}

TEST_CASE("speed limits: below the optimum the upper limit wins") {
  const Model m(quadratic_table());
  const SpeedSuggestion s = run(m, 1.0, 10, 40);
  CHECK(rad_s_to_rpm(s.speed_rad_s) == doctest::Approx(40.0).epsilon(1e-9));
  // Limits beyond the table are clipped to it.
  const SpeedSuggestion t = run(m, 9.99, 0, 5000);
  CHECK(rad_s_to_rpm(t.speed_rad_s) == doctest::Approx(99.9).epsilon(1e-7));
}

TEST_CASE("unreachable: status, and the most the conveyor delivers") {
  const Model m(quadratic_table());
  SpeedSuggestion s = run(m, 20.0, 10, 100, Status::kUnreachable);
  CHECK(kg_s_to_tph(s.max_flow_kg_s) == doctest::Approx(10.0));
  CHECK(rad_s_to_rpm(s.max_flow_speed_rad_s) == doctest::Approx(100.0));
  s = run(m, 9.0, 10, 80, Status::kUnreachable);
  CHECK(kg_s_to_tph(s.max_flow_kg_s) == doctest::Approx(8.0));
  CHECK(rad_s_to_rpm(s.max_flow_speed_rad_s) == doctest::Approx(80.0));
}

TEST_CASE("equal specific energy at every speed: the lowest speed that delivers") {
  // P = 0.02 n, Q = 0.1 n: P/Q = 0.2 kWh/t everywhere. 3.3 t/h first at 33 rpm.
  const Model m(quadratic_table(nullptr, true));
  const SpeedSuggestion s = run(m, 3.3, 10, 100);
  CHECK(rad_s_to_rpm(s.speed_rad_s) == doctest::Approx(33.0).epsilon(1e-7));
}

TEST_CASE("an extended model's effects are part of the search") {
  // drive_losses with P0 = 0.5 kW on P = 0.02 n: P/Q = 0.2 + 5/n falls with speed, so the
  // fastest allowed speed wins; without the effect all speeds tie and the slowest wins.
  const Model m(quadratic_table("drive_losses eta=1 P0_kW=0.5 k_kW_per_rpm=0", true));
  const SpeedSuggestion s = run(m, 1.0, 10, 90);
  CHECK(rad_s_to_rpm(s.speed_rad_s) == doctest::Approx(90.0).epsilon(1e-9));
  CHECK(W_to_kW(s.power_W) == doctest::Approx(0.02 * 90 + 0.5));
}

TEST_CASE("bad arguments and geometry outside the table") {
  const Model m(quadratic_table());
  SpeedSuggestion s;
  CHECK(suggest_speed(m.est, geometry(), 1.0, 5.0, 4.0, &s) == Status::kBadArgument);
  CHECK(suggest_speed(m.est, geometry(), -1.0, 1.0, 5.0, &s) == Status::kBadArgument);
  CHECK(suggest_speed(m.est, geometry(), 1.0, 1.0, 5.0, nullptr) == Status::kBadArgument);
  Estimator closed;
  CHECK(suggest_speed(closed, geometry(), 1.0, 1.0, 5.0, &s) == Status::kBadArgument);
  // Speeds above the table's 100 rpm only.
  CHECK(suggest_speed(m.est, geometry(), 1.0, rpm_to_rad_s(200), rpm_to_rad_s(300), &s) == Status::kOutOfRange);
  Query q = geometry();
  q.outer_diameter_m = 0.300;
  CHECK(suggest_speed(m.est, q, 1.0, 0.0, 100.0, &s) == Status::kOutOfRange);
}

TEST_CASE("suggest_speed allocates nothing") {
  const Model m(quadratic_table());
  SpeedSuggestion s;
  const long before = g_allocations.load();
  const Status st = suggest_speed(m.est, geometry(), tph_to_kg_s(6.3), 0.0, 100.0, &s);
  const long after = g_allocations.load();
  CHECK(st == Status::kOk);
  CHECK(after == before);
}
