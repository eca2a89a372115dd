// REF-160 scenario files (scenario.hpp, ref160.hpp): keys read and mistakes named with file and
// line, the shipped scenario and case, bad start states refused; batch means and VTK snapshots.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "auger/dem/measure/measure.hpp"
#include "auger/dem/scenario/ref160.hpp"
#include "auger/dem/scenario/scenario.hpp"
#include "auger/dem/core/system.hpp"
#include "validation/dem_test_util.hpp"
#include <iterator>

using namespace auger::dem;
using auger::dem::testing::write_scratch;

TEST_CASE("batch means: the standard error of independent batches") {
  // Batches with means 1, 2, 3, 4: se = sd(means) / sqrt(4) = 1.29099 / 2.
  std::vector<double> x;
  for (int b = 1; b <= 4; ++b)
    for (int k = 0; k < 5; ++k) x.push_back(b + (k - 2) * 0.1);
  const SeriesStats s = batch_means(x, 4);
  CHECK(s.mean == doctest::Approx(2.5));
  CHECK(s.stderr_ == doctest::Approx(std::sqrt(5.0 / 3.0) / 2.0));
  CHECK(s.batches == 4);
  CHECK_THROWS_AS(batch_means({}, 4), std::invalid_argument);
}

TEST_CASE("scenario files: values read, mistakes named with file and line") {
  const std::string ok = write_scratch("dem_scn_ok.toml",
                               "[case]\nkind = \"ref160\"\n[run]\nspeed_rpm = 30\nmeasure_s = 0.5\nbatches = 4\n"
                               "[output]\ncsv = \"x.csv\"\n");
  const Scenario s = load_scenario(ok);
  CHECK(s.speed_rpm == 30.0);
  CHECK(s.measure_s == 0.5);
  CHECK(s.batches == 4);
  CHECK(s.csv == "x.csv");
  const std::string bad = write_scratch("dem_scn_bad.toml", "[run]\nspeed_rpm = 30\nspeed = 4\n");
  try {
    load_scenario(bad);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    CHECK(w.find("dem_scn_bad.toml:3") != std::string::npos);
    CHECK(w.find("speed") != std::string::npos);
  }
  const std::string typed = write_scratch("dem_scn_type.toml", "[run]\nspeed_rpm = \"fast\"\n");
  CHECK_THROWS_AS(load_scenario(typed), std::runtime_error);
  const std::string syntax = write_scratch("dem_scn_syntax.toml", "[run\n");
  CHECK_THROWS_AS(load_scenario(syntax), std::runtime_error);
  std::remove(ok.c_str());
  std::remove(bad.c_str());
  std::remove(typed.c_str());
  std::remove(syntax.c_str());
}

TEST_CASE("scenario files: checkpoint, flow planes and fill profile keys") {
  const std::string ok = write_scratch("dem_scn_measure.toml",
                               "[output]\ncheckpoint = \"run.ckpt\"\ncheckpoint_every_s = 0.5\n"
                               "[measure]\nplanes_x_m = [0.0, 0.1125]\nfill_bins = 15\nfill_every_steps = 50\n");
  const Scenario s = load_scenario(ok);
  CHECK(s.checkpoint == "run.ckpt");
  CHECK(s.checkpoint_every_s == 0.5);
  REQUIRE(s.planes_x_m.size() == 2);
  CHECK(s.planes_x_m[1] == 0.1125);
  CHECK(s.fill_bins == 15);
  CHECK(s.fill_every_steps == 50);
  const std::string unknown = write_scratch("dem_scn_measure_bad.toml", "[measure]\nfill_bins = 15\nplanes = [0.0]\n");
  try {
    load_scenario(unknown);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("dem_scn_measure_bad.toml:3") != std::string::npos);
    CHECK(std::string(e.what()).find("planes") != std::string::npos);
  }
  const std::string typed = write_scratch("dem_scn_measure_type.toml", "[measure]\n\nplanes_x_m = [0.0, \"a\"]\n");
  try {
    load_scenario(typed);
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("dem_scn_measure_type.toml:3") != std::string::npos);
  }
  std::remove(ok.c_str());
  std::remove(unknown.c_str());
  std::remove(typed.c_str());
}

TEST_CASE("the shipped REF-160 scenario parses and the case loads") {
  const Scenario s = load_scenario(std::string(AUGER_SOURCE_DIR) + "/dem_offline/scenarios/ref160.toml");
  CHECK(s.speed_rpm == 50.0);
  Ref160Options o;
  o.case_dir = std::string(AUGER_SOURCE_DIR) + "/../shared/cases/REF-160";
  o.keep_below_z_m = -0.07;
  Ref160System c = make_ref160(o);
  CHECK(c.system->particles().size() > 100);
  CHECK(c.system->mesh(c.screw_wall).mesh.triangle_count() == 18376);  // README
  CHECK(read_xyz(o.case_dir + "/settled_xyz.txt.gz").size() == 19076);
  CHECK_THROWS_AS(read_xyz(write_scratch("dem_bad.xyz", "1 0.1 0.2\n")), std::runtime_error);
}

TEST_CASE("the REF-160 folder is found at run time: a candidate, then AUGER_REF160_DIR alone, else a list of where") {
  const std::string shared = std::string(AUGER_SOURCE_DIR) + "/../shared/cases/REF-160";
  const char* was = std::getenv(kRef160DirEnv);
  const std::string saved = was != nullptr ? was : "";
  const std::string empty = std::string(AUGER_BINARY_DIR) + "/dem_no_ref160";
  std::filesystem::create_directories(empty);
  setenv(kRef160DirEnv, empty.c_str(), 1);
  CHECK(find_ref160_dir({empty + "/missing", shared}) == shared);
  // A variable set to a folder without the case is an error that names it, not a fallback.
  const std::string named = std::string(kRef160DirEnv) + "=" + empty + " holds no screw.stl.gz";
  CHECK_THROWS_WITH_AS(find_ref160_dir(), doctest::Contains(named.c_str()), std::runtime_error);
  setenv(kRef160DirEnv, shared.c_str(), 1);
  CHECK(find_ref160_dir() == shared);
  // Unset: found from the program's folder or the current one, else an error listing them all
  // (a test program sits in build/tests/..., where nothing is found unless a copy is at hand).
  unsetenv(kRef160DirEnv);
  std::string found, what;
  try {
    found = find_ref160_dir();
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  if (what.empty()) {
    CHECK(std::filesystem::exists(found + "/screw.stl.gz"));
  } else {
    CHECK(what.find("set AUGER_REF160_DIR") != std::string::npos);
    CHECK(what.find("share/auger/cases/REF-160") != std::string::npos);
    CHECK(what.find("\n  shared/cases/REF-160") != std::string::npos);
  }
  if (was != nullptr) setenv(kRef160DirEnv, saved.c_str(), 1);
}

#include "auger/dem/io/vtk.hpp"

TEST_CASE("VTK snapshots hold every particle and triangle") {
  MaterialTable t;
  t.add({"p", 1675, 1e7, 0.25});
  t.set_pair(0, 0, {0.5, 0.3, 0.0});
  System sys(t, SystemConfig{});
  for (int i = 0; i < 5; ++i) sys.add_particle({0.01 * i, 0, 0}, {}, 0.003, 0);
  const std::string vtu = std::string(AUGER_BINARY_DIR) + "/dem_unit_snapshot.vtu";
  write_particles_vtu(sys, vtu);
  std::ifstream in(vtu);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("NumberOfPoints=\"5\"") != std::string::npos);
  CHECK(text.find("Name=\"radius\"") != std::string::npos);
  TriangleMesh m;
  m.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.weld(1e-9);
  const std::string vtp = std::string(AUGER_BINARY_DIR) + "/dem_unit_snapshot.vtp";
  write_mesh_vtp(m, vtp, {}, {1, 0, 0}, 3.14159265358979323846);
  std::ifstream in2(vtp);
  const std::string t2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  CHECK(t2.find("NumberOfPolys=\"1\"") != std::string::npos);
  CHECK(t2.find("0 -1 ") != std::string::npos);  // (0,1,0) turned by pi about x
  std::remove(vtu.c_str());
  std::remove(vtp.c_str());
  CHECK_THROWS_AS(write_particles_vtu(sys, "/nonexistent/dir/x.vtu"), std::runtime_error);
}

TEST_CASE("a truncated REF-160 start state, a non-finite coordinate or a repeated sphere id is refused") {
  const std::string shared = std::string(AUGER_SOURCE_DIR) + "/../shared/cases/REF-160";
  const std::string dir = std::string(AUGER_BINARY_DIR) + "/dem_truncated_ref160";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(shared + "/screw.stl.gz", dir + "/screw.stl.gz",
                             std::filesystem::copy_options::overwrite_existing);
  {
    // The first 4998 spheres of the shared start, as a plain file under the gzip name.
    const std::vector<Vec3> all = read_xyz(shared + "/settled_xyz.txt.gz");
    std::ofstream out(dir + "/settled_xyz.txt.gz");
    out.precision(17);
    for (std::size_t i = 0; i < 4998; ++i) out << i + 1 << " " << all[i].x << " " << all[i].y << " " << all[i].z << "\n";
  }
  Ref160Options o;
  o.case_dir = dir;
  CHECK_THROWS_WITH_AS(make_ref160(o), doctest::Contains("holds 4998 spheres; the REF-160 start state has 19076"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(read_xyz(write_scratch("dem_twice.xyz", "1 0.1 0.2 0.3\n2 0.1 0.2 0.4\n1 0.2 0.2 0.3\n")),
                       doctest::Contains("dem_twice.xyz:3: sphere id 1 given twice"), std::runtime_error);
  CHECK_THROWS_WITH_AS(read_xyz(write_scratch("dem_nan.xyz", "1 0.1 nan 0.3\n")), doctest::Contains("dem_nan.xyz:1"),
                       std::runtime_error);
}
