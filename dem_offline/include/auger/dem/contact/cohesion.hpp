#pragma once
/// Cohesion laws: simplified JKR (SJKR). Parameter struct + evaluate(); the registry
/// (registry.hpp) maps names to them.
#include <cstdint>

#include "auger/dem/contact/contact_state.hpp"
#include "auger/units.hpp"

namespace auger::dem::contact {

enum class CohesionModel : std::uint8_t { kNone = 0, kSjkr = 1 };

/// The cohesion of one contact.
struct CohesionResult {
  double force_N = 0.0;   ///< attractive, >= 0 (pulls the particle along n, toward the other body)
  double energy_J = 0.0;  ///< potential of the attraction, <= 0 (zero when the contact opens)
};

/// Simplified JKR cohesion, as LIGGGHTS `cohesion sjkr`: while the bodies overlap
///   F = k A,  A = 2 pi R* d
/// with k the cohesion energy density (J/m^3). A is the first-order area of the lens in which
/// the undeformed spheres intersect (exact lens: pi a^2, a^2 = 2 R* d - O(d^2)); LIGGGHTS sjkr
/// takes the exact lens, sjkr2 takes 4 pi R* d. The first-order form has the exact potential
/// U = -pi k R* d^2, so the energy ledger closes. No history. O(1).
struct SjkrCohesion {
  double energy_density_J_m3 = 0.0;  ///< k, >= 0

  CohesionResult evaluate(const ContactState& s) const {
    const double c = kPi * energy_density_J_m3 * s.R_star;
    return {2.0 * c * s.overlap, -c * s.overlap * s.overlap};
  }
};

}  // namespace auger::dem::contact
