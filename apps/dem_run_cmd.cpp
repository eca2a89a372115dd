// `auger-dem run FILE`: a scenario of any kind with the command line's overrides; REF-160 files
// through its own runner (its summary lines here), the other kinds through run_scenario_file.
// SIGINT and SIGTERM make a run write its checkpoint and stop (status 3).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/core/run_stop.hpp"
#include "auger/dem/scenario/scenario.hpp"
#include "auger/dem/scenario/scenario_file.hpp"
#include "auger/units.hpp"
#include "dem_commands.hpp"

namespace auger::dem_cli {

namespace {

struct RunArgs {
  std::string scenario, csv, case_dir, restart, checkpoint, contacts, mesh_contacts;
  double measure_s = -1.0, warmup_s = -1.0, speed_rpm = -1.0, checkpoint_every_s = -1.0, stop_at_s = -1.0;
  int threads = -1;
  std::uint64_t contacts_every = 2000;
};

void run_ref160(const RunArgs& a) {
  auger::dem::Scenario sc = auger::dem::load_scenario(a.scenario);
  if (!a.csv.empty()) sc.csv = a.csv;
  if (!a.case_dir.empty()) sc.case_dir = a.case_dir;
  if (a.measure_s > 0) sc.measure_s = a.measure_s;
  if (a.warmup_s >= 0) sc.warmup_s = a.warmup_s;
  if (a.speed_rpm >= 0) sc.speed_rpm = a.speed_rpm;
  if (a.threads >= 0) sc.threads = a.threads;
  if (!a.checkpoint.empty()) sc.checkpoint = a.checkpoint;
  if (a.checkpoint_every_s >= 0) sc.checkpoint_every_s = a.checkpoint_every_s;
  if (a.stop_at_s >= 0) sc.stop_at_s = a.stop_at_s;
  sc.restart = a.restart;
  sc.contacts = a.contacts;
  sc.contacts_every_steps = a.contacts_every;
  if (!a.mesh_contacts.empty()) sc.mesh_contacts = a.mesh_contacts;
  const auto s = auger::dem::run_scenario(sc, std::cerr);
  std::printf("particles %zu, steps %llu (%llu in this run), simulated %.3f s, wall %.1f s, %.3f M particle-steps/s\n",
              s.particles, static_cast<unsigned long long>(s.steps), static_cast<unsigned long long>(s.steps_this_run),
              s.simulated_s, s.wall_s, s.particle_steps_per_s / 1e6);
  std::printf("Q = %.4f +- %.4f t/h (mean +- standard error, %zu batch means)\n", auger::kg_s_to_tph(s.flow_kg_s.mean),
              auger::kg_s_to_tph(s.flow_kg_s.stderr_), s.flow_kg_s.batches);
  std::printf("torque = %.4f N m (sd %.4f, se %.4f; rolling resistance part %.4f N m, counted)\n", s.torque_N_m.mean,
              s.torque_N_m.stddev, s.torque_N_m.stderr_, s.rolling_torque_N_m);
  std::printf("power = %.3f W for the section (se %.3f), %.4f kW scaled to L = 4.0 m\n", s.power_W.mean,
              s.power_W.stderr_, auger::W_to_kW(s.power_scaled_W));
  for (std::size_t k = 0; k < s.plane_x_m.size(); ++k)
    std::printf("Q through plane x = %.4f m: %.4f +- %.4f t/h\n", s.plane_x_m[k],
                auger::kg_s_to_tph(s.plane_flow_kg_s[k].mean), auger::kg_s_to_tph(s.plane_flow_kg_s[k].stderr_));
  if (!s.fill_fraction.empty()) {
    double mean = 0.0, lo = 1e300, hi = -1e300;
    for (double f : s.fill_fraction) {
      mean += f;
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    std::printf("fill fraction along x: mean %.4f, min %.4f, max %.4f over %zu bins\n",
                mean / static_cast<double>(s.fill_fraction.size()), lo, hi, s.fill_fraction.size());
  }
  if (!sc.csv.empty()) std::printf("time series: %s\n", sc.csv.c_str());
  if (!s.planes_csv.empty()) std::printf("plane flows: %s\n", s.planes_csv.c_str());
  if (!s.fill_csv.empty()) std::printf("fill profile: %s\n", s.fill_csv.c_str());
  if (!sc.checkpoint.empty()) std::printf("checkpoint: %s\n", sc.checkpoint.c_str());
}

void run_other_kind(const RunArgs& a) {
  auger::dem::ScenarioOverrides o;
  o.measure_s = a.measure_s;
  o.warmup_s = a.warmup_s;
  if (a.speed_rpm >= 0) o.speed_rpm = a.speed_rpm;
  o.threads = a.threads;
  o.csv = a.csv;
  o.checkpoint = a.checkpoint;
  o.checkpoint_every_s = a.checkpoint_every_s;
  o.stop_at_s = a.stop_at_s;
  o.restart = a.restart;
  o.contacts = a.contacts;
  o.contacts_every_steps = a.contacts_every;
  o.mesh_contacts = a.mesh_contacts;
  for (const std::string& line : auger::dem::run_scenario_file(a.scenario, o, std::cerr)) std::printf("%s\n", line.c_str());
}

}  // namespace

void register_run_command(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "run a TOML scenario");
  run->add_option("scenario", a->scenario, "scenario .toml")->required();
  run->add_option("--csv", a->csv, "time-series CSV (overrides [output] csv)");
  run->add_option("--case-dir", a->case_dir, "REF-160 folder (overrides [case] case_dir)");
  run->add_option("--measure-s", a->measure_s, "measurement time, s");
  run->add_option("--warmup-s", a->warmup_s, "warm-up time, s");
  run->add_option("--speed-rpm", a->speed_rpm, "screw speed, rpm");
  run->add_option("--threads", a->threads, "OpenMP threads (0: the default; at most 1024)")
      ->check(CLI::Range(0, auger::dem::kMaxThreads));
  run->add_option("--restart", a->restart, "continue the run from this checkpoint file");
  run->add_option("--checkpoint", a->checkpoint, "checkpoint file (overrides [output] checkpoint)");
  run->add_option("--checkpoint-every-s", a->checkpoint_every_s,
                  "simulated seconds between checkpoints (overrides [output] checkpoint_every_s)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--stop-at-s", a->stop_at_s, "stop with the checkpoint at this simulated time, s (ref160, periodic_section)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--contacts", a->contacts, "write the screw's wall contacts to this CSV (ref160, periodic_section)");
  run->add_option("--contacts-every-steps", a->contacts_every, "steps between contact samples")->check(CLI::PositiveNumber);
  run->add_option("--mesh-contacts", a->mesh_contacts, "mesh contact rule (overrides [case] mesh_contacts)")
      ->check(CLI::IsMember({"nearest", "per_facet"}));
  run->callback([a] {
    // A long run that gets SIGINT or SIGTERM writes its checkpoint and stops (run_stop.hpp).
    auger::dem::install_stop_signals();
    if (auger::dem::scenario_file_kind(a->scenario) == "ref160") run_ref160(*a);
    else run_other_kind(*a);
  });
}

}  // namespace auger::dem_cli
