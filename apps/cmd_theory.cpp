// auger theory: the paper's theoretical methods (basic, ISO 7119, CEMA 350) over speed and
// construction; text, JSON, a table file (so a theory can stand wherever a DEM table can) and
// a PNG of Q and P versus speed.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/estimator/cema_tables.hpp"
#include "auger/estimator/plot.hpp"
#include "auger/estimator/theory.hpp"
#include "auger/estimator/theory_table.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

struct TheoryOptions {
  std::string method, D, d, s, n;
  double L_m = 4.0, rho_kg_m3 = 1050.0, incline_deg = 0.0;
  double psi = 0, kn = 0, c0 = 0, lambda = 0, K = 0, Fm = 0, Ff = 0, Fp = 0, Fb = 0, Fd = 0, e = 0;
  std::string bearing, flight, drive, cema_power = "motor";
  int paddles = 0;
  bool no_overload = false, json = false;
  std::string output, plot;
};

std::vector<double> values_of(const std::string& text, const char* option) {
  return parse_range(text, option);
}

// The coefficients each method reads; giving another method's is an error, not silence.
struct CoefficientOption {
  const char* name;
  CLI::Option* option;
  bool basic, iso, cema;
};

void run_theory(const TheoryOptions& o, const std::vector<CoefficientOption>& given) {
  TheoryParams p;
  if (!theory_method_from_name(o.method.c_str(), &p.method))
    throw std::invalid_argument("--method: '" + o.method + "' is not basic, iso7119 or cema");
  for (const CoefficientOption& c : given) {
    if (c.option->count() == 0) continue;
    const bool applies = p.method == TheoryMethod::kBasic     ? c.basic
                         : p.method == TheoryMethod::kIso7119 ? c.iso
                                                              : c.cema;
    if (!applies)
      throw std::invalid_argument(std::string(c.name) + " is not a coefficient of --method " + o.method +
                                  " (basic: --psi --kn --c0; iso7119: --psi --kn --lambda; cema: --K "
                                  "--Fm --Ff/--flight --Fp/--paddles --Fb/--bearing --Fd --e/--drive "
                                  "--no-overload --cema-power)");
  }
  auto given_opt = [&](const char* name) {
    for (const CoefficientOption& c : given)
      if (std::string(c.name) == name) return c.option->count() > 0;
    return false;
  };
  p.length_m = o.L_m;
  p.bulk_density_kg_m3 = o.rho_kg_m3;
  p.inclination_rad = o.incline_deg * kPi / 180.0;
  if (given_opt("--psi")) p.psi = p.psi_iso = o.psi;
  if (given_opt("--kn")) p.k_n = o.kn;
  if (given_opt("--c0")) p.c0 = o.c0;
  if (given_opt("--lambda")) p.lambda = o.lambda;
  if (given_opt("--K")) p.K = o.K;
  if (given_opt("--Fm")) p.Fm = o.Fm;
  if (given_opt("--Fd")) p.Fd = o.Fd;
  if (given_opt("--Ff") && given_opt("--flight")) throw std::invalid_argument("give --Ff or --flight, not both");
  if (given_opt("--Fp") && given_opt("--paddles")) throw std::invalid_argument("give --Fp or --paddles, not both");
  if (given_opt("--Fb") && given_opt("--bearing")) throw std::invalid_argument("give --Fb or --bearing, not both");
  if (given_opt("--e") && given_opt("--drive")) throw std::invalid_argument("give --e or --drive, not both");
  if (given_opt("--Ff")) p.Ff = o.Ff;
  if (given_opt("--flight")) {
    CemaFlight f;
    if (!cema_flight_from_name(o.flight.c_str(), &f))
      throw std::invalid_argument("--flight: '" + o.flight + "' is not standard, cut, cut_folded or ribbon");
    p.Ff = cema_flight_factor(f, p.K);
    if (p.Ff == 0.0)
      throw std::invalid_argument("--flight " + o.flight +
                                  ": CEMA Table J does not recommend it at K = " + format_fixed(p.K, 2));
  }
  if (given_opt("--Fp")) p.Fp = o.Fp;
  if (given_opt("--paddles")) {
    p.Fp = cema_paddle_factor(o.paddles);
    if (p.Fp == 0.0) throw std::invalid_argument("--paddles: CEMA Table K has 0 to 4 paddles per pitch");
  }
  if (given_opt("--Fb")) p.Fb = o.Fb;
  if (given_opt("--bearing")) {
    CemaBearing b;
    if (!cema_bearing_from_name(o.bearing.c_str(), &b))
      throw std::invalid_argument("--bearing: '" + o.bearing +
                                  "' is not ball, bronze, plastic, gatke, nylon or hard_iron");
    p.Fb = cema_bearing_factor(b);
  }
  if (given_opt("--e")) p.drive_efficiency = o.e;
  if (given_opt("--drive")) {
    CemaDrive d;
    if (!cema_drive_from_name(o.drive.c_str(), &d))
      throw std::invalid_argument("--drive: '" + o.drive +
                                  "' is not direct, screw_drive, shaft_mount or gearmotor_chain");
    p.drive_efficiency = cema_drive_efficiency(d);
  }
  p.overload = !o.no_overload;
  if (o.cema_power == "motor") p.cema_power = CemaPower::kMotor;
  else if (o.cema_power == "shaft") p.cema_power = CemaPower::kShaft;
  else if (o.cema_power == "material") p.cema_power = CemaPower::kMaterial;
  else throw std::invalid_argument("--cema-power: '" + o.cema_power + "' is not motor, shaft or material");

  const std::vector<double> Ds = values_of(o.D, "--D"), ds = values_of(o.d, "--d"),
                            ss = values_of(o.s, "--s"), ns = values_of(o.n, "--n");
  const std::vector<std::string> parts = theory_part_channels(p.method);

  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::vector<SpeedCurve> curves;
  std::string text;
  for (double D : Ds)
    for (double d : ds)
      for (double s : ss) {
        SpeedCurve curve;
        curve.label = "D" + format_fixed(D, 0) + " d" + format_fixed(d, 0) + " s" + format_fixed(s, 0);
        for (double n : ns) {
          const double D_m = mm_to_m(D), d_m = mm_to_m(d), s_m = mm_to_m(s), w = rpm_to_rad_s(n);
          if (const char* problem = theory_problem(p, D_m, d_m, s_m, w))
            throw std::invalid_argument("theory at D " + format_fixed(D, 1) + " mm, d " + format_fixed(d, 1) +
                                        " mm, s " + format_fixed(s, 1) + " mm, n " + format_fixed(n, 1) +
                                        " rpm: " + problem);
          const TheoryResult r = evaluate_theory(p, D_m, d_m, s_m, w);
          const double Q = kg_s_to_tph(r.flow_kg_s), P = W_to_kW(r.power_W);
          const std::vector<double> v = theory_part_values(p.method, r);
          nlohmann::ordered_json row;
          row["D_mm"] = D;
          row["d_mm"] = d;
          row["s_mm"] = s;
          row["n_rpm"] = n;
          row["Q_tph"] = Q;
          row["P_kW"] = P;
          for (std::size_t i = 0; i < parts.size(); ++i) row[parts[i]] = v[i];
          rows.push_back(row);
          char line[160];
          std::snprintf(line, sizeof line, "%7.1f %6.1f %6.1f %7.1f %9.4f %9.4f", D, d, s, n, Q, P);
          text += line;
          for (double x : v) {
            std::snprintf(line, sizeof line, " %13.4f", x);
            text += line;
          }
          text += "\n";
          curve.n_rpm.push_back(n);
          curve.Q_tph.push_back(Q);
          curve.P_kW.push_back(P);
        }
        curves.push_back(std::move(curve));
      }

  const std::string source = theory_source(p) + ", L " + format_fixed(p.length_m, 3) + " m, rho " +
                             format_fixed(p.bulk_density_kg_m3, 1) + " kg/m3, incline " +
                             format_fixed(o.incline_deg, 1) + " deg";
  if (o.json) {
    std::cout << rows.dump(2) << "\n";
  } else {
    std::cout << "# " << source << "\n";
    std::printf("%7s %6s %6s %7s %9s %9s", "D_mm", "d_mm", "s_mm", "n_rpm", "Q_tph", "P_kW");
    for (const std::string& name : parts) std::printf(" %13s", name.c_str());
    std::printf("\n");
    std::fflush(stdout);
    std::cout << text;
  }
  if (!o.output.empty()) {
    const Table t = make_theory_table(p, Ds, ds, ss, ns);
    save_table(t, o.output);
    std::cerr << "wrote " << o.output << " (" << t.point_count() << " points, " << t.channels.size()
              << " channels)\n";
  }
  if (!o.plot.empty()) {
    plot_speed_curves(curves, o.plot, source);
    std::cerr << "wrote " << o.plot << "\n";
  }
}

}  // namespace

void register_theory_commands(CLI::App& app) {
  auto o = std::make_shared<TheoryOptions>();
  CLI::App* cmd = app.add_subcommand(
      "theory", "Q and P of the paper's theoretical methods (basic, ISO 7119, CEMA 350)");
  cmd->add_option("--method", o->method, "basic | iso7119 | cema")->required();
  cmd->add_option("--D", o->D, "outer screw diameter, mm (value, list or start:stop:step)")->required();
  cmd->add_option("--d", o->d, "shaft diameter, mm")->required();
  cmd->add_option("--s", o->s, "pitch, mm")->required();
  cmd->add_option("--n", o->n, "speed, rpm: a value or start:stop:step")->required();
  cmd->add_option("--L", o->L_m, "conveyor length, m")->capture_default_str();
  cmd->add_option("--rho", o->rho_kg_m3, "bulk density, kg/m3")->capture_default_str();
  cmd->add_option("--incline", o->incline_deg, "inclination, degrees (positive ascending)")->capture_default_str();
  std::vector<CoefficientOption> coefficients = {
      {"--psi", cmd->add_option("--psi", o->psi, "basic, ISO: filling rate psi (typical 0.25)"), true, true, false},
      {"--kn", cmd->add_option("--kn", o->kn, "basic, ISO: inclination coefficient k_n (1 horizontal)"), true, true, false},
      {"--c0", cmd->add_option("--c0", o->c0, "basic: progress resistance c0 (typical 4.0)"), true, false, false},
      {"--lambda", cmd->add_option("--lambda", o->lambda, "ISO 7119: progress resistance lambda (default 4.0)"), false, true, false},
      {"--K", cmd->add_option("--K", o->K, "CEMA: trough loading K (typical 0.3)"), false, false, true},
      {"--Fm", cmd->add_option("--Fm", o->Fm, "CEMA: material factor Fm (cement 1.4)"), false, false, true},
      {"--Ff", cmd->add_option("--Ff", o->Ff, "CEMA: flight factor Ff (default 1)"), false, false, true},
      {"--flight", cmd->add_option("--flight", o->flight, "CEMA: Ff from Table J: standard|cut|cut_folded|ribbon"), false, false, true},
      {"--Fp", cmd->add_option("--Fp", o->Fp, "CEMA: paddle factor Fp (default 1)"), false, false, true},
      {"--paddles", cmd->add_option("--paddles", o->paddles, "CEMA: Fp from Table K, paddles per pitch 0-4"), false, false, true},
      {"--Fb", cmd->add_option("--Fb", o->Fb, "CEMA: hanger bearing factor Fb (default 4.4, hard iron)"), false, false, true},
      {"--bearing", cmd->add_option("--bearing", o->bearing, "CEMA: Fb from Table M: ball|bronze|plastic|gatke|nylon|hard_iron"), false, false, true},
      {"--Fd", cmd->add_option("--Fd", o->Fd, "CEMA: diameter factor Fd (default: Table L by D)"), false, false, true},
      {"--e", cmd->add_option("--e", o->e, "CEMA: drive efficiency e (default 0.88)"), false, false, true},
      {"--drive", cmd->add_option("--drive", o->drive, "CEMA: e from Table G1: direct|screw_drive|shaft_mount|gearmotor_chain"), false, false, true},
      {"--no-overload", cmd->add_flag("--no-overload", o->no_overload, "CEMA: leave out the overload factor Fo"), false, false, true},
      {"--cema-power", cmd->add_option("--cema-power", o->cema_power, "CEMA: P_kW is motor (default), shaft or material"), false, false, true},
  };
  cmd->add_flag("--json", o->json, "print a JSON array of objects");
  cmd->add_option("-o,--output", o->output, "write the grid as a table (.csv, else .augtab)");
  cmd->add_option("--plot", o->plot, "write Q and P versus speed as a PNG");
  cmd->callback([o, coefficients] { run_theory(*o, coefficients); });
}

}  // namespace auger::cli
