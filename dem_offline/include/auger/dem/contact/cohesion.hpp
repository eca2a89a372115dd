#pragma once
/// Cohesion laws: none, and simplified JKR (SJKR). Each is a law of contact/law.hpp (parameters,
/// kInfo, configure(), evaluate()) listed in contact/laws.hpp.
#include <string>

#include "auger/dem/contact/law.hpp"
#include "auger/units.hpp"

namespace auger::dem::contact {

/// No cohesion: the first of the cohesion list (contact/laws.hpp), never evaluated.
struct NoCohesion {
  static constexpr LawInfo kInfo{"none", "", 0, false, "no cohesion"};

  static NoCohesion configure(const PairProperties&) { return {}; }
  CohesionResult evaluate(const ContactState&) const { return {}; }
};

/// Simplified JKR cohesion, as LIGGGHTS `cohesion sjkr`: while the bodies overlap
///   F = k A,  A = 2 pi R* d
/// with k the cohesion energy density (J/m^3). A is the first-order area of the lens in which
/// the undeformed spheres intersect (exact lens: pi a^2, a^2 = 2 R* d - O(d^2)); LIGGGHTS sjkr
/// takes the exact lens, sjkr2 takes 4 pi R* d. The first-order form has the exact potential
/// U = -pi k R* d^2, so the energy ledger closes. No history. O(1).
struct SjkrCohesion {
  static constexpr LawInfo kInfo{"sjkr", "cohesion_energy_density_J_m3", 0, false,
                                 "simplified JKR, F = k 2 pi R* d while overlapping"};
  double energy_density_J_m3 = 0.0;  ///< k, >= 0

  static SjkrCohesion configure(const PairProperties& p) {
    if (!(p.cohesion_energy_density_J_m3 > 0.0))
      throw BadInput<std::invalid_argument>("cohesion 'sjkr' needs cohesion_energy_density_J_m3 > 0, got " +
                                            std::to_string(p.cohesion_energy_density_J_m3));
    return {p.cohesion_energy_density_J_m3};
  }

  CohesionResult evaluate(const ContactState& s) const {
    const double c = kPi * energy_density_J_m3 * s.R_star;
    return {2.0 * c * s.overlap, -c * s.overlap * s.overlap};
  }
};

}  // namespace auger::dem::contact
