// The diagnosis's table of effects (effect_descriptor): one row per EffectKind in kind order, and
// each row consistent with the estimator's catalogue entry (variants, bend and grid parameters
// within its parameters), its separating tests ranked one text a rank, its boxes and plausible
// ranges non-empty on a record, its sentence and its suite draw usable.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <string>

#include "auger/diagnosis/bench_suite.hpp"
#include "auger/diagnosis/effect_descriptor.hpp"
#include "support.hpp"

using namespace auger;
using namespace auger::diagnosis;
using namespace auger::diagnosis::test;

namespace {

constexpr std::size_t kKinds = static_cast<std::size_t>(EffectKind::kCount);

EffectKind kind_at(std::size_t k) { return static_cast<EffectKind>(k); }

unsigned all_params(EffectKind kind) { return (1u << effect_spec(kind).param_count) - 1u; }

}  // namespace

TEST_CASE("descriptor: one row per effect kind, in kind order") {
  REQUIRE(effect_descriptor_count() == kKinds);
  for (std::size_t k = 0; k < kKinds; ++k) {
    const EffectDescriptor& row = effect_descriptor(kind_at(k));
    CAPTURE(effect_spec(kind_at(k)).name);
    CHECK(row.kind == kind_at(k));
    CHECK(&row.spec() == &effect_spec(kind_at(k)));
    CHECK((row.bounds != nullptr));
    CHECK((row.plausible != nullptr));
    CHECK((row.evidence != nullptr));
  }
}

TEST_CASE("descriptor: variants, bend and grid parameters lie within the catalogue's parameters") {
  for (std::size_t k = 0; k < kKinds; ++k) {
    const EffectKind kind = kind_at(k);
    const EffectDescriptor& row = effect_descriptor(kind);
    CAPTURE(effect_spec(kind).name);
    const std::vector<Term> terms = terms_of(kind);
    REQUIRE(!terms.empty());
    // The catalogue's form first: it is what the pairs and the suite's truth are made of.
    CHECK((terms.front().free_mask & row.bend_mask) == 0);
    for (std::size_t a = 0; a < terms.size(); ++a) {
      CHECK(terms[a].kind == kind);
      CHECK(terms[a].free_mask != 0);
      CHECK((terms[a].free_mask & ~all_params(kind)) == 0);
      // A grid parameter is free in every variant (the profiles move it).
      if (row.grid != GridParam::kNone) CHECK((terms[a].free_mask & 0x1u) != 0);
      for (std::size_t b = a + 1; b < terms.size(); ++b) CHECK(terms[a].free_mask != terms[b].free_mask);
    }
    if (row.bend_mask != 0) {
      CHECK((row.bend_mask & (row.bend_mask - 1u)) == 0);  // one parameter
      CHECK((row.bend_mask & all_params(kind)) != 0);
      CHECK((terms.back().free_mask & row.bend_mask) != 0);  // some variant frees it
    }
    if (row.grid == GridParam::kStepTime || row.grid == GridParam::kDelay) CHECK(effect_spec(kind).param_count >= 2);
  }
}

TEST_CASE("descriptor: separating tests, one text per rank, about other kinds") {
  std::map<int, std::string> text_of;
  std::map<std::string, int> rank_of;
  for (std::size_t k = 0; k < kKinds; ++k) {
    CAPTURE(effect_spec(kind_at(k)).name);
    bool ended = false;
    for (const SeparatingTest& t : effect_descriptor(kind_at(k)).separating) {
      if (t.text == nullptr) {
        ended = true;
        continue;
      }
      CHECK(!ended);  // no test after the end of the list
      CHECK(t.with != kind_at(k));
      CHECK(t.unless != kind_at(k));
      CHECK((t.with == EffectKind::kCount || t.with != t.unless));
      CHECK(text_of.emplace(t.rank, t.text).first->second == t.text);
      rank_of[t.text] = t.rank;
    }
  }
  // Where a test applies (its effect and `with` told apart, nothing else), the one proposed is
  // of its rank or a lower one.
  for (std::size_t k = 0; k < kKinds; ++k)
    for (const SeparatingTest& t : effect_descriptor(kind_at(k)).separating) {
      if (t.text == nullptr) break;
      std::vector<std::string> a = {effect_spec(kind_at(k)).name};
      if (t.with != EffectKind::kCount) a.push_back(effect_spec(t.with).name);
      const std::string got = separating_test(a, {});
      CAPTURE(got);
      REQUIRE(rank_of.count(got) == 1);
      CHECK(rank_of[got] <= t.rank);
    }
  // The exceptions and pairs of the ranks: a feed head against a fuller trough is told apart by
  // an empty and a full hopper, not by filling it; with a hopper shear beside it, by filling it.
  auto says = [](const std::vector<std::string>& a, const std::vector<std::string>& b, const char* words) {
    return separating_test(a, b).find(words) != std::string::npos;
  };
  CHECK(says({"feed_head"}, {"fill_level"}, "nearly empty and nearly full"));
  CHECK(says({"feed_head", "hopper_shear"}, {"fill_level"}, "filled from low to full"));
  CHECK(says({"drive_losses"}, {"fill_level"}, "a fuller trough or a feed head does not"));
  CHECK(says({"scale_lag"}, {"inlet_limit"}, "step up and back down"));
  CHECK(says({"scale_lag"}, {}, "held a few minutes: a lag shows only"));
  CHECK(separating_test({"fill_level"}, {"fill_level"}).empty());
  CHECK(says({"fill_level"}, {}, "runs at the speeds and levels where the alternatives' predictions differ most."));
}

TEST_CASE("descriptor: boxes, plausible ranges and sentences on a record") {
  const Table table = synthetic_table();
  const GeneratorConfig g = test_config(5);
  const SpeedCurve curve = SpeedCurve::from_table(table, g.D_mm, g.d_mm, g.s_mm);
  const MeasuredRecord rec = generate_measured(curve, g);
  const FitData d = make_fit_data(rec, curve, EffectSet(), 0, rec.size(), 1);
  RecordRanges r;
  r.n_min = *std::min_element(d.n_rpm.begin(), d.n_rpm.end());
  r.n_max = *std::max_element(d.n_rpm.begin(), d.n_rpm.end());
  r.h_max = d.h_span;
  r.t_min = d.t_s.front();
  r.t_max = d.t_s.back();
  for (std::size_t k = 0; k < kKinds; ++k) {
    const EffectKind kind = kind_at(k);
    const EffectDescriptor& row = effect_descriptor(kind);
    const EffectSpec& spec = effect_spec(kind);
    CAPTURE(spec.name);
    CHECK(applicable(d, kind));  // the record has a level and hours that change
    for (std::size_t i = 0; i < spec.param_count; ++i) {
      CAPTURE(i);
      ParamBox box;
      box.lo = -1e300;
      box.hi = 1e300;
      row.bounds(d, r, i, &box);
      CHECK(box.lo < box.hi);
      CHECK(box.typical > 0.0);
      double lo = 0.0, hi = 0.0;
      if (plausible_range(d, kind, i, &lo, &hi)) CHECK(lo < hi);
    }
    Effect e;
    e.kind = kind;
    for (std::size_t i = 0; i < spec.param_count; ++i) e.params[i] = spec.neutral[i];
    CHECK(implausibility(d, e) >= 0.0);
    const std::string sentence = row.evidence(e, d);
    CHECK(!sentence.empty());
    CHECK(sentence.back() == '.');
  }
}

TEST_CASE("descriptor: the suite's draws hide the row's effect, or a shape named after it") {
  for (std::size_t k = 0; k < kKinds; ++k) {
    const EffectKind kind = kind_at(k);
    const EffectDescriptor& row = effect_descriptor(kind);
    CAPTURE(effect_spec(kind).name);
    for (const EffectKind other : row.suite_not_with) CHECK(other != kind);
    if (row.suite_draw == nullptr) continue;
    for (const bool off_form : {false, true}) {
      GeneratorConfig g = test_config(1);
      SuiteDraw draw(17 + k, &g, 120.0, 5.0, 0.3);
      draw.T_end_s = record_end_s(g);
      const std::string suffix = row.suite_draw(draw, off_form);
      CHECK(g.effects.count + g.shapes.size() == 1);
      if (g.effects.count == 1) {
        CHECK(g.effects.items[0].kind == kind);
        CHECK(suffix.empty());
        CHECK(effect_problem(g.effects.items[0]) == nullptr);
      } else {
        CHECK(std::string(shape_catalogue_name(g.shapes.front().kind)) == effect_spec(kind).name);
        CHECK(!suffix.empty());
      }
    }
  }
}
