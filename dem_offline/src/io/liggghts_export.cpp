// A built system written as a LIGGGHTS 3.8 deck: the cross-code check runs one case in both codes.
#include "auger/dem/io/liggghts_export.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {

[[noreturn]] void refuse(const std::string& what) {
  throw BadInput<std::invalid_argument>("export liggghts: " + what + " cannot be said in LIGGGHTS 3.8; not exported");
}

// 0, 1, 2 for a unit vector along x, y or z (either sign); -1 otherwise.
int axis_of(const Vec3& u) {
  for (int k = 0; k < 3; ++k) {
    Vec3 e;
    e.at(k) = 1.0;
    if (std::abs(std::abs(dot(u, e)) - 1.0) < 1e-12) return k;
  }
  return -1;
}

std::ofstream open_out(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw IoFailure(path + ": cannot open for writing");
  f << std::setprecision(17);
  return f;
}

// The rolling law every pair shares ("cdt", "cdt_elastic"); LIGGGHTS has one model per run.
std::string shared_rolling_model(const MaterialTable& mt, std::vector<std::string>& differences) {
  std::string model;
  for (std::size_t a = 0; a < mt.size(); ++a)
    for (std::size_t b = a; b < mt.size(); ++b) {
      const auto ia = static_cast<MaterialIndex>(a), ib = static_cast<MaterialIndex>(b);
      if (!mt.has_pair(ia, ib)) continue;
      const PairProperties& p = mt.properties(ia, ib);
      if (p.contact_model != "hertz_mindlin") refuse("contact law '" + p.contact_model + "'");
      if (p.cohesion_model != "none") refuse("cohesion '" + p.cohesion_model + "' (not exported yet)");
      if (p.rolling_model == "epsd") refuse("EPSD rolling (not exported yet)");
      // Both forms of CDT are LIGGGHTS's `cdt`; any other law is refused, not exported as cdt.
      if (p.rolling_model != "cdt" && p.rolling_model != "cdt_elastic") refuse("rolling law '" + p.rolling_model + "'");
      if (!model.empty() && p.rolling_model != model) refuse("pairs with different rolling laws");
      model = p.rolling_model;
    }
  if (model == "cdt")
    differences.push_back(
        "rolling: auger-dem's cdt takes the full normal force on the full relative spin; LIGGGHTS's cdt takes the "
        "elastic normal force and leaves twisting free (auger-dem's cdt_elastic)");
  differences.push_back(
      "rolling against a wall: LIGGGHTS takes the particle's own spin, auger-dem the spin relative to the wall "
      "(they differ on a turning screw); LIGGGHTS's screw torque leaves the rolling torque out");
  return model;
}

void write_pair_matrix(std::ostream& d, const MaterialTable& mt, const char* fix, const char* property,
                       double (*value)(const PairProperties&)) {
  d << "fix " << fix << " all property/global " << property << " peratomtypepair " << mt.size();
  for (std::size_t a = 0; a < mt.size(); ++a)
    for (std::size_t b = 0; b < mt.size(); ++b) {
      const auto ia = static_cast<MaterialIndex>(a), ib = static_cast<MaterialIndex>(b);
      // A pair that never meets still needs a value; LIGGGHTS checks none of them.
      d << " " << (mt.has_pair(ia, ib) ? value(mt.properties(ia, ib)) : 0.5);
    }
  d << "\n";
}

}  // namespace

LiggghtsDeck write_liggghts_deck(System& sys, const LiggghtsDeckOptions& o) {
  if (sys.inlet_count() || sys.outlet_count() || sys.flow_plane_count())
    refuse("an inlet, outlet or flow plane (insertion and removal during the run)");
  if (!(o.flow_length_m > 0.0)) throw BadInput<std::invalid_argument>("export liggghts: flow length must be > 0");
  if (!(o.run_s > 0.0)) throw BadInput<std::invalid_argument>("export liggghts: run time must be > 0");
  if (o.sample_every_steps == 0)
    throw BadInput<std::invalid_argument>("export liggghts: sample_every_steps must be >= 1");
  if (!sys.wall_view(o.screw_wall).mesh)
    throw BadInput<std::invalid_argument>("export liggghts: the screw wall is not a mesh");
  sys.initialize();
  LiggghtsDeck out;
  const MaterialTable& mt = sys.materials();
  const std::string rolling = shared_rolling_model(mt, out.differences);
  if (sys.config().mesh_contacts == SystemConfig::MeshContacts::kNearest)
    out.differences.push_back(
        "mesh contacts: auger-dem counts one contact per touch of a mesh (the nearest feature), LIGGGHTS one per "
        "triangle whose face or owned edge the sphere touches (near a convex edge: a face and an edge, up to twice "
        "the force); [case] mesh_contacts = \"per_facet\" runs LIGGGHTS's rule");
  std::filesystem::create_directories(o.dir);
  const Particles& p = sys.particles();
  const SystemConfig& cfg = sys.config();
  const Periodic& pb = cfg.periodic;

  // The box: the period along its axis; elsewhere everything present, with room to move.
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  auto grow = [&](const Vec3& x, double r) {
    for (int k = 0; k < 3; ++k) {
      lo.at(k) = std::min(lo[k], x[k] - r);
      hi.at(k) = std::max(hi[k], x[k] + r);
    }
  };
  for (std::size_t i = 0; i < p.size(); ++i) grow(p.x[i], p.radius[i]);

  std::ostringstream walls;
  walls << std::setprecision(17);
  std::vector<std::string> mesh_names;
  const std::string law = "model hertz tangential history rolling_friction cdt";
  for (std::size_t w = 0; w < sys.wall_count(); ++w) {
    const System::WallView v = sys.wall_view(w);
    const std::string name = "w" + std::to_string(w);
    if (!v.enabled) continue;
    if (v.plane) {
      const int k = axis_of(v.plane->normal);
      if (k < 0) refuse("plane '" + v.plane->name + "' (not normal to x, y or z)");
      walls << "fix " << name << " all wall/gran " << law << " primitive type " << v.plane->material + 1 << " "
            << "xyz"[k] << "plane " << v.plane->point[k] << "   # " << v.plane->name << "\n";
    } else if (v.cylinder) {
      const CylinderWall& c = *v.cylinder;
      const int k = axis_of(c.axis);
      if (k < 0) refuse("cylinder '" + c.name + "' (not along x, y or z)");
      if (!c.inside) refuse("cylinder '" + c.name + "' with the particles outside it");
      if (std::isfinite(v.cylinder_start_m)) refuse("cylinder '" + c.name + "' acting beyond a start only");
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      walls << "fix " << name << " all wall/gran " << law << " primitive type " << c.material + 1 << " " << "xyz"[k]
            << "cylinder " << c.radius_m << " " << c.point[std::min(k1, k2)] << " " << c.point[std::max(k1, k2)]
            << "   # " << c.name << "\n";
      Vec3 r;
      r.at(k1) = r.at(k2) = c.radius_m;
      grow(c.point, 0.0);
      grow(c.point + r, 0.0);
      grow(c.point - r, 0.0);
    } else {
      const RotatingMesh& m = *v.mesh;
      const int k = axis_of(m.axis_dir);
      if (m.omega_rad_s != 0.0 && k < 0) refuse("mesh '" + m.name + "' turning about an axis not along x, y or z");
      // The mesh in its present pose, in the world frame.
      TriangleMesh now = m.mesh;
      const Rot3 rot = Rot3::about(m.axis_dir, sys.mesh_angle_rad(w));
      for (Vec3& x : now.vertices) {
        x = rot.apply(x - m.axis_point) + m.axis_point;
        grow(x, 0.0);
      }
      const std::string stl = o.dir + "/" + name + ".stl";
      write_stl_ascii(now, stl);
      out.files.push_back(stl);
      walls << "fix " << name << " all mesh/surface/stress file " << name << ".stl type " << m.material + 1
            << " reference_point " << m.axis_point.x << " " << m.axis_point.y << " " << m.axis_point.z << "   # "
            << m.name << "\n";
      if (w == o.screw_wall) out.screw_mesh_index = static_cast<int>(mesh_names.size());
      mesh_names.push_back(name);
    }
  }
  if (!mesh_names.empty()) {
    walls << "fix meshes all wall/gran " << law << " mesh n_meshes " << mesh_names.size() << " meshes";
    for (const auto& n : mesh_names) walls << " " << n;
    walls << "\n";
  }
  // Turning meshes: LIGGGHTS turns counter-clockwise about its axis, so a negative speed
  // turns the axis round.
  for (std::size_t w = 0; w < sys.wall_count(); ++w) {
    const System::WallView v = sys.wall_view(w);
    if (!v.enabled || !v.mesh || v.mesh->omega_rad_s == 0.0) continue;
    const RotatingMesh& m = *v.mesh;
    const Vec3 axis = m.omega_rad_s > 0 ? m.axis_dir : -m.axis_dir;
    walls << "fix turn_w" << w << " all move/mesh mesh w" << w << " rotate origin " << m.axis_point.x << " "
          << m.axis_point.y << " " << m.axis_point.z << " axis " << axis.x << " " << axis.y << " " << axis.z
          << " period " << 2.0 * kPi / std::abs(m.omega_rad_s) << "\n";
  }
  const double margin = 4.0 * sys.max_radius_m() + 0.01;
  for (int k = 0; k < 3; ++k) {
    if (k == pb.axis) {
      lo.at(k) = pb.lo_m;
      hi.at(k) = pb.hi_m;
    } else {
      lo.at(k) -= margin;
      hi.at(k) += margin;
    }
  }

  // The start state.
  const std::string data = o.dir + "/particles.data";
  {
    std::ofstream f = open_out(data);
    f << o.title << " (auger-dem export liggghts, t = " << sys.time_s() << " s)\n\n"
      << p.size() << " atoms\n" << mt.size() << " atom types\n\n";
    for (int k = 0; k < 3; ++k) f << lo[k] << " " << hi[k] << " " << "xyz"[k] << "lo " << "xyz"[k] << "hi\n";
    f << "\nAtoms\n\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      f << i + 1 << " " << p.material[i] + 1 << " " << 2.0 * p.radius[i] << " "
        << mt.material(p.material[i]).density_kg_m3 << " " << p.x[i].x << " " << p.x[i].y << " " << p.x[i].z
        << "\n";
    f << "\nVelocities\n\n";
    for (std::size_t i = 0; i < p.size(); ++i)
      f << i + 1 << " " << p.v[i].x << " " << p.v[i].y << " " << p.v[i].z << " " << p.w[i].x << " " << p.w[i].y
        << " " << p.w[i].z << "\n";
  }

  const double dt = sys.dt_s();
  out.steps = static_cast<std::uint64_t>(std::llround(o.run_s / dt));
  const RotatingMesh& screw = *sys.wall_view(o.screw_wall).mesh;
  const Vec3 u = screw.axis_dir;
  const int flow_axis = axis_of(u);
  if (flow_axis < 0) refuse("a screw axis not along x, y or z");
  const std::string sw = "w" + std::to_string(o.screw_wall);
  const double g = norm(cfg.gravity_m_s2);

  out.deck = o.dir + "/in.auger";
  std::ofstream d = open_out(out.deck);
  d << "# " << o.title << "\n# Written by auger-dem export liggghts: the same particles, walls, materials, contact "
       "law,\n# rotation, gravity, timestep and start time as the auger-dem case. Run: liggghts -in in.auger\n";
  for (const auto& s : out.differences) d << "# Differs: " << s << "\n";
  d << "atom_style granular\natom_modify map array\nboundary";
  for (int k = 0; k < 3; ++k) d << (k == pb.axis ? " p" : " f");
  d << "\nnewton off\ncommunicate single vel yes\nunits si\nread_data particles.data\n"
    << "neighbor " << 0.25 * sys.max_radius_m() << " bin\nneigh_modify delay 0\n";
  d << "fix m1 all property/global youngsModulus peratomtype";
  for (std::size_t a = 0; a < mt.size(); ++a) d << " " << mt.material(static_cast<MaterialIndex>(a)).youngs_modulus();
  d << "\nfix m2 all property/global poissonsRatio peratomtype";
  for (std::size_t a = 0; a < mt.size(); ++a) d << " " << mt.material(static_cast<MaterialIndex>(a)).poisson;
  d << "\n";
  write_pair_matrix(d, mt, "m3", "coefficientRestitution", [](const PairProperties& q) { return q.restitution; });
  write_pair_matrix(d, mt, "m4", "coefficientFriction", [](const PairProperties& q) { return q.friction; });
  write_pair_matrix(d, mt, "m5", "coefficientRollingFriction",
                    [](const PairProperties& q) { return q.rolling_friction; });
  d << "pair_style gran " << law << "\npair_coeff * *\n";
  // The clock starts at step 0 (LIGGGHTS takes a wall/gran/local compute only there); the
  // series' time adds the start time.
  d << "timestep " << dt << "\n";
  if (g > 0.0) {
    const Vec3 e = cfg.gravity_m_s2 * (1.0 / g);
    d << "fix gravity all gravity " << g << " vector " << e.x << " " << e.y << " " << e.z << "\n";
  }
  d << walls.str() << "fix integrate all nve/sphere\n";
  // The series: flow along the screw axis over the section, force and torque on the screw.
  d << "variable mv atom mass*v" << "xyz"[flow_axis] << "\ncompute momentum all reduce sum v_mv\n"
    << "variable t equal time+" << std::setprecision(17) << sys.time_s() << "\nvariable Q equal c_momentum/" << o.flow_length_m << "\n"
    << "variable T equal " << u.x << "*f_" << sw << "[4]+" << u.y << "*f_" << sw << "[5]+" << u.z << "*f_" << sw
    << "[6]\n";
  for (int c = 1; c <= 6; ++c) d << "variable c" << c << " equal f_" << sw << "[" << c << "]\n";
  d << "fix series all print " << o.sample_every_steps
    << " \"${t},${Q},${T},${c4},${c5},${c6},${c1},${c2},${c3}\" file series.csv screen no title "
       "\"t_s,Q_kg_s,torque_N_m,Tx_N_m,Ty_N_m,Tz_N_m,Fx_N,Fy_N,Fz_N\"\n";
  if (o.contacts_every_steps > 0) {
    // The meshes' contacts for the census of both codes (contact_census.hpp): contact point,
    // particle, mesh index, triangle, atom id, force on the particle.
    d << "compute contacts all wall/gran/local pos id force\n"
      << "dump contacts all local " << o.contacts_every_steps << " contacts.dump";
    for (int c = 1; c <= 12; ++c) d << " c_contacts[" << c << "]";
    d << "\n";
  }
  d << "thermo " << std::max<std::uint64_t>(1, out.steps / 100) << "\nthermo_style custom step atoms ke c_momentum\n"
    // A sphere thrown out of an open trough leaves the box and is dropped, as auger-dem's
    // runner takes it out below the trough.
    << "thermo_modify lost ignore norm no\n"
    << "run " << out.steps << "\n";
  if (!d) throw IoFailure(out.deck + ": write failed");
  out.files.insert(out.files.begin(), {out.deck, data});
  return out;
}

}  // namespace auger::dem
