// The diagnosis's internals one by one, each against a figure worked out by hand: the effect
// size, the blocked cross-validation, the noise of a score difference over blocks and over runs,
// the forward selection's gates, the samples it keeps, the geometry it uses and the theory model.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "auger/estimator/theory.hpp"
#include "support.hpp"

using namespace auger;
using namespace auger::diagnosis;
using namespace auger::diagnosis::test;

namespace {

const Table& table() {
  static const Table t = synthetic_table();
  return t;
}

const SpeedCurve& curve() {
  static const SpeedCurve c = SpeedCurve::from_table(table(), 160.0, 60.0, 160.0);
  return c;
}

MeasuredRecord record(const char* hidden, double noise, double drift, std::uint64_t seed = 42) {
  GeneratorConfig g = test_config(seed);
  g.noise_Q = g.noise_P = noise;
  g.drift = drift;
  if (hidden != nullptr) g.effects.add(effect(hidden));
  return generate_measured(curve(), g);
}

FitData fit_data(const MeasuredRecord& r) { return make_fit_data(r, curve(), EffectSet(), 0, r.size(), 1); }

EffectSet set_of(const char* a, const char* b = nullptr) {
  EffectSet s;
  s.add(effect(a));
  if (b != nullptr) s.add(effect(b));
  return s;
}

Candidate candidate_of(EffectKind kind, unsigned mask) {
  Candidate c;
  c.terms.push_back({kind, mask});
  return c;
}

bool names(const Selection& s, EffectKind kind) {
  for (const Term& t : s.best.candidate.terms)
    if (t.kind == kind) return true;
  return false;
}

// score_difference_error's BlockSums with n = 1 per block.
BlockSums blocks_of(const std::vector<double>& sq, const std::vector<double>& sp, std::vector<std::size_t> run = {}) {
  BlockSums b;
  b.sq = sq;
  b.sp = sp;
  b.n.assign(sq.size(), 1.0);
  b.run = std::move(run);
  return b;
}

// Standard error of the mean of x, by hand.
double standard_error(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
}

}  // namespace

TEST_CASE("effect_size: the RMS relative change of the channel that changes more") {
  const FitData d = fit_data(record(nullptr, 0.0, 0.0));
  const std::vector<std::uint8_t> all(d.size(), 1);
  const EffectSet none;
  // The weights are 1 / the model's prediction (every speed of the record is well above 10 %
  // of the mean flow), so a gain of 1.05 is a relative change of 0.05 at every sample.
  CHECK(effect_size(d, set_of("scale_gain g=1.05 b_tph=0"), none, all) == doctest::Approx(0.05).epsilon(1e-12));
  // P / eta: a relative change of 1 / 0.8 - 1 = 0.25 in the power only.
  CHECK(effect_size(d, set_of("drive_losses eta=0.8 P0_kW=0 k_kW_per_rpm=0"), none, all) ==
        doctest::Approx(0.25).epsilon(1e-12));
  // Both: the larger channel, not their sum or mean.
  CHECK(effect_size(d, set_of("scale_gain g=1.05 b_tph=0", "drive_losses eta=0.8 P0_kW=0 k_kW_per_rpm=0"), none,
                    all) == doctest::Approx(0.25).epsilon(1e-12));
  // A change that grows with speed: the RMS of a n over the active samples only.
  std::vector<std::uint8_t> fast(d.size(), 0);
  double ss = 0.0, n = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d.n_rpm[i] > 60.0) {
      fast[i] = 1;
      ss += (0.002 * d.n_rpm[i]) * (0.002 * d.n_rpm[i]);
      n += 1.0;
    }
  REQUIRE(n > 100.0);
  CHECK(effect_size(d, set_of("aeration a_per_rpm=0.002"), none, fast) == doctest::Approx(std::sqrt(ss / n)).epsilon(1e-12));
  CHECK(effect_size(d, none, none, all) == 0.0);
  CHECK(effect_size(d, set_of("scale_gain g=1.05 b_tph=0"), none, std::vector<std::uint8_t>(d.size(), 0)) == 0.0);
}

TEST_CASE("cross_validate: every active sample held out once, in 3 x folds contiguous blocks") {
  // Noise-free aeration: the base model's relative error is a n at every sample, different from
  // sample to sample, so the pooled held-out score shows a sample held out twice or never.
  const FitData d = fit_data(record("aeration a_per_rpm=0.002", 0.0, 0.0));
  std::vector<std::uint8_t> active(d.size(), 1);
  for (std::size_t i = 0; i < d.size(); i += 7) active[i] = 0;  // some samples are not in the fit part
  double sq = 0.0, sp = 0.0, n = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!active[i]) continue;
    const double eq = (d.Q_m[i] - d.Q_y[i]) / d.Q_m[i], ep = (d.P_m[i] - d.P_y[i]) / d.P_m[i];
    sq += eq * eq;
    sp += ep * ep;
    n += 1.0;
  }
  const double by_hand = 0.5 * (std::log(sq / n) + std::log(sp / n));
  BlockSums blocks;
  const double base = cross_validate(d, Candidate(), active, EffectSet(), 5, &blocks);
  CHECK(base == doctest::Approx(by_hand).epsilon(1e-12));
  REQUIRE(blocks.n.size() == 15);
  double bn = 0.0, bsq = 0.0;
  for (std::size_t b = 0; b < blocks.n.size(); ++b) {
    bn += blocks.n[b];
    bsq += blocks.sq[b];
    CHECK(std::fabs(blocks.n[b] - n / 15.0) <= 1.0);  // equal blocks of the active samples
    if (b > 0) CHECK(blocks.run[b] >= blocks.run[b - 1]);
  }
  CHECK(bn == n);
  CHECK(bsq == doctest::Approx(sq).epsilon(1e-12));
  CHECK(blocks.run.back() == 7);  // 8 runs: the last block starts in the last one
  // The true form, refitted without each fold, predicts the held-out blocks to rounding.
  const double fitted = cross_validate(d, candidate_of(EffectKind::kAeration, 1), active, EffectSet(), 5);
  CHECK(fitted < -20.0);
  CHECK(base > -8.0);
  // A record too short for the folds asked is cut to one fold per 30 samples (at least 2).
  std::vector<std::uint8_t> few(d.size(), 0);
  for (std::size_t i = 0; i < 90; ++i) few[i] = 1;
  BlockSums small;
  cross_validate(d, Candidate(), few, EffectSet(), 5, &small);
  CHECK(small.n.size() == 9);
}

TEST_CASE("score_difference_error: the standard error of the blocks' own log ratios") {
  // Block k's ratio is exp(x_k) in both channels: its log ratio is x_k.
  const std::vector<double> x = {0.1, 0.4, 0.2, 0.7, 0.3};
  std::vector<double> ex;
  for (double v : x) ex.push_back(std::exp(v));
  const std::vector<double> ones(x.size(), 1.0);
  CHECK(score_difference_error(blocks_of(ex, ex), blocks_of(ones, ones)) == doctest::Approx(standard_error(x)).epsilon(1e-12));
  // The two channels are averaged: Q ratio exp(2 x), P ratio 1 gives the same x.
  std::vector<double> e2x;
  for (double v : x) e2x.push_back(std::exp(2.0 * v));
  CHECK(score_difference_error(blocks_of(e2x, ones), blocks_of(ones, ones)) ==
        doctest::Approx(standard_error(x)).epsilon(1e-12));
  // A block that holds nothing is no evidence; fewer than three blocks say nothing.
  BlockSums a = blocks_of(ex, ex), b = blocks_of(ones, ones);
  a.n[1] = 0.0;
  CHECK(score_difference_error(a, b) == doctest::Approx(standard_error({0.1, 0.2, 0.7, 0.3})).epsilon(1e-12));
  CHECK(score_difference_error(blocks_of({2.0, 3.0}, {2.0, 3.0}), blocks_of({1.0, 1.0}, {1.0, 1.0})) == 0.0);
  // Blocks that agree on the difference: no noise in it.
  CHECK(score_difference_error(blocks_of({2.0, 2.0, 2.0}, {3.0, 3.0, 3.0}), blocks_of({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0})) ==
        doctest::Approx(0.0).scale(1e-15));
}

TEST_CASE("run_difference_error: the blocks of a run summed, from four runs on") {
  // Eight blocks in four runs of two. Within a run the blocks disagree; the runs' sums agree
  // exactly (each run's ratio is 2), so the error over runs is 0 and over blocks is not.
  const std::vector<double> a = {3.0, 1.0, 1.0, 3.0, 2.5, 1.5, 0.5, 3.5};
  const std::vector<double> b(8, 1.0);
  const std::vector<std::size_t> run = {0, 0, 1, 1, 2, 2, 3, 3};
  const double over_blocks = score_difference_error(blocks_of(a, a), blocks_of(b, b));
  CHECK(over_blocks > 0.1);
  CHECK(run_difference_error(blocks_of(a, a, run), blocks_of(b, b, run)) == doctest::Approx(0.0).scale(1e-15));
  // Runs whose ratios differ: the standard error of ln(run ratio).
  const std::vector<double> c = {3.0, 1.0, 1.0, 5.0, 2.5, 1.5, 0.5, 1.5};  // run sums 4, 6, 4, 2 over 2
  CHECK(run_difference_error(blocks_of(c, c, run), blocks_of(b, b, run)) ==
        doctest::Approx(standard_error({std::log(2.0), std::log(3.0), std::log(2.0), std::log(1.0)})).epsilon(1e-12));
  // Three runs are too few to judge: the blocks' error instead.
  const std::vector<std::size_t> three = {0, 0, 0, 1, 1, 2, 2, 2};
  CHECK(run_difference_error(blocks_of(c, c, three), blocks_of(b, b, three)) ==
        doctest::Approx(score_difference_error(blocks_of(c, c), blocks_of(b, b))).epsilon(1e-12));
}

TEST_CASE("select_effects: an effect is named only past its penalty and its smallest size") {
  const SelectionOptions defaults;
  {
    const FitData d = fit_data(record(nullptr, 0.01, 0.005, 7));
    const Selection s = select_effects(d, std::vector<std::uint8_t>(d.size(), 1), defaults);
    CHECK(s.best.candidate.terms.empty());
    CHECK(!s.tried.empty());  // every effect alone was tried and refused
    for (const CandidateScore& c : s.tried) CHECK(!c.accepted);
  }
  const FitData d = fit_data(record("fill_level f=1.2", 0.01, 0.005, 7));
  const std::vector<std::uint8_t> all(d.size(), 1);
  const Selection s = select_effects(d, all, defaults);
  REQUIRE(s.best.candidate.terms.size() == 1);
  CHECK(names(s, EffectKind::kFillLevel));
  CHECK(s.cv_best < s.cv_none);
  CHECK(s.cv_best_penalised == doctest::Approx(s.cv_best + defaults.penalty_per_param * 1.0));
  // A penalty per parameter above the whole gain names nothing.
  SelectionOptions dear = defaults;
  dear.penalty_per_param = s.cv_none - s.cv_best + 0.01;
  CHECK(select_effects(d, all, dear).best.candidate.terms.empty());
  // A 1 % fill change on quiet data earns its parameter easily, but it is below the 1.5 % a plant
  // engineer would notice (min_effect); with min_effect under 1 % it is named.
  const FitData small = fit_data(record("fill_level f=1.01", 0.002, 0.0, 7));
  const std::vector<std::uint8_t> all_small(small.size(), 1);
  CHECK(select_effects(small, all_small, defaults).best.candidate.terms.empty());
  SelectionOptions keen = defaults;
  keen.min_effect = 0.005;
  CHECK(names(select_effects(small, all_small, keen), EffectKind::kFillLevel));
}

TEST_CASE("usable_samples: standstill, outside the grid and isolated spikes left out and counted") {
  MeasuredRecord r = record(nullptr, 0.005, 0.0);
  const std::size_t n0 = r.size();
  REQUIRE(n0 > 200);
  r.n_rpm[10] = 0.2;    // standstill
  r.n_rpm[11] = 130.0;  // beyond the table's 120 rpm
  r.Q_tph[50] *= 2.0;   // a weigher spike: both neighbours differ the same way
  r.P_kW[80] *= 1.6;    // a power spike
  r.Q_tph[100] *= 1.5;  // a step of two samples is not a spike
  r.Q_tph[101] *= 1.5;
  Excluded ex;
  const MeasuredRecord kept = usable_samples(r, curve(), &ex);
  CHECK(ex.standstill == 1);
  CHECK(ex.outside_grid == 1);
  CHECK(ex.outliers == 2);
  CHECK(kept.size() == n0 - 4);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    CHECK(kept.t_s[i] != r.t_s[50]);
    CHECK(kept.t_s[i] != r.t_s[80]);
  }
  bool step_kept = false;
  for (std::size_t i = 0; i < kept.size(); ++i) step_kept = step_kept || kept.t_s[i] == r.t_s[100];
  CHECK(step_kept);
}

TEST_CASE("resolve_geometry: the options', else the record's, else refused by the file's name") {
  MeasuredRecord r;
  r.source = "lab.csv";
  DiagnoseOptions o;
  auto resolved = [&] {
    std::vector<double> g(3, 0.0);
    resolve_geometry(r, o, &g[0], &g[1], &g[2]);
    return g;
  };
  CHECK_THROWS_WITH_AS(resolved(), doctest::Contains("lab.csv: no geometry"), MeasuredError);
  r.has_geometry = true;
  r.D_mm = 160.0;
  r.d_mm = 70.0;
  r.s_mm = 75.0;
  CHECK(resolved() == std::vector<double>{160.0, 70.0, 75.0});
  o.D_mm = 250.0;
  o.d_mm = 80.0;
  o.s_mm = 200.0;
  CHECK(resolved() == std::vector<double>{250.0, 80.0, 200.0});
}

TEST_CASE("make_theory_model: the basic method at one screw, exact between its speed nodes") {
  TheoryParams p;  // basic: psi 0.25, k_n 1, c0 4, rho 1050, L 4 m
  const Table t = make_theory_model(p, 160.0, 70.0, 75.0, 80.0, 16);
  REQUIRE(t.axes.size() >= 4);
  const std::vector<double>& n = t.axes.back().values;
  REQUIRE(n.size() == 17);
  CHECK(n.front() == 0.0);
  CHECK(n.back() == 80.0);
  // Paper Eq. 1-2 by hand: Q = psi rho (pi D^2 / 4) s n, P = c0 Q g L.
  const SpeedCurve c = SpeedCurve::from_table(t, 160.0, 70.0, 75.0);
  for (double rpm : {5.0, 27.3, 50.0, 79.9}) {
    CAPTURE(rpm);
    const double Q_kg_s = 0.25 * 1050.0 * 3.14159265358979323846 * 0.16 * 0.16 / 4.0 * 0.075 * rpm / 60.0;
    double Q = 0.0, P = 0.0;
    c.predict(rpm, &Q, &P);
    CHECK(Q == doctest::Approx(Q_kg_s * 3.6).epsilon(1e-9));
    CHECK(P == doctest::Approx(4.0 * Q_kg_s * 9.81 * 4.0 / 1000.0).epsilon(1e-9));  // g = 9.81 (units.hpp)
  }
  CHECK_THROWS_AS(make_theory_model(p, 160.0, 70.0, 75.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(make_theory_model(p, 160.0, 70.0, 75.0, 80.0, 1), std::invalid_argument);
  p.psi = 1.5;
  CHECK_THROWS_AS(make_theory_model(p, 160.0, 70.0, 75.0, 80.0), std::invalid_argument);
}
