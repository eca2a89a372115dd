#pragma once
// Pieces shared by the scenario parsers: regions, size distributions, materials and pairs read
// from TOML tables (SI keys with the unit in the name). Private to dem_offline/src.
#include "auger/dem/contact/material.hpp"
#include "auger/dem/regions/regions.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

/// A region table: shape = "box" with lo_m, hi_m; or "annulus" with base_m, axis, length_m,
/// r_inner_m (0), r_outer_m, angle_begin_deg (0), angle_end_deg (360), reference ([0, 1, 0]).
Region region_from_toml(const tomlkeys::Keys& k);

/// Sizes from the keys of a table: radius_m (fixed), or radius_min_m + radius_max_m (uniform in
/// radius), or radii_m + mass_fractions (discrete). `fallback` when none is given (radius <= 0:
/// one is required).
SizeDistribution sizes_from_toml(const tomlkeys::Keys& k, double fallback_radius_m = 0.0);

/// The keys sizes_from_toml reads.
inline constexpr const char* kSizeKeys[] = {"radius_m", "radius_min_m", "radius_max_m", "radii_m", "mass_fractions"};

/// A [[material]] table: name, density_kg_m3, shear_modulus_Pa, poisson (0.25).
Material material_from_toml(const tomlkeys::Keys& k);

/// The pair keys into p: restitution, friction, rolling_friction, contact_model, rolling_model,
/// rolling_damping, cohesion_model, cohesion_energy_density_J_m3 (absent keys keep p's value).
void pair_from_toml(const tomlkeys::Keys& k, PairProperties& p);

}  // namespace auger::dem
