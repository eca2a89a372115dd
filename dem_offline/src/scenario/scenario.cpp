// REF-160 scenario files (scenario.hpp): the TOML read with every key checked, the run with its
// CSVs, snapshots and checkpoints (the runner's state in the user bytes), and `auger-dem bench`.
#include "auger/dem/scenario/scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/measure/contact_census.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/scenario/ref160.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/core/run_stop.hpp"
#include "auger/dem/io/vtk.hpp"
#include "auger/units.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

namespace {

std::string where(const std::string& file, const toml::node& n) {
  std::ostringstream os;
  os << file << ":" << n.source().begin.line;
  return os.str();
}

template <class T>
void read_key(const toml::table& t, const std::string& file, const std::string& section, const char* key, T& out) {
  const toml::node* n = t.get(key);
  if (!n) return;
  if constexpr (std::is_same_v<T, std::string>) {
    if (!n->is_string())
      throw BadInput<std::runtime_error>(where(file, *n) + ": [" + section + "] " + key + " must be a string");
    out = *n->value<std::string>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!n->is_number())
      throw BadInput<std::runtime_error>(where(file, *n) + ": [" + section + "] " + key + " must be a number");
    out = *n->value<double>();
  } else {
    if (!n->is_integer())
      throw BadInput<std::runtime_error>(where(file, *n) + ": [" + section + "] " + key + " must be an integer");
    const auto v = *n->value<long long>();
    if (v < 0) throw BadInput<std::runtime_error>(where(file, *n) + ": [" + section + "] " + key + " must be >= 0");
    out = static_cast<T>(v);
  }
}

void read_numbers(const toml::table& t, const std::string& file, const std::string& section, const char* key,
                  std::vector<double>& out) {
  const toml::node* n = t.get(key);
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a)
    throw BadInput<std::runtime_error>(where(file, *n) + ": [" + section + "] " + key + " must be an array of numbers");
  out.clear();
  for (const toml::node& e : *a) {
    if (!e.is_number())
      throw BadInput<std::runtime_error>(where(file, e) + ": [" + section + "] " + key + " must hold numbers only");
    out.push_back(*e.value<double>());
  }
}

// "<csv without .csv>_<what>.csv"
std::string sibling_csv(const std::string& csv, const std::string& what) {
  std::string stem = csv;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".csv") == 0) stem.resize(stem.size() - 4);
  return stem + "_" + what + ".csv";
}

// The runner's own state, carried in the checkpoint's user bytes.
struct RunnerState {
  std::vector<double> q, torque, power;
  double rolling_sum = 0.0;
  std::vector<std::vector<double>> planes;
  std::vector<double> fill_mass, fill_volume;
  std::uint64_t fill_samples = 0;
  std::int32_t snapshot = 0;
  double next_vtk = 0.0, next_checkpoint = 0.0;
  std::uint64_t csv_bytes = 0, planes_csv_bytes = 0;  // the series' lengths when it was written
};

constexpr std::uint32_t kRunnerTag = 0x52554e32u;  // "RUN2"

std::string save_runner(const RunnerState& r) {
  ByteWriter w;
  w.put(kRunnerTag);
  w.put_vector(r.q); w.put_vector(r.torque); w.put_vector(r.power); w.put(r.rolling_sum);
  w.put<std::uint64_t>(r.planes.size());
  for (const auto& p : r.planes) w.put_vector(p);
  w.put_vector(r.fill_mass); w.put_vector(r.fill_volume); w.put(r.fill_samples);
  w.put(r.snapshot); w.put(r.next_vtk); w.put(r.next_checkpoint);
  w.put(r.csv_bytes); w.put(r.planes_csv_bytes);
  return w.bytes();
}

RunnerState load_runner(const std::string& bytes, const std::string& file, std::size_t planes, std::size_t bins) {
  ByteReader rd(bytes, file);
  RunnerState r;
  if (rd.get<std::uint32_t>("runner tag") != kRunnerTag)
    rd.fail("no REF-160 run state of this auger-dem in this checkpoint (another scenario kind, or an older version)");
  rd.get_vector(r.q, "flow samples");
  rd.get_vector(r.torque, "torque samples", r.q.size());
  rd.get_vector(r.power, "power samples", r.q.size());
  r.rolling_sum = rd.get<double>("rolling torque sum");
  const auto np = rd.get<std::uint64_t>("plane count");
  if (np != planes)
    rd.fail("the checkpoint has " + std::to_string(np) + " flow planes, the scenario " + std::to_string(planes));
  r.planes.resize(static_cast<std::size_t>(np));
  for (auto& p : r.planes) rd.get_vector(p, "plane samples", r.q.size());
  rd.get_vector(r.fill_mass, "fill mass");
  if (r.fill_mass.size() != bins)
    rd.fail("the checkpoint has " + std::to_string(r.fill_mass.size()) + " fill bins, the scenario " + std::to_string(bins));
  rd.get_vector(r.fill_volume, "fill volume", bins);
  r.fill_samples = rd.get<std::uint64_t>("fill samples");
  r.snapshot = rd.get<std::int32_t>("snapshot counter");
  r.next_vtk = rd.get<double>("next snapshot");
  r.next_checkpoint = rd.get<double>("next checkpoint");
  r.csv_bytes = rd.get<std::uint64_t>("series length");
  r.planes_csv_bytes = rd.get<std::uint64_t>("plane series length");
  if (!rd.at_end()) rd.fail("unread bytes after the run state");
  return r;
}

void check_keys(const toml::table& t, const std::string& file, const std::string& section,
                const std::set<std::string>& known) {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str())))
      throw BadInput<std::runtime_error>(where(file, v) + ": unknown key '" + std::string(k.str()) + "' in [" + section + "]");
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  const toml::table root = tomlkeys::parse_file(path);
  // An empty file would silently run the default case: say so instead.
  if (root.empty())
    throw BadInput<std::runtime_error>(path + ": no sections or keys; nothing to run (see dem_offline/scenarios/)");
  Scenario sc;
  sc.source = path;
  check_keys(root, path, "top level", {"case", "run", "output", "measure"});
  if (const toml::table* c = root["case"].as_table()) {
    check_keys(*c, path, "case", {"kind", "case_dir", "rolling_model", "keep_fraction", "mesh_contacts"});
    read_key(*c, path, "case", "kind", sc.kind);
    read_key(*c, path, "case", "case_dir", sc.case_dir);
    read_key(*c, path, "case", "rolling_model", sc.rolling_model);
    read_key(*c, path, "case", "keep_fraction", sc.keep_fraction);
    read_key(*c, path, "case", "mesh_contacts", sc.mesh_contacts);
    if (sc.mesh_contacts != "nearest" && sc.mesh_contacts != "per_facet")
      throw BadInput<std::runtime_error>(where(path, *c->get("mesh_contacts")) + ": [case] mesh_contacts must be 'nearest' or 'per_facet'");
    if (!(sc.keep_fraction > 0.0 && sc.keep_fraction <= 1.0))
      throw BadInput<std::runtime_error>(where(path, *c->get("keep_fraction")) + ": [case] keep_fraction must be in (0, 1]");
    if (sc.kind != "ref160")
      throw BadInput<std::runtime_error>(where(path, *c->get("kind")) + ": [case] kind '" + sc.kind + "' is not known (ref160)");
  }
  if (const toml::table* r = root["run"].as_table()) {
    check_keys(*r, path, "run", {"speed_rpm", "warmup_s", "measure_s", "dt_s", "threads", "batches", "sample_every_steps"});
    read_key(*r, path, "run", "speed_rpm", sc.speed_rpm);
    read_key(*r, path, "run", "warmup_s", sc.warmup_s);
    read_key(*r, path, "run", "measure_s", sc.measure_s);
    read_key(*r, path, "run", "dt_s", sc.dt_s);
    read_key(*r, path, "run", "threads", sc.threads);
    read_key(*r, path, "run", "batches", sc.batches);
    read_key(*r, path, "run", "sample_every_steps", sc.sample_every_steps);
    if (sc.warmup_s < 0.0 || !(sc.measure_s > 0.0))
      throw BadInput<std::runtime_error>(path + ": [run] needs warmup_s >= 0 and measure_s > 0");
    if (sc.sample_every_steps == 0)
      throw BadInput<std::runtime_error>(path + ": [run] sample_every_steps must be >= 1");
    if (const toml::node* n = r->get("dt_s")) check_dt(sc.dt_s, where(path, *n) + ": [run]");
    if (const toml::node* n = r->get("threads")) check_threads(static_cast<long long>(sc.threads), where(path, *n) + ": [run]");
    for (const char* k : {"speed_rpm", "warmup_s", "measure_s"})
      if (const toml::node* n = r->get(k); n && n->is_number() && !std::isfinite(*n->value<double>()))
        throw BadInput<std::runtime_error>(where(path, *n) + ": [run] " + k + " must be a finite number");
  }
  if (const toml::table* o = root["output"].as_table()) {
    check_keys(*o, path, "output",
               {"csv", "progress_every_s", "vtk_every_s", "vtk_prefix", "checkpoint", "checkpoint_every_s"});
    read_key(*o, path, "output", "checkpoint", sc.checkpoint);
    read_key(*o, path, "output", "checkpoint_every_s", sc.checkpoint_every_s);
    if (sc.checkpoint_every_s < 0.0)
      throw BadInput<std::runtime_error>(path + ": [output] checkpoint_every_s must be >= 0");
    read_key(*o, path, "output", "vtk_every_s", sc.vtk_every_s);
    read_key(*o, path, "output", "vtk_prefix", sc.vtk_prefix);
    read_key(*o, path, "output", "csv", sc.csv);
    read_key(*o, path, "output", "progress_every_s", sc.progress_every_s);
  }
  if (const toml::table* m = root["measure"].as_table()) {
    check_keys(*m, path, "measure", {"planes_x_m", "fill_bins", "fill_every_steps"});
    read_numbers(*m, path, "measure", "planes_x_m", sc.planes_x_m);
    read_key(*m, path, "measure", "fill_bins", sc.fill_bins);
    read_key(*m, path, "measure", "fill_every_steps", sc.fill_every_steps);
    if (sc.fill_every_steps == 0)
      throw BadInput<std::runtime_error>(path + ": [measure] fill_every_steps must be >= 1");
  }
  return sc;
}

Ref160Options ref160_options(const Scenario& sc) {
  Ref160Options o;
  o.case_dir = sc.case_dir.empty() ? find_ref160_dir() : sc.case_dir;
  o.omega_rad_s = -rpm_to_rad_s(sc.speed_rpm);  // REF-160 conveys toward +x turning about -x
  if (sc.dt_s > 0.0) o.dt_s = sc.dt_s;
  o.threads = sc.threads;
  o.rolling_model = sc.rolling_model;
  o.keep_fraction = sc.keep_fraction;
  o.mesh_contacts = sc.mesh_contacts == "per_facet" ? SystemConfig::MeshContacts::kPerFacet : SystemConfig::MeshContacts::kNearest;
  return o;
}

RunSummary run_scenario(const Scenario& sc, std::ostream& progress) {
  const Ref160Options o = ref160_options(sc);
  Ref160System c = make_ref160(o);
  System& sys = *c.system;
  const double L = Ref160::kPeriod_m;
  for (double x : sc.planes_x_m) {
    std::ostringstream name;
    name << "x = " << x << " m";
    sys.add_flow_plane({{x, 0, 0}, {1, 0, 0}, name.str()});
  }
  FillProfile fill({0, 0, 0}, {1, 0, 0}, L, std::max<std::size_t>(sc.fill_bins, 1), L);
  RunnerState st;
  st.planes.resize(sc.planes_x_m.size());
  st.next_checkpoint = sc.checkpoint_every_s;
  if (!sc.restart.empty()) {
    st = load_runner(sys.restore_checkpoint(sc.restart), sc.restart, sc.planes_x_m.size(), sc.fill_bins);
    if (sc.fill_bins > 0) fill.set_sums(st.fill_mass, st.fill_volume, static_cast<std::size_t>(st.fill_samples));
    if (sys.mesh(c.screw_wall).omega_rad_s != o.omega_rad_s)
      progress << "restart: the screw speed of the checkpoint is kept, not " << sc.speed_rpm << " rpm\n";
  } else {
    sys.initialize();
  }
  const double dt = sys.dt_s();
  const std::uint64_t n_warm = run_steps(sc.warmup_s, dt, sc.source + ": [run] warmup_s");
  const std::uint64_t total = run_steps(sc.warmup_s + sc.measure_s, dt, sc.source + ": [run] warmup_s + measure_s");
  const std::uint64_t every = sc.sample_every_steps;
  const double np = static_cast<double>(sys.particles().size());
  std::ofstream csv, planes_csv;
  RunSummary s;
  if (!sc.csv.empty()) {
    if (open_series(csv, sc.csv, st.csv_bytes))
      csv << "# scenario: " << sc.source << "\n# case: REF-160, speed_rpm: " << sc.speed_rpm << ", dt_s: " << dt
          << ", particles: " << sys.particles().size() << "\n"
          << "# torque: axial torque of the particles on the screw, rolling-resistance torque included; "
             "values are means over each sample interval\n"
          << "t_s,phase,Q_kg_s,Q_tph,torque_N_m,torque_rolling_N_m,power_W,kinetic_J,contacts,screw_contacts,Fx_N,Fy_N,"
             "Fz_N\n";
    csv << std::setprecision(8);
    if (!sc.planes_x_m.empty()) {
      s.planes_csv = sibling_csv(sc.csv, "planes");
      if (open_series(planes_csv, s.planes_csv, st.planes_csv_bytes)) {
        planes_csv << "# scenario: " << sc.source << "\n# mass flow through planes x = const (normal +x, periodic "
                      "images counted), per sample interval; Q_momentum_kg_s = sum m v_x / L for comparison\n"
                   << "t_s,phase,Q_momentum_kg_s";
        for (double x : sc.planes_x_m) planes_csv << ",Q_x" << x << "_kg_s";
        planes_csv << "\n";
      }
      planes_csv << std::setprecision(8);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  double next_progress = sc.progress_every_s;
  const std::uint64_t done0 = std::min(sys.steps(), total);
  std::uint64_t done = done0;
  auto write_vtk = [&] {
    char tag[16];
    std::snprintf(tag, sizeof(tag), "%05d", static_cast<int>(st.snapshot++));
    write_particles_vtu(sys, sc.vtk_prefix + "_particles_" + tag + ".vtu");
    const RotatingMesh& rm = sys.mesh(c.screw_wall);
    write_mesh_vtp(rm.mesh, sc.vtk_prefix + "_screw_" + tag + ".vtp", rm.axis_point, rm.axis_dir,
                   sys.mesh_angle_rad(c.screw_wall));
  };
  auto checkpoint = [&] {
    if (csv.is_open()) st.csv_bytes = series_bytes(csv, sc.csv);
    if (planes_csv.is_open()) st.planes_csv_bytes = series_bytes(planes_csv, s.planes_csv);
    if (sc.fill_bins > 0) {
      st.fill_mass = fill.mass_sum();
      st.fill_volume = fill.volume_sum();
      st.fill_samples = fill.samples();
    }
    sys.write_checkpoint(sc.checkpoint, save_runner(st));
  };
  const std::size_t nplanes = sc.planes_x_m.size();
  std::vector<double> plane_q(nplanes);
  std::optional<WallContactDump> contacts;
  if (!sc.contacts.empty()) contacts.emplace(sc.contacts, c.screw_wall, sc.contacts_every_steps, sys);
  while (done < total) {
    if (stop_requested() || sys.time_s() >= sc.stop_at_s) [[unlikely]] {
      if (!sc.checkpoint.empty()) checkpoint();
      throw run_stopped(sys.time_s(), sc.checkpoint);
    }
    if (sc.vtk_every_s > 0.0 && sys.time_s() >= st.next_vtk - 0.5 * dt) {
      write_vtk();
      st.next_vtk += sc.vtk_every_s;
    }
    double tq = 0.0, tr = 0.0, pw = 0.0, qv = 0.0;
    std::uint64_t k = 0;
    if (nplanes) sys.begin_interval();
    for (; k < every && done < total; ++k, ++done) {
      if (contacts) contacts->before_step(sys);
      sys.step();
      if (contacts) contacts->after_step(sys);
      const WallLoad& ld = sys.wall_load(c.screw_wall);
      tq += ld.axial_torque_N_m;
      tr += ld.rolling_torque_N_m;
      pw += ld.power_W;
      qv += sys.momentum(0) / L;
      if (sc.fill_bins > 0 && done + 1 > n_warm && (done + 1) % sc.fill_every_steps == 0) fill.sample(sys.particles());
    }
    const double inv = 1.0 / static_cast<double>(k);
    tq *= inv; tr *= inv; pw *= inv; qv *= inv;
    for (std::size_t q = 0; q < nplanes; ++q) plane_q[q] = sys.flow_plane_tally(q).interval_mass_kg / (k * dt);
    const bool measuring = done > n_warm;
    if (measuring) {
      st.q.push_back(qv);
      st.torque.push_back(tq);
      st.power.push_back(pw);
      st.rolling_sum += tr;
      for (std::size_t q = 0; q < nplanes; ++q) st.planes[q].push_back(plane_q[q]);
    }
    if (csv.is_open())
      csv << sys.time_s() << "," << (measuring ? "measure" : "warmup") << "," << qv << "," << kg_s_to_tph(qv) << ","
          << tq << "," << tr << "," << pw << "," << sys.kinetic_energy_J() << "," << sys.contact_count() << ","
          << sys.wall_load(c.screw_wall).contacts << "," << sys.wall_load(c.screw_wall).force_N.x << ","
          << sys.wall_load(c.screw_wall).force_N.y << "," << sys.wall_load(c.screw_wall).force_N.z << "\n";
    if (planes_csv.is_open()) {
      planes_csv << sys.time_s() << "," << (measuring ? "measure" : "warmup") << "," << qv;
      for (double q : plane_q) planes_csv << "," << q;
      planes_csv << "\n";
    }
    if (!sc.checkpoint.empty() && sc.checkpoint_every_s > 0.0 && sys.time_s() >= st.next_checkpoint - 0.5 * dt &&
        done < total) {
      st.next_checkpoint += sc.checkpoint_every_s;
      checkpoint();
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= next_progress || done == total) {
      next_progress = el + sc.progress_every_s;
      const double rate = np * static_cast<double>(done - done0) / std::max(el, 1e-9);
      const double eta = el / static_cast<double>(done - done0) * static_cast<double>(total - done);
      progress << std::fixed << std::setprecision(3) << "t = " << sys.time_s() << " / " << total * dt << " s  ("
               << (measuring ? "measure" : "warm-up") << ")  elapsed " << std::setprecision(0) << el << " s  ETA "
               << eta << " s  " << std::setprecision(2) << rate / 1e6 << " M particle-steps/s  Q "
               << std::setprecision(3) << kg_s_to_tph(qv) << " t/h  torque " << tq << " N m\n"
               << std::defaultfloat << std::flush;
    }
  }
  if (!sc.checkpoint.empty()) checkpoint();
  if (st.q.empty()) throw std::runtime_error("no measurement samples (the run ended before the measurement)");
  s.particles = sys.particles().size();
  s.steps = total;
  s.steps_this_run = done - done0;
  s.simulated_s = total * dt;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.particle_steps_per_s = np * static_cast<double>(s.steps_this_run) / std::max(s.wall_s, 1e-9);
  s.flow_kg_s = batch_means(st.q, sc.batches);
  s.torque_N_m = batch_means(st.torque, sc.batches);
  s.power_W = batch_means(st.power, sc.batches);
  s.rolling_torque_N_m = st.rolling_sum / static_cast<double>(st.q.size());
  s.power_scaled_W = s.power_W.mean * Ref160::kConveyorLength_m / L;
  s.plane_x_m = sc.planes_x_m;
  for (const auto& p : st.planes) s.plane_flow_kg_s.push_back(batch_means(p, sc.batches));
  if (sc.fill_bins > 0) {
    // Free cross-section: tube minus shaft, minus the flight's share t / pitch of the annulus it
    // sweeps (the same at every x, the helix being uniform).
    const double rt = Ref160::kTubeRadius_m, rs = Ref160::kShaftRadius_m, rf = Ref160::kFlightRadius_m;
    const double area = kPi * (rt * rt - rs * rs) - Ref160::kFlightThickness_m / Ref160::kPitch_m * kPi * (rf * rf - rs * rs);
    s.fill_fraction = fill.fill_fraction(area);
    if (!sc.csv.empty()) {
      s.fill_csv = sibling_csv(sc.csv, "fill");
      std::ofstream f(s.fill_csv);
      if (!f) throw IoFailure(s.fill_csv + ": cannot open for writing");
      const std::vector<double> m = fill.mass_kg();
      f << "# scenario: " << sc.source << "\n# fill along x over the measurement: " << fill.samples()
        << " samples every " << sc.fill_every_steps << " steps; free cross-section " << area
        << " m^2 (tube - shaft - flight share)\n"
        << "x_m,mass_kg,mass_per_length_kg_m,fill_fraction\n"
        << std::setprecision(8);
      for (std::size_t b = 0; b < fill.bins(); ++b)
        f << fill.bin_centre_m(b) << "," << m[b] << "," << m[b] / fill.bin_width_m() << "," << s.fill_fraction[b]
          << "\n";
    }
  }
  return s;
}

std::vector<BenchResult> run_bench(const BenchOptions& o, std::ostream& progress) {
  std::vector<BenchResult> out;
  const std::string dir = o.case_dir.empty() ? find_ref160_dir() : o.case_dir;
  for (int th : o.threads) {
    if (th < 1) throw BadInput<std::invalid_argument>("bench: thread counts must be >= 1");
    BenchResult r;
    std::vector<double> cpu_rates;
    r.threads = th;
    r.steps = o.steps;
    for (int rep = 0; rep < std::max(1, o.repeats); ++rep) {
      Ref160Options ro;
      ro.case_dir = dir;
      ro.threads = th;
      ro.skin_m = o.skin_m;
      Ref160System c = make_ref160(ro);
      System& sys = *c.system;
      sys.step(o.warmup_steps);
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      sys.step(o.steps);
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double work = static_cast<double>(sys.particles().size()) * static_cast<double>(o.steps);
      const double rate = work / el;
      r.runs.push_back(rate);
      cpu_rates.push_back(work / std::max(cpu, 1e-9));
      r.particles = sys.particles().size();
      r.bytes_per_particle = sys.bytes_per_particle();
      progress << "threads " << th << " run " << rep + 1 << ": " << std::fixed << std::setprecision(3) << rate / 1e6
               << " M particle-steps/s (" << el << " s wall, " << cpu << " s CPU: " << work / std::max(cpu, 1e-9) / 1e6
               << " M per CPU-second)\n"
               << std::defaultfloat << std::flush;
    }
    std::vector<double> sorted = r.runs;
    std::sort(sorted.begin(), sorted.end());
    r.particle_steps_per_s = sorted[sorted.size() / 2];
    std::sort(cpu_rates.begin(), cpu_rates.end());
    r.particle_steps_per_cpu_s = cpu_rates[cpu_rates.size() / 2];
    out.push_back(r);
  }
  return out;
}

}  // namespace auger::dem
