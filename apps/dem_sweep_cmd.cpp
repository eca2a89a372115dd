// `auger-dem sweep FILE -o TABLE`: every case of a sweep file to steady state into a table,
// resumed from its journal; a shard of the cases (--shard i/N) or the cases spread over MPI
// ranks (--mpi), with the engine version and the time of making in the table's provenance.
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#ifdef AUGER_HAVE_MPI
#include <mpi.h>
#endif

#include "auger/dem/scenario/conveyor_case.hpp"
#include "auger/dem/sweep/sweep.hpp"
#include "auger_dem_version.h"
#include "dem_commands.hpp"

namespace auger::dem_cli {

namespace {

struct SweepArgs {
  std::string spec, output, shard;
  bool mpi = false;
};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void run_sweep_command(const SweepArgs& a) {
  const auger::dem::SweepSpec spec = auger::dem::load_sweep(a.spec);
  // Bad [case] keys fail here, before any case runs.
  const auger::dem::ConveyorCase kase = auger::dem::read_conveyor_case(spec);
  auger::dem::SweepOptions o;
  o.bulk_density_kg_m3 = kase.bulk_density_kg_m3;
  o.output = a.output;
  if (!a.shard.empty()) o.shard = auger::dem::parse_shard(a.shard);
  o.engine_version = AUGER_DEM_VERSION;
  o.created = utc_now();
  auger::dem::SweepReport r;
  if (a.mpi) {
#ifdef AUGER_HAVE_MPI
    MPI_Init(nullptr, nullptr);
    try {
      r = auger::dem::run_sweep_mpi(spec, auger::dem::run_conveyor_case, o, std::cerr);
    } catch (...) {
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Finalize();
    if (rank != 0) return;
#else
    throw std::runtime_error("--mpi: this auger-dem was built without MPI");
#endif
  } else {
    r = auger::dem::run_sweep(spec, auger::dem::run_conveyor_case, o, std::cerr);
  }
  std::printf("sweep %s: %zu cases, %zu run now, %zu resumed from %s\n", spec.name.c_str(), r.cases, r.run, r.resumed,
              r.journal.c_str());
  if (r.table_written) std::printf("table: %s (and its .csv)\n", a.output.c_str());
  else std::printf("partial table: %s (join the shards with auger table merge)\n", r.journal.c_str());
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* sub = app.add_subcommand("sweep", "run a grid of cases to steady state into a table (resumable)");
  sub->add_option("sweep", a->spec, "sweep .toml ([sweep], [grid], [case])")->required();
  sub->add_option("-o,--output", a->output, "table to write (.augtab; its .csv beside it)")->required();
  sub->add_option("--shard", a->shard, "run part i/N of the cases into a partial CSV");
  sub->add_flag("--mpi", a->mpi, "spread the cases over MPI ranks (mpirun -np N auger-dem sweep ...)");
  sub->callback([a] { run_sweep_command(*a); });
}

}  // namespace auger::dem_cli
