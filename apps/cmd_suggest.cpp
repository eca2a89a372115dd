// auger suggest: the speed that delivers a required flow with the least specific energy.
// auger pareto: the non-dominated (construction, speed) points for least power and most flow.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/estimator/estimator.hpp"
#include "auger/estimator/loaded_model.hpp"
#include "auger/estimator/pareto.hpp"
#include "auger/estimator/plot.hpp"
#include "auger/estimator/suggest.hpp"
#include "auger/estimator/table.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct SuggestOptions {
  std::string table;
  double D_mm = 0, d_mm = 0, s_mm = 0, Q_required_tph = 0;
  double n_min_rpm = -kInf, n_max_rpm = kInf;
  std::vector<std::string> axis_values;  // NAME=VALUE for the table's extra axes
  bool json = false;
};

void run_suggest(const SuggestOptions& o) {
  const auto model = LoadedModel::load(o.table);
  const Estimator& est = model->estimator();
  Query q;
  q.outer_diameter_m = mm_to_m(o.D_mm);
  q.shaft_diameter_m = mm_to_m(o.d_mm);
  q.pitch_m = mm_to_m(o.s_mm);
  std::vector<bool> set(est.extra_axis_count(), false);
  for (const std::string& kv : o.axis_values) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--axis: '" + kv + "' is not NAME=VALUE");
    const std::string name = kv.substr(0, eq);
    bool found = false;
    for (std::size_t i = 0; i < est.extra_axis_count(); ++i) {
      if (name == est.table().axis_name(est.extra_axis(i))) {
        q.extra[i] = parse_number(kv.substr(eq + 1), "--axis " + name);
        set[i] = found = true;
      }
    }
    if (!found) throw std::invalid_argument("--axis: " + o.table + " has no extra axis '" + name + "'");
  }
  for (std::size_t i = 0; i < set.size(); ++i)
    if (!set[i])
      throw std::invalid_argument(o.table + " has the axis " + est.table().axis_name(est.extra_axis(i)) +
                                  "; give its value with --axis " + est.table().axis_name(est.extra_axis(i)) +
                                  "=VALUE");

  SpeedSuggestion r;
  const Status s = suggest_speed(est, q, tph_to_kg_s(o.Q_required_tph), rpm_to_rad_s(o.n_min_rpm),
                                 rpm_to_rad_s(o.n_max_rpm), &r);
  const std::string where =
      "D " + format_fixed(o.D_mm, 1) + ", d " + format_fixed(o.d_mm, 1) + ", s " + format_fixed(o.s_mm, 1) + " mm";
  if (s == Status::kOutOfRange)
    throw std::invalid_argument(where + " or the speed limits lie outside " + o.table +
                                " (its speeds: " + format_fixed(rad_s_to_rpm(est.min_speed_rad_s()), 1) + " to " +
                                format_fixed(rad_s_to_rpm(est.max_speed_rad_s()), 1) + " rpm)");
  if (s != Status::kOk && s != Status::kUnreachable)
    throw std::invalid_argument(std::string("suggest: ") + status_message(s));
  const double lo = std::fmax(o.n_min_rpm, rad_s_to_rpm(est.min_speed_rad_s()));
  const double hi = std::fmin(o.n_max_rpm, rad_s_to_rpm(est.max_speed_rad_s()));
  if (s == Status::kUnreachable) {
    if (o.json) {
      nlohmann::ordered_json j;
      j["reachable"] = false;
      j["Q_required_tph"] = o.Q_required_tph;
      j["max_Q_tph"] = kg_s_to_tph(r.max_flow_kg_s);
      j["max_n_rpm"] = rad_s_to_rpm(r.max_flow_speed_rad_s);
      std::cout << j.dump(2) << "\n";
    }
    std::cerr << "auger suggest: " << format_fixed(o.Q_required_tph, 3) << " t/h cannot be delivered at " << where
              << " between " << format_fixed(lo, 1) << " and " << format_fixed(hi, 1)
              << " rpm; the most it delivers is " << format_fixed(kg_s_to_tph(r.max_flow_kg_s), 3) << " t/h at "
              << format_fixed(rad_s_to_rpm(r.max_flow_speed_rad_s), 1) << " rpm\n";
    throw CommandExit{2};
  }
  const double n = rad_s_to_rpm(r.speed_rad_s), Q = kg_s_to_tph(r.flow_kg_s), P = W_to_kW(r.power_W);
  const double e = J_per_kg_to_kWh_per_t(r.specific_energy_J_per_kg);
  if (o.json) {
    nlohmann::ordered_json j;
    j["n_rpm"] = n;
    j["Q_tph"] = Q;
    j["P_kW"] = P;
    j["specific_energy_kWh_per_t"] = e;
    j["Q_required_tph"] = o.Q_required_tph;
    j["reachable"] = true;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << "suggested speed for " << format_fixed(o.Q_required_tph, 3) << " t/h at " << where << " ("
            << format_fixed(lo, 1) << " to " << format_fixed(hi, 1) << " rpm):\n"
            << "  n = " << format_fixed(n, 2) << " rpm\n"
            << "  Q = " << format_fixed(Q, 3) << " t/h\n"
            << "  P = " << format_fixed(P, 4) << " kW\n"
            << "  specific energy = " << format_fixed(e, 5) << " kWh/t\n";
}

struct ParetoCliOptions {
  std::string table, D_range, s_range, plot;
  double n_min_rpm = -kInf, n_max_rpm = kInf;
  std::size_t speeds_per_cell = 4;
  bool json = false;
};

nlohmann::ordered_json point_json(const ParetoResult& r, const DesignPoint& p) {
  nlohmann::ordered_json j;
  j["D_mm"] = m_to_mm(p.outer_diameter_m);
  j["d_mm"] = m_to_mm(p.shaft_diameter_m);
  j["s_mm"] = m_to_mm(p.pitch_m);
  for (std::size_t i = 0; i < r.extra_names.size(); ++i) j[r.extra_names[i]] = p.extra[i];
  j["n_rpm"] = rad_s_to_rpm(p.speed_rad_s);
  j["Q_tph"] = kg_s_to_tph(p.flow_kg_s);
  j["P_kW"] = W_to_kW(p.power_W);
  j["specific_energy_kWh_per_t"] = J_per_kg_to_kWh_per_t(p.specific_energy_J_per_kg);
  j["E_std_kWh_per_t"] = json_number(J_per_kg_to_kWh_per_t(p.specific_energy_std_J_per_kg));
  j["eta_v"] = json_number(p.eta_v);
  j["eta_v_std"] = json_number(p.eta_v_std);
  return j;
}

void range_of(const std::string& text, const char* option, double* lo_m, double* hi_m) {
  if (text.empty()) return;
  const std::vector<double> v = parse_range(text, option);
  double lo = v.front(), hi = v.front();
  for (double x : v) {
    lo = std::fmin(lo, x);
    hi = std::fmax(hi, x);
  }
  // A hair of slack so that a range given in mm includes its ends after the m conversion.
  *lo_m = mm_to_m(lo) * (1.0 - 1e-12);
  *hi_m = mm_to_m(hi) * (1.0 + 1e-12);
}

void run_pareto(const ParetoCliOptions& o) {
  const Table table = load_table(o.table);
  ParetoOptions opt;
  opt.min_speed_rad_s = rpm_to_rad_s(o.n_min_rpm);
  opt.max_speed_rad_s = rpm_to_rad_s(o.n_max_rpm);
  opt.speeds_per_cell = o.speeds_per_cell;
  range_of(o.D_range, "--D-range", &opt.min_outer_diameter_m, &opt.max_outer_diameter_m);
  range_of(o.s_range, "--s-range", &opt.min_pitch_m, &opt.max_pitch_m);
  const ParetoResult r = pareto_from_table(table, opt);
  if (o.json) {
    nlohmann::ordered_json j;
    j["table"] = o.table;
    j["candidates"] = r.candidates.size();
    j["front"] = nlohmann::ordered_json::array();
    for (std::size_t i : r.front) j["front"].push_back(point_json(r, r.candidates[i]));
    j["knee"] = point_json(r, r.candidates[r.knee]);
    j["least_specific_energy"] = point_json(r, r.candidates[r.least_specific_energy]);
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "Pareto front of " << o.table << " (least power, most flow): " << r.front.size() << " of "
              << r.candidates.size() << " points\n";
    std::printf("%7s %6s %6s", "D_mm", "d_mm", "s_mm");
    for (const std::string& name : r.extra_names) std::printf(" %8s", name.c_str());
    std::printf(" %7s %9s %9s %20s %16s\n", "n_rpm", "Q_tph", "P_kW", "kWh_per_t", "eta_v");
    for (std::size_t i : r.front) {
      const DesignPoint& p = r.candidates[i];
      std::printf("%7.1f %6.1f %6.1f", m_to_mm(p.outer_diameter_m), m_to_mm(p.shaft_diameter_m),
                  m_to_mm(p.pitch_m));
      for (double x : p.extra) std::printf(" %8.3f", x);
      std::printf(" %7.2f %9.4f %9.4f %20s %16s%s%s\n", rad_s_to_rpm(p.speed_rad_s), kg_s_to_tph(p.flow_kg_s),
                  W_to_kW(p.power_W),
                  with_error(J_per_kg_to_kWh_per_t(p.specific_energy_J_per_kg),
                             J_per_kg_to_kWh_per_t(p.specific_energy_std_J_per_kg), 5)
                      .c_str(),
                  with_error(p.eta_v, p.eta_v_std, 3).c_str(), i == r.knee ? "  <- knee" : "",
                  i == r.least_specific_energy ? "  <- least kWh/t" : "");
    }
    std::fflush(stdout);
  }
  if (!o.plot.empty()) {
    plot_pareto(r, o.plot, "Pareto front: " + table.meta("source", o.table));
    std::cerr << "wrote " << o.plot << "\n";
  }
}

}  // namespace

void register_suggest_commands(CLI::App& app) {
  auto so = std::make_shared<SuggestOptions>();
  CLI::App* suggest =
      app.add_subcommand("suggest", "The speed that delivers a required flow with the least specific energy");
  suggest->add_option("--table", so->table, "table or extended model (.augtab or .csv)")->required();
  suggest->add_option("--D", so->D_mm, "outer screw diameter, mm")->required();
  suggest->add_option("--d", so->d_mm, "shaft diameter, mm")->required();
  suggest->add_option("--s", so->s_mm, "pitch, mm")->required();
  suggest->add_option("--Q-required", so->Q_required_tph, "required mass flow, t/h")->required();
  suggest->add_option("--n-min", so->n_min_rpm, "lowest allowed speed, rpm (default: the table's)");
  suggest->add_option("--n-max", so->n_max_rpm, "highest allowed speed, rpm (default: the table's)");
  suggest->add_option("--axis", so->axis_values, "value of an extra table axis, NAME=VALUE");
  suggest->add_flag("--json", so->json, "print JSON (n_rpm, Q_tph, P_kW, specific_energy_kWh_per_t)");
  suggest->callback([so] { run_suggest(*so); });

  auto po = std::make_shared<ParetoCliOptions>();
  CLI::App* pareto = app.add_subcommand(
      "pareto", "Non-dominated (construction, speed) points for least power and most flow");
  pareto->add_option("--table", po->table, "table or extended model (.augtab or .csv)")->required();
  pareto->add_option("--n-min", po->n_min_rpm, "lowest speed, rpm (default: the table's)");
  pareto->add_option("--n-max", po->n_max_rpm, "highest speed, rpm (default: the table's)");
  pareto->add_option("--D-range", po->D_range, "outer diameters to consider, mm: a:b");
  pareto->add_option("--s-range", po->s_range, "pitches to consider, mm: a:b");
  pareto->add_option("--speeds-per-cell", po->speeds_per_cell, "speeds per cell of the table's speed axis")
      ->capture_default_str();
  pareto->add_option("--plot", po->plot, "write the front as a PNG");
  pareto->add_flag("--json", po->json, "print JSON (front, knee, least_specific_energy)");
  pareto->callback([po] { run_pareto(*po); });
}

}  // namespace auger::cli
