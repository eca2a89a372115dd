// The diagnosis report (report.hpp): samples.dat and the model curve, a gnuplot script run as a
// process for the residual and side-by-side plots, and report.md, written even without plots.
#include "auger/diagnosis/report.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "auger/number_text.hpp"

namespace auger::diagnosis {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw MeasuredError(path.string() + ": cannot write");
  out << text;
  if (!out) throw MeasuredError(path.string() + ": write failed");
}

// Quotes a path for the shell (single quotes, embedded ones escaped).
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void plot_residuals(std::ostringstream& gp, const char* file, const char* xlabel, const char* xexpr) {
  gp << "set output '" << file << "'\n"
     << "set multiplot layout 2,1 title 'Residuals (measured - prediction) against " << xlabel << "'\n"
     << "set xlabel '" << xlabel << "'\n"
     << "set ylabel 'Q residual [t/h]'\n"
     << "plot 'samples.dat' using " << xexpr << ":($5-$7) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', "
     << "'' using " << xexpr << ":($5-$9) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'\n"
     << "set ylabel 'P residual [kW]'\n"
     << "plot 'samples.dat' using " << xexpr << ":($6-$8) with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', "
     << "'' using " << xexpr << ":($6-$10) with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'\n"
     << "unset multiplot\n";
}

}  // namespace

bool write_report(const std::string& dir, const Table& model, const MeasuredRecord& rec,
                  const DiagnoseOptions& o, const Diagnosis& dg, const ReportInfo& info) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw MeasuredError(dir + ": cannot create the report folder: " + ec.message());
  const fs::path root(dir);

  double D = 0.0, dd = 0.0, s = 0.0;
  resolve_geometry(rec, o, &D, &dd, &s);
  const SpeedCurve curve = SpeedCurve::from_table(model, D, dd, s);
  EffectSet fixed;
  for (const auto& kv : model.metadata) {
    Effect e;
    if (kv.first == "effect" && parse_effect(kv.second.data(), kv.second.size(), &e) == Status::kOk) fixed.add(e);
  }
  const FitData full = make_fit_data(rec, curve, fixed, 0, rec.size(), 1);
  std::vector<double> Qb, Pb, Qa, Pa;
  predict_all(full, fixed, &Qb, &Pb);
  predict_all(full, dg.fitted, &Qa, &Pa);

  // At most ~40k points in the plots: every k-th sample.
  double holdout_op_s = 0.0, end_op_s = 0.0;
  const std::size_t stride = std::max<std::size_t>(1, rec.size() / 40000);
  {
    std::string dat;
    dat.reserve(rec.size() / stride * 120);
    char line[320];
    // Column 12: time of operation, the gaps between runs removed (runs a day apart would
    // otherwise be slivers on the time axis).
    double op = 0.0;
    for (std::size_t i = 0; i < rec.size(); ++i) {
      if (i > 0) op += full.run_start[i] ? full.dt_s : rec.t_s[i] - rec.t_s[i - 1];
      if (i == dg.fit_samples) holdout_op_s = op;
      if (i % stride != 0) continue;
      const int n = std::snprintf(line, sizeof line, "%.8g %.6g %.4g %.7g %.6g %.6g %.6g %.6g %.6g %.6g %d %.8g\n",
                                  rec.t_s[i], rec.n_rpm[i], rec.hopper_level[i], rec.hours[i], rec.Q_tph[i],
                                  rec.P_kW[i], Qb[i], Pb[i], Qa[i], Pa[i], i >= dg.fit_samples ? 1 : 0, op);
      dat.append(line, static_cast<std::size_t>(n));
    }
    write_text(root / "samples.dat", dat);
    end_op_s = op;
  }
  {
    std::string dat;
    for (std::size_t k = 0; k <= 200; ++k) {
      const double n = curve.min_rpm() + (curve.max_rpm() - curve.min_rpm()) * static_cast<double>(k) / 200.0;
      double Q = 0.0, P = 0.0;
      curve.predict(n, &Q, &P);
      dat += format_significant(n, 6) + " " + format_significant(Q, 6) + " " + format_significant(P, 6) + "\n";
    }
    write_text(root / "model_curve.dat", dat);
  }

  std::ostringstream gp;
  gp << "set terminal pngcairo size 1200,800 noenhanced\nset key outside right top\nset grid\n";
  plot_residuals(gp, "residuals_speed.png", "speed n [rpm]", "2");
  plot_residuals(gp, "residuals_time.png", "time of operation [s] (gaps between runs removed)", "12");
  plot_residuals(gp, "residuals_level.png", "hopper level [-]", "3");
  plot_residuals(gp, "residuals_hours.png", "operating hours [h]", "4");
  gp << "set output 'side_by_side_speed.png'\n"
     << "set multiplot layout 2,1 title 'Measured, model and extended model against speed'\n"
     << "set xlabel 'speed n [rpm]'\nset ylabel 'Q [t/h]'\n"
     << "plot 'samples.dat' using 2:5 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', "
     << "'model_curve.dat' using 1:2 with lines lw 2 lc rgb '#d62728' title 'model', "
     << "'samples.dat' using 2:9 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'\n"
     << "set ylabel 'P [kW]'\n"
     << "plot 'samples.dat' using 2:6 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', "
     << "'model_curve.dat' using 1:3 with lines lw 2 lc rgb '#d62728' title 'model', "
     << "'samples.dat' using 2:10 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'\n"
     << "unset multiplot\n";
  gp << "set output 'side_by_side_time.png'\n"
     << "set multiplot layout 2,1 title 'Measured, model and extended model in time (hold-out shaded)'\n"
     << "set xlabel 'time of operation [s] (gaps between runs removed)'\nset ylabel 'Q [t/h]'\n"
     << "set object 1 rect from " << format_significant(holdout_op_s, 8) << ", graph 0 to "
     << format_significant(end_op_s, 8) << ", graph 1 fc rgb '#eeeeee' behind\n"
     << "plot 'samples.dat' using 12:5 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', "
     << "'' using 12:7 with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', "
     << "'' using 12:9 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'\n"
     << "set ylabel 'P [kW]'\n"
     << "plot 'samples.dat' using 12:6 with points pt 7 ps 0.25 lc rgb '#7f7f7f' title 'measured', "
     << "'' using 12:8 with points pt 7 ps 0.25 lc rgb '#d62728' title 'model', "
     << "'' using 12:10 with points pt 7 ps 0.25 lc rgb '#1f77b4' title 'extended model'\n"
     << "unset multiplot\nunset object 1\n";
  write_text(root / "plots.gp", gp.str());
  const std::string command = "cd " + shell_quote(root.string()) + " && " + info.gnuplot + " plots.gp > gnuplot.log 2>&1";
  const bool plots_ok = std::system(command.c_str()) == 0;

  std::ostringstream md;
  md << "# Diagnosis report\n\n"
     << "- model: `" << info.model_name << "`\n"
     << "- measured: `" << info.measured_name << "` (" << rec.size() << " samples, "
     << format_fixed((rec.t_s.back() - rec.t_s.front()) / 3600.0, 2) << " h of record)\n"
     << "- geometry: D " << format_significant(D, 4) << " mm, d " << format_significant(dd, 4) << " mm, s "
     << format_significant(s, 4) << " mm\n"
     << "- fit part: first " << dg.fit_samples << " samples (every " << dg.stride << ". sample fitted); hold-out: last "
     << dg.holdout_samples << " samples (" << format_fixed(100.0 * dg.holdout_fraction, 0)
     << " % of the record in time), never fitted\n\n"
     << "## Cause: `" << dg.cause << "`\n\n"
     << dg.evidence << "\n\n";
  if (!dg.effects.empty()) {
    md << "| effect | parameter | value | 95 % interval | evidence |\n| --- | --- | --- | --- | --- |\n";
    for (const NamedEffect& e : dg.effects) {
      bool first = true;
      for (const NamedParam& p : e.params) {
        md << "| " << (first ? e.name : "") << " | " << p.name << " | " << format_significant(p.value, 4) << " | "
           << format_significant(p.lo, 4) << " .. " << format_significant(p.hi, 4) << " | " << (first ? e.evidence : "")
           << " |\n";
        first = false;
      }
    }
    md << "\n";
  }
  if (!dg.alternatives.empty()) {
    md << "## Explanations that fit alike\n\nWithin the selection's noise (held-out score plus penalty, "
          "lower is better; implausibility 0: every parameter within its plausible range):\n\n"
       << "| | explanation | parameters | score | implausibility |\n| --- | --- | --- | --- | --- |\n";
    auto row = [&](const char* tag, const std::vector<NamedEffect>& effects, double score, double imp) {
      std::string names, params;
      for (const NamedEffect& e : effects) {
        names += (names.empty() ? "" : " + ") + e.name;
        for (const NamedParam& p : e.params)
          params += (params.empty() ? "" : ", ") + p.name + " = " + format_significant(p.value, 4);
      }
      md << "| " << tag << " | " << names << " | " << params << " | " << format_significant(score, 4) << " | "
         << format_significant(imp, 4) << " |\n";
    };
    row("chosen", dg.effects, dg.score, dg.selection.best_implausibility);
    for (const NamedAlternative& a : dg.alternatives) row("alternative", a.effects, a.score, a.implausibility);
    md << "\nThe test that tells them apart: " << dg.separating_test << "\n\n";
  }
  md << "## Gain\n\n| part | Q rmse model [t/h] | Q rmse extended [t/h] | P rmse model [kW] | P rmse extended [kW] |\n"
     << "| --- | --- | --- | --- | --- |\n"
     << "| fit | " << format_significant(dg.fit.Q_before_tph, 4) << " | " << format_significant(dg.fit.Q_after_tph, 4)
     << " | " << format_significant(dg.fit.P_before_kW, 4) << " | " << format_significant(dg.fit.P_after_kW, 4)
     << " |\n"
     << "| hold-out | " << format_significant(dg.holdout.Q_before_tph, 4) << " | "
     << format_significant(dg.holdout.Q_after_tph, 4) << " | " << format_significant(dg.holdout.P_before_kW, 4) << " | "
     << format_significant(dg.holdout.P_after_kW, 4) << " |\n\n"
     << "Extended model: `" << (dg.extended_model.empty() ? std::string("(not written)") : dg.extended_model)
     << "`\n\n";
  md << "## Candidates tried\n\nScore: 0.5 ln MSE_Q + 0.5 ln MSE_P of the relative residuals (lower is "
        "better); held-out score on "
     << o.selection.folds << " contiguous blocks of the fit part; penalty "
     << format_significant(o.selection.penalty_per_param, 4)
     << " per parameter; an effect must change the prediction by at least "
     << format_significant(100.0 * o.selection.min_effect, 4)
     << " % rms. Held-out score of the model alone: " << format_significant(dg.selection.cv_none, 4) << ".\n\n"
     << "| step | candidate | parameters | fit score | held-out score | effect size | chosen |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const CandidateScore& c : dg.selection.tried)
    md << "| " << c.step << " | " << c.label << " | " << c.params << " | " << format_significant(c.fit_score, 4)
       << " | " << (std::isnan(c.cv_score) ? std::string("-") : format_significant(c.cv_score, 4)) << " | "
       << format_fixed(100.0 * c.effect_size, 2) << " % | " << (c.accepted ? "yes" : "") << " |\n";
  md << "\n## Plots\n\n";
  if (!plots_ok) md << "gnuplot could not make the plots (see gnuplot.log); the data are in samples.dat.\n\n";
  md << "Measured data, the model and the extended model side by side:\n\n"
     << "![against speed](side_by_side_speed.png)\n\n![in time](side_by_side_time.png)\n\n"
     << "Residuals against speed, time, hopper level and operating hours (red: model, blue: extended "
        "model):\n\n"
     << "![speed](residuals_speed.png)\n\n![time](residuals_time.png)\n\n"
     << "![hopper level](residuals_level.png)\n\n![hours](residuals_hours.png)\n";
  write_text(root / "report.md", md.str());
  return plots_ok;
}

}  // namespace auger::diagnosis
