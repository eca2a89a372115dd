// One grid point of `auger-dem sweep` (conveyor_case.hpp): the [case] table read and checked, the
// REF-160, periodic-section or hopper-conveyor run to steady state, and its table row (Q, P
// scaled to the table's length, fill, eta_v, energy per tonne and their standard errors).
#include "auger/dem/scenario/conveyor_case.hpp"

#include "auger/dem/errors.hpp"
#include "auger/dem/core/run_limits.hpp"

#include <cmath>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "auger/dem/scenario/ref160.hpp"
#include "auger/dem/scenario/section_run.hpp"
#include "auger/estimator/efficiency.hpp"
#include "auger/units.hpp"
#include "scenario/conveyor_toml.hpp"

namespace auger::dem {

namespace {

std::string key_error(const SweepSpec& spec, const std::string& key, const std::string& what) {
  return spec.source + ": [case] " + key + " " + what;
}

double number(const SweepSpec& spec, const toml::table& t, const char* key, double fallback) {
  const toml::node* n = t.get(key);
  if (n == nullptr) return fallback;
  if (!n->is_number()) throw BadInput<std::runtime_error>(key_error(spec, key, "must be a number"));
  return *n->value<double>();
}

void check_ref160_grid(const SweepSpec& spec, const SweepCase& c) {
  if (std::abs(c.D_mm - 160.0) > 1e-9 || std::abs(c.d_mm - 70.0) > 1e-9 || std::abs(c.s_mm - 75.0) > 1e-9) {
    std::ostringstream os;
    os << spec.source << ": [case] kind \"ref160\" has one geometry (D 160, d 70, s 75 mm); the grid asks for D "
       << c.D_mm << ", d " << c.d_mm << ", s " << c.s_mm;
    throw BadInput<std::runtime_error>(os.str());
  }
}

}  // namespace

ConveyorCase read_conveyor_case(const SweepSpec& spec) {
  toml::table t;
  try {
    t = toml::parse(spec.case_toml, spec.source);
  } catch (const toml::parse_error& e) {
    throw BadInput<std::runtime_error>(spec.source + ": [case]: " + std::string(e.description()));
  }
  ConveyorCase c;
  c.kind = spec.case_kind;
  c.bulk_density_kg_m3 = ConveyorMaterial{}.bulk_density_kg_m3;  // the REF-160 start state's
  if (c.kind == "periodic_section" || c.kind == "hopper_conveyor") {
    // Every key is checked here, before any case runs; the runner reads them again per case.
    const tomlkeys::Keys k(t, spec.source, "[case]");
    if (c.kind == "periodic_section") {
      const PeriodicSectionSpec s = periodic_section_from_case(k, !spec.fill_set.empty());
      c.threads = s.threads;
      c.bulk_density_kg_m3 = s.material.bulk_density_kg_m3;
      c.steady = s.steady;
    } else {
      if (!spec.fill_set.empty())
        throw BadInput<std::runtime_error>(spec.source + ": [grid] fill_set does not apply to hopper_conveyor (its fill follows "
                                                         "from the loop mass)");
      const HopperConveyorSpec s = hopper_conveyor_from_case(k);
      c.threads = s.threads;
      c.bulk_density_kg_m3 = s.material.bulk_density_kg_m3;
      c.steady = s.steady;
    }
    return c;
  }
  static const std::set<std::string> known = {"kind", "case_dir", "threads", "sample_every_steps", "dt_s",
                                              "block_s", "window_blocks", "rel_tol", "target_rel_se",
                                              "min_warmup_s", "min_measure_s", "max_s", "batches"};
  for (const auto& [k, v] : t)
    if (!known.count(std::string(k.str())))
      throw BadInput<std::runtime_error>(key_error(spec, std::string(k.str()), "is not a known key"));
  if (c.kind != "ref160")
    throw BadInput<std::runtime_error>(key_error(spec, "kind", "'" + c.kind +
                                                                   "' is not a known case kind (ref160, periodic_section, "
                                                                   "hopper_conveyor)"));
  if (const toml::node* n = t.get("case_dir")) {
    if (!n->is_string()) throw BadInput<std::runtime_error>(key_error(spec, "case_dir", "must be a string"));
    c.case_dir = *n->value<std::string>();
  }
  c.threads = static_cast<int>(number(spec, t, "threads", 0));
  c.sample_every_steps = static_cast<std::uint64_t>(number(spec, t, "sample_every_steps", 10));
  c.dt_s = number(spec, t, "dt_s", 0.0);
  check_dt(c.dt_s, spec.source + ": [case]");
  check_threads(c.threads, spec.source + ": [case]");
  SteadyStateOptions& s = c.steady;
  s.block_s = number(spec, t, "block_s", 0.1);
  s.window_blocks = static_cast<std::size_t>(number(spec, t, "window_blocks", 10));
  s.rel_tol = number(spec, t, "rel_tol", 0.03);
  s.target_rel_se = number(spec, t, "target_rel_se", 0.01);
  s.min_warmup_s = number(spec, t, "min_warmup_s", 0.5);
  s.min_measure_s = number(spec, t, "min_measure_s", 1.0);
  s.max_s = number(spec, t, "max_s", 8.0);
  s.batches = static_cast<std::size_t>(number(spec, t, "batches", 8));
  // Torque and power near zero at rest: absolute floors keep the tests meaningful there.
  s.abs_tol = {0.01, 0.05, 0.05};
  s.abs_se = {0.002, 0.01, 0.01};
  try {
    validate(s, kSectionChannels);
  } catch (const std::invalid_argument& e) {
    rethrow_as_input(e, spec.source + ": [case] " + e.what());
  }
  return c;
}

namespace {

// A steady run as a table row: power scaled from the simulated screw length to L_m.
CaseResult row_of(const SweepSpec& spec, const SweepCase& sc, const SteadyStateResult& steady, double section_m,
                  double fill, std::uint64_t steps, double max_s, double bulk_density_kg_m3) {
  if (!steady.settled)
    throw std::runtime_error("case D " + std::to_string(sc.D_mm) + " s " + std::to_string(sc.s_mm) + " n " +
                             std::to_string(sc.n_rpm) + " rpm did not reach steady state in " + std::to_string(max_s) +
                             " s (raise [case] max_s)");
  const double scale = spec.length_m / section_m;
  const auto& ch = steady.channels;
  CaseResult out;
  out.Q_tph = kg_s_to_tph(ch[kFlow].mean);
  out.Q_std_tph = kg_s_to_tph(ch[kFlow].stderr_);
  out.P_kW = W_to_kW(ch[kPower].mean * scale);
  out.P_std_kW = W_to_kW(ch[kPower].stderr_ * scale);
  out.fill = fill;
  out.fill_std = 0.0;
  out.run_s = steady.total_s;
  out.steps = static_cast<double>(steps);
  const double full_kg_s =
      plug_flow_kg_s(bulk_density_kg_m3, mm_to_m(sc.D_mm), mm_to_m(sc.d_mm), mm_to_m(sc.s_mm), sc.n_rpm / 60.0);
  // A table holds finite numbers only: at rest (no advance) eta_v is 0, and where no flow comes
  // out the energy per tonne is undefined and written as 0 (tables/schema.md).
  if (full_kg_s > 0.0) {
    out.eta_v = ch[kFlow].mean / full_kg_s;
    out.eta_v_std = ch[kFlow].stderr_ / full_kg_s;
  }
  if (ch[kFlow].mean > 0.0) {
    // The section's power over its flow (J/kg), for L_m: kWh/t.
    const SeriesStats e = steady.ratio(kPower, kFlow);
    out.E_kWh_per_t = J_per_kg_to_kWh_per_t(e.mean * scale);
    out.E_std_kWh_per_t = J_per_kg_to_kWh_per_t(e.stderr_ * scale);
  }
  return out;
}

CaseResult row_of(const SweepSpec& spec, const SweepCase& sc, const ConveyorResult& r, double max_s,
                  double bulk_density_kg_m3) {
  // Fill measured: mass present / (bulk density x free volume).
  return row_of(spec, sc, r.steady, r.section_length_m, r.fill_measured, r.steps, max_s, bulk_density_kg_m3);
}

toml::table case_table(const SweepSpec& spec) {
  try {
    return toml::parse(spec.case_toml, spec.source);
  } catch (const toml::parse_error& e) {
    throw BadInput<std::runtime_error>(spec.source + ": [case]: " + std::string(e.description()));
  }
}

template <class Spec>
void set_grid_point(Spec& s, const SweepCase& sc) {
  s.geometry.D_m = mm_to_m(sc.D_mm);
  s.geometry.d_m = mm_to_m(sc.d_mm);
  s.geometry.s_m = mm_to_m(sc.s_mm);
  s.speed_rpm = sc.n_rpm;
  s.outputs.prefix.clear();
}

}  // namespace

CaseResult run_conveyor_case(const SweepSpec& spec, const SweepCase& sc, std::ostream& progress) {
  const ConveyorCase cc = read_conveyor_case(spec);
  if (cc.kind == "periodic_section") {
    const toml::table t = case_table(spec);
    PeriodicSectionSpec s = periodic_section_from_case(tomlkeys::Keys(t, spec.source, "[case]"), !spec.fill_set.empty());
    set_grid_point(s, sc);
    if (!spec.fill_set.empty()) s.fill = sc.fill_set;
    return row_of(spec, sc, run_periodic_section(s, progress), s.steady.max_s, cc.bulk_density_kg_m3);
  }
  if (cc.kind == "hopper_conveyor") {
    const toml::table t = case_table(spec);
    HopperConveyorSpec s = hopper_conveyor_from_case(tomlkeys::Keys(t, spec.source, "[case]"));
    set_grid_point(s, sc);
    return row_of(spec, sc, run_hopper_conveyor(s, progress), s.steady.max_s, cc.bulk_density_kg_m3);
  }
  check_ref160_grid(spec, sc);
  Ref160Options o;
  o.case_dir = cc.case_dir.empty() ? find_ref160_dir() : cc.case_dir;
  o.omega_rad_s = -rpm_to_rad_s(sc.n_rpm);  // REF-160 conveys toward +x turning about -x
  if (cc.dt_s > 0) o.dt_s = cc.dt_s;
  o.threads = cc.threads;
  Ref160System sys = make_ref160(o);

  SectionRunOptions ro;
  ro.section_length_m = Ref160::kPeriod_m;
  ro.screw_wall = sys.screw_wall;
  ro.sample_every_steps = cc.sample_every_steps;
  ro.steady = cc.steady;
  std::ostringstream label;
  label << "  [n " << sc.n_rpm << " rpm] ";
  ro.label = label.str();
  const SectionRunResult r = run_section_to_steady_state(*sys.system, ro, progress);
  progress << ro.label << r.steady.describe({"Q", "torque", "power"}) << "\n";
  // The closed tube stays as full as its settled start state: fill 1 by definition.
  return row_of(spec, sc, r.steady, Ref160::kPeriod_m, 1.0, r.steps, cc.steady.max_s, cc.bulk_density_kg_m3);
}

}  // namespace auger::dem
