// General scenarios ([case] kind = "general"): the file read into walls, meshes, insertions,
// inlets, outlets and measurements, the system built from it, and the run with its CSV.
#include "auger/dem/scenario/scenario_general.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "auger/dem/errors.hpp"
#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/io/vtk.hpp"
#include "scenario/scenario_mesh.hpp"
#include "scenario/scenario_parts.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

namespace {

using tomlkeys::Keys;

std::string nth(const char* what, std::size_t i) { return "[[" + std::string(what) + "]] #" + std::to_string(i + 1); }

MaterialIndex material_of(const Keys& k, const MaterialTable& mt, const char* key = "material") {
  const std::string name = k.string(key);
  try {
    return mt.find(name);
  } catch (const std::out_of_range&) {
    k.fail(key, "'" + name + "' is not a [[material]]");
  }
}

void read_insert(const Keys& k, const MaterialTable& mt, InsertSpec& s) {
  const toml::table* r = k.table("region");
  if (!r) k.fail("region", "is needed (e.g. region = { shape = \"box\", lo_m = [...], hi_m = [...] })");
  s.region = region_from_toml(Keys(*r, k.file(), k.section() + " region"));
  s.sizes = sizes_from_toml(k);
  s.material = material_of(k, mt);
  s.velocity_m_s = k.vec3("velocity_m_s", Vec3{});
  s.seed = static_cast<std::uint64_t>(k.integer("seed", 1));
  s.max_attempts = static_cast<int>(k.integer("max_attempts", 2000, 1));
  s.gap_m = k.number("gap_m", 0.0);
  s.packing_fraction = k.number("packing_fraction", 0.0);
}

// "_" for characters that would break a CSV header.
std::string column_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return out;
}

}  // namespace

GeneralScenario load_general_scenario(const std::string& path) {
  const toml::table root = tomlkeys::parse_file(path);
  const Keys top(root, path, "top level");
  top.allow({"case", "system", "material", "pair", "plane", "cylinder", "mesh", "insert", "inlet", "outlet",
             "flow_plane", "measure", "run", "output"});
  GeneralScenario sc;
  sc.source = path;
  const std::string dir = folder_of(path);
  if (const toml::table* c = top.table("case")) {
    const Keys k(*c, path, "[case]");
    k.allow({"kind"});
    if (k.string("kind") != "general") k.fail("kind", "must be \"general\" here");
  }
  if (const toml::table* t = top.table("system")) {
    const Keys k(*t, path, "[system]");
    k.allow({"gravity_m_s2", "dt_s", "rayleigh_fraction", "periodic_axis", "periodic_lo_m", "periodic_hi_m", "threads",
             "skin_m", "max_radius_m"});
    SystemConfig& c = sc.config;
    c.gravity_m_s2 = k.vec3("gravity_m_s2", c.gravity_m_s2);
    c.dt_s = k.dt("dt_s");
    c.rayleigh_fraction = k.rayleigh_fraction("rayleigh_fraction", 0.2);
    c.threads = k.threads("threads");
    c.skin_m = k.number("skin_m", 0.0);
    c.max_radius_m = k.number("max_radius_m", 0.0);
    const std::string ax = k.choice("periodic_axis", "none", {"none", "x", "y", "z"});
    if (ax != "none") {
      c.periodic.axis = ax == "x" ? 0 : ax == "y" ? 1 : 2;
      c.periodic.lo_m = k.number("periodic_lo_m");
      c.periodic.hi_m = k.number("periodic_hi_m");
      if (!(c.periodic.hi_m > c.periodic.lo_m)) k.fail("periodic_hi_m", "must be above periodic_lo_m");
    }
  }
  const auto materials = top.tables("material");
  if (materials.empty())
    throw BadInput<std::runtime_error>(path + ": a general scenario needs at least one [[material]]");
  for (std::size_t i = 0; i < materials.size(); ++i) {
    const Keys k(*materials[i], path, nth("material", i));
    const Material m = material_from_toml(k);
    try {
      (void)sc.materials.find(m.name);
      k.fail("name", "'" + m.name + "' is given twice");
    } catch (const std::out_of_range&) {
    }
    sc.materials.add(m);
  }
  const auto pairs = top.tables("pair");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const Keys k(*pairs[i], path, nth("pair", i));
    k.allow({"a", "b", "restitution", "friction", "rolling_friction", "contact_model", "rolling_model",
             "rolling_damping", "cohesion_model", "cohesion_energy_density_J_m3"});
    const MaterialIndex a = material_of(k, sc.materials, "a"), b = material_of(k, sc.materials, "b");
    PairProperties p;
    pair_from_toml(k, p);
    try {
      sc.materials.set_pair(a, b, p);
    } catch (const std::invalid_argument& e) {
      k.fail("a", std::string(": ") + e.what(), e);
    }
  }
  const auto planes = top.tables("plane");
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const Keys k(*planes[i], path, nth("plane", i));
    k.allow({"name", "point_m", "normal", "material"});
    PlaneWall w;
    w.name = k.string("name", "plane" + std::to_string(i + 1));
    w.point = k.vec3("point_m");
    w.normal = k.vec3("normal");
    if (norm(w.normal) == 0.0) k.fail("normal", "must not be zero");
    w.material = material_of(k, sc.materials);
    sc.planes.push_back(w);
  }
  const auto cylinders = top.tables("cylinder");
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    const Keys k(*cylinders[i], path, nth("cylinder", i));
    k.allow({"name", "point_m", "axis", "radius_m", "inside", "material"});
    CylinderWall w;
    w.name = k.string("name", "cylinder" + std::to_string(i + 1));
    w.point = k.vec3("point_m", Vec3{});
    w.axis = k.vec3("axis", Vec3{1, 0, 0});
    if (norm(w.axis) == 0.0) k.fail("axis", "must not be zero");
    w.radius_m = k.positive("radius_m");
    w.inside = k.boolean("inside", true);
    w.material = material_of(k, sc.materials);
    sc.cylinders.push_back(w);
  }
  const auto meshes = top.tables("mesh");
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const Keys k(*meshes[i], path, nth("mesh", i));
    sc.meshes.push_back(mesh_from_toml(k, dir, material_of(k, sc.materials)));
    if (!k.has("name")) sc.meshes.back().name = "mesh" + std::to_string(i + 1);
  }
  std::vector<const char*> insert_keys = {"region", "material", "velocity_m_s", "seed", "max_attempts", "gap_m",
                                          "packing_fraction", "count", "mass_kg"};
  insert_keys.insert(insert_keys.end(), std::begin(kSizeKeys), std::end(kSizeKeys));
  auto allow = [](const Keys& k, const std::vector<const char*>& base, std::initializer_list<const char*> more) {
    std::set<std::string> known(base.begin(), base.end());
    known.insert(more.begin(), more.end());
    for (const auto& [name, node] : k.raw())
      if (!known.count(std::string(name.str())))
        throw BadInput<std::runtime_error>(k.file() + ":" + std::to_string(node.source().begin.line) + ": unknown key '" +
                                           std::string(name.str()) + "' in " + k.section());
  };
  const auto inserts = top.tables("insert");
  for (std::size_t i = 0; i < inserts.size(); ++i) {
    const Keys k(*inserts[i], path, nth("insert", i));
    allow(k, insert_keys, {});
    InsertSpec s;
    read_insert(k, sc.materials, s);
    s.count = static_cast<std::size_t>(k.integer("count", 0));
    s.mass_kg = k.number("mass_kg", 0.0);
    if (s.count == 0 && !(s.mass_kg > 0) && !(s.packing_fraction > 0))
      k.fail("count", "(or mass_kg, or packing_fraction) is needed: the target of the insertion");
    sc.inserts.push_back(std::move(s));
  }
  const auto outlets = top.tables("outlet");
  for (std::size_t i = 0; i < outlets.size(); ++i) {
    const Keys k(*outlets[i], path, nth("outlet", i));
    k.allow({"name", "region", "every_steps"});
    Outlet o;
    o.name = k.string("name", "outlet" + std::to_string(i + 1));
    const toml::table* r = k.table("region");
    if (!r) k.fail("region", "is needed");
    o.region = region_from_toml(Keys(*r, path, k.section() + " region"));
    o.every_steps = static_cast<std::uint64_t>(k.integer("every_steps", 1, 1));
    sc.outlets.push_back(o);
  }
  const auto inlets = top.tables("inlet");
  for (std::size_t i = 0; i < inlets.size(); ++i) {
    const Keys k(*inlets[i], path, nth("inlet", i));
    std::vector<const char*> base(insert_keys.begin(), insert_keys.end() - 2 - std::size(kSizeKeys));
    base.insert(base.end(), std::begin(kSizeKeys), std::end(kSizeKeys));
    allow(k, base, {"name", "rate_kg_s", "every_steps", "feed_from"});
    Inlet in;
    read_insert(k, sc.materials, in.spec);
    in.name = k.string("name", "inlet" + std::to_string(i + 1));
    in.rate_kg_s = k.number("rate_kg_s", 0.0);
    in.every_steps = static_cast<std::uint64_t>(k.integer("every_steps", 100, 1));
    int feed = -1;
    if (k.has("feed_from")) {
      const std::string from = k.string("feed_from");
      for (std::size_t o = 0; o < sc.outlets.size(); ++o)
        if (sc.outlets[o].name == from) feed = static_cast<int>(o);
      if (feed < 0) k.fail("feed_from", "'" + from + "' is not the name of an [[outlet]]");
      sc.outlets[static_cast<std::size_t>(feed)].keep_removed = true;
    }
    sc.inlets.push_back(std::move(in));
    sc.inlet_feed_outlet.push_back(feed);
  }
  const auto flow = top.tables("flow_plane");
  for (std::size_t i = 0; i < flow.size(); ++i) {
    const Keys k(*flow[i], path, nth("flow_plane", i));
    k.allow({"name", "point_m", "normal"});
    FlowPlane f;
    f.name = k.string("name", "plane" + std::to_string(i + 1));
    f.point = k.vec3("point_m");
    f.normal = k.vec3("normal", Vec3{1, 0, 0});
    if (norm(f.normal) == 0.0) k.fail("normal", "must not be zero");
    sc.flow_planes.push_back(f);
  }
  if (const toml::table* t = top.table("measure")) {
    const Keys k(*t, path, "[measure]");
    k.allow({"torque_walls", "force_walls", "fill_bins", "fill_every_steps", "fill_origin_m", "fill_axis", "fill_length_m",
             "fill_period_m", "fill_area_m2"});
    for (const char* key : {"torque_walls", "force_walls"}) {
      const toml::node* n = t->get(key);
      if (!n) continue;
      const toml::array* a = n->as_array();
      if (!a) k.fail(key, "must be an array of wall names");
      for (const toml::node& e : *a) {
        if (!e.is_string()) k.fail(key, "must hold wall names (strings)");
        (std::string(key) == "torque_walls" ? sc.torque_walls : sc.force_walls).push_back(*e.value<std::string>());
      }
    }
    sc.fill_bins = static_cast<std::size_t>(k.integer("fill_bins", 0));
    sc.fill_every_steps = static_cast<std::uint64_t>(k.integer("fill_every_steps", 100, 1));
    if (sc.fill_bins > 0) {
      sc.fill_origin_m = k.vec3("fill_origin_m", Vec3{});
      sc.fill_axis = k.vec3("fill_axis", Vec3{1, 0, 0});
      sc.fill_length_m = k.positive("fill_length_m");
      sc.fill_period_m = k.number("fill_period_m", 0.0);
      sc.fill_area_m2 = k.positive("fill_area_m2");
    }
  }
  if (const toml::table* t = top.table("run")) {
    const Keys k(*t, path, "[run]");
    k.allow({"warmup_s", "measure_s", "sample_every_steps", "batches"});
    sc.warmup_s = k.number("warmup_s", 0.0);
    if (sc.warmup_s < 0) k.fail("warmup_s", "must be >= 0");
    sc.measure_s = k.positive("measure_s", 1.0);
    sc.sample_every_steps = static_cast<std::uint64_t>(k.integer("sample_every_steps", 100, 1));
    sc.batches = static_cast<std::size_t>(k.integer("batches", 8, 1));
  }
  if (const toml::table* t = top.table("output")) {
    const Keys k(*t, path, "[output]");
    k.allow({"csv", "progress_every_s", "vtk_every_s", "vtk_prefix", "checkpoint", "checkpoint_every_s"});
    sc.csv = k.string("csv", "");
    sc.progress_every_s = k.number("progress_every_s", 10.0);
    sc.vtk_every_s = k.number("vtk_every_s", 0.0);
    sc.vtk_prefix = k.string("vtk_prefix", "snapshot");
    sc.checkpoint = k.string("checkpoint", "");
    sc.checkpoint_every_s = k.number("checkpoint_every_s", 0.0);
  }
  // Wall names must be unique for torque_walls, force_walls and the checkpoint check.
  std::vector<std::string> names;
  for (const auto& w : sc.planes) names.push_back(w.name);
  for (const auto& w : sc.cylinders) names.push_back(w.name);
  for (const auto& w : sc.meshes) names.push_back(w.name);
  for (const auto* list : {&sc.torque_walls, &sc.force_walls})
    for (const std::string& tw : *list)
      if (std::find(names.begin(), names.end(), tw) == names.end())
        throw BadInput<std::runtime_error>(Keys(*top.table("measure"), path, "[measure]")
                                               .at(list == &sc.torque_walls ? "torque_walls" : "force_walls") +
                                           " '" + tw + "' is not the name of a wall or mesh");
  return sc;
}

GeneralSystem build_general_system(const GeneralScenario& sc) {
  GeneralSystem g;
  g.system = std::make_unique<System>(sc.materials, sc.config);
  System& sys = *g.system;
  std::vector<std::string> names;
  for (const auto& w : sc.planes) { sys.add_plane(w); names.push_back(w.name); }
  for (const auto& w : sc.cylinders) { sys.add_cylinder(w); names.push_back(w.name); }
  for (const auto& w : sc.meshes) { sys.add_mesh(w); names.push_back(w.name); }
  for (const std::string& tw : sc.torque_walls)
    g.torque_walls.push_back(static_cast<std::size_t>(std::find(names.begin(), names.end(), tw) - names.begin()));
  for (const std::string& fw : sc.force_walls)
    g.force_walls.push_back(static_cast<std::size_t>(std::find(names.begin(), names.end(), fw) - names.begin()));
  for (const auto& o : sc.outlets) sys.add_outlet(o);
  for (const auto& in : sc.inlets) sys.add_inlet(in);
  for (const auto& f : sc.flow_planes) sys.add_flow_plane(f);
  for (std::size_t i = 0; i < sc.inserts.size(); ++i) {
    const InsertSpec& s = sc.inserts[i];
    g.inserted.push_back(sys.insert(s));
    const InsertReport& r = g.inserted.back();
    // A one-shot insertion that cannot reach its target would run a different case than the
    // file describes: refused, saying how far it got.
    if (!r.complete) {
      std::ostringstream os;
      os << sc.source << ": [[insert]] #" << i + 1 << ": placed " << r.inserted << " particles (" << r.mass_kg
         << " kg, packing fraction " << r.packing_fraction << ") and found no free place for the next in "
         << s.max_attempts << " tries; the target (";
      if (s.count > 0) os << "count " << s.count << " ";
      if (s.mass_kg > 0.0) os << "mass " << s.mass_kg << " kg ";
      if (s.packing_fraction > 0.0) os << "packing fraction " << s.packing_fraction << " ";
      os << ") does not fit: random placement fills a region to about 0.3 .. 0.4; lower the target or enlarge the region";
      throw BadInput<std::runtime_error>(os.str());
    }
  }
  return g;
}

GeneralRunSummary run_general_scenario(const GeneralScenario& sc_in, const ScenarioOverrides& o, std::ostream& progress) {
  GeneralScenario sc = sc_in;
  if (o.measure_s > 0) sc.measure_s = o.measure_s;
  if (o.warmup_s >= 0) sc.warmup_s = o.warmup_s;
  if (o.threads >= 0) sc.config.threads = o.threads;
  if (!o.csv.empty()) sc.csv = o.csv;
  if (!o.checkpoint.empty()) sc.checkpoint = o.checkpoint;
  if (o.checkpoint_every_s >= 0) sc.checkpoint_every_s = o.checkpoint_every_s;
  if (o.stop_at_s >= 0)
    throw BadInput<std::invalid_argument>(sc.source + ": --stop-at-s is not available for a general scenario");
  GeneralSystem g = build_general_system(sc);
  System& sys = *g.system;
  if (!o.restart.empty()) (void)sys.restore_checkpoint(o.restart);
  else sys.initialize();
  GeneralRunSummary s;
  s.particles_start = sys.particles().size();
  const double dt = sys.dt_s();
  const std::uint64_t n_warm = run_steps(sc.warmup_s, dt, sc.source + ": [run] warmup_s");
  const std::uint64_t total = run_steps(sc.warmup_s + sc.measure_s, dt, sc.source + ": [run] warmup_s + measure_s");
  const std::size_t nw = g.torque_walls.size(), nf = g.force_walls.size(), np = sc.flow_planes.size();
  std::ofstream csv;
  if (!sc.csv.empty()) {
    csv.open(sc.csv);
    if (!csv) throw IoFailure(sc.csv + ": cannot open for writing");
    csv << "# scenario: " << sc.source << " (general), dt_s: " << dt << "\n# values are means over each sample interval"
        << "\nt_s,phase,particles,kinetic_J,rms_speed_m_s,contacts";
    for (std::size_t w = 0; w < nw; ++w) {
      const std::string n = column_name(sc.torque_walls[w]);
      csv << ",torque_" << n << "_N_m,power_" << n << "_W";
    }
    for (const std::string& w : sc.force_walls) {
      const std::string n = column_name(w);
      csv << ",fx_" << n << "_N,fy_" << n << "_N,fz_" << n << "_N";
    }
    for (const auto& f : sc.flow_planes) csv << ",Q_" << column_name(f.name) << "_kg_s";
    csv << "\n" << std::setprecision(8);
    s.files.push_back(sc.csv);
  }
  FillProfile fill(sc.fill_origin_m, sc.fill_axis, sc.fill_bins ? sc.fill_length_m : 1.0,
                   std::max<std::size_t>(sc.fill_bins, 1), sc.fill_period_m);
  std::vector<std::vector<double>> torque(nw), power(nw), planes(np);
  std::vector<std::array<std::vector<double>, 3>> force(nf);
  const std::uint64_t start = std::min(sys.steps(), total);
  std::uint64_t done = start;
  int snapshot = 0;
  double next_vtk = sys.time_s(), next_ckpt = sys.time_s() + sc.checkpoint_every_s;
  const auto t0 = std::chrono::steady_clock::now();
  double next_progress = sc.progress_every_s;
  std::vector<double> tq(nw), pw(nw);
  std::vector<Vec3> fsum(nf);
  while (done < total) {
    if (sc.vtk_every_s > 0 && sys.time_s() >= next_vtk - 0.5 * dt) {
      char tag[16];
      std::snprintf(tag, sizeof(tag), "%05d", snapshot++);
      write_particles_vtu(sys, sc.vtk_prefix + "_particles_" + tag + ".vtu");
      for (std::size_t m = 0; m < sc.meshes.size(); ++m) {
        const std::size_t wi = sc.planes.size() + sc.cylinders.size() + m;
        const RotatingMesh& rm = sys.mesh(wi);
        write_mesh_vtp(rm.mesh, sc.vtk_prefix + "_" + column_name(rm.name) + "_" + tag + ".vtp", rm.axis_point,
                       rm.axis_dir, sys.mesh_angle_rad(wi));
      }
      next_vtk += sc.vtk_every_s;
    }
    std::fill(tq.begin(), tq.end(), 0.0);
    std::fill(pw.begin(), pw.end(), 0.0);
    std::fill(fsum.begin(), fsum.end(), Vec3{});
    sys.begin_interval();
    std::uint64_t k = 0;
    for (; k < sc.sample_every_steps && done < total; ++k, ++done) {
      sys.step();
      for (std::size_t w = 0; w < nw; ++w) {
        tq[w] += sys.wall_load(g.torque_walls[w]).axial_torque_N_m;
        pw[w] += sys.wall_load(g.torque_walls[w]).power_W;
      }
      for (std::size_t w = 0; w < nf; ++w) fsum[w] += sys.wall_load(g.force_walls[w]).force_N;
      if (sc.fill_bins > 0 && done + 1 > n_warm && (done + 1) % sc.fill_every_steps == 0) fill.sample(sys.particles());
    }
    // Closed loops: what an outlet removed goes back to its inlet.
    for (std::size_t i = 0; i < sc.inlets.size(); ++i)
      if (const int from = sc.inlet_feed_outlet[i]; from >= 0) {
        double m = 0.0;
        for (const RemovedParticle& r : sys.take_removed(static_cast<std::size_t>(from))) m += r.mass_kg;
        if (m > 0) sys.feed_inlet(i, m);
      }
    const double inv = 1.0 / static_cast<double>(k);
    const bool measuring = done > n_warm;
    const double rms = sys.rms_speed_m_s();
    if (csv.is_open())
      csv << sys.time_s() << "," << (measuring ? "measure" : "warmup") << "," << sys.particles().size() << ","
          << sys.kinetic_energy_J() << "," << rms << "," << sys.contact_count();
    for (std::size_t w = 0; w < nw; ++w) {
      if (measuring) { torque[w].push_back(tq[w] * inv); power[w].push_back(pw[w] * inv); }
      if (csv.is_open()) csv << "," << tq[w] * inv << "," << pw[w] * inv;
    }
    for (std::size_t w = 0; w < nf; ++w) {
      const Vec3 f = fsum[w] * inv;
      for (int c = 0; c < 3; ++c) {
        if (measuring) force[w][static_cast<std::size_t>(c)].push_back(f[c]);
        if (csv.is_open()) csv << "," << f[c];
      }
    }
    for (std::size_t q = 0; q < np; ++q) {
      const double flow = sys.flow_plane_tally(q).interval_mass_kg / (static_cast<double>(k) * dt);
      if (measuring) planes[q].push_back(flow);
      if (csv.is_open()) csv << "," << flow;
    }
    if (csv.is_open()) csv << "\n";
    if (!sc.checkpoint.empty() && sc.checkpoint_every_s > 0 && sys.time_s() >= next_ckpt - 0.5 * dt && done < total) {
      next_ckpt += sc.checkpoint_every_s;
      sys.write_checkpoint(sc.checkpoint);
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= next_progress || done == total) {
      next_progress = el + sc.progress_every_s;
      progress << std::fixed << std::setprecision(3) << "t = " << sys.time_s() << " / " << total * dt << " s ("
               << (measuring ? "measure" : "warm-up") << ")  elapsed " << std::setprecision(0) << el << " s  particles "
               << sys.particles().size() << "  rms speed " << std::setprecision(4) << rms << " m/s\n"
               << std::defaultfloat << std::flush;
    }
  }
  if (!sc.checkpoint.empty()) {
    sys.write_checkpoint(sc.checkpoint);
    s.files.push_back(sc.checkpoint);
  }
  s.particles_end = sys.particles().size();
  s.steps = sys.steps();
  s.simulated_s = sys.time_s();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.rms_speed_end_m_s = sys.rms_speed_m_s();
  s.ledger = sys.mass_ledger();
  for (std::size_t w = 0; w < nw; ++w)
    if (!torque[w].empty()) {
      s.torque_N_m.push_back(batch_means(torque[w], sc.batches));
      s.power_W.push_back(batch_means(power[w], sc.batches));
    }
  for (auto& q : planes)
    if (!q.empty()) s.plane_flow_kg_s.push_back(batch_means(q, sc.batches));
  for (std::size_t w = 0; w < nf; ++w) {
    if (force[w][0].empty()) continue;
    s.force_N.push_back({batch_means(force[w][0], sc.batches), batch_means(force[w][1], sc.batches),
                         batch_means(force[w][2], sc.batches)});
    // A plane's normal and tangential load, interval by interval (walls are numbered planes first).
    SeriesStats none;
    none.mean = std::numeric_limits<double>::quiet_NaN();
    if (g.force_walls[w] >= sc.planes.size()) {
      s.normal_N.push_back(none);
      s.tangential_N.push_back(none);
      s.tangential_over_normal.push_back(none);
      continue;
    }
    const Vec3 n = sc.planes[g.force_walls[w]].normal * (1.0 / norm(sc.planes[g.force_walls[w]].normal));
    std::vector<double> fn, ft;
    for (std::size_t i = 0; i < force[w][0].size(); ++i) {
      const Vec3 f{force[w][0][i], force[w][1][i], force[w][2][i]};
      const double along = -dot(f, n);  // the particles push the wall against its normal
      fn.push_back(along);
      ft.push_back(norm(f + n * along));
    }
    s.normal_N.push_back(batch_means(fn, sc.batches));
    s.tangential_N.push_back(batch_means(ft, sc.batches));
    s.tangential_over_normal.push_back(ratio_of_means(ft, fn, sc.batches));
  }
  for (std::size_t i = 0; i < sys.outlet_count(); ++i) s.outlet_mass_kg.push_back(sys.outlet_tally(i).mass_kg);
  if (sc.fill_bins > 0 && fill.samples() > 0) {
    s.fill_fraction = fill.fill_fraction(sc.fill_area_m2);
    if (!sc.csv.empty()) {
      std::string stem = sc.csv;
      if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".csv") == 0) stem.resize(stem.size() - 4);
      const std::string path = stem + "_fill.csv";
      std::ofstream f(path);
      if (!f) throw IoFailure(path + ": cannot open for writing");
      const auto m = fill.mass_kg();
      f << "# fill along the axis over the measurement, " << fill.samples() << " samples\ns_m,mass_kg,fill_fraction\n"
        << std::setprecision(8);
      for (std::size_t b = 0; b < fill.bins(); ++b)
        f << fill.bin_centre_m(b) << "," << m[b] << "," << s.fill_fraction[b] << "\n";
      s.files.push_back(path);
    }
  }
  return s;
}

}  // namespace auger::dem
