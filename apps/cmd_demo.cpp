// auger demo: the main job on the shipped defaults. Predictions from the default table for the
// paper's conveyor, the theoretical methods beside them, and the suggested speed.
#include <cstdio>
#include <iostream>
#include <memory>

#include "auger/estimator/loaded_model.hpp"
#include "auger/estimator/suggest.hpp"
#include "auger/estimator/table.hpp"
#include "auger/estimator/theory.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "cli_util.hpp"
#include "commands.hpp"

namespace auger::cli {
namespace {

struct DemoOptions {
  std::string table = "tables/default.augtab";
  double required_tph = 4.0;
  double n_min = 20.0, n_max = 70.0;
};

// The paper's laboratory conveyor (Table 1) and its cement (Table 2).
constexpr double kD_mm = 160, kd_mm = 70, ks_mm = 75, kL_m = 4.0, kRho = 1050;

TheoryResult theory_at(TheoryMethod method, double n_rpm, bool corrected, CemaPower cema_power = CemaPower::kMotor) {
  TheoryParams p;
  p.method = method;
  p.length_m = kL_m;
  p.bulk_density_kg_m3 = kRho;
  p.psi = p.psi_iso = corrected ? 0.9 : 0.25;
  p.c0 = corrected ? 5.5 : 4.0;
  p.K = corrected ? 1.0 : 0.3;
  p.Fm = corrected ? 3.1 : 1.4;
  p.cema_power = cema_power;
  return evaluate_theory(p, mm_to_m(kD_mm), mm_to_m(kd_mm), mm_to_m(ks_mm), rpm_to_rad_s(n_rpm));
}

void run_demo(const DemoOptions& o) {
  const auto model = LoadedModel::load(o.table);
  const Table& table = model->table();
  const Estimator& est = model->estimator();

  std::printf("auger demo: the paper's conveyor, D %g mm, d %g mm, s %g mm, L %g m, Portland cement %g kg/m3\n",
              kD_mm, kd_mm, ks_mm, kL_m, kRho);
  std::printf("table %s: %zu points; source: %s\n\n", o.table.c_str(), table.point_count(),
              table.meta("source", "not recorded").c_str());

  Query q;
  q.outer_diameter_m = mm_to_m(kD_mm);
  q.shaft_diameter_m = mm_to_m(kd_mm);
  q.pitch_m = mm_to_m(ks_mm);
  std::printf("Q in t/h and P in kW over speed: the table, and the methods at the paper's typical and corrected coefficients\n");
  std::printf("(basic psi 0.25 c0 4.0 | 0.9 5.5; CEMA K 0.3 Fm 1.4 | 1.0 3.1: material part, and motor power with Fo and e)\n");
  std::printf("%6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s\n", "n_rpm", "table", "", "basic",
              "typ", "basic", "corr", "ISO", "7119", "CEMA", "typ", "CEMA", "corr");
  std::printf("%6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s | %6s %6s\n", "", "Q", "P", "Q", "P", "Q", "P",
              "Q", "P", "Q", "Pmat", "Q", "Pmat");
  for (double n = 20; n <= 70.0 + 1e-9; n += 10) {
    q.speed_rad_s = rpm_to_rad_s(n);
    Prediction p;
    if (est.predict(q, OutOfRange::kRefuse, &p) != Status::kOk)
      throw std::runtime_error(o.table + " does not cover the paper's conveyor at " + format_number(n) + " rpm");
    const TheoryResult bt = theory_at(TheoryMethod::kBasic, n, false), bc = theory_at(TheoryMethod::kBasic, n, true);
    const TheoryResult iso = theory_at(TheoryMethod::kIso7119, n, true);
    const TheoryResult ct = theory_at(TheoryMethod::kCema, n, false, CemaPower::kMaterial);
    const TheoryResult cc = theory_at(TheoryMethod::kCema, n, true, CemaPower::kMaterial);
    std::printf("%6.0f | %6.2f %6.3f | %6.2f %6.3f | %6.2f %6.3f | %6.2f %6.3f | %6.2f %6.3f | %6.2f %6.3f\n", n,
                kg_s_to_tph(p.flow_kg_s), W_to_kW(p.power_W), kg_s_to_tph(bt.flow_kg_s), W_to_kW(bt.power_W),
                kg_s_to_tph(bc.flow_kg_s), W_to_kW(bc.power_W), kg_s_to_tph(iso.flow_kg_s), W_to_kW(iso.power_W),
                kg_s_to_tph(ct.flow_kg_s), W_to_kW(ct.power_W), kg_s_to_tph(cc.flow_kg_s), W_to_kW(cc.power_W));
  }
  const TheoryResult motor = theory_at(TheoryMethod::kCema, 50, true);
  std::printf("CEMA at 50 rpm, corrected: friction %.3f kW + material %.3f kW, overload factor Fo %.2f, drive "
              "efficiency %.2f -> motor %.3f kW\n\n",
              W_to_kW(motor.friction_W), W_to_kW(motor.material_W), motor.overload_factor, motor.drive_efficiency,
              W_to_kW(motor.motor_W));

  SpeedSuggestion best;
  const Status ss = suggest_speed(est, q, tph_to_kg_s(o.required_tph), rpm_to_rad_s(o.n_min), rpm_to_rad_s(o.n_max), &best);
  if (ss == Status::kUnreachable) {
    std::printf("required %.2f t/h cannot be delivered within %g-%g rpm: at most %.2f t/h at %.1f rpm\n", o.required_tph,
                o.n_min, o.n_max, kg_s_to_tph(best.max_flow_kg_s), rad_s_to_rpm(best.max_flow_speed_rad_s));
    throw CommandExit{2};
  }
  if (ss != Status::kOk) throw std::runtime_error(std::string("suggest: ") + status_message(ss));
  std::printf("suggested speed for %.2f t/h within %g-%g rpm: %.1f rpm, Q %.2f t/h, P %.3f kW, %.4f kWh/t\n",
              o.required_tph, o.n_min, o.n_max, rad_s_to_rpm(best.speed_rad_s), kg_s_to_tph(best.flow_kg_s),
              W_to_kW(best.power_W), J_per_kg_to_kWh_per_t(best.specific_energy_J_per_kg));
}

}  // namespace

void register_demo_commands(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand("demo", "The main job on the shipped defaults: predictions, theory, suggested speed");
  demo->add_option("--table", o->table, "table or extended model");
  demo->add_option("--Q-required", o->required_tph, "required flow, t/h");
  demo->add_option("--n-min", o->n_min, "lowest speed, rpm");
  demo->add_option("--n-max", o->n_max, "highest speed, rpm");
  demo->callback([o] { run_demo(*o); });
}

}  // namespace auger::cli
