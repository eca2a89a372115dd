// `auger-dem run` on a scenario file: its kind read, the matching runner called, and what it
// measured put into the lines the command prints.
#include "auger/dem/scenario/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/scenario/scenario.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "scenario/conveyor_toml.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

namespace {

SystemConfig::MeshContacts mesh_contacts_rule(const std::string& name) {
  if (name == "nearest") return SystemConfig::MeshContacts::kNearest;
  if (name == "per_facet") return SystemConfig::MeshContacts::kPerFacet;
  throw BadInput<std::invalid_argument>("mesh contacts '" + name + "': must be nearest or per_facet");
}

template <class Spec>
void apply(const ScenarioOverrides& o, Spec& s) {
  if (o.speed_rpm > -1e299) s.speed_rpm = o.speed_rpm;
  if (o.threads >= 0) s.threads = o.threads;
  if (o.warmup_s >= 0) s.steady.min_warmup_s = o.warmup_s;
  if (o.measure_s > 0) {
    // A fixed window: no trend test (any window counts as flat), blocks short enough for it.
    s.steady.min_measure_s = o.measure_s;
    s.steady.window_blocks = 4;
    s.steady.block_s = std::min(s.steady.block_s, 0.25 * o.measure_s);
    // The onset is the second half of the first window after the warm-up: two blocks late.
    s.steady.max_s = s.steady.min_warmup_s + o.measure_s + 2.0 * s.steady.block_s + 1e-9;
    s.steady.rel_tol = 1e6;
  }
  if (!o.mesh_contacts.empty()) s.mesh_contacts = mesh_contacts_rule(o.mesh_contacts);
  if (!o.contacts.empty()) {
    s.outputs.contacts = o.contacts;
    s.outputs.contacts_every_steps = o.contacts_every_steps;
  }
  if (!o.csv.empty()) {
    s.outputs.prefix = o.csv;
    if (o.csv.size() > 4 && o.csv.compare(o.csv.size() - 4, 4, ".csv") == 0) s.outputs.prefix.resize(o.csv.size() - 4);
  }
  if (!o.checkpoint.empty()) s.outputs.checkpoint = o.checkpoint;
  if (o.checkpoint_every_s >= 0.0) s.outputs.checkpoint_every_s = o.checkpoint_every_s;
  if (o.stop_at_s >= 0.0) s.outputs.stop_at_s = o.stop_at_s;
  if constexpr (std::is_same_v<Spec, PeriodicSectionSpec>) {
    s.restart = o.restart;
  } else if (!o.restart.empty() || !s.outputs.checkpoint.empty() || o.stop_at_s >= 0.0) {
    throw BadInput<std::invalid_argument>("checkpoint, restart and stop-at are not available for a hopper conveyor yet");
  }
}

void common_lines(const ConveyorResult& r, double length_m, std::vector<std::string>& out,
                  std::size_t schedule_steps = 0) {
  const auto& ch = r.steady.channels;
  out.push_back(format_text("free volume %.6g m3, poured %.6g kg of %.6g kg in %d layers", r.free_volume_m3,
                            r.pour.mass_kg, r.target_mass_kg, r.pour.layers));
  out.push_back(format_text("particles %.0f, steps %.0f, wall %.1f s, fill measured %.4f",
                            static_cast<double>(r.particles), static_cast<double>(r.steps), r.wall_s, r.fill_measured));
  if (schedule_steps > 0) {  // a schedule's result is its record
    out.push_back(format_text("ran a speed schedule of %.0f steps", static_cast<double>(schedule_steps)));
    return;
  }
  out.push_back(std::string(r.steady.settled ? "steady" : "NOT steady") +
                format_text(" from t = %.3f s over %.3f s", r.steady.onset_s, r.steady.measure_s) +
                (r.steady.precise ? "" : " (standard-error target not reached)"));
  if (ch.size() >= 3) {
    out.push_back(format_text("Q = %.4f +- %.4f t/h", kg_s_to_tph(ch[0].mean), kg_s_to_tph(ch[0].stderr_)));
    out.push_back(format_text("torque = %.4f +- %.4f N m, power = %.3f +- %.3f W", ch[1].mean, ch[1].stderr_,
                              ch[2].mean, ch[2].stderr_));
    out.push_back(format_text("power per length %.4f W/m over %.4f m of screw", ch[2].mean / length_m, length_m));
  }
}

}  // namespace

std::string scenario_file_kind(const std::string& path) {
  return tomlkeys::case_kind(tomlkeys::parse_file(path), path);
}

std::vector<std::string> run_scenario_file(const std::string& path, const ScenarioOverrides& o, std::ostream& progress) {
  const toml::table root = tomlkeys::parse_file(path);
  const std::string kind = tomlkeys::case_kind(root, path);
  std::vector<std::string> out;
  if (kind == "general") {
    const GeneralScenario sc = load_general_scenario(path);
    const GeneralRunSummary s = run_general_scenario(sc, o, progress);
    out.push_back(format_text("particles %.0f at the start, %.0f at the end; steps %.0f, simulated %.4f s",
                              double(s.particles_start), double(s.particles_end), double(s.steps), s.simulated_s));
    out.push_back(format_text("wall %.1f s; rms speed at the end %.4g m/s; mass added %.6g kg, removed %.6g kg",
                              s.wall_s, s.rms_speed_end_m_s, s.ledger.added_kg, s.ledger.removed_kg));
    for (std::size_t w = 0; w < s.torque_N_m.size(); ++w)
      out.push_back("wall '" + sc.torque_walls[w] + "': " +
                    format_text("torque %.4f +- %.4f N m, power %.4f +- %.4f W", s.torque_N_m[w].mean,
                                s.torque_N_m[w].stderr_, s.power_W[w].mean, s.power_W[w].stderr_));
    for (std::size_t w = 0; w < s.force_N.size(); ++w) {
      const auto& f = s.force_N[w];
      out.push_back("wall '" + sc.force_walls[w] + "': " +
                    format_text("force (%.4g +- %.2g, %.4g +- %.2g, %.4g +- %.2g) N", f[0].mean, f[0].stderr_,
                                f[1].mean, f[1].stderr_, f[2].mean, f[2].stderr_));
      if (std::isfinite(s.normal_N[w].mean))
        out.push_back("wall '" + sc.force_walls[w] + "': " +
                      format_text("normal %.4g +- %.2g N, tangential %.4g +- %.2g N, tangential / normal %.4f +- %.4f",
                                  s.normal_N[w].mean, s.normal_N[w].stderr_, s.tangential_N[w].mean,
                                  s.tangential_N[w].stderr_, s.tangential_over_normal[w].mean,
                                  s.tangential_over_normal[w].stderr_));
    }
    for (std::size_t q = 0; q < s.plane_flow_kg_s.size(); ++q)
      out.push_back("flow plane '" + sc.flow_planes[q].name +
                    "': " + format_text("%.5f +- %.5f kg/s", s.plane_flow_kg_s[q].mean, s.plane_flow_kg_s[q].stderr_));
    for (std::size_t i = 0; i < s.outlet_mass_kg.size(); ++i)
      out.push_back("outlet '" + sc.outlets[i].name + "': " + format_text("%.6g kg removed", s.outlet_mass_kg[i]));
    for (const auto& f : s.files) out.push_back("wrote " + f);
  } else if (kind == "periodic_section") {
    PeriodicSectionSpec s = periodic_section_from_file(root, path);
    apply(o, s);
    const ConveyorResult r = run_periodic_section(s, progress);
    common_lines(r, r.section_length_m, out);
    for (const auto& f : r.files) out.push_back("wrote " + f);
  } else if (kind == "hopper_conveyor") {
    HopperConveyorSpec s = hopper_conveyor_from_file(root, path);
    apply(o, s);
    const ConveyorResult r = run_hopper_conveyor(s, progress);
    common_lines(r, r.section_length_m, out, s.schedule.size());
    out.push_back(
        format_text("loop: %.6g kg poured; at the end %.6g kg present + %.6g kg in transit; max error %.3g kg",
                    r.loop_mass_kg, r.present_kg, r.in_transit_kg, r.max_loop_error_kg));
    out.push_back(format_text("outlet took %.6g kg, the hopper got %.6g kg back; hopper level %.4f", r.outlet_mass_kg,
                              r.returned_mass_kg, r.hopper_level));
    for (std::size_t k = 0; k < r.plane_flow_kg_s.size(); ++k)
      out.push_back(format_text("Q through x = %.4f m: %.4f +- %.4f t/h", r.plane_x_m[k],
                                kg_s_to_tph(r.plane_flow_kg_s[k].mean), kg_s_to_tph(r.plane_flow_kg_s[k].stderr_)));
    for (const auto& f : r.files) out.push_back("wrote " + f);
  } else if (kind == "ref160") {
    throw std::invalid_argument(path + ": kind ref160 runs through run_scenario (scenario.hpp)");
  } else {
    throw BadInput<std::runtime_error>(path + ": [case] kind '" + kind +
                                       "' is not known (ref160, general, periodic_section, hopper_conveyor)");
  }
  return out;
}

std::string check_scenario_file(const std::string& path) {
  const toml::table root = tomlkeys::parse_file(path);
  const std::string kind = tomlkeys::case_kind(root, path);
  if (kind == "general") {
    load_general_scenario(path);
  } else if (kind == "periodic_section") {
    periodic_section_from_file(root, path);
  } else if (kind == "hopper_conveyor") {
    hopper_conveyor_from_file(root, path);
  } else if (kind == "ref160") {
    load_scenario(path);
  } else {
    throw BadInput<std::runtime_error>(path + ": [case] kind '" + kind +
                                       "' is not known (ref160, general, periodic_section, hopper_conveyor)");
  }
  return kind;
}

ExportedCase export_scenario_liggghts(const std::string& path, const ScenarioOverrides& o, const std::string& dir,
                                      std::ostream& progress) {
  const toml::table root = tomlkeys::parse_file(path);
  ExportedCase ex;
  ex.kind = tomlkeys::case_kind(root, path);
  LiggghtsDeckOptions d;
  d.dir = dir;
  d.title = ex.kind + " case of " + path;
  std::unique_ptr<System> sys;
  if (ex.kind == "ref160") {
    Scenario sc = load_scenario(path);
    if (o.speed_rpm > -1e299) sc.speed_rpm = o.speed_rpm;
    if (o.warmup_s >= 0) sc.warmup_s = o.warmup_s;
    if (o.measure_s > 0) sc.measure_s = o.measure_s;
    Ref160System c = make_ref160(ref160_options(sc));
    sys = std::move(c.system);
    d.screw_wall = c.screw_wall;
    d.flow_length_m = Ref160::kPeriod_m;
    d.sample_every_steps = sc.sample_every_steps;
    ex.census.rim_radius_m = Ref160::kFlightRadius_m;
    ex.census.shaft_radius_m = Ref160::kShaftRadius_m;
    ex.census.trough_radius_m = Ref160::kTubeRadius_m;
    ex.census.particle_radius_m = Ref160::kParticleRadius_m;
    ex.speed_rpm = sc.speed_rpm;
    ex.warmup_s = sc.warmup_s;
    ex.run_s = sc.warmup_s + sc.measure_s;
  } else if (ex.kind == "periodic_section") {
    PeriodicSectionSpec s = periodic_section_from_file(root, path);
    apply(o, s);
    PourReport pour;
    ConveyorSystem cs = prepare_periodic_section(s, pour, progress);
    sys = std::move(cs.system);
    d.screw_wall = cs.screw_wall;
    d.flow_length_m = cs.section_length_m;
    d.sample_every_steps = s.sample_every_steps;
    const ConveyorGeometry& g = s.geometry;
    ex.census.rim_radius_m = 0.5 * g.D_m;
    ex.census.shaft_radius_m = 0.5 * g.d_m;
    ex.census.trough_radius_m = g.trough_radius_m();
    ex.census.u_trough = g.trough == ConveyorGeometry::Trough::kUTrough;
    const SizeDistribution& sz = s.material.sizes;
    ex.census.particle_radius_m = sz.smallest_m() == sz.largest_m() ? sz.largest_m() : 0.0;
    ex.speed_rpm = s.speed_rpm;
    ex.warmup_s = s.steady.min_warmup_s;
    ex.run_s = s.steady.max_s;
  } else if (ex.kind == "hopper_conveyor") {
    throw BadInput<std::invalid_argument>(path + ": export liggghts: a hopper conveyor's closed loop (an outlet whose mass an inlet "
                                                 "inserts again) cannot be said in LIGGGHTS 3.8; not exported");
  } else {
    throw BadInput<std::invalid_argument>(path + ": export liggghts: kind '" + ex.kind +
                                          "' is not exported (ref160, periodic_section)");
  }
  d.run_s = ex.run_s;
  if (!o.contacts.empty()) d.contacts_every_steps = o.contacts_every_steps;
  const RotatingMesh& screw = sys->mesh(d.screw_wall);
  ex.census.axis_point = screw.axis_point;
  ex.census.axis_dir = screw.axis_dir;
  ex.start_s = sys->time_s();
  ex.deck = write_liggghts_deck(*sys, d);
  ex.dt_s = sys->dt_s();
  ex.section_length_m = d.flow_length_m;
  ex.particles = sys->particles().size();
  return ex;
}

}  // namespace auger::dem
