#include "auger/dem/scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "auger/dem/ref160.hpp"
#include "auger/dem/vtk.hpp"
#include "auger/units.hpp"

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
    if (!n->is_string()) throw std::runtime_error(where(file, *n) + ": [" + section + "] " + key + " must be a string");
    out = *n->value<std::string>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!n->is_number()) throw std::runtime_error(where(file, *n) + ": [" + section + "] " + key + " must be a number");
    out = *n->value<double>();
  } else {
    if (!n->is_integer()) throw std::runtime_error(where(file, *n) + ": [" + section + "] " + key + " must be an integer");
    const auto v = *n->value<long long>();
    if (v < 0) throw std::runtime_error(where(file, *n) + ": [" + section + "] " + key + " must be >= 0");
    out = static_cast<T>(v);
  }
}

void check_keys(const toml::table& t, const std::string& file, const std::string& section,
                const std::set<std::string>& known) {
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str())))
      throw std::runtime_error(where(file, v) + ": unknown key '" + std::string(k.str()) + "' in [" + section + "]");
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw std::runtime_error(os.str());
  }
  Scenario sc;
  sc.source = path;
  check_keys(root, path, "top level", {"case", "run", "output"});
  if (const toml::table* c = root["case"].as_table()) {
    check_keys(*c, path, "case", {"kind", "case_dir"});
    read_key(*c, path, "case", "kind", sc.kind);
    read_key(*c, path, "case", "case_dir", sc.case_dir);
    if (sc.kind != "ref160")
      throw std::runtime_error(where(path, *c->get("kind")) + ": [case] kind '" + sc.kind + "' is not known (ref160)");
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
      throw std::runtime_error(path + ": [run] needs warmup_s >= 0 and measure_s > 0");
    if (sc.sample_every_steps == 0) throw std::runtime_error(path + ": [run] sample_every_steps must be >= 1");
  }
  if (const toml::table* o = root["output"].as_table()) {
    check_keys(*o, path, "output", {"csv", "progress_every_s", "vtk_every_s", "vtk_prefix"});
    read_key(*o, path, "output", "vtk_every_s", sc.vtk_every_s);
    read_key(*o, path, "output", "vtk_prefix", sc.vtk_prefix);
    read_key(*o, path, "output", "csv", sc.csv);
    read_key(*o, path, "output", "progress_every_s", sc.progress_every_s);
  }
  return sc;
}

RunSummary run_scenario(const Scenario& sc, std::ostream& progress) {
  Ref160Options o;
  o.case_dir = sc.case_dir.empty() ? find_ref160_dir() : sc.case_dir;
  o.omega_rad_s = -rpm_to_rad_s(sc.speed_rpm);  // REF-160 conveys toward +x turning about -x
  if (sc.dt_s > 0.0) o.dt_s = sc.dt_s;
  o.threads = sc.threads;
  Ref160System c = make_ref160(o);
  System& sys = *c.system;
  sys.initialize();
  const double dt = sys.dt_s();
  const auto n_warm = static_cast<std::uint64_t>(std::llround(sc.warmup_s / dt));
  const auto n_meas = static_cast<std::uint64_t>(std::llround(sc.measure_s / dt));
  const std::uint64_t total = n_warm + n_meas;
  const std::uint64_t every = sc.sample_every_steps;
  const double L = Ref160::kPeriod_m;
  const double np = static_cast<double>(sys.particles().size());

  std::ofstream csv;
  if (!sc.csv.empty()) {
    csv.open(sc.csv);
    if (!csv) throw std::runtime_error(sc.csv + ": cannot open for writing");
    csv << "# scenario: " << sc.source << "\n# case: REF-160, speed_rpm: " << sc.speed_rpm << ", dt_s: " << dt
        << ", particles: " << sys.particles().size() << "\n"
        << "# torque: axial torque of the particles on the screw, rolling-resistance torque included; "
           "values are means over each sample interval\n"
        << "t_s,phase,Q_kg_s,Q_tph,torque_N_m,torque_rolling_N_m,power_W,kinetic_J,contacts,screw_contacts\n";
    csv << std::setprecision(8);
  }
  std::vector<double> q_s, t_s, p_s;
  double rolling_sum = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  double next_progress = sc.progress_every_s;
  std::uint64_t done = 0;
  int snapshot = 0;
  double next_vtk = 0.0;
  auto write_vtk = [&] {
    char tag[16];
    std::snprintf(tag, sizeof(tag), "%05d", snapshot++);
    write_particles_vtu(sys, sc.vtk_prefix + "_particles_" + tag + ".vtu");
    const RotatingMesh& rm = sys.mesh(c.screw_wall);
    write_mesh_vtp(rm.mesh, sc.vtk_prefix + "_screw_" + tag + ".vtp", rm.axis_point, rm.axis_dir,
                   sys.mesh_angle_rad(c.screw_wall));
  };
  while (done < total) {
    if (sc.vtk_every_s > 0.0 && sys.time_s() >= next_vtk - 0.5 * dt) {
      write_vtk();
      next_vtk += sc.vtk_every_s;
    }
    double tq = 0.0, tr = 0.0, pw = 0.0, qv = 0.0;
    std::uint64_t k = 0;
    for (; k < every && done < total; ++k, ++done) {
      sys.step();
      const WallLoad& ld = sys.wall_load(c.screw_wall);
      tq += ld.axial_torque_N_m;
      tr += ld.rolling_torque_N_m;
      pw += ld.power_W;
      qv += sys.momentum(0) / L;
    }
    const double inv = 1.0 / static_cast<double>(k);
    tq *= inv; tr *= inv; pw *= inv; qv *= inv;
    const bool measuring = done > n_warm;
    if (measuring) {
      q_s.push_back(qv);
      t_s.push_back(tq);
      p_s.push_back(pw);
      rolling_sum += tr;
    }
    if (csv.is_open())
      csv << sys.time_s() << "," << (measuring ? "measure" : "warmup") << "," << qv << "," << kg_s_to_tph(qv) << ","
          << tq << "," << tr << "," << pw << "," << sys.kinetic_energy_J() << "," << sys.contact_count() << ","
          << sys.wall_load(c.screw_wall).contacts << "\n";
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= next_progress || done == total) {
      next_progress = el + sc.progress_every_s;
      const double rate = np * static_cast<double>(done) / std::max(el, 1e-9);
      const double eta = el / static_cast<double>(done) * static_cast<double>(total - done);
      progress << std::fixed << std::setprecision(3) << "t = " << sys.time_s() << " / " << total * dt << " s  ("
               << (measuring ? "measure" : "warm-up") << ")  elapsed " << std::setprecision(0) << el << " s  ETA "
               << eta << " s  " << std::setprecision(2) << rate / 1e6 << " M particle-steps/s  Q "
               << std::setprecision(3) << kg_s_to_tph(qv) << " t/h  torque " << tq << " N m\n"
               << std::defaultfloat << std::flush;
    }
  }
  RunSummary s;
  s.particles = sys.particles().size();
  s.steps = total;
  s.simulated_s = total * dt;
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.particle_steps_per_s = np * static_cast<double>(total) / s.wall_s;
  s.flow_kg_s = batch_means(q_s, sc.batches);
  s.torque_N_m = batch_means(t_s, sc.batches);
  s.power_W = batch_means(p_s, sc.batches);
  s.rolling_torque_N_m = rolling_sum / static_cast<double>(q_s.size());
  s.power_scaled_W = s.power_W.mean * Ref160::kConveyorLength_m / L;
  return s;
}

std::vector<BenchResult> run_bench(const BenchOptions& o, std::ostream& progress) {
  std::vector<BenchResult> out;
  const std::string dir = o.case_dir.empty() ? find_ref160_dir() : o.case_dir;
  for (int th : o.threads) {
    if (th < 1) throw std::invalid_argument("bench: thread counts must be >= 1");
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
