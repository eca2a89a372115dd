// The screw-conveyor kinds on small, fast cases (conveyor_scenario.hpp): the periodic section's
// volume, pour and direction of flow, and the hopper conveyor's mass balance and speed schedule.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "auger/dem/scenario/scenario_general.hpp"
#include "auger/units.hpp"

using namespace auger::dem;

namespace {

// A small section: D 100, d 40, s 60 mm, one pitch, 4 mm spheres, one thread.
PeriodicSectionSpec small_section(double fill, Hand hand) {
  PeriodicSectionSpec s;
  s.geometry.D_m = 0.100;
  s.geometry.d_m = 0.040;
  s.geometry.s_m = 0.060;
  s.geometry.thickness_m = 0.004;
  s.geometry.hand = hand;
  s.pitches = 1;
  s.fill = fill;
  s.material.sizes = SizeDistribution::fixed(0.004);
  s.threads = 1;
  s.pour.max_settle_s = 0.3;
  return s;
}

double mean_flow_kg_s(System& sys, double L, double seconds) {
  const auto n = static_cast<std::uint64_t>(seconds / sys.dt_s());
  double q = 0.0;
  for (std::uint64_t k = 0; k < n; ++k) {
    sys.step();
    q += sys.momentum(0) / L;
  }
  return q / static_cast<double>(n);
}

double poured_fill(ConveyorSystem& cs, const PeriodicSectionSpec& s) {
  double m = 0.0;
  for (double v : cs.system->particles().mass) m += v;
  return m / (s.material.bulk_density_kg_m3 * cs.free_volume_m3);
}

void pour(ConveyorSystem& cs, const PeriodicSectionSpec& s, std::ostream& log) {
  const double R = s.geometry.trough_radius_m(), L = cs.section_length_m, rs = 0.5 * s.geometry.d_m;
  const PourReport r = pour_in_layers(*cs.system, Region::box({0, -R, -R}, {L, R, R}), cs.target_mass_kg,
                                      s.material.sizes, 0, s.pour,
                                      [=](const Vec3& x, double rad) {
                                        const double d = std::hypot(x.y, x.z);
                                        return d < rs + rad || d > R - rad;
                                      },
                                      log);
  MESSAGE("poured " << r.mass_kg << " of " << cs.target_mass_kg << " kg in " << r.layers << " layers, "
                    << r.particles << " spheres, " << r.simulated_s << " s");
  CHECK(r.complete);
}

// A small hopper conveyor: D 80, d 30, s 60 mm, 3 turns, 0.3 kg of 4 mm spheres, one thread.
HopperConveyorSpec small_hopper() {
  HopperConveyorSpec s;
  s.geometry.D_m = 0.080;
  s.geometry.d_m = 0.030;
  s.geometry.s_m = 0.060;
  s.geometry.thickness_m = 0.004;
  // Wider than a sphere: in a U-trough a sphere that cannot pass the gap wedges between the
  // descending rim and the side wall.
  s.geometry.clearance_m = 0.010;
  s.turns = 3;
  s.total_mass_kg = 150;
  s.scale = 0.002;  // 0.3 kg
  s.material.sizes = SizeDistribution::fixed(0.004);
  s.speed_rpm = 60;
  s.hopper_pitches = 1.5;
  s.hopper_height_m = 0.08;
  s.threads = 1;
  s.pour.max_settle_s = 0.3;
  s.feed_every_steps = 50;
  s.steady.block_s = 0.05;
  s.steady.window_blocks = 4;
  s.steady.min_warmup_s = 0.2;
  s.steady.min_measure_s = 0.4;
  s.steady.max_s = 0.65;
  s.steady.abs_tol = {0.01, 0.05, 0.05};
  s.steady.abs_se = {0.002, 0.01, 0.01};
  return s;
}

// Runs the hopper conveyor; a throw fails the test with the run's progress log.
ConveyorResult run_hopper_or_fail(const HopperConveyorSpec& s, std::ostringstream& log) {
  try {
    return run_hopper_conveyor(s, log);
  } catch (const std::exception& e) {
    const std::string what = std::string(e.what()) + "\n" + log.str();
    FAIL(what);
  }
  return {};
}

}  // namespace

TEST_CASE("periodic section: the REF-160 geometry has REF-160's free volume and particle count") {
  ConveyorGeometry g;  // defaults: D 160, d 70, s 75, thickness 5, tube, clearance 5
  const double V = section_free_volume_m3(g, 3);
  MESSAGE("free volume " << V << " m3 (REF-160: 3.997e-3)");
  CHECK(V == doctest::Approx(3.997e-3).epsilon(0.01));
  PeriodicSectionSpec s;  // fill 1.0, 3 mm cement spheres, bulk density 904
  const ConveyorSystem cs = make_periodic_section(s);
  CHECK(cs.free_volume_m3 == doctest::Approx(V));
  const double m1 = 1675.0 * 4.0 / 3.0 * auger::kPi * std::pow(0.003, 3);
  const double count = cs.target_mass_kg / m1;
  MESSAGE("planned particles " << count << " (REF-160: 19,076)");
  CHECK(count == doctest::Approx(19076).epsilon(0.03));
  // A U-trough section is larger by the side walls' rectangle.
  g.trough = ConveyorGeometry::Trough::kUTrough;
  CHECK(section_free_volume_m3(g, 3) > V);
}

TEST_CASE("periodic section: a pour in layers reaches the asked fill past random insertion") {
  // Fill 0.8 of the free volume at 904 kg/m3 is a solids fraction 0.43 of it: more than one
  // random insertion (about 0.3) gives, so it needs layers that settle.
  const PeriodicSectionSpec s = small_section(0.8, Hand::kRight);
  ConveyorSystem cs = make_periodic_section(s);
  std::ostringstream log;
  pour(cs, s, log);
  const double f = poured_fill(cs, s);
  MESSAGE("fill measured " << f << " (asked 0.8)");
  CHECK(f == doctest::Approx(0.8).epsilon(0.03));
  for (const Vec3& x : cs.system->particles().x) {
    const double r = std::hypot(x.y, x.z);
    CHECK_MESSAGE((r > 0.020 && r < s.geometry.trough_radius_m()), "a sphere outside the free space");
  }
}

// Plug flow of the annulus the flights sweep, A = pi/4 (D^2 - d^2), in kg/s: the poured fill is of
// the tube's free section (radius D/2 + clearance, less the shaft and the flight's axial
// thickness over A); filled from below, the annulus holds fill * free / A of itself (at most 1).
double plug_flow_kg_s(const PeriodicSectionSpec& s, double fill, double rev_s) {
  const double pi = 3.14159265358979323846, D = s.geometry.D_m, d = s.geometry.d_m, R = s.geometry.trough_radius_m();
  const double A = pi / 4.0 * (D * D - d * d);
  const double free = pi * R * R - pi / 4.0 * d * d - s.geometry.thickness_m / s.geometry.s_m * A;
  return s.material.bulk_density_kg_m3 * std::min(1.0, fill * free / A) * A * s.geometry.s_m * rev_s;
}

TEST_CASE("periodic section: the flow follows the hand and the sense of turning") {
  std::ostringstream log;
  double q_right = 0, q_right_back = 0, q_left = 0, plug_right = 0, plug_left = 0;
  {
    const PeriodicSectionSpec s = small_section(0.5, Hand::kRight);
    ConveyorSystem cs = make_periodic_section(s);
    pour(cs, s, log);
    plug_right = plug_flow_kg_s(s, poured_fill(cs, s), 1.0);
    cs.system->set_mesh_omega(cs.screw_wall, cs.omega_rad_s * 1.2);  // 60 rpm
    (void)mean_flow_kg_s(*cs.system, cs.section_length_m, 0.06);
    q_right = mean_flow_kg_s(*cs.system, cs.section_length_m, 0.12);
    cs.system->set_mesh_omega(cs.screw_wall, -cs.omega_rad_s * 1.2);
    (void)mean_flow_kg_s(*cs.system, cs.section_length_m, 0.06);
    q_right_back = mean_flow_kg_s(*cs.system, cs.section_length_m, 0.12);
  }
  {
    const PeriodicSectionSpec s = small_section(0.5, Hand::kLeft);
    ConveyorSystem cs = make_periodic_section(s);
    pour(cs, s, log);
    plug_left = plug_flow_kg_s(s, poured_fill(cs, s), 1.0);
    cs.system->set_mesh_omega(cs.screw_wall, cs.omega_rad_s * 1.2);
    (void)mean_flow_kg_s(*cs.system, cs.section_length_m, 0.06);
    q_left = mean_flow_kg_s(*cs.system, cs.section_length_m, 0.12);
  }
  MESSAGE("Q right hand " << auger::kg_s_to_tph(q_right) << " t/h, reversed " << auger::kg_s_to_tph(q_right_back)
                          << " t/h, left hand " << auger::kg_s_to_tph(q_left) << " t/h; plug flow "
                          << auger::kg_s_to_tph(plug_right) << " and " << auger::kg_s_to_tph(plug_left)
                          << " t/h: Q / plug " << q_right / plug_right << ", " << q_right_back / plug_right << ", "
                          << q_left / plug_left);
  // The sign follows the hand and the sense of turning; the size lies below plug flow (the bulk
  // moving with the flights without turning) and above 0.4 of it: conveyor screws run at 0.8-0.9
  // of plug flow at steady state (reference screw-conveyor-methods.md §2.2), and this window
  // starts 0.06 s after the screw does.
  CHECK(q_right > 0.0);
  CHECK(q_right_back < 0.0);
  CHECK(q_left < 0.0);
  for (const auto& [q, plug] : {std::pair{q_right, plug_right}, {-q_right_back, plug_right}, {-q_left, plug_left}}) {
    CHECK(q <= plug);
    CHECK(q >= 0.4 * plug);
  }
}

TEST_CASE("hopper conveyor: the loop keeps its mass, material leaves and comes back") {
  HopperConveyorSpec s = small_hopper();
  std::ostringstream log;
  const ConveyorResult r = run_hopper_or_fail(s, log);
  MESSAGE("loop " << r.loop_mass_kg << " kg: present " << r.present_kg << " + in transit " << r.in_transit_kg
                  << ", max error " << r.max_loop_error_kg << " kg; outlet " << r.outlet_mass_kg << " kg, back "
                  << r.returned_mass_kg << " kg; particles " << r.particles << ", hopper level " << r.hopper_level);
  CHECK(r.pour.complete);
  CHECK(r.loop_mass_kg == doctest::Approx(0.3).epsilon(0.01));
  CHECK(r.max_loop_error_kg < 1e-9);
  CHECK(r.present_kg + r.in_transit_kg == doctest::Approx(r.loop_mass_kg).epsilon(1e-12));
  CHECK(r.outlet_mass_kg > 0.01);
  CHECK(r.returned_mass_kg > 0.005);
}

TEST_CASE("hopper conveyor: a speed schedule writes the plant's measured record") {
  HopperConveyorSpec s = small_hopper();
  s.schedule = {{0.3, 60.0}, {0.2, 0.0}};
  s.outputs.prefix = "test_hopper_schedule";
  s.outputs.png = false;
  std::ostringstream log;
  const ConveyorResult r = run_hopper_or_fail(s, log);
  std::ifstream in(s.outputs.prefix + "_measured.csv");
  REQUIRE(in);
  std::string line;
  std::vector<std::array<double, 5>> rows;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      CHECK(line == "t_s,n_rpm,P_kW,Q_tph,hopper_level");  // DESIGN.md's measured-data CSV
      header = true;
      continue;
    }
    std::array<double, 5> v{};
    std::istringstream fields(line);
    char comma = 0;
    fields >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4];
    REQUIRE(fields);
    rows.push_back(v);
  }
  REQUIRE(rows.size() == 10);  // 0.5 s in blocks of 0.05 s
  double outlet_kg = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i][0] == doctest::Approx(0.05 * static_cast<double>(i + 1)).epsilon(1e-3));
    CHECK(rows[i][1] == (i < 6 ? 60.0 : 0.0));
    if (i < 6) CHECK(rows[i][2] > 0.0);
    if (i >= 6) CHECK(rows[i][2] == 0.0);  // a screw at rest does no work
    CHECK(rows[i][4] >= 0.0);
    outlet_kg += auger::tph_to_kg_s(rows[i][3]) * 0.05;
  }
  // The weighed flow integrates to the mass that left at the discharge.
  CHECK(outlet_kg == doctest::Approx(r.outlet_mass_kg).epsilon(1e-5));
  CHECK(r.outlet_mass_kg > 0.005);
  CHECK_FALSE(r.steady.settled);  // a schedule is not a steady-state run
  HopperConveyorSpec no_prefix = small_hopper();
  no_prefix.schedule = {{0.1, 30.0}};
  CHECK_THROWS_AS(run_hopper_conveyor(no_prefix, log), std::invalid_argument);
}

TEST_CASE("hopper conveyor: a screw with pitch growing and flight widening toward the discharge conveys") {
  HopperConveyorSpec s = small_hopper();
  s.pitch_end_m = 0.090;           // 60 -> 90 mm over the 3 turns
  s.outer_diameter_end_m = 0.090;  // 80 -> 90 mm: the trough fits the larger end
  s.schedule = {{0.4, 60.0}};
  s.outputs.prefix = "test_hopper_variable_pitch";
  s.outputs.png = false;
  std::ostringstream log;
  const ConveyorResult r = run_hopper_or_fail(s, log);
  MESSAGE("outlet " << r.outlet_mass_kg << " kg, loop error " << r.max_loop_error_kg << " kg");
  CHECK(r.section_length_m == doctest::Approx(3 * 0.5 * (0.060 + 0.090)).epsilon(1e-12));
  CHECK(r.max_loop_error_kg < 1e-9);
  CHECK(r.outlet_mass_kg > 0.002);
  HopperConveyorSpec bad = small_hopper();
  bad.pitch_end_m = 0.003;  // thinner than the flight
  CHECK_THROWS(run_hopper_conveyor(bad, log));
}
