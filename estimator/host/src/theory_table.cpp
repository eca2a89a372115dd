// A theory made into a table (theory_table.hpp): a method evaluated on a grid of D, d, s and n
// with its part powers as extra channels and its coefficients in the provenance.
#include "auger/estimator/theory_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "auger/estimator/table.hpp"
#include "auger/units.hpp"

namespace auger {
namespace {

std::vector<double> sorted_axis(const std::vector<double>& v, const char* name) {
  if (v.empty()) throw std::invalid_argument(std::string("theory table: axis ") + name + " has no values");
  for (double x : v)
    if (!std::isfinite(x))
      throw std::invalid_argument(std::string("theory table: axis ") + name + " has a NaN or infinite value");
  std::vector<double> s = v;
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end()), s.end());
  return s;
}

}  // namespace

std::string theory_source(const TheoryParams& p) {
  std::string s = std::string("theory ") + theory_method_name(p.method);
  auto add = [&](const char* name, double v) { s += std::string(" ") + name + "=" + format_number(v); };
  switch (p.method) {
    case TheoryMethod::kBasic:
      add("psi", p.psi);
      add("k_n", p.k_n);
      add("c0", p.c0);
      break;
    case TheoryMethod::kIso7119:
      add("psi", p.psi_iso);
      add("k_n", p.k_n);
      add("lambda", p.lambda);
      add("P_N_W_per_m2", p.no_load_W_per_m2);
      break;
    case TheoryMethod::kCema:
      add("K", p.K);
      add("Fm", p.Fm);
      add("Ff", p.Ff);
      add("Fp", p.Fp);
      add("Fb", p.Fb);
      if (p.Fd > 0.0)
        add("Fd", p.Fd);
      else
        s += " Fd=table_L";
      add("e", p.drive_efficiency);
      s += p.overload ? " Fo=chart_fit" : " Fo=off";
      s += p.cema_power == CemaPower::kMotor   ? " P=motor"
           : p.cema_power == CemaPower::kShaft ? " P=shaft"
                                               : " P=material";
      break;
  }
  return s;
}

std::vector<std::string> theory_part_channels(TheoryMethod method) {
  switch (method) {
    case TheoryMethod::kBasic:
      return {"P_H_kW"};
    case TheoryMethod::kIso7119:
      return {"P_H_kW", "P_N_kW", "P_St_kW"};
    case TheoryMethod::kCema:
      return {"P_friction_kW", "P_material_kW", "P_lift_kW", "P_shaft_kW", "P_motor_kW", "Fo", "e"};
  }
  return {};
}

std::vector<double> theory_part_values(TheoryMethod method, const TheoryResult& r) {
  switch (method) {
    case TheoryMethod::kBasic:
      return {W_to_kW(r.progress_W)};
    case TheoryMethod::kIso7119:
      return {W_to_kW(r.progress_W), W_to_kW(r.no_load_W), W_to_kW(r.lift_W)};
    case TheoryMethod::kCema:
      return {W_to_kW(r.friction_W), W_to_kW(r.material_W), W_to_kW(r.lift_W), W_to_kW(r.shaft_W),
              W_to_kW(r.motor_W),    r.overload_factor,     r.drive_efficiency};
  }
  return {};
}

Table make_theory_table(const TheoryParams& p, const std::vector<double>& D_mm, const std::vector<double>& d_mm,
                        const std::vector<double>& s_mm, const std::vector<double>& n_rpm) {
  Table t;
  t.axes.push_back({"D_mm", "mm", sorted_axis(D_mm, "D_mm")});
  t.axes.push_back({"d_mm", "mm", sorted_axis(d_mm, "d_mm")});
  t.axes.push_back({"s_mm", "mm", sorted_axis(s_mm, "s_mm")});
  t.axes.push_back({"n_rpm", "rpm", sorted_axis(n_rpm, "n_rpm")});
  t.channels.push_back({"Q_tph", "tph"});
  t.channels.push_back({"P_kW", "kW"});
  for (const std::string& name : theory_part_channels(p.method)) t.channels.push_back({name, unit_of_column(name)});
  t.set_meta("source", theory_source(p));
  t.set_meta("theory_method", theory_method_name(p.method));
  t.set_meta("L_m", format_number(p.length_m));
  t.set_meta("bulk_density_kg_m3", format_number(p.bulk_density_kg_m3));
  t.set_meta("inclination_deg", format_number(p.inclination_rad * 180.0 / kPi));

  t.values.assign(t.point_count() * t.channels.size(), 0.0);
  std::size_t flat = 0;
  for (double D : t.axes[0].values)
    for (double d : t.axes[1].values)
      for (double s : t.axes[2].values)
        for (double n : t.axes[3].values) {
          const double D_m = mm_to_m(D), d_m = mm_to_m(d), s_m = mm_to_m(s);
          const double w = rpm_to_rad_s(n);
          if (const char* problem = theory_problem(p, D_m, d_m, s_m, w))
            throw std::invalid_argument("theory table at D_mm=" + format_number(D) + ", d_mm=" + format_number(d) +
                                        ", s_mm=" + format_number(s) + ", n_rpm=" + format_number(n) + ": " + problem);
          const TheoryResult r = evaluate_theory(p, D_m, d_m, s_m, w);
          t.at(flat, 0) = kg_s_to_tph(r.flow_kg_s);
          t.at(flat, 1) = W_to_kW(r.power_W);
          const std::vector<double> parts = theory_part_values(p.method, r);
          for (std::size_t c = 0; c < parts.size(); ++c) t.at(flat, 2 + c) = parts[c];
          ++flat;
        }
  validate_table(t, "theory table");
  return t;
}

}  // namespace auger
