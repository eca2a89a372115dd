// The diagnosis's harder test set (make_suite), run and scored (run_suite, format_suite).
#include "auger/diagnosis/bench_suite.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <stdexcept>
#include <sstream>
#include <thread>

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

}  // namespace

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
  const char* kinds[] = {"fill_level", "inlet_limit", "flight_wear", "aeration", "feed_head",
                         "hopper_shear", "material_change", "drive_losses", "scale_gain", "scale_lag"};
  const std::size_t n_kinds = sizeof kinds / sizeof kinds[0];
  for (std::size_t r = 0; r < count; ++r) {
    std::mt19937_64 rng(seed * 1000003u + r);
    auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    auto coin = [&](double p) { return U(0.0, 1.0) < p; };
    SuiteCase c;
    GeneratorConfig& g = c.config;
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
    const double T_end = static_cast<double>(g.sessions - 1) * (g.session_s + g.gap_s) + g.session_s;
    std::vector<std::string> tags;
    std::vector<std::string> chosen;
    auto clashes = [&](const std::string& k) {
      auto has = [&](const char* x) { return std::find(chosen.begin(), chosen.end(), x) != chosen.end(); };
      if (k == "flight_wear" && !g.write_hours) return true;
      if ((k == "hopper_shear" || k == "feed_head") && !g.write_level) return true;
      if (k == "aeration" && has("inlet_limit")) return true;
      if (k == "inlet_limit" && has("aeration")) return true;
      if (k == "feed_head" && (has("hopper_shear") || has("fill_level"))) return true;
      if ((k == "hopper_shear" || k == "fill_level") && has("feed_head")) return true;
      return has(k.c_str());
    };
    for (int guard = 0; chosen.size() < effects && guard < 100; ++guard) {
      const std::string k = kinds[static_cast<std::size_t>(U(0.0, static_cast<double>(n_kinds))) % n_kinds];
      if (!clashes(k)) chosen.push_back(k);
    }
    char buf[256];
    auto add = [&](const char* fmt, double a, double b = 0.0, double d = 0.0) {
      std::snprintf(buf, sizeof buf, fmt, a, b, d);
      g.effects.add(make_effect(buf));
    };
    auto shape = [&](const char* fmt, double a, double b, double d = 0.0) {
      std::snprintf(buf, sizeof buf, fmt, a, b, d);
      g.shapes.push_back(parse_shape(buf));
    };
    auto sgn = [&]() { return coin(0.5) ? 1.0 : -1.0; };
    for (const std::string& k : chosen) {
      const bool off_form = coin(0.5);
      std::string tag = k;
      if (k == "fill_level") {
        add("fill_level f=%.6g", 1.0 + sgn() * U(0.1, 0.25));
      } else if (k == "inlet_limit") {
        if (off_form) {
          shape("smooth_knee n_c_rpm=%.6g beta=%.6g width_rpm=%.6g", U(0.45, 0.7) * n_max, U(0.2, 0.5), U(0.05, 0.08) * n_max);
          tag += "(smooth)";
        } else {
          add("inlet_limit n_c_rpm=%.6g beta=%.6g", U(0.45, 0.7) * n_max, U(0.2, 0.5));
        }
      } else if (k == "flight_wear") {
        const double loss = U(0.08, 0.2);
        if (off_form) {
          // A curve from the record's start, or (a third of them) a square root of the hours
          // since hour zero: the wear before the record is then a constant the record cannot tell.
          const bool root = coin(0.5);
          const double e = root ? U(0.5, 0.7) : U(1.5, 2.0);
          const double h0 = root && coin(0.6) ? 0.0 : g.hours_start;
          const double x1 = (g.hours_start + g.hours_span - h0) / 1000.0, x0 = (g.hours_start - h0) / 1000.0;
          const double w = loss / (std::pow(x1, e) - std::pow(x0, e));
          std::snprintf(buf, sizeof buf, "curved_wear w_per_kh=%.6g exponent=%.6g h0=%.6g", w, e, h0);
          g.shapes.push_back(parse_shape(buf));
          tag += root ? (h0 == 0.0 ? "(sqrt since 0 h)" : "(sqrt)") : "(curved)";
        } else {
          add("flight_wear w_per_kh=%.6g h0=%.6g", loss / (g.hours_span / 1000.0), g.hours_start);
        }
      } else if (k == "aeration") {
        add("aeration a_per_rpm=%.6g", U(0.12, 0.3) / n_max);
      } else if (k == "feed_head") {
        const double hq = U(0.12, 0.3), hp = hq * U(1.6, 2.5);
        if (off_form) {
          shape("curved_head h_q=%.6g h_p=%.6g exponent=%.6g", hq, hp, U(0.5, 0.8));
          tag += "(curved)";
        } else {
          add("feed_head h_q=%.6g h_p=%.6g", hq, hp);
        }
      } else if (k == "hopper_shear") {
        const double cc = U(0.15, 0.3) * mean_P;
        if (off_form) {
          shape("curved_shear c_kW=%.6g exponent=%.6g", cc, U(1.4, 2.0));
          tag += "(curved)";
        } else {
          add("hopper_shear c_kW=%.6g", cc);
        }
      } else if (k == "material_change") {
        const double t0 = U(0.2, 0.5) * T_end, m = 1.0 + sgn() * U(0.15, 0.3);
        if (off_form) {
          shape("ramp_change t0_s=%.6g m=%.6g ramp_s=%.6g", t0, m, 0.1 * T_end);
          tag += "(ramp)";
        } else {
          add("material_change t0_s=%.6g m=%.6g", t0, m);
        }
      } else if (k == "drive_losses") {
        add("drive_losses eta=%.6g P0_kW=%.6g k_kW_per_rpm=0", U(0.8, 0.9), U(0.1, 0.2) * mean_P);
      } else if (k == "scale_gain") {
        add("scale_gain g=%.6g b_tph=%.6g", 1.0 + sgn() * U(0.04, 0.08), U(-0.02, 0.02) * mean_Q);
      } else if (k == "scale_lag") {
        add("scale_lag tau_s=%.6g T_s=%.6g", std::round(U(4.0, 10.0)), U(2.0, 6.0));
      }
      tags.push_back(tag);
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
