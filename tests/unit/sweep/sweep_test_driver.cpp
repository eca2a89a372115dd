// Runs a sweep with the closed-form case runner: serially, as a shard, or over MPI ranks.
// Usage: sweep_test_driver SPEC OUT [--shard i/N] [--mpi]
#include <cstring>
#include <iostream>
#include <string>

#ifdef AUGER_TEST_WITH_MPI
#include <mpi.h>
#endif

#include "analytic_runner.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: sweep_test_driver SPEC OUT [--shard i/N] [--mpi]\n";
    return 2;
  }
  auger::dem::SweepOptions o;
  o.output = argv[2];
  o.created = "fixed for tests";
  bool mpi = false;
  for (int i = 3; i < argc; ++i) {
    if (std::strcmp(argv[i], "--mpi") == 0) mpi = true;
    else if (std::strcmp(argv[i], "--shard") == 0 && i + 1 < argc) o.shard = auger::dem::parse_shard(argv[++i]);
  }
  try {
    const auger::dem::SweepSpec spec = auger::dem::load_sweep(argv[1]);
    if (mpi) {
#ifdef AUGER_TEST_WITH_MPI
      MPI_Init(&argc, &argv);
      auger::dem::run_sweep_mpi(spec, auger::test::analytic_case, o, std::cout);
      MPI_Finalize();
#else
      std::cerr << "built without MPI\n";
      return 2;
#endif
    } else {
      auger::dem::run_sweep(spec, auger::test::analytic_case, o, std::cout);
    }
  } catch (const std::exception& e) {
    std::cerr << "sweep_test_driver: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
