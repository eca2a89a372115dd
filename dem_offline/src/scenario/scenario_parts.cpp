// The TOML pieces every scenario parser shares (scenario_parts.hpp): regions, size distributions,
// materials and pair properties, each read with its keys checked.
#include "scenario/scenario_parts.hpp"

#include <stdexcept>

#include "auger/units.hpp"

namespace auger::dem {

namespace {
constexpr double kDeg = kPi / 180.0;
}

Region region_from_toml(const tomlkeys::Keys& k) {
  const std::string shape = k.choice("shape", "box", {"box", "annulus"});
  try {
    if (shape == "box") {
      k.allow({"shape", "lo_m", "hi_m"});
      return Region::box(k.vec3("lo_m"), k.vec3("hi_m"));
    }
    k.allow({"shape", "base_m", "axis", "length_m", "r_inner_m", "r_outer_m", "angle_begin_deg", "angle_end_deg",
             "reference"});
    return Region::annulus(k.vec3("base_m"), k.vec3("axis", Vec3{1, 0, 0}), k.positive("length_m"),
                           k.number("r_inner_m", 0.0), k.positive("r_outer_m"), k.number("angle_begin_deg", 0.0) * kDeg,
                           k.number("angle_end_deg", 360.0) * kDeg, k.vec3("reference", Vec3{0, 1, 0}));
  } catch (const std::invalid_argument& e) {
    k.fail("shape", std::string(": ") + e.what(), e);
  }
}

SizeDistribution sizes_from_toml(const tomlkeys::Keys& k, double fallback_radius_m) {
  const int given = int(k.has("radius_m")) + int(k.has("radius_min_m") || k.has("radius_max_m")) +
                    int(k.has("radii_m") || k.has("mass_fractions"));
  if (given > 1) k.fail("radius_m", "radius_m, radius_min_m/radius_max_m and radii_m/mass_fractions: give one");
  try {
    if (k.has("radius_m")) return SizeDistribution::fixed(k.positive("radius_m"));
    if (k.has("radius_min_m") || k.has("radius_max_m"))
      return SizeDistribution::uniform(k.positive("radius_min_m"), k.positive("radius_max_m"));
    if (k.has("radii_m") || k.has("mass_fractions")) {
      if (!k.has("radii_m") || !k.has("mass_fractions")) k.fail("radii_m", "needs mass_fractions too (and back)");
      return SizeDistribution::discrete(k.numbers("radii_m"), k.numbers("mass_fractions"));
    }
  } catch (const std::invalid_argument& e) {
    k.fail("radius_m", std::string(": ") + e.what(), e);
  }
  if (!(fallback_radius_m > 0.0)) k.fail("radius_m", "(or radius_min_m/radius_max_m, or radii_m/mass_fractions) is needed");
  return SizeDistribution::fixed(fallback_radius_m);
}

Material material_from_toml(const tomlkeys::Keys& k) {
  k.allow({"name", "density_kg_m3", "shear_modulus_Pa", "poisson"});
  Material m;
  m.name = k.string("name");
  m.density_kg_m3 = k.positive("density_kg_m3");
  m.shear_modulus = k.positive("shear_modulus_Pa");
  m.poisson = k.number("poisson", 0.25);
  if (!(m.poisson >= 0.0 && m.poisson < 0.5)) k.fail("poisson", "must be in [0, 0.5)");
  return m;
}

void pair_from_toml(const tomlkeys::Keys& k, PairProperties& p) {
  p.restitution = k.number("restitution", p.restitution);
  p.friction = k.number("friction", p.friction);
  p.rolling_friction = k.number("rolling_friction", p.rolling_friction);
  p.contact_model = k.string("contact_model", p.contact_model);
  p.rolling_model = k.string("rolling_model", p.rolling_model);
  p.rolling_damping = k.number("rolling_damping", p.rolling_damping);
  p.cohesion_model = k.string("cohesion_model", p.cohesion_model);
  p.cohesion_energy_density_J_m3 = k.number("cohesion_energy_density_J_m3", p.cohesion_energy_density_J_m3);
}

}  // namespace auger::dem
