// `auger-dem series CSV`: block and batch means of every column of a time series written by
// either code, with the standard errors and a drift test, as text or JSON.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "auger/dem/measure/series_file.hpp"
#include "dem_commands.hpp"

namespace auger::dem_cli {

namespace {

struct SeriesArgs {
  std::string path;
  double from_s = 0.0, block_s = 0.1;
  std::size_t batches = 8;
  bool json = false;
};

void run_series(const SeriesArgs& a) {
  const auto st = auger::dem::analyse_series_csv(a.path, a.from_s, a.block_s, a.batches);
  if (a.json) {
    nlohmann::json cols = nlohmann::json::object();
    for (const auto& c : st.columns)
      cols[c.name] = {{"mean", c.stats.mean}, {"se", c.stats.stderr_}, {"sd", c.stats.stddev}, {"drift_z", c.drift_z}};
    std::cout << nlohmann::json{{"file", a.path}, {"from_s", st.from_s}, {"to_s", st.to_s},
                                {"rows", st.rows}, {"blocks", st.blocks}, {"columns", cols}}.dump(2)
              << "\n";
    return;
  }
  std::printf("%s: %zu rows in %zu blocks, t = %.4f .. %.4f s\n", a.path.c_str(), st.rows, st.blocks, st.from_s, st.to_s);
  for (const auto& c : st.columns)
    std::printf("  %-22s %14.6g +- %-12.4g (sd %.4g, drift %+.1f se)\n", c.name.c_str(), c.stats.mean, c.stats.stderr_,
                c.stats.stddev, c.drift_z);
}

}  // namespace

void register_series_command(CLI::App& app) {
  auto a = std::make_shared<SeriesArgs>();
  auto* sub = app.add_subcommand("series", "statistics of a time-series CSV of either code (block and batch means)");
  sub->add_option("csv", a->path, "CSV with a t_s column")->required();
  sub->add_option("--from-s", a->from_s, "start of the window (simulated time), s");
  sub->add_option("--block-s", a->block_s, "block length, s")->check(CLI::PositiveNumber);
  sub->add_option("--batches", a->batches, "batch means for the standard errors")->check(CLI::Range(2, 1000));
  sub->add_flag("--json", a->json, "print JSON");
  sub->callback([a] { run_series(*a); });
}

}  // namespace auger::dem_cli
