// The diagnosis's harder test set (make_suite, each effect's draws from its row), run and scored
// (run_suite, format_suite).
#include "auger/diagnosis/bench_suite.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <random>
#include <stdexcept>
#include <sstream>
#include <thread>

#include "auger/diagnosis/effect_descriptor.hpp"

namespace auger::diagnosis {
namespace {

Effect make_effect(const std::string& text) {
  Effect e;
  if (parse_effect(text.data(), text.size(), &e) != Status::kOk) throw std::invalid_argument("suite: bad effect " + text);
  return e;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s.empty() ? "none" : s;
}

// Whether the suite hides `kind` in a record that already hides `chosen`: not where the record
// lacks a column it needs, not twice, not beside a kind either row excludes.
bool clashes(EffectKind kind, const std::vector<EffectKind>& chosen, const GeneratorConfig& g) {
  const EffectDescriptor& row = effect_descriptor(kind);
  if ((row.needs & kNeedsHours) != 0 && !g.write_hours) return true;
  if ((row.needs & kNeedsLevel) != 0 && !g.write_level) return true;
  auto excludes = [](const EffectDescriptor& a, EffectKind b) {
    return std::find(std::begin(a.suite_not_with), std::end(a.suite_not_with), b) != std::end(a.suite_not_with);
  };
  for (const EffectKind c : chosen)
    if (c == kind || excludes(row, c) || excludes(effect_descriptor(c), kind)) return true;
  return false;
}

}  // namespace

SuiteDraw::SuiteDraw(std::uint64_t rng_seed, GeneratorConfig* target, double n_max, double mean_Q, double mean_P)
    : rng(rng_seed), config(target), n_max_rpm(n_max), mean_Q_tph(mean_Q), mean_P_kW(mean_P) {}

double SuiteDraw::uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

bool SuiteDraw::coin(double p) { return uniform(0.0, 1.0) < p; }

double SuiteDraw::sign() { return coin(0.5) ? 1.0 : -1.0; }

void SuiteDraw::add(const char* format, double a, double b, double c) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  config->effects.add(make_effect(buf));
}

void SuiteDraw::shape(const char* format, double a, double b, double c) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  config->shapes.push_back(parse_shape(buf));
}

std::vector<SuiteCase> make_suite(std::size_t count, std::uint64_t seed, const SpeedCurve& model,
                                  const GeneratorConfig& base) {
  std::vector<SuiteCase> out;
  const double n_max = base.n_max_rpm > 0.0 ? base.n_max_rpm : model.max_rpm();
  double mean_Q = 0.0, mean_P = 0.0;
  for (int k = 1; k <= 8; ++k) {
    double Q = 0.0, P = 0.0;
    model.predict(n_max * (0.25 + 0.75 * k / 8.0), &Q, &P);
    mean_Q += Q / 8.0;
    mean_P += P / 8.0;
  }
  // The kinds the suite hides, in kind order.
  std::vector<EffectKind> kinds;
  for (std::size_t k = 0; k < effect_descriptor_count(); ++k) {
    const auto kind = static_cast<EffectKind>(k);
    if (effect_descriptor(kind).suite_draw != nullptr) kinds.push_back(kind);
  }
  const std::size_t n_kinds = kinds.size();
  for (std::size_t r = 0; r < count; ++r) {
    SuiteCase c;
    GeneratorConfig& g = c.config;
    SuiteDraw draw(seed * 1000003u + r, &g, n_max, mean_Q, mean_P);
    auto U = [&](double lo, double hi) { return draw.uniform(lo, hi); };
    auto coin = [&](double p) { return draw.coin(p); };
    g = base;
    g.seed = seed * 7919u + r + 1;
    g.effects = EffectSet();
    g.shapes.clear();
    const double kind_draw = U(0.0, 1.0);
    const std::size_t effects = r % 6 == 0 ? 0 : (kind_draw < 0.5 ? 1 : (kind_draw < 0.85 ? 2 : 3));
    g.sessions = effects == 3 ? 6 + static_cast<std::size_t>(U(0.0, 5.0)) : 3 + static_cast<std::size_t>(U(0.0, 8.0));
    const double lengths[] = {150.0, 300.0, 300.0, 600.0};
    g.session_s = lengths[static_cast<std::size_t>(U(0.0, 4.0))];
    if (effects == 3) g.session_s = std::max(g.session_s, 300.0);
    g.drift = U(0.002, 0.01);
    g.noise_Q = U(0.004, 0.01);
    g.noise_P = U(0.015, 0.03);
    g.hours_start = U(200.0, 3000.0);
    g.hours_span = U(1000.0, 4000.0);
    if (coin(0.3)) g.outlier_fraction = U(0.002, 0.006);
    if (coin(0.3)) g.dropouts = 2 + static_cast<std::size_t>(U(0.0, 3.0));
    g.write_level = !coin(0.2);
    g.write_hours = !coin(0.2);
    draw.T_end_s = static_cast<double>(g.sessions - 1) * (g.session_s + g.gap_s) + g.session_s;
    std::vector<EffectKind> picked;
    for (int guard = 0; picked.size() < effects && guard < 100; ++guard) {
      const EffectKind k = kinds[static_cast<std::size_t>(U(0.0, static_cast<double>(n_kinds))) % n_kinds];
      if (!clashes(k, picked, g)) picked.push_back(k);
    }
    // Each effect hidden in its catalogue form or (half of them, where the row has one) in a
    // shape off it.
    std::vector<std::string> tags;
    std::vector<std::string> chosen;
    for (const EffectKind k : picked) {
      const bool off_form = coin(0.5);
      chosen.push_back(effect_spec(k).name);
      tags.push_back(chosen.back() + effect_descriptor(k).suite_draw(draw, off_form));
    }
    std::sort(chosen.begin(), chosen.end());
    c.truth = chosen;
    std::ostringstream label;
    label << "case " << r << ": " << join(tags, " + ") << "; " << g.sessions << " x " << g.session_s << " s";
    if (!g.write_level) label << ", no level";
    if (!g.write_hours) label << ", no hours";
    if (g.outlier_fraction > 0.0) label << ", spikes";
    if (g.dropouts > 0) label << ", dropouts";
    c.label = label.str();
    out.push_back(std::move(c));
  }
  return out;
}

SuiteSummary run_suite(const Table& model, const std::vector<SuiteCase>& cases, const DiagnoseOptions& options,
                       std::size_t threads) {
  SuiteSummary s;
  s.outcomes.resize(cases.size());
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      const SuiteCase& c = cases[i];
      SuiteOutcome& o = s.outcomes[i];
      try {
        const SpeedCurve curve = SpeedCurve::from_table(model, c.config.D_mm, c.config.d_mm, c.config.s_mm);
        const MeasuredRecord rec = generate_measured(curve, c.config);
        const Diagnosis d = diagnose(model, rec, options);
        for (const NamedEffect& e : d.effects) o.named.push_back(e.name);
        std::sort(o.named.begin(), o.named.end());
        for (const NamedAlternative& a : d.alternatives) {
          std::vector<std::string> names;
          for (const NamedEffect& e : a.effects) names.push_back(e.name);
          std::sort(names.begin(), names.end());
          o.alternatives.push_back(names);
        }
      } catch (const std::exception& e) {
        o.error = e.what();
      }
      o.ambiguous = !o.alternatives.empty();
      o.exact = o.error.empty() && (o.named == c.truth ||
                                    std::find(o.alternatives.begin(), o.alternatives.end(), c.truth) != o.alternatives.end());
      o.false_alarm = c.truth.empty() && !o.named.empty();
      for (const std::string& n : o.named)
        o.extra = o.extra || std::find(c.truth.begin(), c.truth.end(), n) == c.truth.end();
      for (const std::string& t : c.truth)
        o.missed = o.missed || std::find(o.named.begin(), o.named.end(), t) == o.named.end();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < std::max<std::size_t>(threads, 1); ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  s.labels = {"none"};
  for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k)
    s.labels.push_back(effect_spec(static_cast<EffectKind>(k)).name);
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < s.labels.size(); ++k) index[s.labels[k]] = k;
  s.confusion.assign(s.labels.size(), std::vector<std::size_t>(s.labels.size(), 0));
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SuiteOutcome& o = s.outcomes[i];
    const std::vector<std::string> truth = cases[i].truth.empty() ? std::vector<std::string>{"none"} : cases[i].truth;
    const std::vector<std::string> named = o.named.empty() ? std::vector<std::string>{"none"} : o.named;
    for (const std::string& t : truth)
      for (const std::string& n : named) ++s.confusion[index[t]][index[n]];
    ++s.records;
    s.clean += cases[i].truth.empty();
    s.exact += o.exact;
    s.ambiguous += o.ambiguous;
    s.false_alarms += o.false_alarm;
    s.extra += o.extra;
    s.missed += o.missed;
  }
  return s;
}

std::string format_suite(const SuiteSummary& s, const std::vector<SuiteCase>& cases) {
  std::ostringstream out;
  char line[512];
  auto pct = [](std::size_t a, std::size_t b) { return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  std::snprintf(line, sizeof line,
                "records %zu (clean %zu) in %.1f s\nexact names   %5.1f %% (%zu; an ambiguous result listing the true set "
                "among its alternatives counts)\nfalse alarms  %5.1f %% of clean records (%zu)\nambiguity     %5.1f %% "
                "(%zu flagged)\nan extra name %5.1f %% (%zu)\na missed name %5.1f %% (%zu)\n",
                s.records, s.clean, s.seconds, pct(s.exact, s.records), s.exact, pct(s.false_alarms, s.clean),
                s.false_alarms, pct(s.ambiguous, s.records), s.ambiguous, pct(s.extra, s.records), s.extra,
                pct(s.missed, s.records), s.missed);
  out << line << "\nconfusion (rows: hidden, columns: named; a record counts once per pair)\n";
  std::snprintf(line, sizeof line, "%-16s", "");
  out << line;
  for (const std::string& l : s.labels) {
    std::snprintf(line, sizeof line, " %6.6s", l.c_str());
    out << line;
  }
  out << "\n";
  for (std::size_t r = 0; r < s.labels.size(); ++r) {
    std::snprintf(line, sizeof line, "%-16s", s.labels[r].c_str());
    out << line;
    for (std::size_t c = 0; c < s.labels.size(); ++c) {
      std::snprintf(line, sizeof line, " %6zu", s.confusion[r][c]);
      out << line;
    }
    out << "\n";
  }
  out << "\nnot exact:\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const SuiteOutcome& o = s.outcomes[i];
    if (o.exact) continue;
    out << "  " << cases[i].label << " -> named " << join(o.named, "+");
    for (const auto& a : o.alternatives) out << " | alt " << join(a, "+");
    if (!o.error.empty()) out << " (error: " << o.error << ")";
    out << "\n";
  }
  return out.str();
}

}  // namespace auger::diagnosis
