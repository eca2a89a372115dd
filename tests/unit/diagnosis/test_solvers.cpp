// The fits' two inner solvers (effects_fit.hpp, Solver): ours and Eigen's Levenberg-Marquardt
// each bring a noise-free record's parameters back to the truth from the same neutral start,
// and hold a parameter whose truth lies on its box's bound on that bound.
#include <doctest/doctest.h>

#include <cmath>

#include "support.hpp"

using namespace auger;
using namespace auger::diagnosis;
using namespace auger::diagnosis::test;

namespace {

FitResult fit_noise_free(const char* hidden, unsigned mask, Solver solver) {
  static const Table table = synthetic_table();
  GeneratorConfig g = test_config(7);
  g.noise_Q = g.noise_P = g.drift = 0.0;
  g.effects.add(effect(hidden));
  const SpeedCurve curve = SpeedCurve::from_table(table, g.D_mm, g.d_mm, g.s_mm);
  const MeasuredRecord rec = generate_measured(curve, g);
  const FitData d = make_fit_data(rec, curve, EffectSet(), 0, rec.size(), 1);
  const std::vector<std::uint8_t> active(d.size(), 1);
  Candidate c;
  c.terms.push_back({effect(hidden).kind, mask});
  return fit_candidate(d, c, active, nullptr, false, solver);
}

const char* name_of(Solver s) { return s == Solver::kEigen ? "eigen" : "own"; }

}  // namespace

TEST_CASE("both solvers: a noise-free record's parameters come back to 1e-3") {
  struct Case {
    const char* hidden;
    unsigned mask;
  };
  // The knee from four starts (none on it), a fill far from its neutral 1, a two-parameter
  // weigher error: each a fit that ends away from where it began.
  const Case cases[] = {
      {"fill_level f=1.31", 1},
      {"inlet_limit n_c_rpm=63 beta=0.27", 3},
      {"scale_gain g=0.93 b_tph=0.2", 3},
      {"aeration a_per_rpm=0.0015", 1},
  };
  for (const Solver solver : {Solver::kOwn, Solver::kEigen}) {
    for (const Case& c : cases) {
      CAPTURE(name_of(solver));
      CAPTURE(c.hidden);
      const FitResult f = fit_noise_free(c.hidden, c.mask, solver);
      REQUIRE(f.ok);
      const Effect truth = effect(c.hidden);
      REQUIRE(f.params.size() == (c.mask == 1 ? 1u : 2u));
      for (const ParamEstimate& p : f.params) {
        CAPTURE(p.index);
        CHECK(p.value == doctest::Approx(truth.params[p.index]).epsilon(1e-3));
      }
      CHECK(f.mse_Q < 1e-8);
    }
  }
}

TEST_CASE("both solvers: a truth on the box's bound is held there") {
  // No no-load power and no speed term: P0 and k sit on their lower bound 0 (a drive does not
  // make power), which the fit must reach without stepping below it.
  for (const Solver solver : {Solver::kOwn, Solver::kEigen}) {
    CAPTURE(name_of(solver));
    const FitResult f = fit_noise_free("drive_losses eta=0.8 P0_kW=0 k_kW_per_rpm=0", 7, solver);
    REQUIRE(f.ok);
    REQUIRE(f.params.size() == 3);
    CHECK(f.params[0].value == doctest::Approx(0.8).epsilon(1e-3));
    for (std::size_t i = 1; i < 3; ++i) {
      CAPTURE(i);
      CHECK(f.params[i].value >= 0.0);
      CHECK(f.params[i].value < 1e-4);
    }
    CHECK(f.mse_P < 1e-8);
  }
}
