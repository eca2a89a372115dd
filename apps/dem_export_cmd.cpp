// `auger-dem export liggghts FILE -o DIR`: the same case as a LIGGGHTS 3.8 deck from the state
// where the screw starts, with case.json (times, geometry for the contact census, the
// differences between the two codes' models) beside it.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "auger/dem/errors.hpp"
#include "auger/dem/scenario/scenario_file.hpp"
#include "auger_dem_version.h"
#include "dem_commands.hpp"

namespace auger::dem_cli {

namespace {

struct ExportArgs {
  std::string scenario, dir;
  double warmup_s = -1.0, measure_s = -1.0, speed_rpm = -1.0;
  std::uint64_t contacts_every = 0;
};

void run_export(const ExportArgs& a) {
  auger::dem::ScenarioOverrides o;
  o.warmup_s = a.warmup_s;
  o.measure_s = a.measure_s;
  if (a.speed_rpm >= 0) o.speed_rpm = a.speed_rpm;
  if (a.contacts_every > 0) {
    o.contacts = "contacts.dump";
    o.contacts_every_steps = a.contacts_every;
  }
  const auto ex = auger::dem::export_scenario_liggghts(a.scenario, o, a.dir, std::cerr);
  const auto& c = ex.census;
  const nlohmann::json j = {{"scenario", a.scenario}, {"kind", ex.kind},
                            {"start_s", ex.start_s}, {"run_s", ex.run_s},
                            {"warmup_s", ex.warmup_s}, {"n_rpm", ex.speed_rpm},
                            {"dt_s", ex.dt_s}, {"steps", ex.deck.steps},
                            {"particles", ex.particles}, {"section_length_m", ex.section_length_m},
                            {"differences", ex.deck.differences}, {"engine_version", AUGER_DEM_VERSION},
                            {"census", {{"axis_point", {c.axis_point.x, c.axis_point.y, c.axis_point.z}},
                                        {"axis_dir", {c.axis_dir.x, c.axis_dir.y, c.axis_dir.z}},
                                        {"rim_radius_m", c.rim_radius_m},
                                        {"shaft_radius_m", c.shaft_radius_m},
                                        {"trough_radius_m", c.trough_radius_m},
                                        {"u_trough", c.u_trough},
                                        {"particle_radius_m", c.particle_radius_m},
                                        {"screw_mesh_index", ex.deck.screw_mesh_index}}}};
  const std::string info = a.dir + "/case.json";
  std::ofstream f(info);
  if (!(f << j.dump(2) << "\n")) throw dem::IoFailure(info + ": cannot write");
  for (const auto& file : ex.deck.files) std::printf("wrote %s\n", file.c_str());
  std::printf("wrote %s\n", info.c_str());
  for (const auto& d : ex.deck.differences) std::printf("differs: %s\n", d.c_str());
  std::printf("%zu particles, %llu steps of %.6g s from t = %.6g s; run it: (cd %s && liggghts -in in.auger)\n",
              ex.particles, static_cast<unsigned long long>(ex.deck.steps), ex.dt_s, ex.start_s, a.dir.c_str());
}

}  // namespace

void register_export_commands(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  auto* sub = app.add_subcommand("export", "write a scenario for another DEM code");
  sub->require_subcommand(1);
  auto* liggghts =
      sub->add_subcommand("liggghts", "a LIGGGHTS 3.8 deck of the same case, from the state where the screw starts");
  liggghts->add_option("scenario", a->scenario, "scenario .toml (ref160 or periodic_section)")->required();
  liggghts->add_option("-o,--output", a->dir, "folder for the deck, data file, meshes and case.json")->required();
  liggghts->add_option("--warmup-s", a->warmup_s, "warm-up time, s");
  liggghts->add_option("--measure-s", a->measure_s, "measurement time, s");
  liggghts->add_option("--speed-rpm", a->speed_rpm, "screw speed, rpm");
  liggghts->add_option("--contacts-every-steps", a->contacts_every,
                       "also dump the screw's contacts (contacts.dump) this often; 0: none");
  liggghts->callback([a] { run_export(*a); });
}

}  // namespace auger::dem_cli
