#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/scenario_file.hpp"
#include "auger/dem/scenario_general.hpp"

using namespace auger::dem;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(AUGER_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kMaterials = R"([case]
kind = "general"
[[material]]
name = "glass"
density_kg_m3 = 2500
shear_modulus_Pa = 1.0e7
[[material]]
name = "steel"
density_kg_m3 = 7800
shear_modulus_Pa = 1.0e7
[[pair]]
a = "glass"
b = "glass"
restitution = 0.3
friction = 0.5
rolling_friction = 0.1
[[pair]]
a = "glass"
b = "steel"
restitution = 0.3
friction = 0.5
rolling_friction = 0.1
)";

// The error message of loading `text`, or "" when it loads.
std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write(name, text);
  try {
    (void)load_general_scenario(path);
  } catch (const std::runtime_error& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

}  // namespace

TEST_CASE("general scenario: errors name file, line and key") {
  // Line numbers count from the first line of kMaterials (22 lines).
  const std::string base = kMaterials;
  std::string e = error_of("dem_gen_unknown.toml", base + "[[plane]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\n"
                                                          "material = \"steel\"\nnormall = 3\n");
  CHECK(e.find("dem_gen_unknown.toml:27") != std::string::npos);
  CHECK(e.find("normall") != std::string::npos);
  e = error_of("dem_gen_missing.toml", base + "[[cylinder]]\nmaterial = \"steel\"\n");
  CHECK(e.find("dem_gen_missing.toml:23") != std::string::npos);
  CHECK(e.find("radius_m") != std::string::npos);
  e = error_of("dem_gen_material.toml", base + "[[plane]]\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\nmaterial = \"wood\"\n");
  CHECK(e.find(":26") != std::string::npos);
  CHECK(e.find("wood") != std::string::npos);
  e = error_of("dem_gen_mesh.toml", base + "[[mesh]]\ngenerator = \"tube\"\nmaterial = \"steel\"\npitch_mm = 50\n");
  CHECK(e.find(":26") != std::string::npos);
  CHECK(e.find("pitch_mm") != std::string::npos);
  e = error_of("dem_gen_gen.toml", base + "[[mesh]]\ngenerator = \"tube\"\nmaterial = \"steel\"\nradius_mm = -4\n");
  CHECK(e.find("radius_mm") != std::string::npos);
  e = error_of("dem_gen_insert.toml",
               base + "[[insert]]\nregion = { shape = \"box\", lo_m = [0, 0, 0], hi_m = [1, 1, 1] }\n"
                      "material = \"glass\"\nradius_m = 0.003\n");
  CHECK(e.find("count") != std::string::npos);  // no target
  e = error_of("dem_gen_region.toml",
               base + "[[insert]]\nregion = { shape = \"box\", lo_m = [0, 0, 0], top_m = [1, 1, 1] }\n"
                      "material = \"glass\"\nradius_m = 0.003\ncount = 3\n");
  CHECK(e.find("top_m") != std::string::npos);
  e = error_of("dem_gen_pair.toml", base + "[[pair]]\na = \"steel\"\nb = \"steel\"\nrolling_model = \"spring\"\n");
  CHECK(e.find(":24") != std::string::npos);  // the line of key a
  CHECK(e.find("spring") != std::string::npos);
  e = error_of("dem_gen_top.toml", base + "[walls]\nx = 1\n");
  CHECK(e.find("walls") != std::string::npos);
  CHECK(error_of("dem_gen_ok.toml", base + "[[mesh]]\ngenerator = \"screw\"\nmaterial = \"steel\"\nturns = 1\n"
                                           "pitch_mm = 60\nouter_diameter_mm = 80\nshaft_diameter_mm = 30\n"
                                           "speed_rpm = 20\nrotate_y_deg = 10\n") == "");
}

TEST_CASE("general scenario: spheres dropped on a floor keep their count and settle") {
  const std::string text = std::string(kMaterials) + R"(
[[plane]]
name = "floor"
point_m = [0, 0, 0]
normal = [0, 0, 1]
material = "steel"
[[plane]]
point_m = [-0.03, 0, 0]
normal = [1, 0, 0]
material = "steel"
[[plane]]
point_m = [0.03, 0, 0]
normal = [-1, 0, 0]
material = "steel"
[[plane]]
point_m = [0, -0.03, 0]
normal = [0, 1, 0]
material = "steel"
[[plane]]
point_m = [0, 0.03, 0]
normal = [0, -1, 0]
material = "steel"
[[insert]]
region = { shape = "box", lo_m = [-0.03, -0.03, 0.01], hi_m = [0.03, 0.03, 0.08] }
radius_m = 0.003
material = "glass"
count = 300
seed = 3
[run]
measure_s = 0.5
sample_every_steps = 100
[output]
progress_every_s = 100
)";
  const std::string path = write("dem_gen_drop.toml", text);
  CHECK(scenario_file_kind(path) == "general");
  const GeneralScenario sc = load_general_scenario(path);
  REQUIRE(sc.inserts.size() == 1);
  GeneralSystem g = build_general_system(sc);
  REQUIRE(g.inserted.size() == 1);
  CHECK(g.inserted[0].inserted == 300);
  std::ostringstream quiet;
  const GeneralRunSummary s = run_general_scenario(sc, {}, quiet);
  MESSAGE("particles " << s.particles_end << ", rms speed at the end " << s.rms_speed_end_m_s << " m/s after "
                       << s.simulated_s << " s");
  CHECK(s.particles_start == 300);
  CHECK(s.particles_end == 300);
  CHECK(s.ledger.removed == 0);
  CHECK(s.rms_speed_end_m_s < 0.02);
  std::remove(path.c_str());
}
