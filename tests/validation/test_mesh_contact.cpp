// Sphere-mesh contact: one touch counted once on faces, edges and vertices; the turning
// REF-160 screw keeps particles on their side and its power balances the energy.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include <cstdlib>
#include <string>

#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/scenario/ref160.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/units.hpp"
#include "dem_test_util.hpp"

using namespace auger::dem;
using auger::dem::testing::cement_materials;
using auger::kPi;

namespace {

constexpr double kR = 0.003;

// A flat square of n x n cells of edge h, each split into two triangles, at z = 0.
TriangleMesh tiled_plane(int n, double h) {
  TriangleMesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a{i * h, j * h, 0}, b{(i + 1) * h, j * h, 0}, c{(i + 1) * h, (j + 1) * h, 0}, d{i * h, (j + 1) * h, 0};
      m.add_triangle(a, b, c);
      m.add_triangle(a, c, d);
    }
  m.weld(1e-12);
  return m;
}

double resting_force(const TriangleMesh& mesh, const Vec3& at, double overlap, Vec3* force = nullptr) {
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  System sys(cement_materials(0.5, 0.3, 0.0, 0.3, 0.0), cfg);
  RotatingMesh rm;
  rm.mesh = mesh;
  rm.material = 1;
  sys.add_mesh(rm);
  sys.add_particle({at.x, at.y, kR - overlap}, {}, kR, 0);
  sys.initialize();
  if (force) *force = sys.wall_load(0).force_N;
  return sys.wall_load(0).force_N.z;
}

}  // namespace

TEST_CASE("a sphere on a many-triangle plane feels the same force on a face, an edge and a vertex") {
  const double h = 0.002;  // triangles smaller than the sphere: it touches many at once
  const TriangleMesh mesh = tiled_plane(20, h);
  const MaterialTable mt = cement_materials(0.5, 0.3, 0.0, 0.3, 0.0);
  const double delta = 2e-5;
  const double hertz = 4.0 / 3.0 * mt.pair(0, 1).E_star * std::sqrt(kR) * std::pow(delta, 1.5);
  const Vec3 face{10.3 * h, 10.6 * h, 0};    // inside a triangle
  const Vec3 edge{10.5 * h, 10.0 * h, 0};    // on an edge between two cells
  const Vec3 diag{10.5 * h, 10.5 * h, 0};    // on a diagonal edge
  const Vec3 vertex{10.0 * h, 10.0 * h, 0};  // a vertex shared by six triangles
  const Vec3 vertex4{11.0 * h, 10.0 * h, 0};
  for (const Vec3& p : {face, edge, diag, vertex, vertex4}) {
    Vec3 f;
    const double fz = resting_force(mesh, p, delta, &f);
    CAPTURE(p.x);
    CAPTURE(p.y);
    CHECK(-fz == doctest::Approx(hertz).epsilon(1e-9));
    CHECK(std::abs(f.x) < 1e-12 * hertz);
    CHECK(std::abs(f.y) < 1e-12 * hertz);
  }
}

TEST_CASE("a sphere in a concave corner of a mesh touches both faces") {
  // Floor and a wall at x = 0 meeting at a right angle: two contacts, each Hertzian.
  TriangleMesh m;
  const double L = 0.02;
  m.add_triangle({0, 0, 0}, {L, 0, 0}, {L, L, 0});
  m.add_triangle({0, 0, 0}, {L, L, 0}, {0, L, 0});
  m.add_triangle({0, 0, 0}, {0, L, 0}, {0, L, L});
  m.add_triangle({0, 0, 0}, {0, L, L}, {0, 0, L});
  m.weld(1e-12);
  SystemConfig cfg;
  cfg.gravity_m_s2 = {0, 0, 0};
  const MaterialTable mt = cement_materials(0.5, 0.3, 0.0, 0.3, 0.0);
  System sys(mt, cfg);
  RotatingMesh rm;
  rm.mesh = m;
  rm.material = 1;
  sys.add_mesh(rm);
  const double delta = 2e-5;
  sys.add_particle({kR - delta, 0.01, kR - delta}, {}, kR, 0);
  sys.initialize();
  const double hertz = 4.0 / 3.0 * mt.pair(0, 1).E_star * std::sqrt(kR) * std::pow(delta, 1.5);
  CHECK(-sys.wall_load(0).force_N.x == doctest::Approx(hertz).epsilon(1e-9));
  CHECK(-sys.wall_load(0).force_N.z == doctest::Approx(hertz).epsilon(1e-9));
  CHECK(sys.wall_load(0).contacts == 2);
}

// Two flat strips meeting at a convex edge along y (x = 0), each falling theta/2 away from it:
// a faceted convex surface such as a flight rim's.
TriangleMesh convex_ridge(double theta_rad) {
  const double a = 0.01, z = -a * std::tan(0.5 * theta_rad);
  TriangleMesh m;
  m.add_triangle({0, -a, 0}, {a, -a, z}, {a, a, z});
  m.add_triangle({0, -a, 0}, {a, a, z}, {0, a, 0});
  m.add_triangle({0, -a, 0}, {0, a, 0}, {-a, a, z});
  m.add_triangle({0, -a, 0}, {-a, a, z}, {-a, -a, z});
  m.weld(1e-12);
  return m;
}

TEST_CASE("near a convex facet edge a sphere feels the Hertz force of its overlap; LIGGGHTS's per-facet rule adds the edge") {
  // A sphere at height kR - delta above a 4-degree ridge, offset x0 from the edge. The solid's
  // surface nearest to it is the face of the strip below it (its foot lies on that face once
  // x0 > h sin(theta/2)) or the edge: one touch, Hertz of kR - that distance. LIGGGHTS 3.8
  // also counts the edge of the other strip, which it owns (the triangle of higher index),
  // at kR - distance to the edge: up to twice the force (tests/validation/facet_ridge.py runs
  // LIGGGHTS on the same). Offsets on the side of the lower triangles, whose neighbour owns it.
  const double theta = 4.0 * kPi / 180.0, delta = 1e-4, h = kR - delta;
  const MaterialTable mt = cement_materials(0.5, 0.3, 0.0, 0.3, 0.0);
  auto hertz = [&](double d) { return d > 0 ? 4.0 / 3.0 * mt.pair(0, 1).E_star * std::sqrt(kR) * std::pow(d, 1.5) : 0.0; };
  for (const double x0 : {0.0, 1.5e-4, 3e-4, 5e-4, 1e-3}) {
    CAPTURE(x0);
    const Vec3 n{std::sin(0.5 * theta), 0, std::cos(0.5 * theta)};  // the x > 0 strip's normal
    const double foot_x = x0 - (x0 * n.x + h * n.z) * n.x;
    const double d_edge = std::hypot(x0, h);
    const double d_face = foot_x > 0 ? x0 * n.x + h * n.z : d_edge;
    for (const auto rule : {SystemConfig::MeshContacts::kNearest, SystemConfig::MeshContacts::kPerFacet}) {
      SystemConfig cfg;
      cfg.gravity_m_s2 = {0, 0, 0};
      cfg.mesh_contacts = rule;
      System sys(mt, cfg);
      RotatingMesh rm;
      rm.mesh = convex_ridge(theta);
      rm.material = 1;
      sys.add_mesh(rm);
      sys.add_particle({x0, 0.001, h}, {}, kR, 0);
      sys.initialize();
      const double f = norm(sys.wall_load(0).force_N);
      if (rule == SystemConfig::MeshContacts::kNearest) {
        CHECK(f == doctest::Approx(hertz(kR - d_face)).epsilon(1e-9));
        CHECK(sys.wall_load(0).contacts == 1);
      } else {
        const bool both = foot_x > 0 && d_edge < kR;
        CHECK(sys.wall_load(0).contacts == (both ? 2u : 1u));
        if (!both) CHECK(f == doctest::Approx(hertz(kR - d_face)).epsilon(1e-9));
        // Two forces along different normals: their sum's length lies between the larger and the sum.
        if (both) {
          CHECK(f > hertz(kR - d_face) * 1.05);
          CHECK(f <= hertz(kR - d_face) + hertz(kR - d_edge) + 1e-12);
        }
      }
    }
  }
}

TEST_CASE("a sphere rolling over a tiled plane behaves as on an analytic plane") {
  // Same start on a mesh plane and an analytic plane: the same path (history kept across triangles).
  auto run = [](bool mesh) {
    SystemConfig cfg;
    cfg.dt_s = 1e-5;
    System sys(cement_materials(0.5, 0.3, 0.05, 0.3, 0.05), cfg);
    if (mesh) {
      RotatingMesh rm;
      rm.mesh = tiled_plane(30, 0.002);
      rm.material = 1;
      sys.add_mesh(rm);
    } else {
      sys.add_plane({{0, 0, 0}, {0, 0, 1}, 1, "floor"});
    }
    sys.add_particle({0.005, 0.0071, kR - 1e-6}, {0.3, 0.05, 0}, kR, 0);
    sys.step(3000);
    return sys.particles().x[0];
  };
  const Vec3 a = run(true), b = run(false);
  CHECK(a.x == doctest::Approx(b.x).epsilon(1e-6));
  CHECK(a.y == doctest::Approx(b.y).epsilon(1e-6));
}

namespace {

// Axial distance (m) of a centre from the nearest flight mid-surface x = s theta / (2 pi)
// (REF-160 README), in the screw's own frame; theta from +y toward +z.
double flight_distance(const Vec3& x, double screw_angle) {
  const double c = std::cos(-screw_angle), s = std::sin(-screw_angle);
  const double y = c * x.y - s * x.z, z = s * x.y + c * x.z;
  const double theta = std::atan2(z, y);
  const double pitch = Ref160::kPitch_m;
  const double u = x.x - pitch * theta / (2.0 * 3.14159265358979323846);
  return std::abs(u - pitch * std::round(u / pitch));
}

std::string ref160_dir() { return std::string(AUGER_SOURCE_DIR) + "/../shared/cases/REF-160"; }

}  // namespace

TEST_CASE("REF-160 screw turning: no particle passes through the flight, and the power balances") {
  // The lower part of the shared settled state, the screw at 150 rpm (faster than the case, to
  // stress the contact). AUGER_DEM_LONG=1 runs 1e5 steps instead of 4000.
  Ref160Options o;
  o.case_dir = ref160_dir();
  o.omega_rad_s = 3.0 * Ref160::kOmega50rpm_rad_s;
  o.keep_below_z_m = -0.06;
  o.track_energy = true;
  o.threads = 1;
  Ref160System c = make_ref160(o);
  System& sys = *c.system;
  sys.initialize();
  const std::uint64_t steps = std::getenv("AUGER_DEM_LONG") ? 100000 : 4000;
  auto total = [&] { return sys.kinetic_energy_J() + sys.potential_energy_J() + sys.energy().elastic_J; };
  const double e0 = total();
  auto min_flight_distance = [&] {
    double d = 1.0;
    for (const Vec3& x : sys.particles().x) {
      const double r = std::hypot(x.y, x.z);
      if (r < Ref160::kFlightRadius_m - Ref160::kParticleRadius_m) d = std::min(d, flight_distance(x, sys.mesh_angle_rad(c.screw_wall)));
    }
    return d;
  };
  const double d_start = min_flight_distance();
  // Half the flight plus most of a radius: a centre closer than this is inside the flight.
  const double limit = 0.5 * Ref160::kFlightThickness_m + 0.5 * Ref160::kParticleRadius_m;
  CHECK(d_start > limit);
  double d_min = d_start;
  for (std::uint64_t s = 0; s < steps; s += 10) {
    sys.step(10);
    d_min = std::min(d_min, min_flight_distance());
  }
  MESSAGE("closest centre to a flight mid-surface: " << d_min * 1e3 << " mm over " << steps << " steps (start "
                                                     << d_start * 1e3 << " mm)");
  CHECK(d_min > limit);
  // The screw turned and carried the material toward +x.
  CHECK(std::abs(sys.mesh_angle_rad(c.screw_wall)) > 0.5);
  CHECK(sys.momentum(0) > 0.0);
  // Torque and power agree: P = -T omega.
  const WallLoad& ld = sys.wall_load(c.screw_wall);
  CHECK(ld.power_W == doctest::Approx(-ld.axial_torque_N_m * o.omega_rad_s).epsilon(1e-9));
  CHECK(ld.axial_torque_N_m * o.omega_rad_s < 0.0);  // the particles resist the turning
  // Power balance: screw work = dissipation + change of kinetic, potential and elastic energy.
  const double work = ld.work_J;
  const double change = total() - e0;
  const double diss = sys.energy().dissipated_J;
  const double residual = (work - (diss + change)) / work;
  MESSAGE("screw work " << work << " J, dissipated " << diss << " J, energy change " << change << " J, residual "
                        << residual * 100 << " % of the work");
  CHECK(work > 0.0);
  // The residual is -0.44 % here, and -0.33, -0.18, -0.24 % at a half, a quarter and an eighth
  // of the timestep (each a different chaotic path). With the tangential spring's stiffness
  // change left out of the ledger (hertz_mindlin.hpp) it was -0.73 % and -0.61 % at half the
  // step; with the rolling law's dissipation left out it is 68 %. 1 % holds it with room across
  // builds; the box ledger of test_rolling_cohesion.cpp holds the stiffness term itself.
  CHECK(std::abs(residual) < 0.01);
}
