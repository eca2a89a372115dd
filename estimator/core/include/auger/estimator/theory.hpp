#pragma once
/// The paper's theoretical design methods, the baselines every DEM table and every measurement
/// is compared with:
///   - the basic method (paper Eq. 1 and 2: filling psi, inclination coefficient k_n, progress
///     resistance c0);
///   - ISO 7119 / DIN 15262: P = P_H + P_N + P_St (progress resistance lambda, the no-load term
///     D L / 20 and the lift term);
///   - CEMA 350: capacity and horsepower in full, as CEMA defines them (friction part with the
///     diameter factor Fd and the hanger bearing factor Fb; material part with Ff, Fm, Fp;
///     overload factor Fo; drive efficiency e). The paper's print of CEMA differs; see
///     docs/theory.md.
/// SI in and out. No heap, no exceptions: the estimator core and the firmware compile this.
#include "auger/status.hpp"

namespace auger {

enum class TheoryMethod { kBasic, kIso7119, kCema };

/// What CEMA's power_W stands for. CEMA's design (motor) power is (hp_f + hp_m) Fo / e; the
/// paper compared its measurements (drive power minus the empty conveyor's) with the material
/// part alone.
enum class CemaPower {
  kMotor,     ///< (friction + material + lift) x Fo / e: CEMA's motor horsepower (default)
  kShaft,     ///< friction + material + lift, without Fo and e
  kMaterial,  ///< the material part hp_m alone (what the paper plotted)
};

/// Coefficients of the three methods. The defaults are the paper's conveyor and its typical
/// coefficients (psi 0.25, c0 4.0; K 0.3, Fm 1.4): L 4 m, Portland cement 1050 kg/m3,
/// horizontal. The CEMA factors the paper does not give default to a standard flight without
/// paddles (Ff = Fp = 1), hard-iron hanger bearings (Fb = 4.4: CEMA puts Portland cement in
/// component series 2D, group D) and a screw conveyor drive (e = 0.88, CEMA Table G1).
struct TheoryParams {
  TheoryMethod method = TheoryMethod::kBasic;
  double length_m = 4.0;               ///< conveyor length along its axis
  double bulk_density_kg_m3 = 1050.0;  ///< bulk density of the material
  double inclination_rad = 0.0;        ///< positive ascending

  // Basic method, paper Eq. 1-2.
  double psi = 0.25;  ///< filling rate, 0 < psi <= 1 (typical 0.15 to 0.45)
  double k_n = 1.0;   ///< inclination coefficient of the capacity (1 horizontal); also ISO's
  double c0 = 4.0;    ///< progress resistance coefficient of the material

  // ISO 7119 / DIN 15262.
  double lambda = 4.0;   ///< progress resistance coefficient (ISO wording: cement about 4.0)
  double psi_iso = 0.25; ///< filling rate of the ISO capacity (same form as the basic one)
  /// No-load coefficient: P_N = D L / 20 kW with D and L in m, i.e. 50 W per m2 of D L.
  double no_load_W_per_m2 = 50.0;

  // CEMA 350.
  double K = 0.3;     ///< trough loading, fraction of the cross-section (0.15, 0.30, 0.45 ...)
  double Fm = 1.4;    ///< material factor (Portland cement 1.4)
  double Ff = 1.0;    ///< flight factor (Table J; standard flight 1)
  double Fp = 1.0;    ///< paddle factor (Table K; no paddles 1)
  double Fb = 4.4;    ///< hanger bearing factor (Table M; hard iron 4.4)
  double Fd = 0.0;    ///< diameter factor; 0 = from Table L by the outer diameter
  double drive_efficiency = 0.88;  ///< e, overall drive efficiency (Table G1)
  bool overload = true;            ///< apply the overload factor Fo (CEMA does below 5.2 hp)
  CemaPower cema_power = CemaPower::kMotor;
};

/// One operating point of a theory. Parts that a method does not have are 0, except the
/// factors Fo and e, which are 1 outside CEMA.
struct TheoryResult {
  Status status = Status::kOk;  ///< kBadArgument: see theory_problem() for which input
  double flow_kg_s = 0.0;       ///< mass flow Q
  double volume_flow_m3_s = 0.0;
  double power_W = 0.0;  ///< the method's power: basic P_H; ISO P_H + P_N + P_St; CEMA as asked

  double progress_W = 0.0;  ///< basic and ISO: P_H = c0 (or lambda) Q g L
  double no_load_W = 0.0;   ///< ISO: P_N = D L / 20 kW
  double lift_W = 0.0;      ///< ISO P_St and CEMA lift: Q g L sin(inclination)

  double friction_W = 0.0;      ///< CEMA hp_f = L N Fd Fb / 1e6 (L ft, N rpm), in W
  double material_W = 0.0;      ///< CEMA hp_m = C L W Ff Fm Fp / 1e6 (C ft3/h, W lb/ft3), in W
  double shaft_W = 0.0;         ///< CEMA friction + material + lift
  double overload_factor = 1.0; ///< CEMA Fo of the shaft horsepower
  double drive_efficiency = 1.0;///< CEMA e
  double motor_W = 0.0;         ///< CEMA shaft x Fo / e
  double diameter_factor = 0.0; ///< CEMA Fd used
};

/// Evaluates the method of `p` at one construction and speed: outer diameter D, shaft
/// diameter d, pitch s (m), speed in rad/s. Capacity:
///   basic, ISO: Q = psi k_n rho (pi D^2 / 4) s n            (paper Eq. 1; full D^2)
///   CEMA:       Q = K rho (pi / 4) (D^2 - d^2) s n           (paper Eq. 3 / CEMA, in SI)
/// with n in revolutions per second. Power: see TheoryResult. On invalid input returns a
/// result with status kBadArgument and zero values. O(1), no heap.
TheoryResult evaluate_theory(const TheoryParams& p, double outer_diameter_m,
                             double shaft_diameter_m, double pitch_m, double speed_rad_s);

/// nullptr when the inputs are valid, else a static sentence naming the field that is not
/// (e.g. "psi must be in (0, 1]"), for messages at the edges.
const char* theory_problem(const TheoryParams& p, double outer_diameter_m,
                           double shaft_diameter_m, double pitch_m, double speed_rad_s);

/// "basic", "iso7119", "cema".
const char* theory_method_name(TheoryMethod method);
/// Parses a method name (also "iso", "din15262"); false when unknown.
bool theory_method_from_name(const char* name, TheoryMethod* out);

}  // namespace auger
