// auger compare: several models (DEM tables, theory tables written by `auger theory -o`, any
// table of DESIGN.md's format) at one construction over speed, side by side: a text table with
// each model's ratio to the first, a CSV, and one PNG of Q and P against speed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/estimator/loaded_model.hpp"
#include "auger/estimator/plot.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

struct CompareOptions {
  std::vector<std::string> models;  // PATH or PATH=LABEL
  std::string geometry = "160,70,75";
  std::string n = "20:70:10";
  std::string png, csv, title = "Q and P against speed";
};

struct Model {
  std::string label;
  std::unique_ptr<LoadedModel> model;
};

Model open_model(const std::string& arg) {
  Model m;
  const std::size_t eq = arg.find('=');
  const std::string path = arg.substr(0, eq);
  m.label = eq == std::string::npos ? path.substr(path.find_last_of('/') + 1) : arg.substr(eq + 1);
  m.model = LoadedModel::load(path);
  if (m.model->estimator().extra_axis_count() != 0)
    throw std::invalid_argument(path + ": has axes beyond D, d, s, n; compare takes tables of those four");
  return m;
}

void run_compare(const CompareOptions& o) {
  const std::vector<double> g = parse_range(o.geometry, "--geometry");
  if (g.size() != 3) throw std::invalid_argument("--geometry: give D,d,s in mm");
  const std::vector<double> ns = parse_range(o.n, "--n");
  std::vector<Model> models;
  for (const std::string& a : o.models) models.push_back(open_model(a));

  std::vector<SpeedCurve> curves;
  std::string csv = "model,n_rpm,Q_tph,P_kW,eta_v,eta_v_std,E_kWh_per_t,E_std_kWh_per_t\n";
  std::vector<int> width;
  for (const Model& m : models) width.push_back(static_cast<int>(std::max<std::size_t>(m.label.size(), 30)));
  std::printf("D %s d %s s %s mm; each model: Q t/h, P kW\n%8s", format_number(g[0]).c_str(),
              format_number(g[1]).c_str(), format_number(g[2]).c_str(), "n rpm");
  for (std::size_t i = 0; i < models.size(); ++i) std::printf("  %*s", width[i], models[i].label.c_str());
  std::printf("\n");
  std::vector<std::vector<double>> Q(models.size()), P(models.size());
  std::vector<std::vector<TableEfficiency>> eff(models.size());
  // A CSV cell: empty where the model cannot say (no bulk density, no standard error).
  auto csv_cell = [](double v) { return std::isfinite(v) ? format_number(v) : std::string(); };
  for (std::size_t i = 0; i < models.size(); ++i) {
    SpeedCurve c;
    c.label = models[i].label;
    for (double n : ns) {
      Query q;
      q.outer_diameter_m = mm_to_m(g[0]);
      q.shaft_diameter_m = mm_to_m(g[1]);
      q.pitch_m = mm_to_m(g[2]);
      q.speed_rad_s = rpm_to_rad_s(n);
      Prediction p;
      const bool ok = models[i].model->estimator().predict(q, OutOfRange::kRefuse, &p) == Status::kOk;
      Q[i].push_back(ok ? kg_s_to_tph(p.flow_kg_s) : NAN);
      P[i].push_back(ok ? W_to_kW(p.power_W) : NAN);
      eff[i].push_back(ok ? efficiency_of(models[i].model->estimator(), q, p) : TableEfficiency{NAN, NAN, NAN, NAN});
      if (!ok) continue;
      c.n_rpm.push_back(n);
      c.Q_tph.push_back(Q[i].back());
      c.P_kW.push_back(P[i].back());
      const TableEfficiency& e = eff[i].back();
      csv += c.label + "," + format_number(n) + "," + format_number(Q[i].back()) + "," + format_number(P[i].back()) +
             "," + csv_cell(e.eta_v) + "," + csv_cell(e.eta_v_std) + "," + csv_cell(e.E_kWh_per_t) + "," +
             csv_cell(e.E_std_kWh_per_t) + "\n";
    }
    if (c.n_rpm.empty())
      throw std::invalid_argument(models[i].label + ": the construction or the speeds lie outside its table");
    curves.push_back(c);
  }
  for (std::size_t k = 0; k < ns.size(); ++k) {
    std::printf("%8s", format_number(ns[k]).c_str());
    for (std::size_t i = 0; i < models.size(); ++i) {
      char cell[64];
      if (std::isnan(Q[i][k])) std::snprintf(cell, sizeof cell, "outside the table");
      else if (i == 0) std::snprintf(cell, sizeof cell, "%.3f  %.4f", Q[i][k], P[i][k]);
      else
        std::snprintf(cell, sizeof cell, "%.3f (x%.2f) %.4f (x%.2f)", Q[i][k], Q[i][k] / Q[0][k], P[i][k],
                      P[i][k] / P[0][k]);
      std::printf("  %*s", width[i], cell);
    }
    std::printf("\n");
  }
  if (models.size() > 1) std::printf("(xR: ratio to %s)\n", models[0].label.c_str());
  // The same speeds again: how well each model uses the screw's size and its power.
  std::printf("\neach model: volumetric efficiency eta_v, energy E kWh/t (- : the table cannot say)\n%8s",
              "n rpm");
  for (std::size_t i = 0; i < models.size(); ++i) std::printf("  %*s", width[i], models[i].label.c_str());
  std::printf("\n");
  for (std::size_t k = 0; k < ns.size(); ++k) {
    std::printf("%8s", format_number(ns[k]).c_str());
    for (std::size_t i = 0; i < models.size(); ++i) {
      const TableEfficiency& e = eff[i][k];
      const std::string text = std::isnan(Q[i][k]) ? "outside the table"
                                                    : with_error(e.eta_v, e.eta_v_std, 3) + "  " +
                                                          with_error(e.E_kWh_per_t, e.E_std_kWh_per_t, 4);
      std::printf("  %*s", width[i], text.c_str());
    }
    std::printf("\n");
  }
  if (!o.csv.empty()) {
    std::ofstream f(o.csv);
    if (!(f << csv)) throw std::runtime_error(o.csv + ": cannot write");
    std::printf("csv: %s\n", o.csv.c_str());
  }
  if (!o.png.empty()) {
    plot_speed_curves(curves, o.png, o.title);
    std::printf("plot: %s\n", o.png.c_str());
  }
}

}  // namespace

void register_compare_commands(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand("compare", "Several models at one construction over speed: text, CSV and one plot");
  c->add_option("models", o->models, "tables to compare, each PATH or PATH=LABEL (the first is the reference)")
      ->required();
  c->add_option("--geometry", o->geometry, "D,d,s in mm")->capture_default_str();
  c->add_option("--n", o->n, "speeds, rpm (list or start:stop:step)")->capture_default_str();
  c->add_option("--png", o->png, "write the plot of Q and P against speed");
  c->add_option("--csv", o->csv, "write the compared values");
  c->add_option("--title", o->title, "plot title");
  c->callback([o] { run_compare(*o); });
}

}  // namespace auger::cli
