// The paper's theoretical methods evaluated (theory.hpp): the basic method, ISO 7119 and CEMA 350,
// with the checks of their inputs and the methods' names. No heap: the firmware compiles it too.
#include "auger/estimator/theory.hpp"

#include <cmath>
#include <cstring>

#include "auger/estimator/cema_tables.hpp"
#include "auger/units.hpp"

namespace auger {
namespace {

bool finite_all(const TheoryParams& p) {
  const double v[] = {p.length_m, p.bulk_density_kg_m3, p.inclination_rad, p.psi, p.k_n, p.c0,
                      p.lambda, p.psi_iso, p.no_load_W_per_m2, p.K, p.Fm, p.Ff, p.Fp, p.Fb,
                      p.Fd, p.drive_efficiency};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Capacity of the basic and ISO forms, paper Eq. 1 in SI: psi k_n rho (pi D^2/4) s n, with n
// in rev/s. The paper's 60 converts rpm to rev/h and rho is in t/m3 there, giving t/h.
double full_section_flow_kg_s(double psi, double k_n, double rho, double D, double s,
                              double rev_s) {
  return psi * k_n * rho * (kPi * D * D / 4.0) * s * rev_s;
}

}  // namespace

const char* theory_problem(const TheoryParams& p, double D, double d, double s, double w) {
  if (!finite_all(p) || !std::isfinite(D) || !std::isfinite(d) || !std::isfinite(s) ||
      !std::isfinite(w))
    return "a value is NaN or infinite";
  if (!(D > 0.0)) return "the outer diameter D must be positive";
  if (!(d >= 0.0 && d < D)) return "the shaft diameter d must be at least 0 and below D";
  if (!(s > 0.0)) return "the pitch s must be positive";
  if (!(w >= 0.0)) return "the speed n must not be negative";
  if (!(p.length_m > 0.0)) return "the length L must be positive";
  if (!(p.bulk_density_kg_m3 > 0.0)) return "the bulk density rho must be positive";
  if (!(std::fabs(p.inclination_rad) <= kPi / 2.0))
    return "the inclination must lie between -90 and 90 degrees";
  switch (p.method) {
    case TheoryMethod::kBasic:
      if (!(p.psi > 0.0 && p.psi <= 1.0)) return "psi must be in (0, 1]";
      if (!(p.k_n > 0.0)) return "k_n must be positive";
      if (!(p.c0 >= 0.0)) return "c0 must not be negative";
      return nullptr;
    case TheoryMethod::kIso7119:
      if (!(p.psi_iso > 0.0 && p.psi_iso <= 1.0)) return "psi must be in (0, 1]";
      if (!(p.k_n > 0.0)) return "k_n must be positive";
      if (!(p.lambda >= 0.0)) return "lambda must not be negative";
      if (!(p.no_load_W_per_m2 >= 0.0)) return "the no-load coefficient must not be negative";
      return nullptr;
    case TheoryMethod::kCema:
      if (!(p.K > 0.0 && p.K <= 1.0)) return "K must be in (0, 1]";
      if (!(p.Fm > 0.0)) return "Fm must be positive";
      if (!(p.Ff > 0.0)) return "Ff must be positive";
      if (!(p.Fp > 0.0)) return "Fp must be positive";
      if (!(p.Fb > 0.0)) return "Fb must be positive";
      if (!(p.Fd >= 0.0)) return "Fd must not be negative (0 = from CEMA Table L)";
      if (!(p.drive_efficiency > 0.0 && p.drive_efficiency <= 1.0))
        return "the drive efficiency e must be in (0, 1]";
      return nullptr;
  }
  return "unknown method";
}

TheoryResult evaluate_theory(const TheoryParams& p, double D, double d, double s, double w) {
  TheoryResult r;
  if (theory_problem(p, D, d, s, w) != nullptr) {
    r.status = Status::kBadArgument;
    return r;
  }
  const double rev_s = w / (2.0 * kPi);
  const double rho = p.bulk_density_kg_m3;
  const double L = p.length_m;
  const double H = L * std::sin(p.inclination_rad);  // lift height, negative descending

  switch (p.method) {
    case TheoryMethod::kBasic: {
      // Eq. 1 and Eq. 2: P_H = c0 Q L / 367 (Q t/h, L m, kW); 367 = 3600 / g, so in SI
      // P_H = c0 Q g L. The basic method has no no-load or lift term.
      r.flow_kg_s = full_section_flow_kg_s(p.psi, p.k_n, rho, D, s, rev_s);
      r.progress_W = p.c0 * r.flow_kg_s * kGravity_m_s2 * L;
      r.power_W = r.progress_W;
      break;
    }
    case TheoryMethod::kIso7119: {
      // ISO 7119: P = P_H + P_N + P_St, P_H = I_m L lambda / 367, P_N = D L / 20,
      // P_St = I_m H / 367 (kW, I_m t/h, D, L, H m): in SI lambda Q g L, 50 D L, Q g H.
      r.flow_kg_s = full_section_flow_kg_s(p.psi_iso, p.k_n, rho, D, s, rev_s);
      r.progress_W = p.lambda * r.flow_kg_s * kGravity_m_s2 * L;
      r.no_load_W = p.no_load_W_per_m2 * D * L;
      r.lift_W = r.flow_kg_s * kGravity_m_s2 * H;
      r.power_W = r.progress_W + r.no_load_W + r.lift_W;
      break;
    }
    case TheoryMethod::kCema: {
      // Capacity, paper Eq. 3 as CEMA defines it: C = 0.7854 (Ds^2 - Dp^2) P K 60 N / 1728
      // ft3/h (inches, rpm): a volume flow; the mass flow is C W.
      const double area_m2 = kPi / 4.0 * (D * D - d * d);
      r.volume_flow_m3_s = p.K * area_m2 * s * rev_s;
      r.flow_kg_s = r.volume_flow_m3_s * rho;
      // Horsepower in CEMA's units.
      const double C_ft3_h = r.volume_flow_m3_s * 3600.0 / kM3_per_ft3;
      const double W_lb_ft3 = rho / kKg_m3_per_lb_ft3;
      const double L_ft = L / kM_per_ft;
      const double N_rpm = rad_s_to_rpm(w);
      const double Fd = p.Fd > 0.0 ? p.Fd : cema_diameter_factor(D);
      const double hp_f = L_ft * N_rpm * Fd * p.Fb / 1e6;  // friction: speed and size only
      // Material: C already holds the speed; the paper's Eq. 4 multiplies by N once more.
      const double hp_m = C_ft3_h * L_ft * W_lb_ft3 * p.Ff * p.Fm * p.Fp / 1e6;
      r.lift_W = r.flow_kg_s * kGravity_m_s2 * H;  // m g H: the potential energy per second
      r.friction_W = hp_f * kW_per_hp;
      r.material_W = hp_m * kW_per_hp;
      r.shaft_W = r.friction_W + r.material_W + r.lift_W;
      r.diameter_factor = Fd;
      r.overload_factor = p.overload ? cema_overload_factor(r.shaft_W / kW_per_hp) : 1.0;
      r.drive_efficiency = p.drive_efficiency;
      r.motor_W = r.shaft_W * r.overload_factor / r.drive_efficiency;
      switch (p.cema_power) {
        case CemaPower::kMotor: r.power_W = r.motor_W; break;
        case CemaPower::kShaft: r.power_W = r.shaft_W; break;
        case CemaPower::kMaterial: r.power_W = r.material_W; break;
      }
      break;
    }
  }
  if (r.volume_flow_m3_s == 0.0) r.volume_flow_m3_s = r.flow_kg_s / rho;
  return r;
}

const char* theory_method_name(TheoryMethod method) {
  switch (method) {
    case TheoryMethod::kBasic: return "basic";
    case TheoryMethod::kIso7119: return "iso7119";
    case TheoryMethod::kCema: return "cema";
  }
  return "unknown";
}

bool theory_method_from_name(const char* name, TheoryMethod* out) {
  if (name == nullptr || out == nullptr) return false;
  if (std::strcmp(name, "basic") == 0) {
    *out = TheoryMethod::kBasic;
  } else if (std::strcmp(name, "iso7119") == 0 || std::strcmp(name, "iso") == 0 ||
             std::strcmp(name, "din15262") == 0) {
    *out = TheoryMethod::kIso7119;
  } else if (std::strcmp(name, "cema") == 0) {
    *out = TheoryMethod::kCema;
  } else {
    return false;
  }
  return true;
}

}  // namespace auger
