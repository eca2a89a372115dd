// auger-dem: the workstation DEM simulator. Parses, calls auger::dem, prints.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <ctime>
#include <fstream>

#ifdef AUGER_HAVE_MPI
#include <mpi.h>
#endif

#include "auger/dem/conveyor_case.hpp"
#include "auger/dem/ref160.hpp"
#include "auger/dem/run_limits.hpp"
#include "auger/dem/run_stop.hpp"
#include "auger/dem/scenario.hpp"
#include "auger/dem/scenario_file.hpp"
#include "auger/dem/series_file.hpp"
#include "auger/dem/sweep.hpp"
#include "auger/units.hpp"
#include "auger_dem_version.h"
#include "dem_calibrate_cmd.hpp"
#include "dem_calibrate_conveyor_cmd.hpp"
#include "dem_contacts_cmd.hpp"
#include "dem_mesh_cmd.hpp"

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

int run_sweep_command(const std::string& spec_path, const std::string& output, const std::string& shard, bool mpi,
                      int argc, char** argv) {
  const auger::dem::SweepSpec spec = auger::dem::load_sweep(spec_path);
  // Bad [case] keys fail here, before any case runs.
  const auger::dem::ConveyorCase kase = auger::dem::read_conveyor_case(spec);
  auger::dem::SweepOptions o;
  o.bulk_density_kg_m3 = kase.bulk_density_kg_m3;
  o.output = output;
  if (!shard.empty()) o.shard = auger::dem::parse_shard(shard);
  o.engine_version = AUGER_DEM_VERSION;
  o.created = utc_now();
  auger::dem::SweepReport r;
  if (mpi) {
#ifdef AUGER_HAVE_MPI
    MPI_Init(&argc, &argv);
    try {
      r = auger::dem::run_sweep_mpi(spec, auger::dem::run_conveyor_case, o, std::cerr);
    } catch (...) {
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Finalize();
    if (rank != 0) return 0;
#else
    (void)argc;
    (void)argv;
    throw std::runtime_error("--mpi: this auger-dem was built without MPI");
#endif
  } else {
    r = auger::dem::run_sweep(spec, auger::dem::run_conveyor_case, o, std::cerr);
  }
  std::printf("sweep %s: %zu cases, %zu run now, %zu resumed from %s\n", spec.name.c_str(), r.cases, r.run, r.resumed,
              r.journal.c_str());
  if (r.table_written) std::printf("table: %s (and its .csv)\n", output.c_str());
  else std::printf("partial table: %s (join the shards with auger table merge)\n", r.journal.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"auger-dem: DEM simulation of screw conveyors"};
  app.set_version_flag("--version", AUGER_DEM_VERSION);
  app.require_subcommand(1);

  auto* bench = app.add_subcommand("bench", "REF-160 speed: particle-steps per second on 1 and 2 threads");
  std::string bench_case;
  std::uint64_t bench_steps = 2000;
  std::uint64_t bench_warmup = 300;
  std::vector<int> bench_threads{1, 2};
  int bench_repeats = 3;
  bool bench_json = false;
  double bench_skin_mm = 0.0;
  bench->add_option("--case-dir", bench_case, "REF-160 folder (default: <source root>/../shared/cases/REF-160)");
  bench->add_option("--steps", bench_steps, "timed steps per run")->check(CLI::PositiveNumber);
  bench->add_option("--warmup", bench_warmup, "steps before timing");
  bench->add_option("--threads", bench_threads, "thread counts, e.g. 1,2")->delimiter(',')
      ->check(CLI::Range(1, auger::dem::kMaxThreads));
  bench->add_option("--repeats", bench_repeats, "runs per thread count (median reported)")->check(CLI::PositiveNumber);
  bench->add_flag("--json", bench_json, "print JSON");
  bench->add_option("--skin-mm", bench_skin_mm, "neighbour-list skin, mm (default 0.25 x radius)");

  auto* run = app.add_subcommand("run", "run a TOML scenario");
  std::string scenario_path, csv_override, run_case, restart_path, checkpoint_override;
  double measure_override = -1.0, warmup_override = -1.0, rpm_override = -1.0;
  int run_threads = -1;
  run->add_option("scenario", scenario_path, "scenario .toml")->required();
  run->add_option("--csv", csv_override, "time-series CSV (overrides [output] csv)");
  run->add_option("--case-dir", run_case, "REF-160 folder (overrides [case] case_dir)");
  run->add_option("--measure-s", measure_override, "measurement time, s");
  run->add_option("--warmup-s", warmup_override, "warm-up time, s");
  run->add_option("--speed-rpm", rpm_override, "screw speed, rpm");
  run->add_option("--threads", run_threads, "OpenMP threads (0: the default; at most 1024)")
      ->check(CLI::Range(0, auger::dem::kMaxThreads));
  run->add_option("--restart", restart_path, "continue the run from this checkpoint file");
  run->add_option("--checkpoint", checkpoint_override, "checkpoint file (overrides [output] checkpoint)");
  double checkpoint_every = -1.0;
  run->add_option("--checkpoint-every-s", checkpoint_every,
                  "simulated seconds between checkpoints (overrides [output] checkpoint_every_s)")
      ->check(CLI::NonNegativeNumber);
  double stop_at = -1.0;
  run->add_option("--stop-at-s", stop_at,
                  "stop with the checkpoint at this simulated time, s (ref160, periodic_section)")
      ->check(CLI::NonNegativeNumber);
  std::string contacts_path;
  std::uint64_t contacts_every = 2000;
  run->add_option("--contacts", contacts_path, "write the screw's wall contacts to this CSV (ref160, periodic_section)");
  run->add_option("--contacts-every-steps", contacts_every, "steps between contact samples")->check(CLI::PositiveNumber);
  std::string mesh_contacts_override;
  run->add_option("--mesh-contacts", mesh_contacts_override, "mesh contact rule (overrides [case] mesh_contacts)")
      ->check(CLI::IsMember({"nearest", "per_facet"}));

  auto* sweep = app.add_subcommand("sweep", "run a grid of cases to steady state into a table (resumable)");
  std::string sweep_path, sweep_out, sweep_shard;
  bool sweep_mpi = false;
  sweep->add_option("sweep", sweep_path, "sweep .toml ([sweep], [grid], [case])")->required();
  sweep->add_option("-o,--output", sweep_out, "table to write (.augtab; its .csv beside it)")->required();
  sweep->add_option("--shard", sweep_shard, "run part i/N of the cases into a partial CSV");
  sweep->add_flag("--mpi", sweep_mpi, "spread the cases over MPI ranks (mpirun -np N auger-dem sweep ...)");
  auto* export_cmd = app.add_subcommand("export", "write a scenario for another DEM code");
  export_cmd->require_subcommand(1);
  auto* export_liggghts =
      export_cmd->add_subcommand("liggghts", "a LIGGGHTS 3.8 deck of the same case, from the state where the screw starts");
  std::string export_path, export_dir;
  double export_warmup = -1.0, export_measure = -1.0, export_rpm = -1.0;
  export_liggghts->add_option("scenario", export_path, "scenario .toml (ref160 or periodic_section)")->required();
  export_liggghts->add_option("-o,--output", export_dir, "folder for the deck, data file, meshes and case.json")->required();
  export_liggghts->add_option("--warmup-s", export_warmup, "warm-up time, s");
  export_liggghts->add_option("--measure-s", export_measure, "measurement time, s");
  export_liggghts->add_option("--speed-rpm", export_rpm, "screw speed, rpm");
  std::uint64_t export_contacts_every = 0;
  export_liggghts->add_option("--contacts-every-steps", export_contacts_every,
                              "also dump the screw's contacts (contacts.dump) this often; 0: none");

  auto* series = app.add_subcommand("series", "statistics of a time-series CSV of either code (block and batch means)");
  std::string series_path;
  double series_from = 0.0, series_block = 0.1;
  std::size_t series_batches = 8;
  bool series_json = false;
  series->add_option("csv", series_path, "CSV with a t_s column")->required();
  series->add_option("--from-s", series_from, "start of the window (simulated time), s");
  series->add_option("--block-s", series_block, "block length, s")->check(CLI::PositiveNumber);
  series->add_option("--batches", series_batches, "batch means for the standard errors")->check(CLI::Range(2, 1000));
  series->add_flag("--json", series_json, "print JSON");
  auto* check = app.add_subcommand("check", "read scenario files and report their faults without running them");
  std::vector<std::string> check_paths;
  check->add_option("scenario", check_paths, "scenario .toml files")->required();
  auger::dem_cli::MeshCommand mesh(app);
  auger::dem_cli::CalibrateCommand calibrate(app);
  auger::dem_cli::CalibrateConveyorCommand calibrate_conveyor(app);
  auger::dem_cli::ContactsCommand contacts(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  // A long run that gets SIGINT or SIGTERM writes its checkpoint and stops (run_stop.hpp).
  if (*run) auger::dem::install_stop_signals();
  try {
    if (mesh.selected()) {
      mesh.run(std::cout);
    } else if (contacts.selected()) {
      contacts.run(std::cout);
    } else if (calibrate.selected()) {
      calibrate.run(std::cout, std::cerr);
    } else if (calibrate_conveyor.selected()) {
      calibrate_conveyor.run(std::cout, std::cerr);
    } else if (*bench) {
      auger::dem::BenchOptions o;
      o.case_dir = bench_case;
      o.steps = bench_steps;
      o.warmup_steps = bench_warmup;
      o.threads = bench_threads;
      o.repeats = bench_repeats;
      o.skin_m = auger::mm_to_m(bench_skin_mm);
      std::ostringstream quiet;
      const auto results = auger::dem::run_bench(o, bench_json ? static_cast<std::ostream&>(quiet) : std::cerr);
      if (bench_json) {
        std::cout << "[";
        for (std::size_t i = 0; i < results.size(); ++i) {
          const auto& r = results[i];
          std::cout << (i ? ",\n " : "") << "{\"particles\": " << r.particles << ", \"steps\": " << r.steps
                    << ", \"threads\": " << r.threads << ", \"particle_steps_per_s\": " << r.particle_steps_per_s
                    << ", \"bytes_per_particle\": " << r.bytes_per_particle
                    << ", \"particle_steps_per_cpu_s\": " << r.particle_steps_per_cpu_s << "}";
        }
        std::cout << "]\n";
      } else {
        for (const auto& r : results)
          std::printf("threads %d: %.3f M particle-steps/s (median of %zu; %.3f M per CPU-second), %zu particles, "
                      "%llu steps, %.0f bytes/particle\n",
                      r.threads, r.particle_steps_per_s / 1e6, r.runs.size(), r.particle_steps_per_cpu_s / 1e6, r.particles,
                      static_cast<unsigned long long>(r.steps), r.bytes_per_particle);
        if (results.size() >= 2)
          std::printf("speed-up %d -> %d threads: %.2fx\n", results[0].threads, results[1].threads,
                      results[1].particle_steps_per_s / results[0].particle_steps_per_s);
      }
    } else if (*export_liggghts) {
      auger::dem::ScenarioOverrides o;
      o.warmup_s = export_warmup;
      o.measure_s = export_measure;
      if (export_rpm >= 0) o.speed_rpm = export_rpm;
      if (export_contacts_every > 0) {
        o.contacts = "contacts.dump";
        o.contacts_every_steps = export_contacts_every;
      }
      const auto ex = auger::dem::export_scenario_liggghts(export_path, o, export_dir, std::cerr);
      const nlohmann::json j = {{"scenario", export_path}, {"kind", ex.kind},
                                {"start_s", ex.start_s}, {"run_s", ex.run_s},
                                {"warmup_s", ex.warmup_s}, {"n_rpm", ex.speed_rpm},
                                {"dt_s", ex.dt_s}, {"steps", ex.deck.steps},
                                {"particles", ex.particles}, {"section_length_m", ex.section_length_m},
                                {"differences", ex.deck.differences}, {"engine_version", AUGER_DEM_VERSION},
                                {"census", {{"axis_point", {ex.census.axis_point.x, ex.census.axis_point.y, ex.census.axis_point.z}},
                                            {"axis_dir", {ex.census.axis_dir.x, ex.census.axis_dir.y, ex.census.axis_dir.z}},
                                            {"rim_radius_m", ex.census.rim_radius_m},
                                            {"shaft_radius_m", ex.census.shaft_radius_m},
                                            {"trough_radius_m", ex.census.trough_radius_m},
                                            {"u_trough", ex.census.u_trough},
                                            {"particle_radius_m", ex.census.particle_radius_m},
                                            {"screw_mesh_index", ex.deck.screw_mesh_index}}}};
      const std::string info = export_dir + "/case.json";
      std::ofstream f(info);
      if (!(f << j.dump(2) << "\n")) throw std::runtime_error(info + ": cannot write");
      for (const auto& file : ex.deck.files) std::printf("wrote %s\n", file.c_str());
      std::printf("wrote %s\n", info.c_str());
      for (const auto& d : ex.deck.differences) std::printf("differs: %s\n", d.c_str());
      std::printf("%zu particles, %llu steps of %.6g s from t = %.6g s; run it: (cd %s && liggghts -in in.auger)\n",
                  ex.particles, static_cast<unsigned long long>(ex.deck.steps), ex.dt_s, ex.start_s, export_dir.c_str());
    } else if (*check) {
      // Every file is read; the faults of all of them are printed before the exit status says so.
      int bad = 0;
      for (const auto& p : check_paths) {
        try {
          std::printf("%s: ok (%s)\n", p.c_str(), auger::dem::check_scenario_file(p).c_str());
        } catch (const std::exception& e) {
          std::fprintf(stderr, "auger-dem: %s\n", e.what());
          ++bad;
        }
      }
      if (bad) return 1;
    } else if (*series) {
      const auto st = auger::dem::analyse_series_csv(series_path, series_from, series_block, series_batches);
      if (series_json) {
        nlohmann::json cols = nlohmann::json::object();
        for (const auto& c : st.columns)
          cols[c.name] = {{"mean", c.stats.mean}, {"se", c.stats.stderr_}, {"sd", c.stats.stddev}, {"drift_z", c.drift_z}};
        std::cout << nlohmann::json{{"file", series_path}, {"from_s", st.from_s}, {"to_s", st.to_s},
                                    {"rows", st.rows}, {"blocks", st.blocks}, {"columns", cols}}.dump(2)
                  << "\n";
      } else {
        std::printf("%s: %zu rows in %zu blocks, t = %.4f .. %.4f s\n", series_path.c_str(), st.rows, st.blocks, st.from_s,
                    st.to_s);
        for (const auto& c : st.columns)
          std::printf("  %-22s %14.6g +- %-12.4g (sd %.4g, drift %+.1f se)\n", c.name.c_str(), c.stats.mean,
                      c.stats.stderr_, c.stats.stddev, c.drift_z);
      }
    } else if (*sweep) {
      return run_sweep_command(sweep_path, sweep_out, sweep_shard, sweep_mpi, argc, argv);
    } else if (*run && auger::dem::scenario_file_kind(scenario_path) != "ref160") {
      auger::dem::ScenarioOverrides o;
      o.measure_s = measure_override;
      o.warmup_s = warmup_override;
      if (rpm_override >= 0) o.speed_rpm = rpm_override;
      o.threads = run_threads;
      o.csv = csv_override;
      o.checkpoint = checkpoint_override;
      o.checkpoint_every_s = checkpoint_every;
      o.stop_at_s = stop_at;
      o.restart = restart_path;
      o.contacts = contacts_path;
      o.contacts_every_steps = contacts_every;
      o.mesh_contacts = mesh_contacts_override;
      for (const std::string& line : auger::dem::run_scenario_file(scenario_path, o, std::cerr))
        std::printf("%s\n", line.c_str());
    } else if (*run) {
      auger::dem::Scenario sc = auger::dem::load_scenario(scenario_path);
      if (!csv_override.empty()) sc.csv = csv_override;
      if (!run_case.empty()) sc.case_dir = run_case;
      if (measure_override > 0) sc.measure_s = measure_override;
      if (warmup_override >= 0) sc.warmup_s = warmup_override;
      if (rpm_override >= 0) sc.speed_rpm = rpm_override;
      if (run_threads >= 0) sc.threads = run_threads;
      if (!checkpoint_override.empty()) sc.checkpoint = checkpoint_override;
      if (checkpoint_every >= 0) sc.checkpoint_every_s = checkpoint_every;
      if (stop_at >= 0) sc.stop_at_s = stop_at;
      sc.restart = restart_path;
      sc.contacts = contacts_path;
      sc.contacts_every_steps = contacts_every;
      if (!mesh_contacts_override.empty()) sc.mesh_contacts = mesh_contacts_override;
      const auto s = auger::dem::run_scenario(sc, std::cerr);
      std::printf("particles %zu, steps %llu (%llu in this run), simulated %.3f s, wall %.1f s, %.3f M particle-steps/s\n",
                  s.particles, static_cast<unsigned long long>(s.steps), static_cast<unsigned long long>(s.steps_this_run),
                  s.simulated_s, s.wall_s, s.particle_steps_per_s / 1e6);
      std::printf("Q = %.4f +- %.4f t/h (mean +- standard error, %zu batch means)\n",
                  auger::kg_s_to_tph(s.flow_kg_s.mean), auger::kg_s_to_tph(s.flow_kg_s.stderr_), s.flow_kg_s.batches);
      std::printf("torque = %.4f N m (sd %.4f, se %.4f; rolling resistance part %.4f N m, counted)\n",
                  s.torque_N_m.mean, s.torque_N_m.stddev, s.torque_N_m.stderr_, s.rolling_torque_N_m);
      std::printf("power = %.3f W for the section (se %.3f), %.4f kW scaled to L = 4.0 m\n", s.power_W.mean,
                  s.power_W.stderr_, auger::W_to_kW(s.power_scaled_W));
      for (std::size_t k = 0; k < s.plane_x_m.size(); ++k)
        std::printf("Q through plane x = %.4f m: %.4f +- %.4f t/h\n", s.plane_x_m[k],
                    auger::kg_s_to_tph(s.plane_flow_kg_s[k].mean), auger::kg_s_to_tph(s.plane_flow_kg_s[k].stderr_));
      if (!s.fill_fraction.empty()) {
        double mean = 0.0, lo = 1e300, hi = -1e300;
        for (double f : s.fill_fraction) { mean += f; lo = std::min(lo, f); hi = std::max(hi, f); }
        std::printf("fill fraction along x: mean %.4f, min %.4f, max %.4f over %zu bins\n",
                    mean / static_cast<double>(s.fill_fraction.size()), lo, hi, s.fill_fraction.size());
      }
      if (!sc.csv.empty()) std::printf("time series: %s\n", sc.csv.c_str());
      if (!s.planes_csv.empty()) std::printf("plane flows: %s\n", s.planes_csv.c_str());
      if (!s.fill_csv.empty()) std::printf("fill profile: %s\n", s.fill_csv.c_str());
      if (!sc.checkpoint.empty()) std::printf("checkpoint: %s\n", sc.checkpoint.c_str());
    }
  } catch (const auger::dem::RunStopped& e) {
    std::fprintf(stderr, "auger-dem: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auger-dem: %s\n", e.what());
    return 1;
  }
  return 0;
}
