// The harder test set (bench_suite): a subset in CI, the whole set with AUGER_DIAG_SUITE=N
// records (`auger diagnose-bench --suite` runs it from the command line). Prints the rates and
// the confusion matrix; holds the exact-name and false-alarm rates at the floors reached.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>

#include "auger/diagnosis/bench_suite.hpp"
#include "support.hpp"

using namespace auger;
using namespace auger::diagnosis;
using namespace auger::diagnosis::test;

TEST_CASE("suite: exact names, false alarms, ambiguity on records off the catalogue's forms") {
  const char* env = std::getenv("AUGER_DIAG_SUITE");
  const std::size_t records = env != nullptr && std::atoi(env) > 0 ? static_cast<std::size_t>(std::atoi(env)) : 60;
  const Table table = synthetic_table();
  GeneratorConfig g = test_config(1);
  const SpeedCurve curve = SpeedCurve::from_table(table, g.D_mm, g.d_mm, g.s_mm);
  // Another draw of the suite (AUGER_DIAG_SUITE_SEED) checks that the selection was not tuned
  // to the records of the first.
  const char* seed = std::getenv("AUGER_DIAG_SUITE_SEED");
  std::vector<SuiteCase> cases = make_suite(records, seed != nullptr ? std::strtoull(seed, nullptr, 10) : 1, curve, g);
  if (const char* one = std::getenv("AUGER_DIAG_CASE")) cases = {cases.at(static_cast<std::size_t>(std::atoi(one)))};
  DiagnoseOptions options;
  // Calibration by hand: AUGER_DIAG_Z sets the significance of an added effect's gain.
  if (const char* z = std::getenv("AUGER_DIAG_Z")) options.selection.significance = std::atof(z);
  const SuiteSummary s = run_suite(table, cases, options, 2);
  if (std::getenv("AUGER_DIAG_CASE") != nullptr) {
    // One case by hand: every candidate the selection tried, to see why it chose as it did.
    const Diagnosis d = diagnose(table, generate_measured(curve, cases.front().config), options);
    for (const CandidateScore& c : d.selection.tried)
      std::printf("  step %zu %-60s fit %8.4f cv %8.4f size %.4f%s\n", c.step, c.label.c_str(), c.fit_score,
                  c.cv_score, c.effect_size, c.accepted ? " accepted" : "");
    for (const NamedEffect& e : d.effects) {
      std::printf("  named %s", e.name.c_str());
      for (const NamedParam& p : e.params) std::printf(" %s=%.4g [%.4g, %.4g]", p.name.c_str(), p.value, p.lo, p.hi);
      std::printf("\n");
    }
  }
  std::printf("%s", format_suite(s, cases).c_str());
  const double exact = static_cast<double>(s.exact) / static_cast<double>(s.records);
  const double alarms = s.clean ? static_cast<double>(s.false_alarms) / static_cast<double>(s.clean) : 0.0;
  CHECK(s.records == cases.size());
  // The bars: exact >= 95 %, false alarms <= 2 %. Reached (docs/diagnosis.md): 240
  // records of each of the suite seeds 1, 2, 3 at 96.2, 95.4, 95.0 % exact, 0 % false alarms;
  // this subset of 60: 96.7 % (58), so one more record may fail before the bar does.
  CHECK(exact >= 0.95);
  CHECK(alarms <= 0.02);
}
