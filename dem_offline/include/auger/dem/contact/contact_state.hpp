#pragma once
/// What every contact law sees (ContactState) and gives back (ContactResult).
#include "auger/dem/core/vec3.hpp"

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
  /// Effective rolling inertia 1 / sum 1 / (I_i + m_i R_i^2), kg m^2 (Ai et al. 2011, sect. 2.3;
  /// a wall counts as infinite). Read only by the EPSD rolling damping.
  double I_star = 0.0;
};

/// What a contact gives the particle.
struct ContactResult {
  Vec3 force;           ///< total force on the particle, N
  Vec3 tangential;      ///< the tangential part of force, N (its torque arm is the caller's)
  Vec3 rolling_torque;  ///< rolling-resistance torque on the particle, N m
  double fn = 0.0;      ///< normal force, N (> 0 repulsive; cohesion included)
  double kn = 0.0;      ///< normal secant stiffness F_n,elastic / d, N/m (read by EPSD rolling)
  double dissipated_J = 0.0;  ///< energy dissipated during this step (dashpots, slip, rolling; less the
                              ///< tangential stiffness change), J
  double elastic_J = 0.0;     ///< energy stored now (springs, minus the cohesion well depth), J
};

}  // namespace auger::dem::contact
