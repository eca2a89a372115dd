// The paper's theoretical methods against numbers worked out by hand from the formulas
// (paper Eq. 1-4, ISO 7119, CEMA 350), and against CEMA's own capacity table.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>

#include "auger/estimator/cema_tables.hpp"
#include "auger/estimator/theory.hpp"
#include "auger/units.hpp"

using namespace auger;

namespace {

// The paper's experimental conveyor (its Table 1 and 2): D 160 mm, d 70 mm, s 75 mm, L 4 m,
// Portland cement 1050 kg/m3, horizontal.
constexpr double kD = 0.160, kd = 0.070, ks = 0.075;

TheoryResult paper(TheoryParams p, double n_rpm) {
  p.length_m = 4.0;
  p.bulk_density_kg_m3 = 1050.0;
  return evaluate_theory(p, kD, kd, ks, rpm_to_rad_s(n_rpm));
}

TheoryParams basic(double psi, double c0) {
  TheoryParams p;
  p.method = TheoryMethod::kBasic;
  p.psi = psi;
  p.c0 = c0;
  return p;
}

TheoryParams cema(double K, double Fm) {
  TheoryParams p;
  p.method = TheoryMethod::kCema;
  p.K = K;
  p.Fm = Fm;
  return p;
}

}  // namespace

TEST_CASE("basic method, corrected coefficients (psi 0.9, c0 5.5): paper Eq. 1 and 2") {
  // Eq. 1 at 70 rpm: Q = 60 * (pi 0.16^2 / 4) * 70 * 0.075 * 0.9 * 1.05 * 1
  //   pi 0.0256 / 4 = 0.0201062 m2; * 60 * 70 = 84.446; * 0.075 = 6.3335; * 0.9 = 5.7001;
  //   * 1.05 t/m3 = 5.9851 t/h.
  // Eq. 2: P = c0 Q L / 367 = 5.5 * 5.9851 * 4 / 367 = 0.35878 kW.
  const TheoryResult r = paper(basic(0.9, 5.5), 70.0);
  REQUIRE(r.status == Status::kOk);
  CHECK(kg_s_to_tph(r.flow_kg_s) == doctest::Approx(5.9851).epsilon(1e-4));
  CHECK(W_to_kW(r.power_W) == doctest::Approx(0.35878).epsilon(1e-3));  // 367 vs 3600/9.81
  CHECK(r.power_W == doctest::Approx(r.progress_W));
  CHECK(r.no_load_W == 0.0);
  CHECK(r.lift_W == 0.0);
  // At 20 rpm everything scales by 20/70: Q = 1.7100 t/h, P = 0.10251 kW.
  const TheoryResult r20 = paper(basic(0.9, 5.5), 20.0);
  CHECK(kg_s_to_tph(r20.flow_kg_s) == doctest::Approx(1.7100).epsilon(1e-4));
  CHECK(W_to_kW(r20.power_W) == doctest::Approx(0.10251).epsilon(1e-3));
}

TEST_CASE("basic method, typical coefficients (psi 0.25, c0 4.0)") {
  // Q(70) = 5.9851 * 0.25 / 0.9 = 1.6625 t/h; P = 4.0 * 1.6625 * 4 / 367 = 0.072481 kW.
  const TheoryResult r = paper(basic(0.25, 4.0), 70.0);
  CHECK(kg_s_to_tph(r.flow_kg_s) == doctest::Approx(1.6625).epsilon(1e-4));
  CHECK(W_to_kW(r.power_W) == doctest::Approx(0.072481).epsilon(1e-3));
  // The paper's finding: the typical coefficients underestimate; the corrected flow is
  // 0.9 / 0.25 = 3.6 times as large, the power 3.6 * 5.5 / 4 = 4.95 times.
  const TheoryResult c = paper(basic(0.9, 5.5), 70.0);
  CHECK(c.flow_kg_s / r.flow_kg_s == doctest::Approx(3.6));
  CHECK(c.power_W / r.power_W == doctest::Approx(4.95));
}

TEST_CASE("basic method: Q linear in n, s, psi, rho, k_n; P/Q = c0 g L") {
  TheoryParams p = basic(0.3, 4.0);
  const TheoryResult a = paper(p, 30.0), b = paper(p, 60.0);
  CHECK(b.flow_kg_s == doctest::Approx(2.0 * a.flow_kg_s));
  CHECK(a.power_W / a.flow_kg_s == doctest::Approx(4.0 * kGravity_m_s2 * 4.0));
  p.k_n = 0.8;  // an inclined conveyor's capacity coefficient
  CHECK(paper(p, 30.0).flow_kg_s == doctest::Approx(0.8 * a.flow_kg_s));
  // The basic method uses the full D^2: the shaft does not change its capacity.
  CHECK(evaluate_theory(p, kD, 0.0, ks, 3.0).flow_kg_s ==
        doctest::Approx(evaluate_theory(p, kD, kd, ks, 3.0).flow_kg_s));
}

TEST_CASE("ISO 7119: P = P_H + P_N + P_St") {
  TheoryParams p;
  p.method = TheoryMethod::kIso7119;
  p.psi_iso = 0.9;
  p.lambda = 5.5;
  // Same capacity form as the basic method: 5.9851 t/h at 70 rpm; P_H = 0.35878 kW as above;
  // P_N = D L / 20 = 0.16 * 4 / 20 = 0.032 kW; horizontal, so P_St = 0.
  TheoryResult r = paper(p, 70.0);
  REQUIRE(r.status == Status::kOk);
  CHECK(kg_s_to_tph(r.flow_kg_s) == doctest::Approx(5.9851).epsilon(1e-4));
  CHECK(W_to_kW(r.progress_W) == doctest::Approx(0.35878).epsilon(1e-3));
  CHECK(W_to_kW(r.no_load_W) == doctest::Approx(0.032));
  CHECK(r.lift_W == doctest::Approx(0.0));
  CHECK(r.power_W == doctest::Approx(r.progress_W + r.no_load_W + r.lift_W));
  // At 10 deg ascending: H = 4 sin 10 deg = 0.69459 m; P_St = Q H / 367
  //   = 5.9851 * 0.69459 / 367 = 0.011328 kW. Descending, the same with the sign turned.
  p.inclination_rad = 10.0 * kPi / 180.0;
  r = paper(p, 70.0);
  CHECK(W_to_kW(r.lift_W) == doctest::Approx(0.011328).epsilon(1e-3));
  p.inclination_rad = -p.inclination_rad;
  CHECK(W_to_kW(paper(p, 70.0).lift_W) == doctest::Approx(-0.011328).epsilon(1e-3));
  // The no-load term does not depend on the speed.
  CHECK(paper(p, 20.0).no_load_W == doctest::Approx(r.no_load_W));
}

TEST_CASE("CEMA capacity reproduces CEMA Table D (12 in screw, 3.5 in pipe, 12 in pitch)") {
  // C per rpm = 0.7854 (12^2 - 3.5^2) 12 K 60 / 1728 = 19.40 / 12.93 / 6.47 ft3/h at 45 / 30 /
  // 15 %; CEMA Table D lists 19.4, 12.9 and 6.5 (reference notes 1.1 and 1.8).
  TheoryParams p = cema(0.45, 1.0);
  p.bulk_density_kg_m3 = 1000.0;
  const double D = 12 * kM_per_in, d = 3.5 * kM_per_in, s = 12 * kM_per_in;
  const double w = rpm_to_rad_s(1.0);
  auto ft3_h = [&](double K) {
    p.K = K;
    return evaluate_theory(p, D, d, s, w).volume_flow_m3_s * 3600.0 / kM3_per_ft3;
  };
  CHECK(ft3_h(0.45) == doctest::Approx(19.4).epsilon(0.005));
  CHECK(ft3_h(0.30) == doctest::Approx(12.9).epsilon(0.005));
  CHECK(ft3_h(0.15) == doctest::Approx(6.5).epsilon(0.01));
}

TEST_CASE("CEMA, corrected coefficients (K 1.0, Fm 3.1): the material part alone is about 0.36 kW") {
  // Ds = 160/25.4 = 6.2992 in, Dp = 2.7559 in, P = 2.9528 in.
  // C = 0.7854 (39.680 - 7.595) 2.9528 * 1.0 * 60 * 70 / 1728 = 180.85 ft3/h.
  // Q = C W = 180.85 ft3/h * 65.550 lb/ft3 (1050 / 16.018) = 11855 lb/h = 5.3773 t/h.
  // hp_m = C L W Ff Fm Fp / 1e6 = 180.85 * 13.123 ft * 65.550 * 1 * 3.1 * 1 / 1e6 = 0.48228 hp
  //      = 0.35964 kW: close to the basic method's 0.35878 kW with c0 5.5, which is why the
  //      paper found both corrected methods in agreement.
  const TheoryResult r = paper(cema(1.0, 3.1), 70.0);
  REQUIRE(r.status == Status::kOk);
  CHECK(kg_s_to_tph(r.flow_kg_s) == doctest::Approx(5.3773).epsilon(1e-4));
  CHECK(r.volume_flow_m3_s * 3600.0 / kM3_per_ft3 == doctest::Approx(180.85).epsilon(1e-4));
  CHECK(r.material_W / kW_per_hp == doctest::Approx(0.48228).epsilon(1e-4));
  CHECK(W_to_kW(r.material_W) == doctest::Approx(0.3596).epsilon(1e-3));
  CHECK(W_to_kW(r.material_W) == doctest::Approx(W_to_kW(paper(basic(0.9, 5.5), 70.0).power_W)).epsilon(0.01));
}

TEST_CASE("CEMA friction part, overload factor and drive efficiency for the paper's conveyor") {
  // Fd for 6.2992 in, interpolated in Table L between 6 in (18) and 9 in (31):
  //   18 + 0.2992 / 3 * 13 = 19.297. Fb 4.4 (hard iron, cement's series 2D).
  // hp_f = L N Fd Fb / 1e6 = 13.123 * 70 * 19.297 * 4.4 / 1e6 = 0.077997 hp = 0.058162 kW.
  // Fo = 2.024 - 0.6115 ln(0.077997 + 0.48228) = 2.024 + 0.35426 = 2.3783.
  // Motor = (0.077997 + 0.48228) * 2.3783 / 0.88 = 1.5142 hp = 1.1291 kW.
  TheoryResult r = paper(cema(1.0, 3.1), 70.0);
  CHECK(r.diameter_factor == doctest::Approx(19.297).epsilon(1e-4));
  CHECK(r.friction_W / kW_per_hp == doctest::Approx(0.077997).epsilon(1e-4));
  CHECK(r.overload_factor == doctest::Approx(2.3783).epsilon(1e-4));
  CHECK(r.drive_efficiency == doctest::Approx(0.88));
  CHECK(W_to_kW(r.motor_W) == doctest::Approx(1.1291).epsilon(1e-4));
  CHECK(r.power_W == doctest::Approx(r.motor_W));  // the default: CEMA's motor power
  CHECK(r.shaft_W == doctest::Approx(r.friction_W + r.material_W));
  // At 40 rpm: hp_f = 0.044570, hp_m = 0.27559; Fo = 2.024 - 0.6115 ln(0.32016) = 2.7205: for a
  // conveyor this small the overload factor alone is about 2.7.
  r = paper(cema(1.0, 3.1), 40.0);
  CHECK(r.overload_factor == doctest::Approx(2.7205).epsilon(1e-4));
  // Typical coefficients at 70 rpm: hp_m = 0.065342 hp (K 0.3, Fm 1.4), so the sum is
  // 0.14334 hp and Fo = 3.2119.
  r = paper(cema(0.3, 1.4), 70.0);
  CHECK(r.material_W / kW_per_hp == doctest::Approx(0.065342).epsilon(1e-4));
  CHECK(r.overload_factor == doctest::Approx(3.2119).epsilon(1e-4));
  // The paper's finding with typical coefficients: CEMA's material power lies below the basic
  // method's (0.0487 kW against 0.0725 kW).
  CHECK(r.material_W < paper(basic(0.25, 4.0), 70.0).power_W);
}

TEST_CASE("CEMA reference worked example: hp_f, hp_m and Fo of a 6 in cement screw") {
  // Reference notes section 9: L 16.4 ft, N 60, Fd 18, Fb 4.4 -> hp_f = 16.4*60*18*4.4/1e6
  // = 0.07793 hp; C = 122.7 ft3/h, W = 94 lb/ft3, Fm 1.4 -> hp_m = 122.7*16.4*94*1.4/1e6 =
  // 0.26482 hp; Fo = 2.024 - 0.6115 ln(0.34275) = 2.6787 ("Fo = 2.68").
  TheoryParams p = cema(0.30, 1.4);
  p.length_m = 16.4 * kM_per_ft;
  p.bulk_density_kg_m3 = 94.0 * kKg_m3_per_lb_ft3;
  p.Fd = 18.0;
  // A shaftless 6 in screw of pitch s with C = 122.7 ft3/h at 60 rpm and K 0.3:
  //   s = 122.7 * 1728 / (0.7854 * 36 * 0.3 * 60 * 60) in.
  const double s_in = 122.7 * 1728.0 / (0.7854 * 36.0 * 0.3 * 60.0 * 60.0);
  const TheoryResult r = evaluate_theory(p, 6 * kM_per_in, 0.0, s_in * kM_per_in, rpm_to_rad_s(60.0));
  CHECK(r.friction_W / kW_per_hp == doctest::Approx(0.07793).epsilon(1e-3));
  CHECK(r.material_W / kW_per_hp == doctest::Approx(0.26482).epsilon(1e-3));
  CHECK(r.overload_factor == doctest::Approx(2.68).epsilon(2e-3));
}

TEST_CASE("CEMA as CEMA defines it: the material part is linear in N (the paper's Eq. 4 slip)") {
  // The paper's Eq. 4 multiplies C (which holds N) by N again: doubling the speed would give
  // four times the material power. CEMA's hp_m doubles, like the friction part.
  const TheoryResult a = paper(cema(1.0, 3.1), 30.0), b = paper(cema(1.0, 3.1), 60.0);
  CHECK(b.material_W == doctest::Approx(2.0 * a.material_W));
  CHECK(b.friction_W == doctest::Approx(2.0 * a.friction_W));
  CHECK(b.flow_kg_s == doctest::Approx(2.0 * a.flow_kg_s));
}

TEST_CASE("CEMA options: what P stands for, Fo off, lift, shaft area") {
  TheoryParams p = cema(1.0, 3.1);
  const TheoryResult motor = paper(p, 50.0);
  p.cema_power = CemaPower::kShaft;
  CHECK(paper(p, 50.0).power_W == doctest::Approx(motor.shaft_W));
  p.cema_power = CemaPower::kMaterial;
  CHECK(paper(p, 50.0).power_W == doctest::Approx(motor.material_W));
  p.cema_power = CemaPower::kMotor;
  p.overload = false;
  CHECK(paper(p, 50.0).power_W == doctest::Approx(motor.shaft_W / 0.88));
  p.overload = true;
  // Lift: m g H, H = 4 sin 20 deg; part of the shaft power.
  p.inclination_rad = 20.0 * kPi / 180.0;
  const TheoryResult up = paper(p, 50.0);
  CHECK(up.lift_W == doctest::Approx(up.flow_kg_s * 9.81 * 4.0 * std::sin(p.inclination_rad)));
  CHECK(up.shaft_W == doctest::Approx(up.friction_W + up.material_W + up.lift_W));
  // CEMA deducts the shaft: Q(d) / Q(0) = (D^2 - d^2) / D^2.
  p.inclination_rad = 0.0;
  const double q0 = evaluate_theory(p, kD, 0.0, ks, 5.0).flow_kg_s;
  const double q1 = evaluate_theory(p, kD, kd, ks, 5.0).flow_kg_s;
  CHECK(q1 / q0 == doctest::Approx((kD * kD - kd * kd) / (kD * kD)));
  // With no shaft and K = psi, CEMA's capacity equals the basic method's.
  CHECK(q0 == doctest::Approx(evaluate_theory(basic(1.0, 4.0), kD, 0.0, ks, 5.0).flow_kg_s));
}

TEST_CASE("invalid inputs are refused with the field named") {
  const TheoryParams p = basic(0.9, 5.5);
  TheoryResult r = evaluate_theory(p, 0.16, 0.17, 0.075, 5.0);
  CHECK(r.status == Status::kBadArgument);
  CHECK(r.flow_kg_s == 0.0);
  CHECK(std::strstr(theory_problem(p, 0.16, 0.17, 0.075, 5.0), "shaft diameter") != nullptr);
  CHECK(std::strstr(theory_problem(p, 0.16, 0.07, 0.0, 5.0), "pitch") != nullptr);
  CHECK(std::strstr(theory_problem(p, 0.16, 0.07, 0.075, -1.0), "speed") != nullptr);
  CHECK(std::strstr(theory_problem(p, NAN, 0.07, 0.075, 1.0), "NaN") != nullptr);
  CHECK(std::strstr(theory_problem(basic(1.5, 4.0), 0.16, 0.07, 0.075, 1.0), "psi") != nullptr);
  TheoryParams c = cema(0.3, 1.4);
  c.drive_efficiency = 1.2;
  CHECK(std::strstr(theory_problem(c, 0.16, 0.07, 0.075, 1.0), "efficiency") != nullptr);
  CHECK(theory_problem(cema(0.3, 1.4), 0.16, 0.07, 0.075, 1.0) == nullptr);
  // Speed zero is valid: nothing moves.
  r = evaluate_theory(cema(0.3, 1.4), 0.16, 0.07, 0.075, 0.0);
  CHECK(r.status == Status::kOk);
  CHECK(r.power_W == 0.0);
}

TEST_CASE("method names") {
  TheoryMethod m;
  REQUIRE(theory_method_from_name("iso7119", &m));
  CHECK(m == TheoryMethod::kIso7119);
  REQUIRE(theory_method_from_name("cema", &m));
  CHECK(std::strcmp(theory_method_name(m), "cema") == 0);
  CHECK_FALSE(theory_method_from_name("Cema350", &m));
}
