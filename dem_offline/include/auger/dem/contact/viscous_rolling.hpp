#pragma once
/// Viscous rolling resistance, the rolling law "viscous": a torque against the relative spin
/// that grows with it. A law of contact/law.hpp, listed in contact/laws.hpp.
#include "auger/dem/contact/law.hpp"

namespace auger::dem::contact {

/// Viscous rolling resistance, Ai et al., Powder Technol. 206 (2011) 269, sect. 2.2 (model B):
/// CDT's torque (model A) times the speed of the contact point due to the relative spin,
/// V_w = R* |w_rel|:
///   M_r = -mu_r R* F_n |V_w| w_rel / |w_rel| = -mu_r R*^2 F_n w_rel     (F_n clipped at 0)
/// with mu_r in s/m (PairProperties::rolling_friction; CDT's is dimensionless). As Kratos's
/// DEMRollingFrictionModelViscousTorque (which cites the same model) but with R* for V_w and the
/// arm, so that a pair and a wall contact of the same R* agree; the full relative spin, twist
/// included, as `cdt`. Dissipates mu_r R*^2 F_n |w_rel|^2 dt a step. No torque at rest: unlike
/// CDT it holds no heap by itself, it slows rolling in proportion to its speed.
/// Explicit in time: the spin relaxes at the rate mu_r R*^2 F_n / I, so mu_r R*^2 F_n dt / I
/// must stay well below 1 (7e-4 for a 3 mm cement sphere resting on a wall and spinning about
/// the normal, mu_r = 1 s/m, the REF-160 timestep). No history, no I*: the engine's default
/// contact loop runs it. O(1), no square root.
struct ViscousRolling {
  static constexpr LawInfo kInfo{"viscous", "rolling_friction", 0, false,
                                 "viscous torque mu_r R*^2 F_n w_rel, mu_r in s/m (Ai et al. 2011 model B)"};
  double mu_r = 0.0;  ///< viscous rolling coefficient, s/m, >= 0

  static ViscousRolling configure(const PairProperties& p) {
    require_nonnegative("rolling_friction", p.rolling_friction);
    return {p.rolling_friction};
  }

  /// F_n is load.fn.
  RollingResult evaluate(const ContactState& s, const NormalLoad& load, Vec3& /*history*/) const {
    RollingResult r;
    if (mu_r > 0.0) {
      const double c = mu_r * s.R_star * s.R_star * (load.fn > 0.0 ? load.fn : 0.0);  // N m s
      r.torque = s.w_rel * -c;
      r.dissipated_J = c * norm2(s.w_rel) * s.dt;
    }
    return r;
  }
};

}  // namespace auger::dem::contact
