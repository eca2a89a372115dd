// Pareto front (least power, most flow), knee point and specific energy.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "auger/estimator/pareto.hpp"
#include "auger/estimator/theory_table.hpp"
#include "auger/units.hpp"

using namespace auger;

namespace {

DesignPoint pt(double P_W, double Q_kg_s) {
  DesignPoint p;
  p.power_W = P_W;
  p.flow_kg_s = Q_kg_s;
  p.specific_energy_J_per_kg = Q_kg_s > 0 ? P_W / Q_kg_s : 0.0;
  return p;
}

}  // namespace

TEST_CASE("front of a hand-made set, as in the paper's Fig. 10") {
  // A(1,1) B(2,3) C(4,4) are non-dominated; D(3,2) is beaten by B, E(5,4) by C (same flow,
  // more power), F(2,1) by A... and B (same power as B, less flow), G(0,0) delivers nothing.
  const std::vector<DesignPoint> v = {pt(3, 2), pt(1, 1), pt(4, 4), pt(5, 4), pt(2, 3), pt(2, 1), pt(0, 0)};
  const std::vector<std::size_t> f = pareto_front(v);
  CHECK(f == std::vector<std::size_t>{1, 4, 2});
  CHECK(dominates(v[4], v[0]));
  CHECK(dominates(v[2], v[3]));
  CHECK_FALSE(dominates(v[1], v[4]));
  CHECK_FALSE(dominates(v[4], v[1]));
  CHECK_FALSE(dominates(v[1], v[1]));
}

TEST_CASE("front of random points: nothing on it is dominated, everything off it is") {
  const unsigned seed = 20261214u;
  MESSAGE("seed " << seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int round = 0; round < 20; ++round) {
    std::vector<DesignPoint> v;
    for (int i = 0; i < 200; ++i) {
      // Round to a coarse grid so that ties in power and in flow occur.
      const double P = std::round(u(rng) * 50) / 50 + 0.01;
      const double Q = std::round(std::sqrt(P) * (0.5 + 0.5 * u(rng)) * 50) / 50;
      v.push_back(pt(P, Q));
    }
    const std::vector<std::size_t> f = pareto_front(v);
    std::vector<bool> on(v.size(), false);
    for (std::size_t i : f) on[i] = true;
    for (std::size_t k = 1; k < f.size(); ++k) {
      CHECK(v[f[k]].power_W > v[f[k - 1]].power_W);
      CHECK(v[f[k]].flow_kg_s > v[f[k - 1]].flow_kg_s);
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i].flow_kg_s <= 0.0) {
        CHECK_FALSE(on[i]);
        continue;
      }
      if (on[i]) {
        int beaten = 0;
        for (const DesignPoint& other : v) beaten += dominates(other, v[i]) ? 1 : 0;
        CHECK(beaten == 0);
      } else {
        bool beaten_or_equal = false;
        for (std::size_t j : f)
          beaten_or_equal = beaten_or_equal || dominates(v[j], v[i]) ||
                            (v[j].power_W == v[i].power_W && v[j].flow_kg_s == v[i].flow_kg_s);
        CHECK(beaten_or_equal);
      }
    }
  }
}

TEST_CASE("knee point: the farthest above the chord in scaled coordinates") {
  // Points on Q = sqrt(P), P in 0..1 step 1/16 (P = 0 has no flow and is left out): scaled
  // P' = (P - 1/16) / (15/16), Q' = (sqrt P - 1/4) / (3/4); Q' - P' is largest where
  // d/dP: 1/(2 sqrt P) / (3/4) = 1 / (15/16), i.e. sqrt P = 15/24, P = 0.390625 = 6.25/16,
  // between the grid points 6/16 and 7/16; 6/16 is the higher of the two.
  std::vector<DesignPoint> v;
  for (int k = 0; k <= 16; ++k) v.push_back(pt(k / 16.0, std::sqrt(k / 16.0)));
  const auto f = pareto_front(v);
  REQUIRE(f.size() == 16);
  const std::size_t knee = knee_point(v, f);
  CHECK(v[knee].power_W == doctest::Approx(6.0 / 16.0));
  // A front of one point is its own knee; an empty front gives size().
  const std::vector<DesignPoint> one = {pt(1, 1)};
  CHECK(knee_point(one, pareto_front(one)) == 0);
  CHECK(knee_point(one, {}) == 1);
}

TEST_CASE("front over a table: the paper's six constructions (its Table 4) under CEMA") {
  TheoryParams p;
  p.method = TheoryMethod::kCema;
  p.K = 1.0;
  p.Fm = 3.1;
  const Table t = make_theory_table(p, {150, 200}, {60}, {100, 150, 200}, {20, 30, 40, 50, 60, 70, 80});
  ParetoOptions o;
  o.min_speed_rad_s = rpm_to_rad_s(40);
  o.max_speed_rad_s = rpm_to_rad_s(60);
  o.speeds_per_cell = 2;
  const ParetoResult r = pareto_from_table(t, o);
  // 6 constructions x speeds 40, 45, 50, 55, 60.
  CHECK(r.candidates.size() == 30);
  REQUIRE_FALSE(r.front.empty());
  for (const DesignPoint& c : r.candidates) {
    CHECK(rad_s_to_rpm(c.speed_rad_s) >= 40.0 - 1e-9);
    CHECK(rad_s_to_rpm(c.speed_rad_s) <= 60.0 + 1e-9);
    // Each candidate is the theory itself (CEMA is linear in n between the grid speeds except
    // for Fo, so compare at the grid speeds only).
    const double n = rad_s_to_rpm(c.speed_rad_s);
    if (std::fabs(n - std::round(n / 10) * 10) < 1e-9) {
      const TheoryResult e = evaluate_theory(p, c.outer_diameter_m, c.shaft_diameter_m, c.pitch_m, c.speed_rad_s);
      CHECK(c.flow_kg_s == doctest::Approx(e.flow_kg_s));
      CHECK(c.power_W == doctest::Approx(e.power_W));
    }
  }
  // The least specific energy over the front is the least over all candidates (a dominating
  // point never has a larger P/Q).
  double least = HUGE_VAL;
  for (const DesignPoint& c : r.candidates) least = std::min(least, c.specific_energy_J_per_kg);
  CHECK(r.candidates[r.least_specific_energy].specific_energy_J_per_kg == doctest::Approx(least));
  // The most flow: the largest screw (D 200, s 200) at 60 rpm is the front's last point.
  const DesignPoint& top = r.candidates[r.front.back()];
  CHECK(m_to_mm(top.outer_diameter_m) == doctest::Approx(200));
  CHECK(m_to_mm(top.pitch_m) == doctest::Approx(200));
  CHECK(rad_s_to_rpm(top.speed_rad_s) == doctest::Approx(60));

  // Ranges: only D 150 and s up to 150.
  o.max_outer_diameter_m = 0.1500001;
  o.max_pitch_m = 0.1500001;
  const ParetoResult small = pareto_from_table(t, o);
  CHECK(small.candidates.size() == 10);
  for (const DesignPoint& c : small.candidates) {
    CHECK(c.outer_diameter_m == doctest::Approx(0.150));
    CHECK(c.pitch_m <= 0.1500001);
  }
  o.min_outer_diameter_m = 0.3;
  CHECK_THROWS_AS(pareto_from_table(t, o), std::invalid_argument);
}
