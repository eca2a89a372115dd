#pragma once
/// What is set for a pair of materials: the properties the contact laws read and the law names.
/// Its own header so that a law's configure function (contact/law.hpp) can read it without the
/// material table (material.hpp), which stores the laws.
#include <string>

namespace auger::dem {

/// What is set for a pair of materials. The law names are those of contact/registry.hpp; a
/// value that the chosen laws do not read (rolling_damping without "epsd", a cohesion energy
/// density without "sjkr") is refused by MaterialTable::set_pair.
struct PairProperties {
  double restitution = 0.5;        ///< normal coefficient of restitution e in (0, 1]
  double friction = 0.5;           ///< Coulomb sliding friction mu >= 0
  double rolling_friction = 0.0;   ///< rolling resistance coefficient mu_r >= 0 (its unit is the rolling law's)
  std::string contact_model = "hertz_mindlin";  ///< normal and tangential law
  std::string rolling_model = "cdt";            ///< a rolling law of contact/laws.hpp ("cdt", "epsd", ...)
  double rolling_damping = 0.0;    ///< epsd: viscous rolling damping ratio eta_r >= 0
  std::string cohesion_model = "none";          ///< "none" or a cohesion law of contact/laws.hpp ("sjkr")
  double cohesion_energy_density_J_m3 = 0.0;    ///< sjkr: k in F = k A, >= 0
};

}  // namespace auger::dem
