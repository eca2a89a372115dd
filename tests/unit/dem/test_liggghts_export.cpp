// The LIGGGHTS deck of a built system (liggghts_export.hpp): what it says, and what it refuses.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/io/liggghts_export.hpp"
#include "auger/dem/walls/screw_geometry.hpp"

using namespace auger::dem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Built {
  std::unique_ptr<System> sys;
  std::size_t screw = 0;
};

// Two spheres in a tube with a turning screw, periodic along x.
Built build(const std::string& rolling = "cdt_elastic",
            SystemConfig::MeshContacts rule = SystemConfig::MeshContacts::kNearest) {
  MaterialTable mt;
  const auto grain = mt.add({"grain", 1500.0, 1.0e7, 0.25});
  const auto steel = mt.add({"steel", 7800.0, 2.0e7, 0.3});
  PairProperties pp{0.6, 0.3, 0.1}, pw{0.4, 0.5, 0.02};
  pp.rolling_model = pw.rolling_model = rolling;
  mt.set_pair(grain, grain, pp);
  mt.set_pair(grain, steel, pw);
  mt.set_pair(steel, steel, pw);
  SystemConfig cfg;
  cfg.dt_s = 1e-5;
  cfg.periodic = {0, 0.0, 0.1};
  cfg.mesh_contacts = rule;
  Built b;
  b.sys = std::make_unique<System>(mt, cfg);
  ScrewParams sp = constant_pitch_screw(0.08, 0.03, 0.05, 0.004, 2.0);
  sp.segments_per_turn = 24;
  sp.radial_divisions = 2;
  sp.periodic = true;
  RotatingMesh screw;
  screw.mesh = make_screw(sp);
  screw.omega_rad_s = -4.0;
  screw.material = steel;
  screw.name = "screw";
  b.screw = b.sys->add_mesh(std::move(screw));
  b.sys->add_cylinder({{0, 0, 0}, {1, 0, 0}, 0.045, true, steel, "tube"});
  b.sys->add_particle({0.02, 0.0, -0.03}, {0.1, 0, 0}, 0.003, grain, {0, 2.0, 0});
  b.sys->add_particle({0.06, 0.0, -0.03}, {}, 0.003, grain);
  return b;
}

}  // namespace

TEST_CASE("export liggghts: materials, pairs, walls, rotation, start state and series in the deck") {
  Built b = build();
  LiggghtsDeckOptions o;
  o.dir = std::string(AUGER_BINARY_DIR) + "/liggghts_deck";
  o.screw_wall = b.screw;
  o.flow_length_m = 0.1;
  o.run_s = 0.01;
  o.title = "test";
  const LiggghtsDeck d = write_liggghts_deck(*b.sys, o);
  CHECK(d.steps == 1000);
  const std::string deck = slurp(d.deck);
  CHECK(deck.find("boundary p f f") != std::string::npos);
  CHECK(deck.find("youngsModulus peratomtype 25000000 52000000") != std::string::npos);
  CHECK(deck.find("coefficientRestitution peratomtypepair 2 0.59999999999999998 0.40000000000000002 "
                  "0.40000000000000002 0.40000000000000002") != std::string::npos);
  CHECK(deck.find("coefficientRollingFriction peratomtypepair 2 0.10000000000000001 0.02 0.02 0.02") != std::string::npos);
  CHECK(deck.find("pair_style gran model hertz tangential history rolling_friction cdt") != std::string::npos);
  CHECK(deck.find("xcylinder 0.044999999999999998 0 0") != std::string::npos);
  // omega -4 rad/s about +x: LIGGGHTS turns counter-clockwise, so about -x with period 2 pi / 4.
  CHECK(deck.find("rotate origin 0 0 0 axis -1 -0 -0 period 1.5707963267948966") != std::string::npos);
  CHECK(deck.find("variable Q equal c_momentum/0.10000000000000001") != std::string::npos);
  CHECK(deck.find("run 1000") != std::string::npos);
  // The clock starts at step 0; the series' time adds the start time.
  CHECK(deck.find("reset_timestep") == std::string::npos);
  CHECK(deck.find("variable t equal time+0\n") != std::string::npos);
  CHECK(deck.find("wall/gran/local") == std::string::npos);  // no contacts asked for
  // cdt_elastic is LIGGGHTS's own law: no rolling difference but the wall spin and the mesh rule are named.
  REQUIRE(d.differences.size() == 2);
  CHECK(d.differences[0].find("against a wall") != std::string::npos);
  CHECK(d.differences[1].find("mesh contacts") != std::string::npos);
  const std::string data = slurp(o.dir + "/particles.data");
  CHECK(data.find("2 atoms\n2 atom types") != std::string::npos);
  CHECK(data.find("0 0.10000000000000001 xlo xhi") != std::string::npos);
  CHECK(data.find("\n1 1 0.0060000000000000001 1500 0.02") != std::string::npos);
  CHECK(data.find("\n1 0.10000000000000001 0 0 0 2 0\n") != std::string::npos);
  const std::string stl = slurp(o.dir + "/w0.stl");
  CHECK(stl.find("facet normal") != std::string::npos);
  std::filesystem::remove_all(o.dir);
}

TEST_CASE("export liggghts: with LIGGGHTS's mesh rule no mesh difference is named; the contacts dump when asked") {
  Built b = build("cdt_elastic", SystemConfig::MeshContacts::kPerFacet);
  LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_pf", b.screw, 0.1, 0.01, 10, "t", 50};
  const LiggghtsDeck d = write_liggghts_deck(*b.sys, o);
  REQUIRE(d.differences.size() == 1);
  CHECK(d.differences[0].find("against a wall") != std::string::npos);
  CHECK(d.screw_mesh_index == 0);
  const std::string deck = slurp(d.deck);
  // LIGGGHTS takes the compute only at step 0, after the wall fix it reads.
  const auto compute = deck.find("compute contacts all wall/gran/local pos id force\n");
  REQUIRE(compute != std::string::npos);
  CHECK(compute > deck.find("fix meshes all wall/gran"));
  CHECK(deck.find("dump contacts all local 50 contacts.dump c_contacts[1]") != std::string::npos);
  CHECK(deck.find("c_contacts[12]\n") != std::string::npos);
  std::filesystem::remove_all(o.dir);
}

TEST_CASE("export liggghts: auger-dem's own CDT is named as a difference; what LIGGGHTS cannot say is refused") {
  {
    Built b = build("cdt");
    LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_cdt", b.screw, 0.1, 0.01, 10, "t"};
    const LiggghtsDeck d = write_liggghts_deck(*b.sys, o);
    REQUIRE(d.differences.size() == 3);
    CHECK(d.differences[0].find("full normal force") != std::string::npos);
    std::filesystem::remove_all(o.dir);
  }
  {
    Built b = build("epsd");
    LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_x", b.screw, 0.1, 0.01, 10, "t"};
    CHECK_THROWS_WITH_AS(write_liggghts_deck(*b.sys, o), doctest::Contains("EPSD"), std::invalid_argument);
  }
  {
    // A rolling law that LIGGGHTS 3.8 has no model for is refused by its name, not exported as cdt.
    Built b = build("viscous");
    LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_x", b.screw, 0.1, 0.01, 10, "t"};
    CHECK_THROWS_WITH_AS(write_liggghts_deck(*b.sys, o), doctest::Contains("rolling law 'viscous'"),
                         std::invalid_argument);
  }
  {
    Built b = build();
    b.sys->add_outlet({Region::box({-1, -1, -1}, {1, 1, -0.5}), 1, false, "drain"});
    LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_x", b.screw, 0.1, 0.01, 10, "t"};
    CHECK_THROWS_WITH_AS(write_liggghts_deck(*b.sys, o), doctest::Contains("outlet"), std::invalid_argument);
  }
  {
    Built b = build();
    b.sys->set_cylinder_start(1, 0.01);
    LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_x", b.screw, 0.1, 0.01, 10, "t"};
    CHECK_THROWS_WITH_AS(write_liggghts_deck(*b.sys, o), doctest::Contains("beyond a start"), std::invalid_argument);
  }
  {
    Built b = build();
    LiggghtsDeckOptions o{std::string(AUGER_BINARY_DIR) + "/liggghts_deck_x", 1, 0.1, 0.01, 10, "t"};
    CHECK_THROWS_WITH_AS(write_liggghts_deck(*b.sys, o), doctest::Contains("not a mesh"), std::invalid_argument);
  }
  std::filesystem::remove_all(std::string(AUGER_BINARY_DIR) + "/liggghts_deck_x");
}
