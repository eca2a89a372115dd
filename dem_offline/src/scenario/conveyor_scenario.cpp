// The screw-conveyor kinds built and run (conveyor_scenario.hpp): the periodic section in a tube
// or U-trough, poured in layers and run to steady state (restartable from a checkpoint), and the
// hopper-fed closed loop of the paper's Fig. 11, to steady state or through a speed schedule.
#include "auger/dem/scenario/conveyor_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/walls/mesh_properties.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/scenario/section_run.hpp"
#include "auger/dem/measure/velocity_field.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "scenario/conveyor_plots.hpp"
#include "scenario/section_checkpoint.hpp"
#include "auger/dem/scenario/scenario_general.hpp"

namespace auger::dem {

namespace {

struct Built {
  MaterialTable table;
  MaterialIndex particle = 0, wall = 0;  ///< wall: the screw's
  MaterialIndex trough = 0;              ///< the static walls' (the screw's unless set apart)
};

Built materials_of(const ConveyorMaterial& m) {
  Built b;
  b.particle = b.table.add(m.particle);
  b.wall = b.table.add(m.wall);
  b.table.set_pair(b.particle, b.particle, m.particle_particle);
  b.table.set_pair(b.particle, b.wall, m.particle_wall);
  b.table.set_pair(b.wall, b.wall, m.particle_wall);
  b.trough = b.wall;
  if (m.particle_trough) {
    Material trough = m.wall;
    trough.name = m.wall.name + " trough";
    b.trough = b.table.add(trough);
    b.table.set_pair(b.particle, b.trough, *m.particle_trough);
    b.table.set_pair(b.trough, b.trough, *m.particle_trough);
    b.table.set_pair(b.wall, b.trough, m.particle_wall);
  }
  return b;
}

SystemConfig config_of(const ConveyorGeometry& g, const ConveyorMaterial& m, int threads, double dt_s,
                       double rayleigh_fraction, double max_overlap_fraction, SystemConfig::MeshContacts mesh_contacts) {
  SystemConfig c;
  c.mesh_contacts = mesh_contacts;
  const double a = g.inclination_deg * kPi / 180.0;
  c.gravity_m_s2 = {-kGravity_m_s2 * std::sin(a), 0.0, -kGravity_m_s2 * std::cos(a)};
  c.dt_s = dt_s;
  c.rayleigh_fraction = rayleigh_fraction;
  c.threads = threads;
  c.max_radius_m = m.sizes.largest_m();
  c.max_overlap_fraction = max_overlap_fraction;
  return c;
}

void check_geometry(const ConveyorGeometry& g) {
  if (!(g.D_m > g.d_m && g.d_m > 0)) throw BadInput<std::invalid_argument>("conveyor: needs D > d > 0");
  if (!(g.s_m > g.thickness_m && g.thickness_m > 0))
    throw BadInput<std::invalid_argument>("conveyor: needs s > thickness > 0");
  if (!(g.clearance_m >= 0)) throw BadInput<std::invalid_argument>("conveyor: clearance must be >= 0");
}

ScrewParams screw_params(const ConveyorGeometry& g, double turns) {
  ScrewParams p = constant_pitch_screw(g.D_m, g.d_m, g.s_m, g.thickness_m, turns, g.hand);
  p.segments_per_turn = g.segments_per_turn;
  p.radial_divisions = g.radial_divisions;
  return p;
}

// Area of the trough's cross-section as meshed: the tube is analytic; the U-trough's bottom is
// the inscribed half polygon, plus the side walls' rectangle.
double trough_area_m2(const ConveyorGeometry& g) {
  const double R = g.trough_radius_m();
  if (g.trough == ConveyorGeometry::Trough::kTube) return kPi * R * R;
  const double n = static_cast<double>(g.segments_per_turn);
  return 0.25 * n * R * R * std::sin(2.0 * kPi / n) + 2.0 * R * g.side_height();
}

// Keeps poured spheres out of the shaft and outside the trough's bottom, where no wall would
// see them (a centre outside a mesh further than r from it).
std::function<bool(const Vec3&, double)> pour_reject(const ConveyorGeometry& g, double x_lo, double x_hi) {
  const double rs = 0.5 * g.d_m, R = g.trough_radius_m();
  const bool tube = g.trough == ConveyorGeometry::Trough::kTube;
  return [=](const Vec3& x, double r) {
    const double rad = std::hypot(x.y, x.z);
    if (x.x >= x_lo && x.x <= x_hi && rad < rs + r) return true;
    if ((tube || x.z < 0) && rad > R - r) return true;
    return std::abs(x.y) > R - r;
  };
}

// Where the rim descends toward a vertical side wall the gap narrows to the clearance: a sphere
// that cannot pass it is wedged there and crushed (soft spheres overlap until the run stops).
void warn_wedge(const ConveyorGeometry& g, const SizeDistribution& sizes, std::ostream& progress) {
  if (g.trough == ConveyorGeometry::Trough::kUTrough && g.clearance_m < 2.0 * sizes.largest_m())
    progress << "warning: U-trough clearance " << g.clearance_m << " m is below the sphere diameter "
             << 2.0 * sizes.largest_m() << " m: spheres can wedge between the flight rim and the side walls\n";
}

double present_mass(const System& sys) {
  double m = 0;
  for (double v : sys.particles().mass) m += v;
  return m;
}

}  // namespace

double section_free_volume_m3(const ConveyorGeometry& g, int pitches) {
  check_geometry(g);
  if (pitches < 1) throw BadInput<std::invalid_argument>("periodic section: pitches must be >= 1");
  ScrewParams p = screw_params(g, pitches);
  p.periodic = true;
  const double L = pitches * g.s_m;
  return trough_area_m2(g) * L - enclosed_volume(make_screw(p), 0);
}

ConveyorSystem make_periodic_section(const PeriodicSectionSpec& spec) {
  const ConveyorGeometry& g = spec.geometry;
  check_geometry(g);
  if (spec.pitches < 1) throw BadInput<std::invalid_argument>("periodic section: pitches must be >= 1");
  if (!(spec.fill > 0 && spec.fill <= 1.2))
    throw BadInput<std::invalid_argument>("periodic section: fill must be in (0, 1.2]");
  Built b = materials_of(spec.material);
  SystemConfig cfg = config_of(g, spec.material, spec.threads, spec.dt_s, spec.rayleigh_fraction,
                               spec.max_overlap_fraction, spec.mesh_contacts);
  ConveyorSystem cs;
  cs.section_length_m = spec.pitches * g.s_m;
  cfg.periodic = {0, 0.0, cs.section_length_m};
  cs.system = std::make_unique<System>(b.table, cfg);
  System& sys = *cs.system;
  ScrewParams sp = screw_params(g, spec.pitches);
  sp.periodic = true;
  RotatingMesh screw;
  screw.mesh = make_screw(sp);
  screw.material = b.wall;
  screw.name = "screw";
  const double screw_volume = enclosed_volume(screw.mesh, 0);
  cs.screw_wall = sys.add_mesh(std::move(screw));
  const double R = g.trough_radius_m();
  if (g.trough == ConveyorGeometry::Trough::kTube) {
    sys.add_cylinder({{0, 0, 0}, {1, 0, 0}, R, true, b.trough, "tube"});
  } else {
    TroughParams tp;
    tp.radius_m = R;
    tp.side_height_m = g.side_height();
    tp.length_m = cs.section_length_m;
    tp.end_plates = false;
    tp.segments_per_turn = g.segments_per_turn;
    RotatingMesh trough;
    trough.mesh = make_trough(tp);
    trough.material = b.trough;
    trough.name = "trough";
    sys.add_mesh(std::move(trough));
  }
  cs.free_volume_m3 = trough_area_m2(g) * cs.section_length_m - screw_volume;
  cs.target_mass_kg = spec.fill * cs.free_volume_m3 * spec.material.bulk_density_kg_m3;
  cs.omega_rad_s = -rpm_to_rad_s(spec.speed_rpm);  // about -x: a right hand conveys toward +x (REF-160)
  return cs;
}

PourReport pour_in_layers(System& sys, const Region& region, double mass_kg, const SizeDistribution& sizes,
                          MaterialIndex material, const PourOptions& o,
                          const std::function<bool(const Vec3&, double)>& reject, std::ostream& progress) {
  PourReport rep;
  const double t0 = sys.time_s();
  const double m_min = sys.materials().material(material).density_kg_m3 * 4.0 / 3.0 * kPi *
                       std::pow(sizes.smallest_m(), 3);
  while (rep.layers < o.max_layers && mass_kg - rep.mass_kg >= m_min) {
    InsertSpec s;
    s.region = region;
    s.sizes = sizes;
    s.material = material;
    s.velocity_m_s = {0, 0, -o.drop_speed_m_s};
    s.mass_kg = mass_kg - rep.mass_kg;
    s.seed = o.seed + static_cast<std::uint64_t>(rep.layers) * 7919u;
    s.reject = reject;
    const InsertReport r = sys.insert(s);
    rep.mass_kg += r.mass_kg;
    rep.particles += r.inserted;
    ++rep.layers;
    if (r.inserted == 0) break;  // no free place left
    if (!sys.steps()) sys.initialize();
    (void)run_steps(o.max_settle_s, sys.dt_s(), "[pour] max_settle_s");
    const auto chunk = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(0.01 / sys.dt_s())));
    const double ts = sys.time_s();
    for (;;) {
      sys.step(chunk);
      const double t = sys.time_s() - ts;
      if (t >= o.max_settle_s || (t >= o.min_settle_s && sys.rms_speed_m_s() < o.settle_speed_m_s)) break;
    }
    progress << "  pour layer " << rep.layers << ": +" << r.inserted << " spheres, " << std::setprecision(4)
             << rep.mass_kg << " of " << mass_kg << " kg, settled at t = " << sys.time_s() << " s (rms speed "
             << sys.rms_speed_m_s() << " m/s)\n"
             << std::flush;
    if (r.complete || r.mass_kg < o.min_layer_fraction * mass_kg) break;
  }
  rep.complete = mass_kg - rep.mass_kg < m_min;
  rep.simulated_s = sys.time_s() - t0;
  return rep;
}

ConveyorSystem prepare_periodic_section(const PeriodicSectionSpec& spec, PourReport& pour, std::ostream& progress) {
  ConveyorSystem cs = make_periodic_section(spec);
  const ConveyorGeometry& g = spec.geometry;
  const double L = cs.section_length_m, R = g.trough_radius_m();
  const double top = g.trough == ConveyorGeometry::Trough::kTube ? R : g.side_height();
  warn_wedge(g, spec.material.sizes, progress);
  progress << "periodic section: free volume " << cs.free_volume_m3 << " m3, pouring " << cs.target_mass_kg << " kg\n";
  pour = pour_in_layers(*cs.system, Region::box({0, -R, -R}, {L, R, top}), cs.target_mass_kg, spec.material.sizes, 0,
                        spec.pour, pour_reject(g, -1.0, L + 1.0), progress);
  if (!pour.complete)
    progress << "periodic section: only " << pour.mass_kg << " of " << cs.target_mass_kg << " kg went in\n";
  cs.system->set_mesh_omega(cs.screw_wall, cs.omega_rad_s);
  return cs;
}

ConveyorResult run_periodic_section(const PeriodicSectionSpec& spec, std::ostream& progress) {
  ConveyorResult res;
  const bool restart = !spec.restart.empty();
  if (restart && !spec.outputs.contacts.empty())
    throw BadInput<std::invalid_argument>("periodic section: a restarted run cannot go on with a contacts file; run without it");
  // A restart builds the same section without pouring: the checkpoint brings the particles.
  ConveyorSystem cs = restart ? make_periodic_section(spec) : prepare_periodic_section(spec, res.pour, progress);
  System& sys = *cs.system;
  const ConveyorGeometry& g = spec.geometry;
  const double L = cs.section_length_m, R = g.trough_radius_m();
  const double top = g.trough == ConveyorGeometry::Trough::kTube ? R : g.side_height();
  res.free_volume_m3 = cs.free_volume_m3;
  res.target_mass_kg = cs.target_mass_kg;
  res.section_length_m = L;
  // A U-trough is open on top: a sphere the screw throws over a side wall falls past the bottom
  // and is taken out (a stray would otherwise fall for ever and coarsen the contact grid).
  std::optional<std::size_t> spill;
  if (g.trough == ConveyorGeometry::Trough::kUTrough)
    spill = sys.add_outlet({Region::box({-10, -10, -20}, {10, 10, -R - 0.05}), 1, false, "spill"});

  const ConveyorOutputs& out = spec.outputs;
  FillProfile fill({0, 0, 0}, {1, 0, 0}, L, std::max<std::size_t>(out.fill_bins, 1), L);
  const double vx_lo = out.velocity_x_hi_m > out.velocity_x_lo_m ? out.velocity_x_lo_m : 0.5 * (L - g.s_m);
  const double vx_hi = out.velocity_x_hi_m > out.velocity_x_lo_m ? out.velocity_x_hi_m : vx_lo + g.s_m;
  VelocityField vel(vx_lo, vx_hi, -R, R, -R, top, out.velocity_ny, out.velocity_nz, L);
  SectionCheckpoint ck;
  if (restart) {
    ck = load_section_checkpoint(sys.restore_checkpoint(spec.restart), spec.restart, fill, vel);
    res.pour = ck.pour;
    if (sys.mesh(cs.screw_wall).omega_rad_s != cs.omega_rad_s)
      progress << "restart: the screw speed of the checkpoint is kept, not " << spec.speed_rpm << " rpm\n";
    progress << "periodic section: continuing from " << spec.restart << " at t = " << sys.time_s() << " s\n";
  } else {
    ck.pour = res.pour;
    ck.start_s = sys.time_s();
    ck.log.next_checkpoint_s = ck.start_s + out.checkpoint_every_s;
  }
  std::ofstream csv;
  const std::string csv_path = out.prefix.empty() ? std::string() : out.prefix + ".csv";
  if (!csv_path.empty()) {
    if (open_series(csv, csv_path, restart ? ck.csv_bytes : 0))
      csv << "# periodic section D " << g.D_m << " d " << g.d_m << " s " << g.s_m << " m, " << spec.pitches
          << " pitches, speed " << spec.speed_rpm << " rpm, fill asked " << spec.fill << "; block means\n"
          << "t_s,phase,Q_kg_s,Q_tph,torque_N_m,power_W,Fx_N,Fy_N,Fz_N\n";
    csv << std::setprecision(8);
  }
  SectionRunOptions ro;
  ro.section_length_m = L;
  ro.screw_wall = cs.screw_wall;
  ro.sample_every_steps = spec.sample_every_steps;
  ro.steady = spec.steady;
  ro.steady.min_warmup_s += ck.start_s;  // the pour's time is not warm-up
  ro.steady.max_s += ck.start_s;
  ro.log = &ck.log;
  ro.stop_at_s = out.stop_at_s;
  auto write_checkpoint = [&](System& s) {
    if (csv.is_open()) ck.csv_bytes = series_bytes(csv, csv_path);
    s.write_checkpoint(out.checkpoint, save_section_checkpoint(ck, fill, vel));
    return out.checkpoint;
  };
  if (!out.checkpoint.empty()) {
    ro.checkpoint_every_s = out.checkpoint_every_s;
    ro.checkpoint = write_checkpoint;
  }
  ro.label = "  [section] ";
  std::optional<WallContactDump> contacts;
  if (!out.contacts.empty()) {
    contacts.emplace(out.contacts, cs.screw_wall, out.contacts_every_steps, sys);
    ro.contacts = &*contacts;
  }
  ro.on_block = [&](System& s, double t, const std::vector<double>& m, bool settled) {
    if (csv.is_open())
      csv << t << "," << (settled ? "measure" : "warmup") << "," << m[kFlow] << "," << kg_s_to_tph(m[kFlow]) << ","
          << m[kTorque] << "," << m[kPower] << "," << m[kSectionChannels] << "," << m[kSectionChannels + 1] << ","
          << m[kSectionChannels + 2] << "\n";
    if (settled) {
      fill.sample(s.particles());
      vel.sample(s.particles());
    }
  };
  const SectionRunResult r = run_section_to_steady_state(sys, ro, progress);
  if (!out.checkpoint.empty()) (void)write_checkpoint(sys);
  res.steady = r.steady;
  res.steps = sys.steps();
  res.wall_s = r.wall_s;
  res.particles = sys.particles().size();
  res.fill_measured = present_mass(sys) / (spec.material.bulk_density_kg_m3 * cs.free_volume_m3);
  if (spill && sys.outlet_tally(*spill).count > 0)
    progress << "periodic section: " << sys.outlet_tally(*spill).count << " spheres ("
             << sys.outlet_tally(*spill).mass_kg << " kg) were thrown out of the trough\n";
  if (!out.prefix.empty()) {
    csv.close();
    res.files = write_conveyor_outputs(out.prefix, out.png, fill, cs.free_volume_m3 / L,
                                       "periodic section fill over the period", vel, 4, 5, progress);
  }
  return res;
}

ConveyorResult run_hopper_conveyor(const HopperConveyorSpec& spec, std::ostream& progress) {
  // The trough fits the screw's largest diameter (a tapered flight); g is the trough's view.
  ConveyorGeometry g = spec.geometry;
  g.D_m = std::max(g.D_m, spec.outer_diameter_end_m);
  check_geometry(g);
  const double s0 = spec.geometry.s_m, s1 = spec.pitch_end_m > 0 ? spec.pitch_end_m : s0;
  const double s_mean = 0.5 * (s0 + s1);  // the pitch runs linearly in the flight angle
  if (!(spec.turns >= 1)) throw BadInput<std::invalid_argument>("hopper conveyor: turns must be >= 1");
  if (!(spec.scale > 0 && spec.total_mass_kg > 0))
    throw BadInput<std::invalid_argument>("hopper conveyor: mass and scale > 0");
  for (const SpeedStep& st : spec.schedule)
    if (!(st.duration_s > 0))
      throw BadInput<std::invalid_argument>("hopper conveyor: every schedule step needs a duration > 0");
  if (!spec.schedule.empty() && spec.outputs.prefix.empty())
    throw BadInput<std::invalid_argument>("hopper conveyor: a speed schedule needs an output prefix (its record is the result)");
  Built b = materials_of(spec.material);
  System sys(b.table, config_of(g, spec.material, spec.threads, spec.dt_s, spec.rayleigh_fraction,
                                spec.max_overlap_fraction, spec.mesh_contacts));
  const double R = g.trough_radius_m(), t = g.thickness_m;
  double h = g.side_height();
  const double rmax = spec.material.sizes.largest_m();
  // The flight starts two diameters off the inlet-end plate: a sphere in a narrower gap is crushed
  // between the plate and the turning flight end.
  const double x_flight = 1.5 * t + 4.0 * rmax, x_end = x_flight + spec.turns * s_mean;
  const double L_trough = x_end + (spec.discharge_m < 0 ? 0.5 * s1 : spec.discharge_m);
  const double hop_x = spec.hopper_pitches * s0, hop_y = 2.0 * R;
  const double top_x = spec.hopper_top_x_m > 0 ? spec.hopper_top_x_m : 2.0 * hop_x;
  const double top_y = spec.hopper_top_y_m > 0 ? spec.hopper_top_y_m : 2.0 * hop_y;
  const double hop_h = spec.hopper_height_m > 0 ? spec.hopper_height_m : 2.0 * R;
  sys.add_plane({{0, 0, 0}, {1, 0, 0}, b.trough, "inlet_end"});
  ScrewParams sp = screw_params(spec.geometry, spec.turns);
  sp.x_start_m = x_flight;
  sp.outer_diameter_end_m = spec.outer_diameter_end_m;
  sp.segments[0].pitch_end_m = spec.pitch_end_m;
  RotatingMesh screw;
  screw.mesh = make_screw(sp);
  screw.material = b.wall;
  screw.name = "screw";
  const double screw_volume = enclosed_volume(screw.mesh);
  const std::size_t screw_wall = sys.add_mesh(std::move(screw));
  auto static_mesh = [&](TriangleMesh m, const char* name) {
    RotatingMesh rm;
    rm.mesh = std::move(m);
    rm.material = b.trough;
    rm.name = name;
    sys.add_mesh(std::move(rm));
  };
  TroughParams tp;
  tp.radius_m = R;
  tp.side_height_m = h;
  tp.end_plates = false;
  tp.segments_per_turn = g.segments_per_turn;
  if (g.trough == ConveyorGeometry::Trough::kTube) {
    // A tube cannot take material from above: a U-trough under the hopper, the tube after it.
    h = R;
    tp.side_height_m = R;
    tp.length_m = hop_x;
    static_mesh(make_trough(tp), "trough");
    TubeParams up;
    up.radius_m = R;
    up.x_start_m = hop_x;
    up.length_m = L_trough - hop_x;
    up.segments_per_turn = g.segments_per_turn;
    static_mesh(make_tube(up), "tube");
  } else {
    tp.length_m = L_trough;
    static_mesh(make_trough(tp), "trough");
  }
  HopperParams hp;
  hp.bottom_x_m = hop_x;
  hp.bottom_y_m = hop_y;
  hp.top_x_m = top_x;
  hp.top_y_m = top_y;
  hp.height_m = hop_h;
  hp.position = {0.5 * hop_x, 0.0, h};
  static_mesh(make_hopper(hp), "hopper");
  // Outlets: the open discharge end, and anything that fell outside the trough.
  Outlet discharge{Region::box({L_trough, -10, -10}, {L_trough + 10, 10, 10}), 1, true, "discharge"};
  Outlet spill{Region::box({-10, -10, -20}, {L_trough, 10, -R - 0.05}), 1, true, "spill"};
  const std::size_t out_discharge = sys.add_outlet(discharge), out_spill = sys.add_outlet(spill);
  Inlet feed;
  feed.name = "hopper_feed";
  const double ztop = h + hop_h;
  feed.spec.region = Region::box({std::max(rmax, 0.5 * hop_x - 0.25 * top_x), -0.25 * top_y, ztop - 0.3 * hop_h},
                                 {0.5 * hop_x + 0.25 * top_x, 0.25 * top_y, ztop - rmax});
  feed.spec.sizes = spec.material.sizes;
  feed.spec.material = b.particle;
  feed.spec.packing_fraction = 0.3;
  feed.spec.seed = spec.pour.seed + 101;
  feed.every_steps = spec.feed_every_steps;
  const std::size_t inlet = sys.add_inlet(feed);
  std::vector<double> plane_x;
  for (std::size_t k = 0; k < spec.planes; ++k) {
    plane_x.push_back(x_flight +
                      (static_cast<double>(k) + 1.0) / (static_cast<double>(spec.planes) + 1.0) * spec.turns * s_mean);
    sys.add_flow_plane({{plane_x.back(), 0, 0}, {1, 0, 0}, "x" + std::to_string(k)});
  }

  ConveyorResult res;
  res.section_length_m = x_end - x_flight;
  ConveyorGeometry gt = g;
  gt.side_height_m = h;
  const double free_area = trough_area_m2(gt);
  res.free_volume_m3 = free_area * res.section_length_m - screw_volume;
  res.target_mass_kg = spec.total_mass_kg * spec.scale;
  warn_wedge(g, spec.material.sizes, progress);
  progress << "hopper conveyor: trough " << L_trough << " m, hopper " << hop_x << " x " << hop_y << " -> " << top_x
           << " x " << top_y << " m, " << hop_h << " m high; pouring " << res.target_mass_kg << " kg\n";
  auto reject = pour_reject(g, x_flight - t, x_end + t);
  PourOptions trough_pour = spec.pour;  // what the trough no longer takes goes into the hopper
  trough_pour.min_layer_fraction = std::max(trough_pour.min_layer_fraction, 0.02);
  PourReport p1 = pour_in_layers(sys, Region::box({0, -R, -R}, {x_end, R, h}), res.target_mass_kg, spec.material.sizes,
                                 b.particle, trough_pour, reject, progress);
  res.pour = p1;
  if (!p1.complete) {
    const double bx = std::min(hop_x, top_x);
    const PourReport p2 = pour_in_layers(sys, Region::box({0, -0.5 * hop_y + rmax, h}, {bx, 0.5 * hop_y - rmax, ztop}),
                                         res.target_mass_kg - p1.mass_kg, spec.material.sizes, b.particle, spec.pour,
                                         nullptr, progress);
    res.pour.mass_kg += p2.mass_kg;
    res.pour.particles += p2.particles;
    res.pour.layers += p2.layers;
    res.pour.complete = p2.complete;
    res.pour.simulated_s += p2.simulated_s;
  }
  // What fell out while pouring goes back too: the loop holds everything poured.
  res.loop_mass_kg = res.pour.mass_kg;
  double fed = 0.0;
  auto take_and_feed = [&] {
    double m = 0.0;
    for (std::size_t o : {out_discharge, out_spill})
      for (const RemovedParticle& r : sys.take_removed(o)) m += r.mass_kg;
    if (m > 0) {
      sys.feed_inlet(inlet, m);
      fed += m;
    }
  };
  take_and_feed();
  const double inlet_before = sys.inlet_tally(inlet).mass_kg;
  const double outlet_before = sys.outlet_tally(out_discharge).mass_kg;
  // Removed and not yet inserted again (the feed inlet inserted nothing while pouring).
  auto in_transit = [&] { return fed - (sys.inlet_tally(inlet).mass_kg - inlet_before); };
  sys.set_mesh_omega(screw_wall, -rpm_to_rad_s(spec.speed_rpm));

  // Hopper volume as blocked by the inlet-end plane at x = 0 (its back half is vertical there).
  double hopper_volume = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double f = (k + 0.5) / 100.0;
    const double wx = hop_x + f * (top_x - hop_x), wy = hop_y + f * (top_y - hop_y);
    hopper_volume += (0.5 * hop_x + 0.5 * wx) * wy * hop_h / 100.0;
  }
  auto hopper_level = [&] {
    double m = 0.0;
    const Particles& ps = sys.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.x[i].z > h) m += ps.mass[i];
    return m / (hopper_volume * spec.material.bulk_density_kg_m3);
  };

  const ConveyorOutputs& out = spec.outputs;
  FillProfile fill({0, 0, 0}, {1, 0, 0}, L_trough, std::max<std::size_t>(out.fill_bins, 1));
  const double vx_lo =
      out.velocity_x_hi_m > out.velocity_x_lo_m ? out.velocity_x_lo_m : 0.5 * (x_flight + x_end - s_mean);
  const double vx_hi = out.velocity_x_hi_m > out.velocity_x_lo_m ? out.velocity_x_hi_m : vx_lo + s_mean;
  VelocityField vel(vx_lo, vx_hi, -R, R, -R, h, out.velocity_ny, out.velocity_nz);
  std::ofstream csv;
  if (!out.prefix.empty()) {
    csv.open(out.prefix + ".csv");
    if (!csv) throw IoFailure(out.prefix + ".csv: cannot open for writing");
    csv << "# hopper conveyor D " << spec.geometry.D_m << " d " << g.d_m << " s " << s0 << " m, " << spec.turns
        << " turns, speed " << spec.speed_rpm << " rpm, loop mass " << res.loop_mass_kg << " kg; block means\n"
        << "t_s,phase,Q_tph,torque_N_m,power_W,present_kg,in_transit_kg,hopper_level";
    for (std::size_t k = 0; k < plane_x.size(); ++k) csv << ",Q_plane_x" << plane_x[k] << "_tph";
    csv << "\n" << std::setprecision(8);
  }
  SteadyStateOptions so = spec.steady;
  so.min_warmup_s += sys.time_s();
  so.max_s += sys.time_s();
  SteadyStateDetector det(so, kSectionChannels);
  const double dt = sys.dt_s();
  const auto per_block = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(so.block_s / dt)));
  std::vector<std::vector<double>> plane_series(plane_x.size());
  // A schedule replaces the steady-state run: its record is the plant's measured data.
  const bool scheduled = !spec.schedule.empty();
  const double t_start = sys.time_s();
  double schedule_end = t_start;
  for (const SpeedStep& st : spec.schedule) schedule_end += st.duration_s;
  // Blocks are taken whole: each block runs at the speed of the step its middle falls in.
  const double block_len = static_cast<double>(per_block) * dt;
  auto scheduled_rpm = [&](double at_s) {
    double end = t_start;
    for (const SpeedStep& st : spec.schedule)
      if (at_s < (end += st.duration_s)) return st.rpm;
    return spec.schedule.back().rpm;
  };
  std::ofstream record;
  if (scheduled) {
    record.open(out.prefix + "_measured.csv");
    if (!record) throw IoFailure(out.prefix + "_measured.csv: cannot open for writing");
    record << "# plant record of a DEM hopper conveyor (auger-dem): D " << spec.geometry.D_m * 1e3 << " d "
           << g.d_m * 1e3 << " s " << s0 * 1e3 << " mm, " << spec.turns << " turns; block means of "
           << so.block_s << " s; Q at the discharge, P the screw's power on the material\n"
           << "t_s,n_rpm,P_kW,Q_tph,hopper_level\n"
           << std::setprecision(8);
  }
  auto finished = [&] { return scheduled ? sys.time_s() + 0.5 * block_len >= schedule_end : det.done(); };
  const auto t0 = std::chrono::steady_clock::now();
  double next_progress = 0.0;
  while (!finished()) {
    const double rpm = scheduled ? scheduled_rpm(sys.time_s() + 0.5 * block_len) : spec.speed_rpm;
    if (scheduled) sys.set_mesh_omega(screw_wall, -rpm_to_rad_s(rpm));
    sys.begin_interval();
    double tq = 0, pw = 0;
    for (std::uint64_t k = 0; k < per_block; ++k) {
      sys.step();
      tq += sys.wall_load(screw_wall).axial_torque_N_m;
      pw += sys.wall_load(screw_wall).power_W;
      if ((k + 1) % spec.feed_every_steps == 0) take_and_feed();
    }
    take_and_feed();
    const double q = sys.outlet_tally(out_discharge).interval_mass_kg / block_len;
    const std::vector<double> means{q, tq / static_cast<double>(per_block), pw / static_cast<double>(per_block)};
    if (!scheduled) det.add_block(sys.time_s(), means);
    const bool measuring = scheduled || det.settled();
    const double present = present_mass(sys), transit = in_transit();
    res.max_loop_error_kg = std::max(res.max_loop_error_kg, std::abs(present + transit - res.loop_mass_kg));
    const double level = hopper_level();
    if (record.is_open())
      record << sys.time_s() - t_start << "," << rpm << "," << means[2] * 1e-3 << "," << kg_s_to_tph(q) << ","
             << level << "\n";
    if (measuring) {
      fill.sample(sys.particles());
      vel.sample(sys.particles());
    }
    if (csv.is_open()) {
      csv << sys.time_s() << "," << (measuring ? "measure" : "warmup") << "," << kg_s_to_tph(q) << "," << means[1]
          << "," << means[2] << "," << present << "," << transit << "," << level;
    }
    for (std::size_t k = 0; k < plane_x.size(); ++k) {
      const double qp = sys.flow_plane_tally(k).interval_mass_kg / block_len;
      if (measuring) plane_series[k].push_back(qp);
      if (csv.is_open()) csv << "," << kg_s_to_tph(qp);
    }
    if (csv.is_open()) csv << "\n";
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= next_progress || finished()) {
      next_progress = el + 10.0;
      progress << "  [hopper conveyor] t = " << std::fixed << std::setprecision(2) << sys.time_s() << " s ("
               << (scheduled ? "n " + std::to_string(std::lround(rpm)) + " rpm" : measuring ? "measure" : "warm-up")
               << ") elapsed " << std::setprecision(0) << el
               << " s  Q outlet " << format_fixed(kg_s_to_tph(q), 3) << " t/h  torque " << std::setprecision(3) << means[1]
               << " N m  hopper level " << level << "  loop error " << std::scientific << std::setprecision(2)
               << res.max_loop_error_kg << " kg\n"
               << std::defaultfloat << std::flush;
    }
  }
  if (!scheduled) res.steady = det.result();
  res.steps = sys.steps();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.particles = sys.particles().size();
  res.present_kg = present_mass(sys);
  res.in_transit_kg = in_transit();
  res.outlet_mass_kg = sys.outlet_tally(out_discharge).mass_kg - outlet_before;
  res.returned_mass_kg = sys.inlet_tally(inlet).mass_kg - inlet_before;
  res.hopper_level = hopper_level();
  double in_trough = 0.0;
  for (std::size_t i = 0; i < sys.particles().size(); ++i) {
    const Vec3& x = sys.particles().x[i];
    if (x.x >= x_flight && x.x < x_end && x.z <= h) in_trough += sys.particles().mass[i];
  }
  res.fill_measured = in_trough / (spec.material.bulk_density_kg_m3 * res.free_volume_m3);
  res.plane_x_m = plane_x;
  for (const auto& sv : plane_series)
    if (!sv.empty()) res.plane_flow_kg_s.push_back(batch_means(sv, so.batches));
  if (!out.prefix.empty()) {
    csv.close();
    const double area = free_area - (screw_volume / res.section_length_m);
    res.files = write_conveyor_outputs(out.prefix, out.png, fill, area,
                                       "fill along the trough (free area of the screw part)", vel, 3, 4, progress);
    if (scheduled) res.files.push_back(out.prefix + "_measured.csv");
  }
  return res;
}

}  // namespace auger::dem
