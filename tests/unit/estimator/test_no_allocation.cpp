// A prediction allocates nothing: every global operator new is counted.
#include <atomic>
#include <cstdlib>
#include <doctest/doctest.h>
#include <new>

#include "auger/estimator/estimator.hpp"
#include "auger/units.hpp"
#include "table_fixtures.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace auger;

TEST_CASE("predict and interpolate allocate nothing, with and without effects") {
  Table t = test::make_table({150, 200}, {50, 60}, {100, 150, 200}, {20, 50, 80}, test::linear_model);
  t.metadata.push_back({"effect", "inlet_limit n_c_rpm=40 beta=0.5"});
  const std::vector<std::uint8_t> blob = encode_augtab(t);
  const long before_open = g_allocations.load();
  TableView view;
  REQUIRE(view.open(blob.data(), blob.size()) == Status::kOk);
  Estimator est;
  REQUIRE(est.open(&view) == Status::kOk);
  Query q;
  q.outer_diameter_m = 0.170;
  q.shaft_diameter_m = 0.055;
  q.pitch_m = 0.120;
  double sum = 0.0;
  for (int i = 0; i < 1000; ++i) {
    q.speed_rad_s = rpm_to_rad_s(20.0 + 0.06 * i);
    Prediction p;
    REQUIRE(est.predict(q, OutOfRange::kRefuse, &p) == Status::kOk);
    sum += p.flow_kg_s;
  }
  CHECK(sum > 0.0);
  CHECK(g_allocations.load() == before_open);
  // The counter itself works: a vector allocates.
  std::vector<int> v(10);
  CHECK(g_allocations.load() > before_open);
}
