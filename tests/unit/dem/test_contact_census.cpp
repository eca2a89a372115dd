// The census of a screw's contacts (contact_census.hpp): the record the engine keeps, the file
// it writes, LIGGGHTS's dump local, and the split of the torque over flight faces, rim, shaft.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "auger/dem/measure/contact_census.hpp"
#include "auger/dem/core/system.hpp"
#include "validation/dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::write_scratch;

namespace {

CensusGeometry screw() {
  CensusGeometry g;
  g.rim_radius_m = 0.05;
  g.shaft_radius_m = 0.02;
  g.trough_radius_m = 0.055;
  g.particle_radius_m = 0.003;
  return g;
}

}  // namespace

TEST_CASE("census: a rim contact of a pinched sphere, a flight-face and a shaft contact, split and summed") {
  // Axis x through the origin. A sphere at radius 52.5 mm touching the rim at (0, 0, -0.05)
  // from below and the tube (52.5 + 3 > 55): pinched; its force on the particle has a
  // tangential part -y of 0.4 N, so the screw feels +0.4 N in y at z = -0.05: torque about +x
  // = y F_z - z F_y = 0 - (-0.05)(0.4) = 0.02 N m. A flight-face contact at radius 35 mm with an
  // axial force, no torque; a shaft contact at 20 mm with a tangential force 0.1 N in +z at y =
  // 0.02 on the particle: the screw gets -0.1 N z: torque = 0.02 (-0.1) = -0.002 N m.
  const std::string ours = write_scratch("census_ours.csv",
                                 "# auger-dem wall contacts\n"
                                 "t_s,particle,radius_m,cx,cy,cz,px,py,pz,fx,fy,fz\n"
                                 "# sample 0.5\n"
                                 "0.5,1,0.003,0,0,-0.05,0,0,-0.0525,0,-0.2,-3\n"  // before the window
                                 "# sample 1.0\n"
                                 "1.0,1,0.003,0,0,-0.05,0,0,-0.0525,0,-0.4,-3\n"
                                 "1.0,2,0.003,0.01,0.035,0,0.0129,0.035,0,2,0,0\n"
                                 "1.0,3,0.003,0,0.02,0,0,0.0229,0,0,3,0.1\n"
                                 "# sample 1.1\n"
                                 "1.1,1,0.003,0,0,-0.05,0,0,-0.0525,0,-0.4,-3\n");
  const ContactCensus c = census_of_contacts(ours, screw(), 0.9);
  CHECK(c.samples == 2);
  CHECK(c.from_s == doctest::Approx(1.0));
  CHECK(c.to_s == doctest::Approx(1.1));
  CHECK(c.rim.contacts == doctest::Approx(1.0));
  CHECK(c.rim.torque_N_m == doctest::Approx(0.02));
  CHECK(c.pinched.contacts == doctest::Approx(1.0));
  CHECK(c.pinched.normal_N == doctest::Approx(3.0));
  CHECK(c.pinched.tangential_N == doctest::Approx(0.4));
  CHECK(c.flight.contacts == doctest::Approx(0.5));
  CHECK(c.flight.torque_N_m == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(c.shaft.torque_N_m == doctest::Approx(-0.001));  // -0.002 in one of two samples
  CHECK(c.all.torque_N_m == doctest::Approx(0.02 - 0.001));
  CHECK(c.all.spheres == doctest::Approx(2.0));
}

TEST_CASE("census: LIGGGHTS's dump local reads the same, counts a sphere's two contacts once as a sphere") {
  // Step 100 at dt 0.01 from t0 = 0.5: t = 1.5. Two contacts of atom 7 on neighbouring rim
  // triangles, one of another mesh (index 1, left out), one without force (not a contact).
  const std::string dump = write_scratch("census.dump",
                                 "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n4\nITEM: BOX BOUNDS pp ff ff\n"
                                 "0 0.05\n-0.1 0.1\n-0.1 0.1\nITEM: ENTRIES c_c[1] c_c[2]\n"
                                 "0 0 -0.05 0 0 -0.0525 0 11 7 0 -0.4 -3 \n"
                                 "0.001 0 -0.05 0.001 0 -0.0525 0 12 7 0 -0.4 -3 \n"
                                 "0 0 -0.05 0 0 -0.0525 1 3 8 0 -9 -9 \n"
                                 "0 0 -0.05 0 0 -0.0525 0 13 9 0 0 0 \n");
  const ContactCensus c = census_of_contacts(dump, screw(), 1.0, 0.01, 0, 0.5);
  CHECK(c.samples == 1);
  CHECK(c.from_s == doctest::Approx(1.5));
  CHECK(c.rim.contacts == doctest::Approx(2.0));
  CHECK(c.rim.spheres == doctest::Approx(1.0));
  CHECK(c.pinched.torque_N_m == doctest::Approx(0.04));
  CHECK_THROWS_WITH_AS(census_of_contacts(dump, screw(), 2.0, 0.01, 0, 0.5), doctest::Contains("no sample at t >="),
                       std::runtime_error);
  const std::string bad = write_scratch("census_bad.dump", "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS\n"
                                                   "0 1\n0 1\n0 1\nITEM: ENTRIES x\n1 2 3\n");
  CHECK_THROWS_WITH_AS(census_of_contacts(bad, screw(), 0.0, 0.01), doctest::Contains("census_bad.dump:10: expected 12"),
                       std::runtime_error);
}

TEST_CASE("the engine's record of a wall's contacts adds up to the wall's load, and stops when asked") {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, -9.81};
  System sys(testing::cement_materials(0.5, 0.5, 0.0, 0.5, 0.0), cfg);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
  for (int k = 0; k < 5; ++k) sys.add_particle({0.01 * k, 0, 0.0029 - 1e-5 * k}, {0.01, 0, 0}, 0.003, 0);
  sys.initialize();
  sys.record_wall_contacts(0);
  sys.step();
  const auto& rec = sys.wall_contact_record();
  REQUIRE(rec.size() == 5);
  Vec3 sum;
  for (const auto& c : rec) {
    sum += c.force_on_particle_N;
    CHECK(c.point.z == doctest::Approx(-0.5 * c.overlap_m).epsilon(1e-9));  // the middle of the overlap
  }
  const Vec3 load = sys.wall_load(0).force_N;
  CHECK(load.x == doctest::Approx(-sum.x).epsilon(1e-12));
  CHECK(load.z == doctest::Approx(-sum.z).epsilon(1e-12));
  for (std::size_t k = 1; k < rec.size(); ++k) CHECK(rec[k].particle > rec[k - 1].particle);
  sys.record_wall_contacts(-1);
  sys.step();
  CHECK(sys.wall_contact_record().empty());
  CHECK_THROWS_AS(sys.record_wall_contacts(3), std::out_of_range);
}
