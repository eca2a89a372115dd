#pragma once
/// Materials and material pairs of the DEM engine, and the pair coefficients derived from them.
#include <cstdint>
#include <string>
#include <vector>

#include "auger/dem/contact/laws.hpp"
#include "auger/dem/contact/pair_properties.hpp"

namespace auger::dem {

using MaterialIndex = std::uint8_t;

/// A solid material: particles or walls. SI units.
struct Material {
  std::string name;
  double density_kg_m3 = 2500.0;  ///< particle density; unused for walls
  double shear_modulus = 1.0e7;   ///< G in Pa
  double poisson = 0.25;          ///< Poisson ratio nu, in [0, 0.5)

  /// Young's modulus E = 2 G (1 + nu), Pa.
  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson); }
};

/// Coefficients used by the contact laws for one pair of materials.
struct PairCoefficients {
  double E_star = 0.0;    ///< effective Young's modulus, 1/E* = sum (1 - nu_i^2) / E_i, Pa
  double G_star = 0.0;    ///< effective shear modulus, 1/G* = sum (2 - nu_i) / G_i, Pa
  double beta = 0.0;      ///< damping ratio -ln e / sqrt(ln^2 e + pi^2), >= 0
  double friction = 0.0;  ///< mu
  /// The rolling law and its parameters (contact/laws.hpp; the index is the law, registry order).
  contact::RollingLaw rolling;
  /// The cohesion law and its parameters; index 0 is none.
  contact::CohesionLaw cohesion;
  /// History each chosen law keeps per contact, in doubles, indexed by contact::LawSlot: its
  /// registry row's history_doubles. The engine sizes its contact-history store from these.
  std::uint8_t history_doubles[3] = {0, 0, 0};
};

/// All materials and their pairs. Every pair that is used must be set.
class MaterialTable {
 public:
  /// Adds a material and returns its index. Throws std::invalid_argument on a bad value or
  /// more than 255 materials.
  MaterialIndex add(const Material& m);
  /// Sets the properties of the pair (a, b), symmetric. Throws std::invalid_argument on a bad
  /// value or an unknown law name (the message lists the known ones, contact/registry.hpp).
  void set_pair(MaterialIndex a, MaterialIndex b, const PairProperties& p);
  /// The index of the named material; throws std::out_of_range when unknown.
  MaterialIndex find(const std::string& name) const;

  std::size_t size() const { return materials_.size(); }
  const Material& material(MaterialIndex i) const { return materials_.at(i); }
  /// The derived coefficients of a pair; throws std::logic_error when the pair was never set.
  const PairCoefficients& pair(MaterialIndex a, MaterialIndex b) const;
  bool has_pair(MaterialIndex a, MaterialIndex b) const;
  /// What was set for the pair (for writers of other codes' input); throws std::logic_error
  /// when the pair was never set.
  const PairProperties& properties(MaterialIndex a, MaterialIndex b) const;

 private:
  std::vector<Material> materials_;
  std::vector<PairCoefficients> pairs_;  // size() x size(), symmetric
  std::vector<PairProperties> properties_;  // as pairs_
  std::vector<char> set_;
  void grow();
};

/// The damping ratio of the viscous dashpot that gives restitution e with Hertz contact
/// (EDEM, LIGGGHTS): beta = -ln e / sqrt(ln^2 e + pi^2); 0 for e = 1.
double damping_ratio_from_restitution(double e);

/// The Rayleigh time of a sphere, t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), in s.
double rayleigh_time(double radius_m, const Material& m);

}  // namespace auger::dem
