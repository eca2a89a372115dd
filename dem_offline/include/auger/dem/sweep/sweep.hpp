#pragma once
/// Sweeps: the grid of (D, d, s, n[, fill_set]) cases, each run to steady state by a case runner,
/// gathered into a lookup table. Resumable (a journal of finished cases), shardable for batch
/// schedulers (--shard i/N, joined by `auger table merge`) and spread over MPI ranks.
///
/// Sweep file (TOML):
///   [sweep]  name = "paper-table4-cement"; L_m = 4.0   (power is scaled to this length)
///   [grid]   D_mm = [150, 200]; d_mm = [60]; s_mm = [100, 150, 200];
///            n_rpm = [20, 30, 40]   (or "20:80:10"); fill_set = [0.5, 1.0]   (optional axis)
///   [case]   kind = "periodic"; ... (everything the case runner reads; kept as TOML text)
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace auger::dem {

struct SweepSpec {
  std::string source;  ///< the sweep file, for messages and provenance
  std::string name;
  double length_m = 4.0;
  /// [sweep] provenance: where the case's values come from (which targets fitted which
  /// parameters), written into the table's metadata; one line.
  std::string provenance;
  std::vector<double> D_mm, d_mm, s_mm, n_rpm;
  std::vector<double> fill_set;  ///< empty: the table has no fill axis
  std::string case_kind;         ///< [case] kind
  std::string case_toml;         ///< the [case] table as TOML text, for the runner
  std::uint32_t crc = 0;         ///< CRC-32 of the sweep file's text
};

/// Reads a sweep file. Throws std::runtime_error naming the file, line and key.
SweepSpec load_sweep(const std::string& path);

struct SweepCase {
  std::size_t index = 0;  ///< row-major over D, d, s, n, fill_set
  double D_mm = 0, d_mm = 0, s_mm = 0, n_rpm = 0;
  double fill_set = 0;  ///< meaningful when the spec has a fill axis
};

/// Every case of the grid, in index order.
std::vector<SweepCase> sweep_cases(const SweepSpec& spec);

/// What a case runner measured at steady state (power already scaled to spec.length_m).
struct CaseResult {
  double Q_tph = 0, Q_std_tph = 0;  ///< mean flow and its standard error
  double P_kW = 0, P_std_kW = 0;    ///< mean power and its standard error
  double fill = 0, fill_std = 0;    ///< fill of the free volume
  double run_s = 0;                 ///< simulated seconds the case took to reach and measure steady state
  double steps = 0;                 ///< timesteps run
  /// Volumetric efficiency: Q over the full-section flow rho_b pi/4 (D^2 - d^2) s n, with the
  /// case's bulk density (the table's `bulk_density_kg_m3`), and its standard error.
  double eta_v = 0, eta_v_std = 0;
  /// Specific energy P / Q (P for L_m) over the same batches as Q and P, kWh/t, and its error.
  double E_kWh_per_t = 0, E_std_kWh_per_t = 0;
};

using CaseRunner = std::function<CaseResult(const SweepSpec&, const SweepCase&, std::ostream& progress)>;

/// Part i (0-based) of N of the cases: those with index % N == i.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};

/// Parses "i/N" (0 <= i < N). Throws std::invalid_argument.
Shard parse_shard(const std::string& text);

struct SweepOptions {
  /// The table to write (.augtab; its CSV beside it). With a shard: the partial CSV to write.
  std::string output;
  Shard shard;
  std::string engine_version;  ///< provenance
  double bulk_density_kg_m3 = 0;  ///< provenance: the bulk density of eta_v (0: not written)
  std::string created;         ///< provenance: the date, given by the caller (UTC, ISO 8601)
};

struct SweepReport {
  std::size_t cases = 0;    ///< cases of this shard
  std::size_t resumed = 0;  ///< found finished in the journal, not run again
  std::size_t run = 0;      ///< run now
  bool table_written = false;
  std::string journal;      ///< where finished cases are kept
};

/// The journal of a sweep: the partial CSV that finished cases are appended to.
std::string journal_path(const SweepOptions& options);

/// Runs every case of the shard that the journal does not hold yet, appending each result to
/// the journal as it finishes (flushed to disk), then writes the table when the grid is
/// complete (the full sweep) or leaves the journal as the shard's partial table. A journal made
/// from another sweep file (CRC differs) is an error, never mixed in.
SweepReport run_sweep(const SweepSpec& spec, const CaseRunner& runner, const SweepOptions& options,
                      std::ostream& progress);

/// As run_sweep, with the cases dealt out over the ranks of MPI_COMM_WORLD (MPI initialised by
/// the caller); rank 0 keeps the journal and writes the table. Only where built with MPI.
SweepReport run_sweep_mpi(const SweepSpec& spec, const CaseRunner& runner, const SweepOptions& options,
                          std::ostream& progress);

/// True when this build has MPI.
bool sweep_has_mpi();

}  // namespace auger::dem
