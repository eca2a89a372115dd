// Mass through planes against the axial momentum in a periodic flow: over a run, the mass that
// crosses a plane equals the time integral of Q = sum m v_x / L within the granularity of
// single particles (each contributes less than one crossing of error).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "auger/dem/regions/regions.hpp"
#include "auger/dem/core/system.hpp"
#include "dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::cement_materials;

TEST_CASE("periodic chute: the plane counts over time match the axial-momentum flow") {
  const double L = 0.06, slope = 0.6;  // rad, steeper than the wall friction angle
  SystemConfig cfg;
  cfg.gravity_m_s2 = {9.81 * std::sin(slope), 0, -9.81 * std::cos(slope)};
  cfg.periodic = {0, 0.0, L};
  cfg.dt_s = 2e-5;
  cfg.threads = 1;
  System sys(cement_materials(0.5, 0.4, 0.05, 0.3, 0.05), cfg);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  sys.add_plane({{0, 0, 0}, {0, 1, 0}, 1, "side -y"});
  sys.add_plane({{0, 0.03, 0}, {0, -1, 0}, 1, "side +y"});
  InsertSpec s;
  s.region = Region::box({0, 0, 0}, {L, 0.03, 0.03});
  s.sizes = SizeDistribution::uniform(0.0015, 0.002);
  s.packing_fraction = 0.3;
  s.seed = 11;
  const InsertReport rep = sys.insert(s);
  REQUIRE(rep.inserted > 300);
  constexpr int kPlanes = 8;
  for (int k = 0; k < kPlanes; ++k) sys.add_flow_plane({{L * k / kPlanes, 0, 0}, {1, 0, 0}, "x" + std::to_string(k)});
  sys.initialize();
  double mom_mass = 0.0;  // integral of Q dt, kg
  const int steps = 15000;
  for (int i = 0; i < steps; ++i) {
    sys.step();
    mom_mass += sys.momentum(0) / L * sys.dt_s();
  }
  double mean_plane = 0.0;
  double m_mean = 0.0;
  for (double m : sys.particles().mass) m_mean += m;
  m_mean /= static_cast<double>(sys.particles().size());
  const double n = static_cast<double>(sys.particles().size());
  // Each particle's fractional crossing is uniform in (-1, 1) x m at worst: sd sqrt(n / 3) m.
  const double single_tol = 4.0 * std::sqrt(n / 3.0) * m_mean;
  for (int k = 0; k < kPlanes; ++k) {
    const double mk = sys.flow_plane_tally(static_cast<std::size_t>(k)).mass_kg;
    CAPTURE(k);
    CHECK(std::abs(mk - mom_mass) < single_tol);
    mean_plane += mk / kPlanes;
  }
  std::printf("chute: %zu particles, %.3f s: momentum integral %.5f kg, planes mean %.5f kg (one particle %.2e kg, "
              "%.1f periods travelled)\n",
              sys.particles().size(), sys.time_s(), mom_mass, mean_plane, m_mean,
              mom_mass / (n * m_mean));
  CHECK(mom_mass > 1.5 * n * m_mean);  // the material moved over 1.5 periods on average
  // Averaged over evenly spaced planes, each particle's error is below 1/kPlanes of a crossing.
  CHECK(std::abs(mean_plane - mom_mass) < 4.0 * std::sqrt(n / 3.0) * m_mean / kPlanes + 1e-9);
  CHECK(std::abs(mean_plane - mom_mass) < 0.01 * mom_mass);
}
