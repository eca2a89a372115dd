#pragma once
/// Rolling-resistance laws: constant directional torque (CDT), its LIGGGHTS form, and
/// elastic-plastic spring-dashpot (EPSD). Each is a law of contact/law.hpp (parameters, kInfo,
/// configure(), evaluate()) listed in contact/laws.hpp.
#include <cmath>

#include "auger/dem/contact/law.hpp"

namespace auger::dem::contact {

/// Constant directional torque, Ai et al., Powder Technol. 206 (2011) 269, sect. 2.1 (model A):
///   M_r = -mu_r R* F_n w_rel / |w_rel|   (F_n clipped at 0; the full w_rel, twist included).
/// No history. O(1).
struct CdtRolling {
  static constexpr LawInfo kInfo{"cdt", "rolling_friction", 0, false,
                                 "constant directional torque mu_r R* F_n (Ai et al. 2011 model A)"};
  double mu_r = 0.0;  ///< rolling resistance coefficient, >= 0

  static CdtRolling configure(const PairProperties& p) {
    require_nonnegative("rolling_friction", p.rolling_friction);
    return {p.rolling_friction};
  }

  /// F_n is load.fn; mu_r = 0 gives no torque (nothing evaluated).
  RollingResult evaluate(const ContactState& s, const NormalLoad& load, Vec3& /*history*/) const {
    RollingResult r;
    if (mu_r > 0.0) {
      const double fn = load.fn;
      const double w = norm(s.w_rel);
      if (w > 1e-12) {
        const double mr = mu_r * s.R_star * (fn > 0.0 ? fn : 0.0);
        r.torque = s.w_rel * (-mr / w);
        r.dissipated_J = mr * w * s.dt;
      }
    }
    return r;
  }
};

/// Constant directional torque as LIGGGHTS 3.8 `rolling_friction cdt` computes it (its
/// rolling_model_cdt.h, torsionTorque off): the elastic normal force only, and the torque's
/// component along the normal taken out, so twisting meets no resistance and a contact that
/// both rolls and twists gets less than the full mu_r R* F_n:
///   M_r = -mu_r R* F_n,el (w_rel - (w_rel . n) n) / |w_rel|,  F_n,el = 4/3 E* sqrt(R*) d^{3/2}
/// The engine passes the relative spin for walls too (LIGGGHTS takes the particle's own spin
/// against a wall, moving or not). No history. O(1).
struct CdtElasticRolling {
  static constexpr LawInfo kInfo{
      "cdt_elastic", "rolling_friction", 0, false,
      "CDT on the elastic normal force, twist left free (LIGGGHTS 3.8 rolling_friction cdt)"};
  double mu_r = 0.0;  ///< rolling resistance coefficient, >= 0

  static CdtElasticRolling configure(const PairProperties& p) { return {CdtRolling::configure(p).mu_r}; }

  /// F_n,el is load.kn d (the contact law's secant stiffness); mu_r = 0 gives no torque.
  RollingResult evaluate(const ContactState& s, const NormalLoad& load, Vec3& /*history*/) const {
    RollingResult r;
    if (mu_r > 0.0) {
      const double fn_elastic = load.kn * s.overlap;
      const double w = norm(s.w_rel);
      if (w > 1e-12) {
        const double mr = mu_r * s.R_star * (fn_elastic > 0.0 ? fn_elastic : 0.0);
        const Vec3 w_roll = s.w_rel - dot(s.w_rel, s.n) * s.n;
        r.torque = w_roll * (-mr / w);
        r.dissipated_J = mr * norm2(w_roll) / w * s.dt;
      }
    }
    return r;
  }
};

/// Elastic-plastic spring-dashpot rolling resistance, Ai et al. 2011, sect. 2.3 (model C), as
/// LIGGGHTS `rolling_friction epsd`:
///   w_r = w_rel - (w_rel . n) n                      (rolling part; twist does not count)
///   k_r = 2.25 k_n mu_r^2 R*^2                       (Ai et al.; k_n = F_n,el / d, Hertz secant)
///   M_k <- M_k - k_r w_r dt,  |M_k| <= M_m = mu_r R* max(F_n, 0)
///   M_d = -eta_r 2 sqrt(I* k_r) w_r  while |M_k| < M_m, else 0   (Ai et al. f = 0)
///   M_r = M_k + M_d, its length also kept <= M_m.
/// `history` is M_k (N m, in the tangent plane; turned with the contact frame and kept at its
/// length, like the tangential spring). Pure apart from `history`. O(1).
struct EpsdRolling {
  static constexpr LawInfo kInfo{"epsd", "rolling_friction, rolling_damping", 3, true,
                                 "elastic-plastic spring-dashpot, k_r = 2.25 k_n mu_r^2 R*^2 (Ai et al. 2011 model C)"};
  double mu_r = 0.0;     ///< rolling resistance coefficient, >= 0
  double damping = 0.0;  ///< viscous rolling damping ratio eta_r, >= 0 (LIGGGHTS epsd: 0 to 1)

  static EpsdRolling configure(const PairProperties& p) {
    require_nonnegative("rolling_friction", p.rolling_friction);
    require_nonnegative("rolling_damping", p.rolling_damping);
    return {p.rolling_friction, p.rolling_damping};
  }

  /// F_n is load.fn, k_n is load.kn.
  RollingResult evaluate(const ContactState& s, const NormalLoad& load, Vec3& history) const {
    const double fn = load.fn, kn = load.kn;
    RollingResult r;
    const double kr = 2.25 * kn * mu_r * mu_r * s.R_star * s.R_star;
    const double cap = mu_r * s.R_star * (fn > 0.0 ? fn : 0.0);
    if (!(kr > 0.0) || !(cap > 0.0)) {
      // An unloaded contact forgets its spring; the energy it held is dissipated.
      if (kr > 0.0) r.dissipated_J = 0.5 * norm2(history) / kr;
      history = Vec3{};
      return r;
    }
    const Vec3 wr = s.w_rel - dot(s.w_rel, s.n) * s.n;
    Vec3 mk = history;
    const double m2_old = norm2(mk);
    if (m2_old > 0.0) {
      mk -= dot(mk, s.n) * s.n;
      const double m2_new = norm2(mk);
      if (m2_new > 0.0) mk *= std::sqrt(m2_old / m2_new);
    }
    mk -= (kr * s.dt) * wr;
    const double m = norm(mk);
    if (m > cap) {
      // Full mobilisation: the spring slips back to the cap over the rotation (m - cap) / k_r,
      // against the mean of the old and the capped torque (exact for steady rolling, cap x w dt,
      // and for a cap that drops with no rotation, the whole stored energy above it).
      r.dissipated_J = (m - cap) * (std::sqrt(m2_old) + cap) / (2.0 * kr);
      mk *= cap / m;
      r.torque = mk;
    } else {
      Vec3 t = mk;
      if (damping > 0.0 && s.I_star > 0.0) t -= (2.0 * damping * std::sqrt(s.I_star * kr)) * wr;
      const double tl = norm(t);
      if (tl > cap) t *= cap / tl;
      r.torque = t;
      r.dissipated_J = -dot(t - mk, wr) * s.dt;
    }
    history = mk;
    r.elastic_J = 0.5 * norm2(mk) / kr;
    return r;
  }
};

}  // namespace auger::dem::contact
