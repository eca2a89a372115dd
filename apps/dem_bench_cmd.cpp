// `auger-dem bench`: REF-160 from its start state, particle-steps per second on the thread
// counts asked for (median of the repeats), as text or JSON.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "auger/dem/scenario/scenario.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/units.hpp"
#include "dem_commands.hpp"

namespace auger::dem_cli {

namespace {

struct BenchArgs {
  std::string case_dir;
  std::uint64_t steps = 2000, warmup = 300;
  std::vector<int> threads{1, 2};
  int repeats = 3;
  bool json = false;
  double skin_mm = 0.0;
};

void bench(const BenchArgs& a) {
  auger::dem::BenchOptions o;
  o.case_dir = a.case_dir;
  o.steps = a.steps;
  o.warmup_steps = a.warmup;
  o.threads = a.threads;
  o.repeats = a.repeats;
  o.skin_m = auger::mm_to_m(a.skin_mm);
  std::ostringstream quiet;
  const auto results = auger::dem::run_bench(o, a.json ? static_cast<std::ostream&>(quiet) : std::cerr);
  if (a.json) {
    std::cout << "[";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      std::cout << (i ? ",\n " : "") << "{\"particles\": " << r.particles << ", \"steps\": " << r.steps
                << ", \"threads\": " << r.threads << ", \"particle_steps_per_s\": " << r.particle_steps_per_s
                << ", \"bytes_per_particle\": " << r.bytes_per_particle
                << ", \"particle_steps_per_cpu_s\": " << r.particle_steps_per_cpu_s << "}";
    }
    std::cout << "]\n";
    return;
  }
  for (const auto& r : results)
    std::printf("threads %d: %.3f M particle-steps/s (median of %zu; %.3f M per CPU-second), %zu particles, "
                "%llu steps, %.0f bytes/particle\n",
                r.threads, r.particle_steps_per_s / 1e6, r.runs.size(), r.particle_steps_per_cpu_s / 1e6, r.particles,
                static_cast<unsigned long long>(r.steps), r.bytes_per_particle);
  if (results.size() >= 2)
    std::printf("speed-up %d -> %d threads: %.2fx\n", results[0].threads, results[1].threads,
                results[1].particle_steps_per_s / results[0].particle_steps_per_s);
}

}  // namespace

void register_bench_command(CLI::App& app) {
  auto a = std::make_shared<BenchArgs>();
  auto* sub = app.add_subcommand("bench", "REF-160 speed: particle-steps per second on 1 and 2 threads");
  sub->add_option("--case-dir", a->case_dir, "REF-160 folder (default: $AUGER_REF160_DIR, else found from the program's folder: "
                  "../share/auger/cases/REF-160, or the checkout's shared/cases/REF-160 or ../shared/cases/REF-160)");
  sub->add_option("--steps", a->steps, "timed steps per run")->check(CLI::PositiveNumber);
  sub->add_option("--warmup", a->warmup, "steps before timing");
  sub->add_option("--threads", a->threads, "thread counts, e.g. 1,2")->delimiter(',')
      ->check(CLI::Range(1, auger::dem::kMaxThreads));
  sub->add_option("--repeats", a->repeats, "runs per thread count (median reported)")->check(CLI::PositiveNumber);
  sub->add_flag("--json", a->json, "print JSON");
  sub->add_option("--skin-mm", a->skin_mm, "neighbour-list skin, mm (default 0.25 x radius)");
  sub->callback([a] { bench(*a); });
}

}  // namespace auger::dem_cli
