#pragma once
// Private: the state of System's inlets, outlets and flow planes (system_regions.cpp).
#include <cstdint>
#include <vector>

#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/regions/regions.hpp"
#include "auger/dem/core/system.hpp"

namespace auger::dem {

struct InletState {
  Inlet def;
  SplitMix64 rng;
  double fed_kg = 0.0;         // handed over by feed_inlet, cumulative
  double next_radius_m = 0.0;  // drawn, waiting for room (0: none drawn)
  std::uint64_t start_step = 0;
  double start_time_s = 0.0;
  Tally tally;
};

struct OutletState {
  Outlet def;
  Tally tally;
  std::vector<RemovedParticle> removed;
};

struct PlaneState {
  FlowPlane def;
  Tally tally;
};

struct System::Regions {
  std::vector<InletState> inlets;
  std::vector<OutletState> outlets;
  std::vector<PlaneState> planes;
  MassLedger ledger;
  double interval_start_s = 0.0;
  std::vector<Vec3> x_prev;  // positions before the drift (planes only)
  // Mesh bins for touches_wall() before the first step (the engine's are built by then).
  std::vector<MeshBins> probe_bins;
  double probe_margin_m = 0.0;
};

}  // namespace auger::dem
