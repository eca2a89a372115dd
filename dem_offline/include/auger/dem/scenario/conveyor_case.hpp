#pragma once
/// Case runners for `auger-dem sweep`: each grid point (D, d, s, n[, fill]) built as a DEM
/// system, run to steady state, and reduced to the table's channels.
///
///   [case] kind = "ref160"   the REF-160 section from its shared settled state at speed n (the
///                            grid must be D 160, d 70, s 75); case_dir = "..." (optional)
///   [case] kind = "periodic_section" | "hopper_conveyor"   built from the grid's D, d, s, n (and
///                            fill with fill_set) and the other keys of conveyor_scenario.hpp's
///                            kinds, flat in [case] (docs/dem.md, "Screw-conveyor kinds")
///   ref160 steady-state keys (all optional): block_s, window_blocks, rel_tol, target_rel_se,
///   min_warmup_s, min_measure_s, max_s, batches; and threads, sample_every_steps, dt_s.
#include <iosfwd>
#include <string>

#include "auger/dem/measure/steady_state.hpp"
#include "auger/dem/sweep/sweep.hpp"

namespace auger::dem {

/// The [case] table of a sweep, read.
struct ConveyorCase {
  std::string kind;
  std::string case_dir;
  int threads = 0;
  std::uint64_t sample_every_steps = 10;
  double dt_s = 0.0;  ///< 0: the case's own
  SteadyStateOptions steady;
  /// The bulk density that eta_v divides by: the material's `bulk_density_kg_m3` (what a fill of
  /// 1.0 means), for ref160 its settled start state's 904 kg/m3.
  double bulk_density_kg_m3 = 0.0;
};

/// Parses spec.case_toml. Throws std::runtime_error naming the sweep file, [case] and the key.
ConveyorCase read_conveyor_case(const SweepSpec& spec);

/// The CaseRunner of `auger-dem sweep`: builds, runs to steady state, reports Q, P (scaled to
/// spec.length_m), fill, eta_v, the energy per tonne and their standard errors. Throws on a case
/// it cannot build.
CaseResult run_conveyor_case(const SweepSpec& spec, const SweepCase& c, std::ostream& progress);

}  // namespace auger::dem
