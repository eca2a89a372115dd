#pragma once
/// Hertz-Mindlin (no-slip) contact with tangential history, Coulomb cap and viscous damping
/// derived from restitution, as EDEM and LIGGGHTS (gran model hertz) use it:
///   S_n = 2 E* sqrt(R* d),  S_t = 8 G* sqrt(R* d)
///   F_n = 4/3 E* sqrt(R*) d^{3/2} + 2 sqrt(5/6) beta sqrt(S_n m*) v_n      (repulsive > 0)
///   F_t = -S_t s - 2 sqrt(5/6) beta sqrt(S_t m*) v_t,  |S_t s| <= mu F_n
/// (Mindlin 1949; Tsuji et al. 1992 for the d^{1/4} damping; EDEM Theory Reference Guide 2011,
/// eqs. 1-8; LIGGGHTS normal_model_hertz / tangential_model_history). When the spring force
/// exceeds mu F_n the history is scaled back to the cap and the tangential dashpot is dropped.
/// Rolling resistance: constant directional torque, M_r = -mu_r R* F_n w_r / |w_r|
/// (Ai et al., Powder Technology 206 (2011) 269, model A).
#include <cmath>

#include "auger/dem/material.hpp"
#include "auger/dem/vec3.hpp"

namespace auger::dem::contact {

/// The geometric and kinematic state of one contact, seen from the particle.
struct ContactState {
  double overlap = 0.0;  ///< d > 0, m
  Vec3 n;                ///< unit normal from the particle toward the other body
  Vec3 v_rel;            ///< velocity of the particle's contact point minus the other's, m/s
  Vec3 w_rel;            ///< angular velocity of the particle minus the other's, rad/s
  double R_star = 0.0;   ///< effective radius, m
  double m_star = 0.0;   ///< effective mass, kg
  double dt = 0.0;       ///< timestep, s
};

/// What a contact gives the particle.
struct ContactResult {
  Vec3 force;           ///< total force on the particle, N
  Vec3 tangential;      ///< the tangential part of force, N (its torque arm is the caller's)
  Vec3 rolling_torque;  ///< rolling-resistance torque on the particle, N m
  double fn = 0.0;      ///< normal force, N (> 0 repulsive)
  double dissipated_J = 0.0;  ///< energy dissipated during this step (dashpots, slip, rolling), J
  double elastic_J = 0.0;     ///< elastic energy stored now (normal and tangential springs), J
};

/// Evaluates the contact and updates the tangential history `shear` (m, in the contact's
/// tangent plane; turned with the contact frame and kept at its length). Pure apart from
/// `shear`. O(1).
inline ContactResult hertz_mindlin(const ContactState& s, const PairCoefficients& c, Vec3& shear) {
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

  if (c.rolling_friction > 0.0) {
    const double w = norm(s.w_rel);
    if (w > 1e-12) {
      const double mr = c.rolling_friction * s.R_star * (fn > 0.0 ? fn : 0.0);
      r.rolling_torque = s.w_rel * (-mr / w);
      diss += mr * w * s.dt;
    }
  }
  r.dissipated_J = diss;
  return r;
}

}  // namespace auger::dem::contact
