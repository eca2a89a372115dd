#pragma once
/// Hertz-Mindlin (no-slip) contact with tangential history, Coulomb cap and viscous damping
/// derived from restitution, as EDEM and LIGGGHTS (gran model hertz) use it:
///   S_n = 2 E* sqrt(R* d),  S_t = 8 G* sqrt(R* d)
///   F_n = 4/3 E* sqrt(R*) d^{3/2} + 2 sqrt(5/6) beta sqrt(S_n m*) v_n      (repulsive > 0)
///   F_t = -S_t s - 2 sqrt(5/6) beta sqrt(S_t m*) v_t,  |S_t s| <= mu F_n
/// (Mindlin 1949; Tsuji et al. 1992 for the d^{1/4} damping; EDEM Theory Reference Guide 2011,
/// eqs. 1-8; LIGGGHTS normal_model_hertz / tangential_model_history). When the spring force
/// exceeds mu F_n the history is scaled back to the cap and the tangential dashpot is dropped.
/// hertz_mindlin() adds the pair's rolling law as the engine's default contact loop does; the
/// laws of the full loop and cohesion are composed with hertz_mindlin_sliding() by
/// contact::evaluate() (registry.hpp).
#include <cmath>

#include "auger/dem/contact/contact_state.hpp"
#include "auger/dem/contact/laws.hpp"
#include "auger/dem/contact/material.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem::contact {

/// The normal and tangential parts only (no rolling torque): updates the tangential history
/// `shear` (m, in the contact's tangent plane; turned with the contact frame and kept at its
/// length). Pure apart from `shear`. O(1).
inline ContactResult hertz_mindlin_sliding(const ContactState& s, const PairCoefficients& c, Vec3& shear) {
  constexpr double k2sqrt56 = 1.8257418583505538;  // 2 sqrt(5/6)
  ContactResult r;
  const double sqrt_rd = std::sqrt(s.R_star * s.overlap);
  const double Sn = 2.0 * c.E_star * sqrt_rd;
  const double St = 8.0 * c.G_star * sqrt_rd;
  const double vn = dot(s.v_rel, s.n);  // > 0 approaching
  const double eta_n = k2sqrt56 * c.beta * std::sqrt(Sn * s.m_star);
  const double fn_el = (2.0 / 3.0) * Sn * s.overlap;
  const double fn = fn_el + eta_n * vn;
  r.fn = fn;
  r.kn = (2.0 / 3.0) * Sn;
  const Vec3 vt = s.v_rel - vn * s.n;

  // Turn the history into the current tangent plane, keeping its length.
  const double s2_old = norm2(shear);
  Vec3 sh = shear;
  if (s2_old > 0.0) {
    sh -= dot(sh, s.n) * s.n;
    const double s2_new = norm2(sh);
    if (s2_new > 0.0) sh *= std::sqrt(s2_old / s2_new);
  }
  sh += vt * s.dt;

  double diss = eta_n * vn * vn * s.dt;
  // The incremental spring is not a potential: S_t follows the overlap, so its stored energy
  // 0.5 S_t s^2 changes by 0.5 (S_t - S_t,before) s^2 with no force doing work (positive while
  // the overlap grows). Counted against the dissipation so that the ledger closes; the overlap a
  // step before is d - v_n dt. Energy bookkeeping only: dropped by the compiler without it.
  if (s2_old > 0.0) {
    const double before = s.overlap - vn * s.dt;
    const double St_before = before > 0.0 ? 8.0 * c.G_star * std::sqrt(s.R_star * before) : 0.0;
    diss -= 0.5 * (St - St_before) * s2_old;
  }
  Vec3 ft;
  if (c.friction > 0.0) {
    const double eta_t = k2sqrt56 * c.beta * std::sqrt(St * s.m_star);
    Vec3 f_spring = -St * sh;
    const double fs = norm(f_spring);
    const double cap = c.friction * (fn > 0.0 ? fn : 0.0);
    if (fs > cap) {
      const double scale = fs > 0.0 ? cap / fs : 0.0;
      const double slip = (1.0 - scale) * norm(sh);
      sh *= scale;
      ft = f_spring * scale;
      diss += cap * slip;
    } else {
      ft = f_spring - eta_t * vt;
      diss += eta_t * norm2(vt) * s.dt;
    }
  } else {
    sh = Vec3{};
  }
  shear = sh;
  r.tangential = ft;
  r.force = ft - fn * s.n;
  r.elastic_J = 0.4 * fn_el * s.overlap + 0.5 * St * norm2(sh);
  r.dissipated_J = diss;
  return r;
}

/// Hertz-Mindlin with the pair's rolling law when it is one of the default contact loop's
/// (contact::kDefaultLoop: CDT, its LIGGGHTS form; no torque for another): the default law of the
/// engine, what contact::evaluate<false, false> computes. Updates `shear` as
/// hertz_mindlin_sliding(). O(1).
inline ContactResult hertz_mindlin(const ContactState& s, const PairCoefficients& c, Vec3& shear) {
  ContactResult r = hertz_mindlin_sliding(s, c, shear);
  Vec3 no_history;
  add_rolling<false>(c.rolling, s, r, no_history);
  return r;
}

}  // namespace auger::dem::contact
