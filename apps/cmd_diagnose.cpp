// auger diagnose: what the model gets wrong, the named cause, the extended model and its gain.
// auger make-measured: hidden-effect records for tests and demonstrations.
// auger diagnose-bench: a day of plant data at 10 Hz, generated and diagnosed, timed; --suite
// the harder test set; --compare-solvers the fits' two inner solvers on the suite's records.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/diagnosis/bench_suite.hpp"
#include "auger/diagnosis/diagnose.hpp"
#include "auger/diagnosis/effects_fit.hpp"
#include "auger/diagnosis/generator.hpp"
#include "auger/diagnosis/report.hpp"
#include "auger/estimator/theory.hpp"
#include "auger/estimator/theory_table.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

void parse_geometry(const std::string& text, double* D, double* d, double* s) {
  if (text.empty()) return;
  double v[3];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) != 3 || !(v[0] > 0.0) ||
      !(v[1] >= 0.0) || !(v[2] > 0.0))
    throw std::invalid_argument("--geometry: '" + text + "' is not D,d,s in mm (e.g. 160,60,160)");
  *D = v[0];
  *d = v[1];
  *s = v[2];
}

struct TheoryOptions {
  std::string method;
  double psi = 0.25, c0 = 4.0, k_n = 1.0, lambda = 4.0, K = 0.3, Fm = 1.4;
  double L_m = 4.0, rho_kg_m3 = 1050.0;
};

TheoryParams theory_params(const TheoryOptions& o) {
  TheoryParams p;
  if (!theory_method_from_name(o.method.c_str(), &p.method))
    throw std::invalid_argument("--theory: '" + o.method + "' is not basic, iso7119 or cema");
  p.psi = p.psi_iso = o.psi;
  p.c0 = o.c0;
  p.k_n = o.k_n;
  p.lambda = o.lambda;
  p.K = o.K;
  p.Fm = o.Fm;
  p.length_m = o.L_m;
  p.bulk_density_kg_m3 = o.rho_kg_m3;
  return p;
}

std::string default_extended(const std::string& json) {
  const std::size_t dot = json.rfind('.');
  const std::size_t slash = json.rfind('/');
  const std::string stem = dot != std::string::npos && (slash == std::string::npos || dot > slash) ? json.substr(0, dot) : json;
  return stem + ".extended.augtab";
}

void print_diagnosis(const diagnosis::Diagnosis& dg) {
  std::printf("cause: %s\n%s\n", dg.cause.c_str(), dg.evidence.c_str());
  for (const auto& e : dg.effects) {
    std::printf("  %s:", e.name.c_str());
    for (const auto& p : e.params) std::printf(" %s=%.4g [%.4g, %.4g]", p.name.c_str(), p.value, p.lo, p.hi);
    std::printf("\n");
  }
  for (const auto& a : dg.alternatives) {
    std::printf("  alternative (score %.4g, implausibility %.3g):", a.score, a.implausibility);
    for (const auto& e : a.effects) {
      std::printf(" %s", e.name.c_str());
      for (const auto& p : e.params) std::printf(" %s=%.4g", p.name.c_str(), p.value);
    }
    std::printf("\n");
  }
  if (!dg.separating_test.empty()) std::printf("  to tell them apart: %s\n", dg.separating_test.c_str());
  std::printf("fit      Q rmse %.4g -> %.4g t/h, P rmse %.4g -> %.4g kW\n", dg.fit.Q_before_tph, dg.fit.Q_after_tph,
              dg.fit.P_before_kW, dg.fit.P_after_kW);
  std::printf("hold-out Q rmse %.4g -> %.4g t/h, P rmse %.4g -> %.4g kW (last %.0f %% in time, never fitted)\n",
              dg.holdout.Q_before_tph, dg.holdout.Q_after_tph, dg.holdout.P_before_kW, dg.holdout.P_after_kW,
              100.0 * dg.holdout_fraction);
  if (dg.excluded.standstill + dg.excluded.outside_grid + dg.excluded.outliers > 0)
    std::printf("left out: %zu samples at standstill, %zu at speeds outside the model's grid, %zu isolated spikes\n",
                dg.excluded.standstill, dg.excluded.outside_grid, dg.excluded.outliers);
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << text;
  if (!out) throw std::runtime_error(path + ": write failed");
}

struct DiagnoseCli {
  std::string table, measured, geometry, json, report, extended;
  TheoryOptions theory;
  diagnosis::DiagnoseOptions options;
};

void run_diagnose(const DiagnoseCli& c) {
  if (c.table.empty() == c.theory.method.empty())
    throw std::invalid_argument("give the model as one of --table FILE or --theory METHOD");
  diagnosis::DiagnoseOptions o = c.options;
  parse_geometry(c.geometry, &o.D_mm, &o.d_mm, &o.s_mm);
  // The outputs never replace an input (nor each other).
  const std::string extended = c.extended.empty() ? default_extended(c.json) : c.extended;
  refuse_overwriting_inputs(c.json, "--json", {{"--measured", c.measured}, {"--table", c.table}});
  refuse_overwriting_inputs(extended, "--extended",
                            {{"--measured", c.measured}, {"--table", c.table}, {"--json", c.json}});
  const diagnosis::MeasuredRecord rec = diagnosis::load_measured(c.measured);
  if (rec.duplicates_dropped > 0)
    std::fprintf(stderr, "warning: %s: %zu samples repeated the one before them exactly and were left out\n",
                 c.measured.c_str(), rec.duplicates_dropped);
  Table model;
  std::string model_name = c.table;
  if (!c.table.empty()) {
    model = load_table(c.table);
  } else {
    double D = 0.0, d = 0.0, s = 0.0;
    diagnosis::resolve_geometry(rec, o, &D, &d, &s);
    double n_max = 0.0;
    for (double n : rec.n_rpm) n_max = std::max(n_max, n);
    const TheoryParams p = theory_params(c.theory);
    model = diagnosis::make_theory_model(p, D, d, s, std::ceil(n_max * 1.05 + 1.0));
    model_name = theory_source(p);
  }
  diagnosis::Diagnosis dg = diagnosis::diagnose(model, rec, o);
  dg.extended_model = extended;
  save_table(diagnosis::extended_model(model, dg), dg.extended_model);
  write_file(c.json, diagnosis::diagnosis_json(dg));
  print_diagnosis(dg);
  std::printf("extended model: %s\njson: %s\n", dg.extended_model.c_str(), c.json.c_str());
  if (!c.report.empty()) {
    diagnosis::ReportInfo info;
    info.model_name = model_name;
    info.measured_name = c.measured;
    const bool plots = diagnosis::write_report(c.report, model, rec, o, dg, info);
    std::printf("report: %s/report.md%s\n", c.report.c_str(), plots ? "" : " (gnuplot failed: no plots)");
  }
}

struct MakeCli {
  std::string table, out, geometry;
  std::vector<std::string> effects, shapes;
  diagnosis::GeneratorConfig config;
};

diagnosis::MeasuredRecord run_generator(const MakeCli& c, Table* model_out) {
  const Table model = load_table(c.table);
  diagnosis::GeneratorConfig g = c.config;
  parse_geometry(c.geometry, &g.D_mm, &g.d_mm, &g.s_mm);
  if (g.D_mm <= 0.0) {  // a table of one screw: take its geometry
    const int a[3] = {model.find_axis("D_mm"), model.find_axis("d_mm"), model.find_axis("s_mm")};
    double* dst[3] = {&g.D_mm, &g.d_mm, &g.s_mm};
    for (int k = 0; k < 3; ++k) {
      if (a[k] < 0 || model.axes[static_cast<std::size_t>(a[k])].values.size() != 1)
        throw std::invalid_argument("--geometry D,d,s is needed: the table holds more than one screw");
      *dst[k] = model.axes[static_cast<std::size_t>(a[k])].values[0];
    }
  }
  for (const std::string& e : c.effects) {
    Effect effect;
    if (parse_effect(e.data(), e.size(), &effect) != Status::kOk || g.effects.add(effect) != Status::kOk)
      throw std::invalid_argument("--effect '" + e + "': not 'name p=v ...' with every parameter of a catalogue effect");
  }
  for (const std::string& s : c.shapes) g.shapes.push_back(diagnosis::parse_shape(s));
  const diagnosis::SpeedCurve curve = diagnosis::SpeedCurve::from_table(model, g.D_mm, g.d_mm, g.s_mm);
  if (model_out != nullptr) *model_out = model;
  return diagnosis::generate_measured(curve, g);
}

void add_generator_options(CLI::App* cmd, MakeCli& c) {
  cmd->add_option("--table", c.table, "model table (.csv or .augtab) that the plant follows")->required();
  cmd->add_option("--geometry", c.geometry, "D,d,s in mm (needed when the table holds several screws)");
  cmd->add_option("--effect", c.effects, "hidden effect in the catalogue's form, e.g. \"inlet_limit n_c_rpm=52 beta=0.3\"");
  cmd->add_option("--shape", c.shapes,
                  "hidden effect of another shape: \"smooth_knee n_c_rpm= beta= width_rpm=\", "
                  "\"curved_wear w_per_kh= exponent=\", \"ramp_change t0_s= m= ramp_s=\"");
  cmd->add_option("--seed", c.config.seed, "random seed")->capture_default_str();
  cmd->add_option("--sessions", c.config.sessions, "runs over the conveyor's life")->capture_default_str();
  cmd->add_option("--session-s", c.config.session_s, "length of one run, s")->capture_default_str();
  cmd->add_option("--gap-s", c.config.gap_s, "time between runs, s")->capture_default_str();
  cmd->add_option("--rate-hz", c.config.rate_hz, "sampling rate")->capture_default_str();
  cmd->add_option("--hours-start", c.config.hours_start, "operating hours at the start")->capture_default_str();
  cmd->add_option("--hours-span", c.config.hours_span, "operating hours from the first run to the last")->capture_default_str();
  cmd->add_option("--n-min-rpm", c.config.n_min_rpm, "lowest speed step (0: a quarter of the top speed)");
  cmd->add_option("--n-max-rpm", c.config.n_max_rpm, "highest speed step (0: the table's top speed)");
  cmd->add_option("--noise-q", c.config.noise_Q, "weigher noise, relative")->capture_default_str();
  cmd->add_option("--noise-p", c.config.noise_P, "power meter noise, relative")->capture_default_str();
  cmd->add_option("--drift", c.config.drift, "bulk-density drift, relative")->capture_default_str();
  cmd->add_option("--drift-time-s", c.config.drift_time_s, "drift correlation time, s")->capture_default_str();
}

void add_selection_options(CLI::App* cmd, diagnosis::DiagnoseOptions& o) {
  cmd->add_option("--holdout", o.holdout_fraction, "last fraction of the record in time kept out of the fit")->capture_default_str();
  cmd->add_option("--max-effects", o.selection.max_effects, "effects named at most")->capture_default_str();
  cmd->add_option("--min-effect", o.selection.min_effect, "smallest RMS relative change worth naming")->capture_default_str();
  cmd->add_option("--penalty", o.selection.penalty_per_param, "held-out score penalty per parameter")->capture_default_str();
  cmd->add_option("--significance", o.selection.significance,
                  "an added effect's held-out gain in block jackknife errors")->capture_default_str();
  cmd->add_option("--folds", o.selection.folds, "held-out blocks of the fit part")->capture_default_str();
  cmd->add_option("--max-fit-samples", o.max_fit_samples, "longer fit parts are thinned")->capture_default_str();
}

// The suite's records as run_suite makes them, over the table of `c` (its geometry, or the
// table's own screw).
std::vector<diagnosis::SuiteCase> suite_cases(const MakeCli& bench, std::size_t records, std::uint64_t seed,
                                              Table* model) {
  MakeCli c = bench;
  c.config.sessions = 1;
  c.config.session_s = 10.0;
  c.config.rate_hz = 1.0;
  run_generator(c, model);  // resolves the geometry and checks the table
  diagnosis::GeneratorConfig g = c.config;
  parse_geometry(c.geometry, &g.D_mm, &g.d_mm, &g.s_mm);
  if (g.D_mm <= 0.0) {
    g.D_mm = model->axes[static_cast<std::size_t>(model->find_axis("D_mm"))].values[0];
    g.d_mm = model->axes[static_cast<std::size_t>(model->find_axis("d_mm"))].values[0];
    g.s_mm = model->axes[static_cast<std::size_t>(model->find_axis("s_mm"))].values[0];
  }
  g.gap_s = 86400.0;
  const diagnosis::SpeedCurve curve = diagnosis::SpeedCurve::from_table(*model, g.D_mm, g.d_mm, g.s_mm);
  return diagnosis::make_suite(records, seed, curve, g);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

// Times and final scores of the two inner solvers over one kind of fit.
struct SolverTally {
  struct Diff {
    double d;  // our score minus Eigen's: > 0 where Eigen's is lower
    std::size_t record;
    std::string candidate;
  };
  std::vector<double> t_own, t_eigen;
  std::vector<Diff> diffs;
  std::size_t failed_own = 0, failed_eigen = 0;

  // Fits with both solvers, one after the other, the order alternating so that the machine's
  // load falls on both alike.
  void fit(const diagnosis::FitData& fd, const diagnosis::Candidate& c, const std::vector<std::uint8_t>& active,
           const EffectSet* start, bool quick, std::size_t record, diagnosis::FitResult* own = nullptr) {
    using Clock = std::chrono::steady_clock;
    diagnosis::FitResult f[2];
    double secs[2] = {0.0, 0.0};
    const bool eigen_first = t_own.size() % 2 == 1;
    for (int pass = 0; pass < 2; ++pass) {
      const int which = (pass == 0) == eigen_first ? 1 : 0;  // 0: ours, 1: Eigen's
      const auto t0 = Clock::now();
      f[which] = diagnosis::fit_candidate(fd, c, active, start, quick,
                                          which == 1 ? diagnosis::Solver::kEigen : diagnosis::Solver::kOwn);
      secs[which] = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    t_own.push_back(secs[0]);
    t_eigen.push_back(secs[1]);
    if (!f[0].ok) ++failed_own;
    if (!f[1].ok) ++failed_eigen;
    if (f[0].ok && f[1].ok) diffs.push_back({f[0].score() - f[1].score(), record, c.label()});
    if (own != nullptr) *own = f[0];
  }

  void print(const char* title, const std::vector<diagnosis::SuiteCase>& cases) {
    double sum_own = 0.0, sum_eigen = 0.0;
    for (double t : t_own) sum_own += t;
    for (double t : t_eigen) sum_eigen += t;
    std::size_t eigen_lower = 0, own_lower = 0, equal = 0;
    for (const Diff& d : diffs) {
      if (d.d > 1e-4) ++eigen_lower;
      else if (d.d < -1e-4) ++own_lower;
      else ++equal;
    }
    const double n = std::max<double>(1.0, static_cast<double>(diffs.size()));
    std::printf("%s\n  fits: %zu per solver (%zu compared; failed: ours %zu, Eigen %zu)\n", title, t_own.size(),
                diffs.size(), failed_own, failed_eigen);
    std::printf("  time, ours:  total %.2f s, median %.3f ms per fit\n", sum_own, 1e3 * median_of(t_own));
    std::printf("  time, Eigen: total %.2f s, median %.3f ms per fit\n", sum_eigen, 1e3 * median_of(t_eigen));
    std::printf("  Eigen / ours: total %.3f, median %.3f\n", sum_eigen / std::max(sum_own, 1e-300),
                median_of(t_eigen) / std::max(median_of(t_own), 1e-300));
    std::printf("  score (0.5 ln mse_Q + 0.5 ln mse_P) lower by more than 1e-4: Eigen %.1f %% (%zu), ours %.1f %% "
                "(%zu); equal within 1e-4: %.1f %% (%zu)\n",
                100.0 * static_cast<double>(eigen_lower) / n, eigen_lower, 100.0 * static_cast<double>(own_lower) / n,
                own_lower, 100.0 * static_cast<double>(equal) / n, equal);
    std::sort(diffs.begin(), diffs.end(), [](const Diff& a, const Diff& b) { return a.d > b.d; });
    std::printf("  largest differences, Eigen lower (ours - Eigen):\n");
    for (std::size_t k = 0; k < std::min<std::size_t>(5, diffs.size()) && diffs[k].d > 1e-4; ++k)
      std::printf("    %+.5f  %s | %s\n", diffs[k].d, cases[diffs[k].record].label.c_str(), diffs[k].candidate.c_str());
    std::printf("  largest differences, ours lower (ours - Eigen):\n");
    for (std::size_t k = 0; k < std::min<std::size_t>(5, diffs.size()) && diffs[diffs.size() - 1 - k].d < -1e-4; ++k) {
      const Diff& d = diffs[diffs.size() - 1 - k];
      std::printf("    %+.5f  %s | %s\n", d.d, cases[d.record].label.c_str(), d.candidate.c_str());
    }
  }
};

// --compare-solvers: every record of the suite prepared as diagnose() prepares its fit part, a
// fixed list of candidates (each applicable catalogue effect alone in each of its variants, and
// the record's true set) fitted from the same start by both inner solvers (full fits); then each
// refitted quickly from our full fit without a fold of held-out blocks, as the selection's
// cross-validation does many times per candidate (quick refits).
void compare_solvers(const Table& model, const std::vector<diagnosis::SuiteCase>& cases,
                     const diagnosis::DiagnoseOptions& o) {
  SolverTally full, quick;
  std::size_t records_used = 0, skipped = 0;
  EffectSet fixed;
  for (const auto& kv : model.metadata) {
    if (kv.first != "effect") continue;
    Effect e;
    if (parse_effect(kv.second.data(), kv.second.size(), &e) != Status::kOk || fixed.add(e) != Status::kOk)
      throw std::invalid_argument("model table: effect line '" + kv.second + "' cannot be read");
  }
  for (std::size_t r = 0; r < cases.size(); ++r) {
    if (r % 10 == 0) std::fprintf(stderr, "record %zu of %zu, %zu full fits so far\n", r, cases.size(), full.t_own.size());
    const diagnosis::SuiteCase& sc = cases[r];
    const diagnosis::SpeedCurve curve =
        diagnosis::SpeedCurve::from_table(model, sc.config.D_mm, sc.config.d_mm, sc.config.s_mm);
    diagnosis::Excluded excluded;
    const diagnosis::MeasuredRecord rec =
        diagnosis::usable_samples(diagnosis::generate_measured(curve, sc.config), curve, &excluded);
    // The fit part and its thinning exactly as diagnose() makes them.
    const std::size_t N = rec.size();
    const double t_split =
        N == 0 ? 0.0 : rec.t_s.front() + (1.0 - o.holdout_fraction) * (rec.t_s.back() - rec.t_s.front());
    const auto n_fit =
        static_cast<std::size_t>(std::lower_bound(rec.t_s.begin(), rec.t_s.end(), t_split) - rec.t_s.begin());
    if (N < 50 || n_fit < 40 || N - n_fit < 10) {
      ++skipped;
      continue;
    }
    const std::size_t stride =
        std::max<std::size_t>(1, (n_fit + o.max_fit_samples - 1) / std::max<std::size_t>(o.max_fit_samples, 1));
    const diagnosis::FitData fd = diagnosis::make_fit_data(rec, curve, fixed, 0, n_fit, stride);
    const std::vector<std::uint8_t> active(fd.size(), 1);
    // The selection's first fold: 15 contiguous blocks, every fifth one held out.
    std::vector<std::uint8_t> train = active;
    for (std::size_t i = 0; i < fd.size(); ++i)
      if ((i * 15 / fd.size()) % 5 == 0) train[i] = 0;
    ++records_used;
    std::vector<diagnosis::Candidate> list;
    for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
      const auto kind = static_cast<EffectKind>(k);
      if (!diagnosis::applicable(fd, kind)) continue;
      for (const diagnosis::Term& t : diagnosis::terms_of(kind)) list.push_back({{t}});
    }
    diagnosis::Candidate truth;
    for (const std::string& name : sc.truth) {
      EffectKind kind;
      if (effect_kind_from_name(name.data(), name.size(), &kind)) truth.terms.push_back(diagnosis::terms_of(kind)[0]);
    }
    const bool listed = std::any_of(list.begin(), list.end(), [&](const diagnosis::Candidate& c) {
      return c.label() == truth.label();
    });
    if (!truth.terms.empty() && !listed) list.push_back(truth);
    for (const diagnosis::Candidate& c : list) {
      diagnosis::FitResult own;
      full.fit(fd, c, active, nullptr, false, r, &own);
      if (own.ok) quick.fit(fd, c, train, &own.effects, true, r);
    }
  }
  std::printf("records: %zu (%zu skipped: too few samples)\n", records_used, skipped);
  full.print("full fits (quick=false, from the catalogue's starts):", cases);
  quick.print("quick refits (quick=true, from our full fit, a fold of 3 of 15 blocks held out):", cases);
}

}  // namespace

void register_diagnose_commands(CLI::App& app) {
  static DiagnoseCli dc;
  CLI::App* diag = app.add_subcommand("diagnose", "Name what the model gets wrong, fit it, write the extended model");
  diag->add_option("--table", dc.table, "the model: a table (.csv or .augtab) of any origin");
  diag->add_option("--theory", dc.theory.method, "the model: a theoretical method (basic, iso7119, cema)");
  diag->add_option("--psi", dc.theory.psi, "theory: filling rate")->capture_default_str();
  diag->add_option("--c0", dc.theory.c0, "theory (basic): progress resistance")->capture_default_str();
  diag->add_option("--kn", dc.theory.k_n, "theory: inclination coefficient")->capture_default_str();
  diag->add_option("--lambda", dc.theory.lambda, "theory (ISO 7119): progress resistance")->capture_default_str();
  diag->add_option("--K", dc.theory.K, "theory (CEMA): trough loading")->capture_default_str();
  diag->add_option("--Fm", dc.theory.Fm, "theory (CEMA): material factor")->capture_default_str();
  diag->add_option("--L", dc.theory.L_m, "theory: conveyor length, m")->capture_default_str();
  diag->add_option("--rho", dc.theory.rho_kg_m3, "theory: bulk density, kg/m3")->capture_default_str();
  diag->add_option("--measured", dc.measured, "measured record: CSV (DESIGN.md) or the logger's SQLite database")->required();
  diag->add_option("--geometry", dc.geometry, "D,d,s in mm when the record has no geometry");
  diag->add_option("--json", dc.json, "result (DESIGN.md JSON)")->required();
  diag->add_option("--report", dc.report, "folder for the Markdown report with plots");
  diag->add_option("--extended", dc.extended, "extended model to write (.augtab, or .csv); default next to the JSON");
  add_selection_options(diag, dc.options);
  diag->callback([] { run_diagnose(dc); });

  static MakeCli mc;
  CLI::App* make = app.add_subcommand("make-measured", "Make a measured record from a table plus hidden effects");
  add_generator_options(make, mc);
  make->add_option("--out", mc.out, "measured-data CSV to write")->required();
  make->callback([] {
    const diagnosis::MeasuredRecord r = run_generator(mc, nullptr);
    diagnosis::save_measured_csv(r, mc.out);
    std::printf("%s: %zu samples over %.1f h (%.0f operating hours)\n", mc.out.c_str(), r.size(),
                (r.t_s.back() - r.t_s.front()) / 3600.0, r.hours.back() - r.hours.front());
  });

  static MakeCli bc;
  static diagnosis::DiagnoseOptions bo;
  bc.config.sessions = 1;
  bc.config.session_s = 86400.0;
  bc.config.rate_hz = 10.0;
  bc.config.hours_span = 0.0;
  CLI::App* bench = app.add_subcommand("diagnose-bench",
                                       "Benchmark: generate a record (default a day at 10 Hz) and time its diagnosis");
  add_generator_options(bench, bc);
  add_selection_options(bench, bo);
  static bool suite = false;
  static std::size_t suite_records = 240, suite_threads = 2;
  static std::uint64_t suite_seed = 1;
  bench->add_flag("--suite", suite,
                  "the harder test set instead: records of 1-3 effects off the catalogue's forms, drift, short "
                  "records, gaps, spikes, missing columns; prints the confusion matrix and the rates");
  static bool compare = false;
  bench->add_flag("--compare-solvers", compare,
                  "the fits' inner solvers compared on the harder set's records: ours against Eigen's "
                  "Levenberg-Marquardt, each catalogue effect alone and the true set, same starts; prints "
                  "times and scores");
  bench->add_option("--records", suite_records, "--suite, --compare-solvers: records")->capture_default_str();
  bench->add_option("--suite-seed", suite_seed, "--suite, --compare-solvers: seed of the set")->capture_default_str();
  bench->add_option("--threads", suite_threads, "--suite: threads")->capture_default_str();
  bench->callback([] {
    if (compare) {
      Table model;
      const auto cases = suite_cases(bc, suite_records, suite_seed, &model);
      compare_solvers(model, cases, bo);
      return;
    }
    if (suite) {
      Table model;
      const auto cases = suite_cases(bc, suite_records, suite_seed, &model);
      const auto summary = diagnosis::run_suite(model, cases, bo, suite_threads);
      std::printf("%s", diagnosis::format_suite(summary, cases).c_str());
      return;
    }
    Table model;
    const auto t0 = std::chrono::steady_clock::now();
    const diagnosis::MeasuredRecord r = run_generator(bc, &model);
    const auto t1 = std::chrono::steady_clock::now();
    const diagnosis::Diagnosis dg = diagnosis::diagnose(model, r, bo);
    const auto t2 = std::chrono::steady_clock::now();
    print_diagnosis(dg);
    std::printf("samples: %zu (fit part thinned to every %zu.)\ngenerate: %.2f s\ndiagnose: %.2f s\n", r.size(),
                dg.stride, std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
  });
}

}  // namespace auger::cli
