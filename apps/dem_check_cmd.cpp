// `auger-dem check FILE...`: every scenario file read as a run would read it, and its faults
// reported, without running anything.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "auger/dem/scenario/scenario_file.hpp"
#include "dem_commands.hpp"
#include "dem_exit.hpp"

namespace auger::dem_cli {

void register_check_command(CLI::App& app) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto* sub = app.add_subcommand("check", "read scenario files and report their faults without running them");
  sub->add_option("scenario", *paths, "scenario .toml files")->required();
  sub->callback([paths] {
    // Every file is read; the faults of all of them are printed before the exit status says so:
    // that of the first fault (dem_exit.hpp; 2 for bad input).
    int status = 0;
    for (const auto& p : *paths) {
      try {
        std::printf("%s: ok (%s)\n", p.c_str(), auger::dem::check_scenario_file(p).c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "auger-dem: %s\n", e.what());
        if (status == 0) status = exit_status(e);
      }
    }
    if (status != 0) throw auger::cli::CommandExit{status};
  });
}

}  // namespace auger::dem_cli
