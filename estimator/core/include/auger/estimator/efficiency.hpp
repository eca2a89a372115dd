#pragma once
/// How well a screw uses its size and its power: the volumetric efficiency eta_v (the flow over
/// the flow of a full section moving as a plug at the screw's advance) and the specific energy
/// (power over flow). One definition for the DEM tables, the estimator and the firmware. No heap.
#include <cstddef>

#include "auger/units.hpp"

namespace auger {

/// Bulk densities a table may name (`bulk_density_kg_m3` metadata), kg/m3.
constexpr double kMinBulkDensity_kg_m3 = 10.0;
constexpr double kMaxBulkDensity_kg_m3 = 20000.0;

/// The flow of a full section as a plug at the screw's advance: rho_b pi/4 (D^2 - d^2) s n,
/// n in rev/s; kg/s.
constexpr double plug_flow_kg_s(double bulk_density_kg_m3, double D_m, double d_m, double s_m, double rev_s) {
  return bulk_density_kg_m3 * (kPi / 4.0) * (D_m * D_m - d_m * d_m) * s_m * rev_s;
}

/// 1 kWh/t = 3.6e6 J per 1000 kg.
constexpr double J_per_kg_to_kWh_per_t(double J_per_kg) { return J_per_kg / 3600.0; }
constexpr double kWh_per_t_to_J_per_kg(double kWh_per_t) { return kWh_per_t * 3600.0; }

/// Reads a decimal number ([sign] digits [. digits] [e [sign] digits], nothing else) of n
/// characters: strtod would pull a large part of the C library into a controller image.
/// False for anything else or a value out of the double range.
bool read_decimal(const char* text, std::size_t n, double* out);

}  // namespace auger
