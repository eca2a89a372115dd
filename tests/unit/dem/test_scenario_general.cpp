// General scenarios: the file read and its errors, runs checked against conservation and statics.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/scenario/scenario.hpp"
#include "auger/dem/scenario/scenario_file.hpp"
#include "auger/dem/scenario/scenario_general.hpp"
#include "auger/dem/walls/screw_geometry.hpp"
#include "auger/dem/core/system.hpp"
#include "validation/dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::write_scratch;

namespace {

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

// A steel floor at z = 0 (appended to kMaterials).
const char* kFloor = R"(
[[plane]]
name = "floor"
point_m = [0, 0, 0]
normal = [0, 0, 1]
material = "steel"
)";

// The error message of loading `text`, or "" when it loads.
std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write_scratch(name, text);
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
  const std::string screw = base + "[[mesh]]\ngenerator = \"screw\"\nmaterial = \"steel\"\n";
  e = error_of("dem_gen_seg_both.toml", screw + "pitch_mm = 60\nsegments = [{ turns = 1 }]\n");
  CHECK(e.find("dem_gen_seg_both.toml:26") != std::string::npos);  // pitch_mm's line
  CHECK(e.find("segments") != std::string::npos);
  e = error_of("dem_gen_seg_key.toml", screw + "segments = [\n{ turns = 1 },\n{ turns = 1, hnad = \"left\" },\n]\n");
  CHECK(e.find("dem_gen_seg_key.toml:28") != std::string::npos);
  CHECK(e.find("hnad") != std::string::npos);
  CHECK(e.find("segments[2]") != std::string::npos);
  e = error_of("dem_gen_seg_gap.toml",
               screw + "segments = [{ turns = 1 }, { turns = 1, hand = \"left\", gap_mm = -3 }]\n");
  CHECK(e.find("gap_mm") != std::string::npos);
  CHECK(error_of("dem_gen_ok.toml", base + "[[mesh]]\ngenerator = \"screw\"\nmaterial = \"steel\"\nturns = 1\n"
                                           "pitch_mm = 60\nouter_diameter_mm = 80\nshaft_diameter_mm = 30\n"
                                           "speed_rpm = 20\nrotate_y_deg = 10\n") == "");
}

TEST_CASE("general scenario: spheres dropped on a floor keep their count and settle") {
  const std::string text = std::string(kMaterials) + kFloor + R"([[plane]]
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
  const std::string path = write_scratch("dem_gen_drop.toml", text);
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

TEST_CASE("general scenario: a bed at rest on a tilted floor loads it with its weight, tangential / normal tan theta") {
  // Periodic along x, frictionless side walls in y, gravity tilted 10 deg towards +x: a bed held
  // by the floor's friction (0.5 > tan 10 deg) presses on it with N = m g cos 10 deg and drags it
  // with T = m g sin 10 deg; the side walls take no load along x.
  const double g = 9.81, theta = 10.0 * M_PI / 180.0;
  std::ostringstream text;
  text << kMaterials << R"([[material]]
name = "ptfe"
density_kg_m3 = 2200
shear_modulus_Pa = 1.0e7
[[pair]]
a = "glass"
b = "ptfe"
restitution = 0.3
friction = 0.0
[system]
periodic_axis = "x"
periodic_lo_m = -0.03
periodic_hi_m = 0.03
gravity_m_s2 = [)" << g * std::sin(theta) << ", 0, " << -g * std::cos(theta) << R"(]
)" << kFloor << R"([[plane]]
name = "left"
point_m = [0, -0.03, 0]
normal = [0, 1, 0]
material = "ptfe"
[[plane]]
name = "right"
point_m = [0, 0.03, 0]
normal = [0, -1, 0]
material = "ptfe"
[[insert]]
region = { shape = "box", lo_m = [-0.03, -0.03, 0.002], hi_m = [0.03, 0.03, 0.06] }
radius_m = 0.003
material = "glass"
count = 250
seed = 5
[measure]
force_walls = ["floor", "left", "right"]
[run]
warmup_s = 0.4
measure_s = 0.2
sample_every_steps = 50
[output]
progress_every_s = 100
)";
  const std::string path = write_scratch("dem_gen_tilt.toml", text.str());
  const GeneralScenario sc = load_general_scenario(path);
  std::ostringstream quiet;
  const GeneralRunSummary s = run_general_scenario(sc, {}, quiet);
  REQUIRE(s.force_N.size() == 3);
  REQUIRE(s.particles_end == 250);
  const double m = 250 * 2500.0 * 4.0 / 3.0 * M_PI * std::pow(0.003, 3);
  MESSAGE("floor N " << s.normal_N[0].mean << " N against " << m * g * std::cos(theta) << ", T / N "
                     << s.tangential_over_normal[0].mean << " against " << std::tan(theta) << "; rms speed "
                     << s.rms_speed_end_m_s);
  CHECK(s.rms_speed_end_m_s < 0.02);
  CHECK(s.normal_N[0].mean == doctest::Approx(m * g * std::cos(theta)).epsilon(0.02));
  CHECK(s.tangential_N[0].mean == doctest::Approx(m * g * std::sin(theta)).epsilon(0.02));
  CHECK(s.tangential_over_normal[0].mean == doctest::Approx(std::tan(theta)).epsilon(0.02));
  // The floor is pushed down and dragged along +x by the whole weight's x part (T also holds the
  // y loads locked in by the fill); the frictionless side walls carry nothing along x.
  CHECK(s.force_N[0][2].mean < 0.0);
  CHECK(s.force_N[0][0].mean == doctest::Approx(m * g * std::sin(theta)).epsilon(0.005));
  for (int w : {1, 2}) CHECK(std::abs(s.force_N[static_cast<std::size_t>(w)][0].mean) < 1e-9);
  // The walls together carry the weight.
  for (int c : {0, 1, 2}) {
    const double sum = s.force_N[0][static_cast<std::size_t>(c)].mean + s.force_N[1][static_cast<std::size_t>(c)].mean +
                       s.force_N[2][static_cast<std::size_t>(c)].mean;
    const double weight = m * sc.config.gravity_m_s2[c];
    CHECK(sum == doctest::Approx(weight).epsilon(0.02).scale(m * g));
  }
  // A force wall must be a wall.
  std::string bad = text.str();
  bad.replace(bad.find("\"right\"]"), 8, "\"rigth\"]");
  CHECK(error_of("dem_gen_tilt_bad.toml", bad).find("force_walls 'rigth' is not the name of a wall") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("general scenario: screw segments of both hands convey both halves to the middle") {
  const GeneralScenario sc =
      load_general_scenario(std::string(AUGER_SOURCE_DIR) + "/dem_offline/scenarios/reversible_screw.toml");
  REQUIRE(sc.meshes.size() == 2);
  // The file's segments give the generator's screw: two right-hand turns, a 20 mm gap, two
  // left-hand turns.
  ScrewParams p;
  p.outer_diameter_m = 0.100;
  p.shaft_diameter_m = 0.040;
  p.segments = {ScrewSegment{0.060, 0.0, 2.0, 0.0, Hand::kRight, 0.0},
                ScrewSegment{0.060, 0.0, 2.0, 0.0, Hand::kLeft, 0.020}};
  p.segments_per_turn = 48;
  const TriangleMesh expected = make_screw(p);
  const TriangleMesh& screw = sc.meshes[0].mesh;
  REQUIRE(screw.vertices.size() == expected.vertices.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < screw.vertices.size(); ++i)
    worst = std::max(worst, norm(screw.vertices[i] - expected.vertices[i]));
  CHECK(worst < 1e-12);

  // Turning, the right-hand half carries its spheres toward +x and the left-hand half toward -x:
  // their mean distance from the middle of the gap shrinks.
  GeneralSystem g = build_general_system(sc);
  System& s = *g.system;
  const double middle = 0.130;  // the gap between the flights: 120-140 mm
  auto spread = [&] {
    double sum = 0.0;
    for (const Vec3& x : s.particles().x) sum += std::fabs(x.x - middle);
    return sum / static_cast<double>(s.particles().size());
  };
  s.initialize();
  s.step(static_cast<std::uint64_t>(0.2 / s.dt_s()));  // fallen into the trough
  const double before = spread();
  s.step(static_cast<std::uint64_t>(0.8 / s.dt_s()));  // 0.8 turns
  const double after = spread();
  MESSAGE("mean distance from the middle: " << before * 1e3 << " mm -> " << after * 1e3 << " mm");
  CHECK(after < before - 0.005);
}

TEST_CASE("general scenario: absurd run values are refused where the file is read") {
  const std::string box = std::string(kMaterials) + kFloor + R"([run]
measure_s = 0.1
)";
  CHECK(error_of("dem_gen_nan_g.toml", box + "[system]\ngravity_m_s2 = [0, 0, nan]\n").find("must hold finite numbers") !=
        std::string::npos);
  CHECK(error_of("dem_gen_inf_dt.toml", box + "[system]\ndt_s = inf\n").find("finite") != std::string::npos);
  CHECK(error_of("dem_gen_tiny_dt.toml", box + "[system]\ndt_s = 1e-300\n").find("dt_s must be 0 (automatic) or within") !=
        std::string::npos);
  CHECK(error_of("dem_gen_threads.toml", box + "[system]\nthreads = 100000\n").find("threads must be at most 1024") !=
        std::string::npos);
  CHECK(error_of("dem_gen_rayleigh.toml", box + "[system]\nrayleigh_fraction = 1e-300\n").find("rayleigh_fraction") !=
        std::string::npos);
  CHECK(error_of("dem_gen_dt_ok.toml", box + "[system]\ndt_s = 1e-5\nthreads = 2\n") == "");
}

TEST_CASE("general scenario: a run of more steps than the limit is refused before its first step") {
  const std::string text = std::string(kMaterials) + kFloor + R"([[insert]]
region = { shape = "box", lo_m = [-0.03, -0.03, 0.01], hi_m = [0.03, 0.03, 0.08] }
radius_m = 0.003
material = "glass"
count = 10
seed = 3
[system]
dt_s = 1e-9
[run]
measure_s = 10
)";
  const std::string path = write_scratch("dem_gen_long.toml", text);
  const GeneralScenario sc = load_general_scenario(path);
  std::ostringstream quiet;
  std::string e;
  try {
    (void)run_general_scenario(sc, {}, quiet);
  } catch (const std::runtime_error& err) {
    e = err.what();
  }
  CHECK(e.find("dem_gen_long.toml: [run] warmup_s + measure_s: 10 s at a timestep of 1e-09 s is 1e+10 steps, above the "
               "limit of 1e+09") != std::string::npos);
  std::remove(path.c_str());
  // The limit itself, and times that are not a count of steps.
  CHECK(run_steps(1e4, 1e-5, "t") == 1000000000u);
  CHECK_THROWS_WITH_AS(run_steps(1e4 + 1.0, 1e-5, "t"), doctest::Contains("above the limit"), std::runtime_error);
  CHECK_THROWS_WITH_AS(run_steps(-1.0, 1e-5, "t"), doctest::Contains("must be 0 or more"), std::runtime_error);
  CHECK_THROWS_AS(run_steps(std::nan(""), 1e-5, "t"), std::runtime_error);
}

TEST_CASE("general scenario: insertion targets that cannot be reached are refused") {
  const std::string head = std::string(kMaterials) + kFloor + R"([run]
measure_s = 0.1
[[insert]]
radius_m = 0.003
material = "glass"
seed = 3
)";
  auto build_error = [](const std::string& name, const std::string& text) {
    const std::string path = write_scratch(name, text);
    try {
      const GeneralScenario sc = load_general_scenario(path);
      (void)build_general_system(sc);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string small = "region = { shape = \"box\", lo_m = [-0.03, -0.03, 0.01], hi_m = [0.03, 0.03, 0.08] }\n";
  // A count far beyond what the box holds: placed what fits, then refused, saying so.
  const std::string full = build_error("dem_gen_full.toml", head + small + "count = 100000\n");
  MESSAGE(full);
  CHECK(full.find("[[insert]] #1: placed") != std::string::npos);
  CHECK(full.find("does not fit") != std::string::npos);
  // A count (or packing fraction of a huge box) that would exhaust memory: refused at once.
  CHECK(build_error("dem_gen_huge.toml", head + small + "count = 10000000000\n").find("at most") != std::string::npos);
  const std::string km = "region = { shape = \"box\", lo_m = [-1000, -1000, 0.01], hi_m = [1000, 1000, 2000] }\n";
  CHECK(build_error("dem_gen_km.toml", head + km + "packing_fraction = 0.5\n").find("at most") != std::string::npos);
  CHECK(build_error("dem_gen_fits.toml", head + small + "count = 50\n") == "");
}

TEST_CASE("scenario files: a folder or an empty file is refused, not run as the default case") {
  CHECK_THROWS_WITH_AS(scenario_file_kind(std::string(AUGER_BINARY_DIR)), doctest::Contains("is a folder"),
                       std::runtime_error);
  const std::string empty = write_scratch("dem_empty.toml", "");
  CHECK(scenario_file_kind(empty) == "ref160");
  CHECK_THROWS_WITH_AS(load_scenario(empty), doctest::Contains("nothing to run"), std::runtime_error);
  const std::string comments = write_scratch("dem_comments.toml", "# only a comment\n\n");
  CHECK_THROWS_WITH_AS(load_scenario(comments), doctest::Contains("nothing to run"), std::runtime_error);
  CHECK_THROWS_WITH_AS(load_scenario(std::string(AUGER_BINARY_DIR)), doctest::Contains("is a folder"), std::runtime_error);
}
