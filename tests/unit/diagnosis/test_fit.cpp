// The fits: on noise-free records every catalogue effect's parameters come back exactly (the
// forward model is the estimator's own), and the intervals cover the truth with noise.
#include <doctest/doctest.h>

#include <cmath>

#include "support.hpp"

using namespace auger;
using namespace auger::diagnosis;
using namespace auger::diagnosis::test;

namespace {

FitResult fit_alone(const char* hidden, unsigned mask, double noise) {
  static const Table table = synthetic_table();
  GeneratorConfig g = test_config(42);
  g.noise_Q = g.noise_P = g.drift = noise;
  g.effects.add(effect(hidden));
  const SpeedCurve curve = SpeedCurve::from_table(table, g.D_mm, g.d_mm, g.s_mm);
  const MeasuredRecord rec = generate_measured(curve, g);
  static FitData d;
  d = make_fit_data(rec, curve, EffectSet(), 0, rec.size(), 1);
  const std::vector<std::uint8_t> active(d.size(), 1);
  Candidate c;
  c.terms.push_back({effect(hidden).kind, mask});
  FitResult f = fit_candidate(d, c, active);
  compute_intervals(d, active, &f);
  return f;
}

}  // namespace

TEST_CASE("noise-free records: the parameters come back") {
  struct Case {
    const char* hidden;
    unsigned mask;
  };
  const Case cases[] = {
      {"fill_level f=1.17", 1},
      {"inlet_limit n_c_rpm=66 beta=0.35", 3},
      {"flight_wear w_per_kh=0.05 h0=500", 1},
      {"feed_head h_q=0.15 h_p=0.35", 3},
      {"aeration a_per_rpm=0.002", 1},
      {"hopper_shear c_kW=0.05", 1},
      {"drive_losses eta=0.85 P0_kW=0.04 k_kW_per_rpm=0.0003", 7},
      {"scale_gain g=1.06 b_tph=0.12", 3},
      {"scale_lag tau_s=7 T_s=3.5", 3},
  };
  for (const Case& c : cases) {
    CAPTURE(c.hidden);
    const FitResult f = fit_alone(c.hidden, c.mask, 0.0);
    REQUIRE(f.ok);
    const Effect truth = effect(c.hidden);
    for (const ParamEstimate& p : f.params) {
      CAPTURE(p.index);
      CHECK(p.value == doctest::Approx(truth.params[p.index]).epsilon(1e-3).scale(1e-6));
    }
    CHECK(f.mse_Q < 1e-8);
  }
}

TEST_CASE("material_change: the step time is found between the right samples") {
  // t0 inside the third run (runs start every 86700 s and last 300 s).
  const FitResult f = fit_alone("material_change t0_s=173550 m=1.2", 3, 0.0);
  REQUIRE(f.ok);
  CHECK(f.params[0].value > 173549.0);
  CHECK(f.params[0].value <= 173550.0);
  CHECK(f.params[1].value == doctest::Approx(1.2).epsilon(1e-6));
}

TEST_CASE("with noise the 95 % intervals hold the truth") {
  const FitResult f = fit_alone("inlet_limit n_c_rpm=66 beta=0.35", 3, 0.005);
  REQUIRE(f.ok);
  const double truth[2] = {66.0, 0.35};
  for (const ParamEstimate& p : f.params) {
    CAPTURE(p.index);
    CHECK(p.lo <= truth[p.index]);
    CHECK(p.hi >= truth[p.index]);
    CHECK(p.hi - p.lo < 0.2 * truth[p.index]);  // and say something
  }
}
