// Insertion, outlets, flow planes and the fill profile (regions.hpp, fill_profile.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/scenario/ref160.hpp"
#include "auger/dem/regions/regions.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/units.hpp"

using namespace auger::dem;

namespace {

using auger::kPi;

MaterialTable mats() {
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.add({"w", 7800, 1e7, 0.25});
  t.set_pair(0, 0, {0.5, 0.3, 0.05});
  t.set_pair(0, 1, {0.5, 0.3, 0.05});
  return t;
}

// Smallest gap between two spheres (negative: overlap), brute force.
double min_gap(const Particles& p) {
  double g = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) g = std::min(g, norm(p.x[i] - p.x[j]) - p.radius[i] - p.radius[j]);
  return g;
}

double total_mass(const Particles& p) {
  double m = 0.0;
  for (double v : p.mass) m += v;
  return m;
}

}  // namespace

TEST_CASE("insertion reaches the packing fraction asked, without overlaps, and is deterministic per seed") {
  auto fill = [](std::uint64_t seed) {
    SystemConfig cfg;
    System sys(mats(), cfg);
    InsertSpec s;
    s.region = Region::box({0, 0, 0}, {0.04, 0.04, 0.04});
    s.sizes = SizeDistribution::fixed(0.002);
    s.packing_fraction = 0.25;
    s.seed = seed;
    const InsertReport r = sys.insert(s);
    return std::make_pair(r, sys.particles());
  };
  const auto [rep, p] = fill(7);
  const double V = 0.04 * 0.04 * 0.04, v1 = 4.0 / 3.0 * kPi * 0.002 * 0.002 * 0.002;
  CHECK(rep.complete);
  CHECK(rep.packing_fraction <= 0.25);
  CHECK(rep.packing_fraction > 0.25 - v1 / V);
  CHECK(rep.inserted == p.size());
  CHECK(min_gap(p) >= 0.0);
  for (const Vec3& x : p.x)
    for (int k = 0; k < 3; ++k) {
      CHECK(x[k] >= 0.002);
      CHECK(x[k] <= 0.038);
    }
  const auto again = fill(7);
  REQUIRE(again.second.size() == p.size());
  bool same = true;
  for (std::size_t i = 0; i < p.size(); ++i) same = same && again.second.x[i].x == p.x[i].x && again.second.x[i].z == p.x[i].z;
  CHECK(same);
  const auto other = fill(8);
  CHECK(other.second.x[0].x != p.x[0].x);
}

TEST_CASE("insertion by count and by mass; discrete sizes split the mass as asked") {
  System sys(mats(), SystemConfig{});
  InsertSpec s;
  s.region = Region::box({0, 0, 0}, {0.1, 0.1, 0.1});
  s.sizes = SizeDistribution::discrete({0.0015, 0.003}, {0.3, 0.7});
  s.mass_kg = 0.25;
  const InsertReport r = sys.insert(s);
  CHECK(r.complete);
  CHECK(r.mass_kg <= 0.25);
  CHECK(r.mass_kg > 0.25 - 1675 * 4.0 / 3.0 * kPi * 0.003 * 0.003 * 0.003);
  double small = 0.0;
  for (std::size_t i = 0; i < sys.particles().size(); ++i)
    if (sys.particles().radius[i] < 0.002) small += sys.particles().mass[i];
  CHECK(small / r.mass_kg == doctest::Approx(0.3).epsilon(0.1));
  CHECK(min_gap(sys.particles()) >= 0.0);
  InsertSpec c = s;
  c.mass_kg = 0.0;
  c.count = 25;
  c.seed = 3;
  const std::size_t before = sys.particles().size();
  CHECK(sys.insert(c).inserted == 25);
  CHECK(sys.particles().size() == before + 25);
  CHECK(min_gap(sys.particles()) >= 0.0);  // clear of those already there
  InsertSpec none = s;
  none.mass_kg = 0.0;
  CHECK_THROWS_AS(sys.insert(none), std::invalid_argument);
  CHECK_THROWS_AS(SizeDistribution::discrete({0.001, 0.002}, {0.5, 0.6}), std::invalid_argument);
}

TEST_CASE("an annulus sector between shaft and tube fills clear of both walls") {
  System sys(mats(), SystemConfig{});
  sys.add_cylinder({{0, 0, 0}, {1, 0, 0}, 0.05, true, 1, "tube"});
  sys.add_cylinder({{0, 0, 0}, {1, 0, 0}, 0.02, false, 1, "shaft"});
  InsertSpec s;
  // Region wider than the free space: the walls must reject what pokes into them.
  s.region = Region::annulus({0, 0, 0}, {1, 0, 0}, 0.06, 0.015, 0.055, -kPi, 0.0, {0, 1, 0});
  s.sizes = SizeDistribution::uniform(0.002, 0.003);
  s.count = 300;
  const InsertReport r = sys.insert(s);
  CHECK(r.inserted == 300);
  const Particles& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double rr = std::hypot(p.x[i].y, p.x[i].z);
    CHECK(rr + p.radius[i] <= 0.05);
    CHECK(rr - p.radius[i] >= 0.02);
    CHECK(p.x[i].z <= -p.radius[i] + 1e-12);  // lower half: angles -pi..0 from +y about +x
  }
  sys.initialize();
  CHECK(sys.contact_count() == 0);
}

TEST_CASE("insertion into the REF-160 free space keeps clear of the screw mesh") {
  Ref160Options o;
  o.case_dir = std::string(AUGER_SOURCE_DIR) + "/../shared/cases/REF-160";
  o.keep_below_z_m = -1.0;  // no particles from the settled state
  o.keep_below_z_m = -0.078;
  Ref160System c = make_ref160(o);
  System& sys = *c.system;
  const std::size_t n0 = sys.particles().size();
  InsertSpec s;
  s.region = Region::annulus({0, 0, 0}, {1, 0, 0}, Ref160::kPeriod_m, Ref160::kShaftRadius_m, Ref160::kTubeRadius_m);
  s.sizes = SizeDistribution::fixed(Ref160::kParticleRadius_m);
  s.count = 1500;
  CHECK(sys.insert(s).inserted == 1500);
  sys.initialize();
  CHECK(sys.particles().size() == n0 + 1500);
  // The contact code (not the insertion's own probe) finds no inserted sphere touching the
  // screw, the tube or another sphere: the contacts are those the settled ones had.
  Ref160System ref = make_ref160(o);
  ref.system->initialize();
  CHECK(sys.contact_count() == ref.system->contact_count());
  CHECK(sys.wall_load(c.screw_wall).contacts == ref.system->wall_load(ref.screw_wall).contacts);
}

TEST_CASE("a particle added during a run collides: the neighbour lists are rebuilt") {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  cfg.dt_s = 1e-6;
  System sys(mats(), cfg);
  sys.add_particle({0, 0, 0}, {}, 0.003, 0);
  sys.add_particle({0.5, 0, 0}, {}, 0.003, 0);
  sys.step(100);
  const std::uint32_t id = sys.add_particle({0.0062, 0, 0}, {-0.5, 0, 0}, 0.003, 0);
  CHECK(id == 2);
  sys.step(2000);
  const Particles& p = sys.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Equal masses, e = 0.5: the hitter keeps (1 - e)/2 of its speed, the other takes (1 + e)/2.
    if (p.id[i] == 2) CHECK(p.v[i].x == doctest::Approx(-0.125).epsilon(0.05));
    if (p.id[i] == 0) CHECK(p.v[i].x == doctest::Approx(-0.375).epsilon(0.05));
  }
  CHECK_THROWS_AS(sys.add_particle({1, 1, 1}, {}, 0.004, 0), std::invalid_argument);  // above r_max
}

TEST_CASE("plane flow equals m x count for particles thrown through at a known speed, with the periodic wrap") {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  cfg.dt_s = 2e-5;
  cfg.periodic = {0, 0.0, 0.1};
  System sys(mats(), cfg);
  const double v = 0.7, T = 0.2;  // each particle travels 0.14 m: more than the period
  std::vector<double> x0;
  for (int i = 0; i < 20; ++i) {
    x0.push_back(0.0012 + 0.005 * i);  // no start or end within 1 mm of a plane image
    // Rows apart in y so that they never touch; the odd ones fly backwards at half the speed.
    sys.add_particle({x0.back(), 0.01 * i, 0}, {i % 2 ? -0.5 * v : v, 0, 0}, 0.002, 0);
  }
  const std::size_t at_lo = sys.add_flow_plane({{0.0, 0, 0}, {1, 0, 0}, "x=0 (period boundary)"});
  const std::size_t at_hi = sys.add_flow_plane({{0.1, 0, 0}, {1, 0, 0}, "x=L (the same plane)"});
  const std::size_t mid = sys.add_flow_plane({{0.0525, 0, 0}, {-1, 0, 0}, "x=0.0525, normal -x"});
  const std::size_t side = sys.add_flow_plane({{0, 0.0425, 0}, {0, 1, 0}, "y=0.0425, never crossed"});
  const auto steps = static_cast<std::uint64_t>(std::llround(T / cfg.dt_s));
  sys.step(steps);
  CHECK(sys.rebuilds() > 5);
  const double m = sys.particles().mass[0];
  // Analytic: the images x = plane + k L passed by x0 -> x0 +- v T.
  auto crossings = [&](double plane) {
    long long n = 0;
    for (int i = 0; i < 20; ++i) {
      const double a = x0[i], b = x0[i] + (i % 2 ? -0.5 * v : v) * T;
      n += static_cast<long long>(std::floor((b - plane) / 0.1)) - static_cast<long long>(std::floor((a - plane) / 0.1));
    }
    return n;
  };
  const long long expect0 = crossings(0.0);
  CHECK(expect0 != 0);
  CHECK(sys.flow_plane_tally(at_lo).count == expect0);
  CHECK(sys.flow_plane_tally(at_hi).count == expect0);
  CHECK(sys.flow_plane_tally(mid).count == -crossings(0.0525));
  CHECK(sys.flow_plane_tally(side).count == 0);
  // Forward only: rerun with all particles forward.
  System fw(mats(), cfg);
  for (int i = 0; i < 20; ++i) fw.add_particle({x0[i], 0.01 * i, 0}, {v, 0, 0}, 0.002, 0);
  fw.add_flow_plane({{0.0, 0, 0}, {1, 0, 0}, "x=0"});
  fw.add_flow_plane({{0.0525, 0, 0}, {1, 0, 0}, "x=0.0525"});
  fw.step(steps);
  long long e0 = 0, e1 = 0;
  for (int i = 0; i < 20; ++i) {
    e0 += static_cast<long long>(std::floor((x0[i] + v * T) / 0.1)) - static_cast<long long>(std::floor(x0[i] / 0.1));
    e1 += static_cast<long long>(std::floor((x0[i] + v * T - 0.0525) / 0.1)) -
          static_cast<long long>(std::floor((x0[i] - 0.0525) / 0.1));
  }
  CHECK(e0 == 28);  // 12 particles pass one image, 8 pass two
  CHECK(fw.flow_plane_tally(0).count == e0);
  CHECK(fw.flow_plane_tally(0).mass_kg == doctest::Approx(m * static_cast<double>(e0)).epsilon(1e-12));
  CHECK(fw.flow_plane_tally(1).count == e1);
  // Interval tallies restart at begin_interval().
  fw.begin_interval();
  CHECK(fw.flow_plane_tally(0).interval_count == 0);
  fw.step(500);
  CHECK(fw.flow_plane_tally(0).interval_count == fw.flow_plane_tally(0).count - e0);
  CHECK(fw.interval_start_s() == doctest::Approx(T));
}

TEST_CASE("mass is conserved at every step with an inlet and an outlet, and a closed loop feeds back") {
  SystemConfig cfg;
  cfg.dt_s = 2e-5;
  System sys(mats(), cfg);
  sys.add_plane({{0, 0, -0.2}, {0, 0, 1}, 1, "floor far below"});
  // A few particles present from the start.
  InsertSpec first;
  first.region = Region::box({0, 0, 0.0}, {0.04, 0.04, 0.02});
  first.sizes = SizeDistribution::fixed(0.002);
  first.count = 40;
  sys.insert(first);
  Inlet in;
  in.spec.region = Region::box({0, 0, 0.02}, {0.04, 0.04, 0.05});
  in.spec.sizes = SizeDistribution::uniform(0.0015, 0.0025);
  in.spec.packing_fraction = 0.2;
  in.spec.velocity_m_s = {0, 0, -0.5};
  in.rate_kg_s = 0.2;
  in.every_steps = 25;
  const std::size_t inlet = sys.add_inlet(in);
  Outlet out;
  out.region = Region::box({-1, -1, -1}, {1, 1, -0.03});
  out.keep_removed = true;
  const std::size_t outlet = sys.add_outlet(out);
  Inlet loop = in;  // the closed loop: only what the outlet removed
  loop.rate_kg_s = 0.0;
  loop.spec.seed = 99;
  loop.spec.region = Region::box({0.05, 0, 0.02}, {0.09, 0.04, 0.05});
  loop.name = "return";
  const std::size_t back = sys.add_inlet(loop);
  double fed = 0.0;
  bool ok = true;
  for (int s = 0; s < 6000; ++s) {
    sys.step();
    for (const RemovedParticle& r : sys.take_removed(outlet)) {
      sys.feed_inlet(back, r.mass_kg);
      fed += r.mass_kg;
    }
    const MassLedger& L = sys.mass_ledger();
    const double present = total_mass(sys.particles());
    ok = ok && std::abs(present - (L.added_kg - L.removed_kg)) <= 1e-12 * L.added_kg &&
         L.added - L.removed == sys.particles().size();
  }
  CHECK(ok);
  const MassLedger& L = sys.mass_ledger();
  CHECK(sys.inlet_tally(inlet).count > 100);
  CHECK(sys.outlet_tally(outlet).count > 50);
  CHECK(L.removed == static_cast<std::uint64_t>(sys.outlet_tally(outlet).count));
  CHECK(L.added == 40 + static_cast<std::uint64_t>(sys.inlet_tally(inlet).count + sys.inlet_tally(back).count));
  // The inlet keeps its rate within one particle mass per interval (the region never filled up).
  const double due = 0.2 * sys.time_s();
  CHECK(sys.inlet_tally(inlet).mass_kg <= due);
  CHECK(sys.inlet_tally(inlet).mass_kg > due - 0.2 * 25 * cfg.dt_s - 1675 * 4.0 / 3.0 * kPi * 0.0025 * 0.0025 * 0.0025);
  // The return inlet put back what the outlet removed, up to the last particle or so.
  CHECK(sys.inlet_tally(back).mass_kg <= fed);
  CHECK(sys.inlet_tally(back).mass_kg > fed - 2 * 1675 * 4.0 / 3.0 * kPi * 0.0025 * 0.0025 * 0.0025);
  CHECK(min_gap(sys.particles()) > -0.3 * 0.0025);
}

TEST_CASE("the fill profile sums to the total mass and gives the solids fraction") {
  System sys(mats(), SystemConfig{});
  InsertSpec s;
  s.region = Region::box({0, 0, 0}, {0.1, 0.03, 0.03});
  s.sizes = SizeDistribution::uniform(0.0015, 0.0025);
  s.count = 400;
  sys.insert(s);
  FillProfile fp({0, 0, 0}, {1, 0, 0}, 0.1, 10);
  fp.sample(sys.particles());
  fp.sample(sys.particles());
  const std::vector<double> m = fp.mass_kg();
  double sum = 0.0, vol = 0.0;
  for (double v : m) sum += v;
  CHECK(sum == doctest::Approx(total_mass(sys.particles())).epsilon(1e-12));
  for (double r : sys.particles().radius) vol += 4.0 / 3.0 * kPi * r * r * r;
  const std::vector<double> f = fp.fill_fraction(0.03 * 0.03);
  double fsum = 0.0;
  for (double v : f) fsum += v * 0.03 * 0.03 * fp.bin_width_m();
  CHECK(fsum == doctest::Approx(vol).epsilon(1e-12));
  CHECK(fp.samples() == 2);
  // Periodic: a particle beyond the period counts in the bin of its image.
  Particles one;
  one.x = {{0.105, 0, 0}};
  one.radius = {0.001};
  one.mass = {1.0};
  FillProfile per({0, 0, 0}, {1, 0, 0}, 0.1, 10, 0.1);
  per.sample(one);
  CHECK(per.mass_kg()[0] == 1.0);
  CHECK_THROWS_AS(FillProfile({0, 0, 0}, {0, 0, 0}, 0.1, 10), std::invalid_argument);
}
