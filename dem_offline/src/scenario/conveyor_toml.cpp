// The conveyor kinds' keys read from TOML (conveyor_toml.hpp): a scenario file's [case],
// [material], [pour], [run] and [output] tables, or a sweep's flat [case] table; unknown keys
// are refused.
#include "scenario/conveyor_toml.hpp"

#include <set>
#include <stdexcept>
#include <vector>

#include "auger/dem/errors.hpp"
#include "auger/units.hpp"
#include "scenario/scenario_parts.hpp"

namespace auger::dem {

namespace {

using tomlkeys::Keys;
using Names = std::vector<const char*>;

const Names kGeometry = {"D_mm", "d_mm", "s_mm", "thickness_mm", "hand", "trough", "clearance_mm", "side_height_mm",
                         "inclination_deg", "segments_per_turn", "radial_divisions"};
const Names kSection = {"pitches", "fill", "speed_rpm", "mesh_contacts"};
const Names kHopper = {"turns", "s_end_mm", "D_end_mm", "total_mass_kg", "scale", "speed_rpm", "schedule_rpm",
                       "schedule_step_s", "hopper_pitches", "hopper_top_mm", "hopper_height_mm", "discharge_mm",
                       "planes", "feed_every_steps", "mesh_contacts"};
const Names kMaterial = {"density_kg_m3", "shear_modulus_Pa", "poisson", "wall_shear_modulus_Pa", "wall_poisson",
                         "restitution", "friction", "rolling_friction", "rolling_model", "rolling_damping",
                         "cohesion_model", "cohesion_energy_density_J_m3", "wall_restitution", "wall_friction",
                         "wall_rolling_friction", "trough_restitution", "trough_friction",
                         "trough_rolling_friction", "bulk_density_kg_m3", "radius_m", "radius_min_m", "radius_max_m",
                         "radii_m", "mass_fractions"};
const Names kPour = {"settle_speed_m_s", "min_settle_s", "max_settle_s", "max_layers", "seed", "drop_speed_m_s"};
const Names kRun = {"threads", "dt_s", "rayleigh_fraction", "max_overlap_fraction", "sample_every_steps", "block_s",
                    "window_blocks", "rel_tol", "target_rel_se", "min_warmup_s", "min_measure_s", "max_s", "batches"};
const Names kOutput = {"prefix", "png", "fill_bins", "velocity_ny", "velocity_nz", "velocity_x_lo_mm",
                       "velocity_x_hi_mm", "checkpoint", "checkpoint_every_s"};

void allow(const Keys& k, std::initializer_list<const Names*> lists, std::initializer_list<const char*> more = {}) {
  std::set<std::string> known(more.begin(), more.end());
  for (const Names* l : lists) known.insert(l->begin(), l->end());
  for (const auto& [name, node] : k.raw())
    if (!known.count(std::string(name.str())))
      throw BadInput<std::runtime_error>(k.file() + ":" + std::to_string(node.source().begin.line) + ": unknown key '" +
                                         std::string(name.str()) + "' in " + k.section());
}

void read_geometry(const Keys& k, ConveyorGeometry& g, const char* default_trough, bool need_dds) {
  if (need_dds) {
    g.D_m = mm_to_m(k.positive("D_mm"));
    g.d_m = mm_to_m(k.positive("d_mm"));
    g.s_m = mm_to_m(k.positive("s_mm"));
  }
  g.thickness_m = mm_to_m(k.positive("thickness_mm", 5.0));
  g.hand = k.choice("hand", "right", {"right", "left"}) == "right" ? Hand::kRight : Hand::kLeft;
  g.trough = k.choice("trough", default_trough, {"tube", "u_trough"}) == "tube" ? ConveyorGeometry::Trough::kTube
                                                                                 : ConveyorGeometry::Trough::kUTrough;
  g.clearance_m = mm_to_m(k.number("clearance_mm", 5.0));
  if (g.clearance_m < 0) k.fail("clearance_mm", "must be >= 0");
  g.side_height_m = k.has("side_height_mm") ? mm_to_m(k.number("side_height_mm")) : -1.0;
  g.inclination_deg = k.number("inclination_deg", 0.0);
  g.segments_per_turn = static_cast<int>(k.integer("segments_per_turn", 90, 8));
  g.radial_divisions = static_cast<int>(k.integer("radial_divisions", 9, 1));
  if (need_dds && !(g.D_m > g.d_m)) k.fail("D_mm", "must be larger than d_mm");
  if (need_dds && !(g.s_m > g.thickness_m)) k.fail("s_mm", "must be larger than thickness_mm");
}

void read_material(const Keys& k, ConveyorMaterial& m) {
  m.particle.density_kg_m3 = k.positive("density_kg_m3", m.particle.density_kg_m3);
  m.particle.shear_modulus = k.positive("shear_modulus_Pa", m.particle.shear_modulus);
  m.particle.poisson = k.number("poisson", m.particle.poisson);
  m.wall.shear_modulus = k.positive("wall_shear_modulus_Pa", m.wall.shear_modulus);
  m.wall.poisson = k.number("wall_poisson", m.wall.poisson);
  pair_from_toml(k, m.particle_particle);
  m.particle_wall.restitution = k.number("wall_restitution", m.particle_wall.restitution);
  m.particle_wall.friction = k.number("wall_friction", m.particle_wall.friction);
  m.particle_wall.rolling_friction = k.number("wall_rolling_friction", m.particle_wall.rolling_friction);
  m.particle_wall.rolling_model = m.particle_particle.rolling_model;
  // The trough apart from the screw: its own values where given, the screw's elsewhere.
  if (k.has("trough_restitution") || k.has("trough_friction") || k.has("trough_rolling_friction")) {
    PairProperties t = m.particle_wall;
    t.restitution = k.number("trough_restitution", t.restitution);
    t.friction = k.number("trough_friction", t.friction);
    t.rolling_friction = k.number("trough_rolling_friction", t.rolling_friction);
    m.particle_trough = t;
  }
  m.bulk_density_kg_m3 = k.positive("bulk_density_kg_m3", m.bulk_density_kg_m3);
  m.sizes = sizes_from_toml(k, 0.003);
  try {  // the pairs' checks, early and with the file's line
    MaterialTable t;
    const auto a = t.add(m.particle), b = t.add(m.wall);
    t.set_pair(a, a, m.particle_particle);
    t.set_pair(a, b, m.particle_wall);
    if (m.particle_trough) t.set_pair(a, b, *m.particle_trough);
  } catch (const std::invalid_argument& e) {
    k.fail("friction", std::string(": ") + e.what(), e);
  }
}

void read_pour(const Keys& k, PourOptions& p) {
  p.settle_speed_m_s = k.positive("settle_speed_m_s", p.settle_speed_m_s);
  p.min_settle_s = k.number("min_settle_s", p.min_settle_s);
  p.max_settle_s = k.positive("max_settle_s", p.max_settle_s);
  p.max_layers = static_cast<int>(k.integer("max_layers", p.max_layers, 1));
  p.seed = static_cast<std::uint64_t>(k.integer("seed", static_cast<std::int64_t>(p.seed)));
  p.drop_speed_m_s = k.number("drop_speed_m_s", p.drop_speed_m_s);
}

template <class Spec>
void read_run(const Keys& k, Spec& s, double abs_flow_kg_s) {
  s.threads = k.threads("threads");
  s.dt_s = k.dt("dt_s");
  s.rayleigh_fraction = k.rayleigh_fraction("rayleigh_fraction", 0.2);
  s.max_overlap_fraction = k.positive("max_overlap_fraction", 0.3);
  s.sample_every_steps = static_cast<std::uint64_t>(k.integer("sample_every_steps", 10, 1));
  SteadyStateOptions& o = s.steady;
  o.block_s = k.positive("block_s", 0.1);
  o.window_blocks = static_cast<std::size_t>(k.integer("window_blocks", 10, 4));
  o.rel_tol = k.positive("rel_tol", 0.03);
  o.target_rel_se = k.positive("target_rel_se", 0.01);
  o.min_warmup_s = k.number("min_warmup_s", 0.5);
  o.min_measure_s = k.number("min_measure_s", 1.0);
  o.max_s = k.positive("max_s", 8.0);
  o.batches = static_cast<std::size_t>(k.integer("batches", 8, 1));
  // Flow, torque and power near zero (a slow or empty screw): absolute floors.
  o.abs_tol = {abs_flow_kg_s, 0.05, 0.05};
  o.abs_se = {0.2 * abs_flow_kg_s, 0.01, 0.01};
  try {
    validate(o, 3);
  } catch (const InvalidSteadyState& e) {
    k.fail(e.field.c_str(), std::string(": ") + e.what());
  }
}

void read_output(const Keys& k, ConveyorOutputs& o) {
  o.prefix = k.string("prefix", "");
  o.png = k.boolean("png", true);
  o.fill_bins = static_cast<std::size_t>(k.integer("fill_bins", 15, 1));
  o.velocity_ny = static_cast<std::size_t>(k.integer("velocity_ny", 24, 1));
  o.velocity_nz = static_cast<std::size_t>(k.integer("velocity_nz", 24, 1));
  o.velocity_x_lo_m = mm_to_m(k.number("velocity_x_lo_mm", 0.0));
  o.velocity_x_hi_m = mm_to_m(k.number("velocity_x_hi_mm", -1.0));
  o.checkpoint = k.string("checkpoint", "");
  o.checkpoint_every_s = k.number("checkpoint_every_s", 0.0);
  if (!(o.checkpoint_every_s >= 0.0)) k.fail("checkpoint_every_s", "must be >= 0");
}

SystemConfig::MeshContacts read_mesh_contacts(const Keys& k) {
  return k.choice("mesh_contacts", "nearest", {"nearest", "per_facet"}) == "nearest" ? SystemConfig::MeshContacts::kNearest
                                                                                      : SystemConfig::MeshContacts::kPerFacet;
}

void read_section(const Keys& k, PeriodicSectionSpec& s, bool fill) {
  s.pitches = static_cast<int>(k.integer("pitches", 3, 1));
  if (fill) s.fill = k.positive("fill", 1.0);
  if (s.fill > 1.2) k.fail("fill", "must be at most 1.2 (a fraction of the free volume)");
  s.speed_rpm = k.number("speed_rpm", 50.0);
  s.mesh_contacts = read_mesh_contacts(k);
}

void read_hopper(const Keys& k, HopperConveyorSpec& s) {
  s.turns = k.positive("turns", 10.0);
  s.pitch_end_m = k.has("s_end_mm") ? mm_to_m(k.positive("s_end_mm")) : 0.0;
  s.outer_diameter_end_m = k.has("D_end_mm") ? mm_to_m(k.positive("D_end_mm")) : 0.0;
  s.total_mass_kg = k.positive("total_mass_kg", 150.0);
  s.scale = k.positive("scale", 1.0);
  s.speed_rpm = k.number("speed_rpm", s.speed_rpm);
  s.mesh_contacts = read_mesh_contacts(k);
  s.hopper_pitches = k.positive("hopper_pitches", 2.0);
  if (k.has("hopper_top_mm")) {
    const auto v = k.numbers("hopper_top_mm");
    if (v.size() != 2) k.fail("hopper_top_mm", "must be [x, y] in mm");
    s.hopper_top_x_m = mm_to_m(v[0]);
    s.hopper_top_y_m = mm_to_m(v[1]);
  }
  s.hopper_height_m = mm_to_m(k.number("hopper_height_mm", 0.0));
  s.discharge_m = k.has("discharge_mm") ? mm_to_m(k.number("discharge_mm")) : -1.0;
  s.planes = static_cast<std::size_t>(k.integer("planes", 3));
  s.feed_every_steps = static_cast<std::uint64_t>(k.integer("feed_every_steps", 100, 1));
  if (k.has("schedule_rpm") != k.has("schedule_step_s"))
    k.fail(k.has("schedule_rpm") ? "schedule_rpm" : "schedule_step_s",
           "needs schedule_rpm and schedule_step_s together");
  if (k.has("schedule_rpm")) {
    const double step = k.positive("schedule_step_s");
    for (double rpm : k.numbers("schedule_rpm")) s.schedule.push_back({step, rpm});
    if (s.schedule.empty()) k.fail("schedule_rpm", "must list at least one speed");
  }
}

// The optional tables of a scenario file; an absent table reads as empty.
struct Tables {
  toml::table empty;
  const toml::table* get(const Keys& top, const char* name) const {
    const toml::table* t = top.table(name);
    return t ? t : &empty;
  }
};

template <class Spec, class ReadCase>
Spec from_file(const toml::table& root, const std::string& file, const Names& kind_keys, const char* trough,
               ReadCase read_case) {
  const Keys top(root, file, "top level");
  top.allow({"case", "material", "pour", "run", "output"});
  Tables tb;
  const Keys c(*tb.get(top, "case"), file, "[case]"), m(*tb.get(top, "material"), file, "[material]"),
      p(*tb.get(top, "pour"), file, "[pour]"), r(*tb.get(top, "run"), file, "[run]"),
      o(*tb.get(top, "output"), file, "[output]");
  allow(c, {&kGeometry, &kind_keys}, {"kind"});
  allow(m, {&kMaterial});
  allow(p, {&kPour});
  allow(r, {&kRun});
  allow(o, {&kOutput});
  Spec s;
  read_geometry(c, s.geometry, trough, true);
  read_case(c, s);
  read_material(m, s.material);
  read_pour(p, s.pour);
  read_run(r, s, 0.01);
  read_output(o, s.outputs);
  return s;
}

}  // namespace

PeriodicSectionSpec periodic_section_from_file(const toml::table& root, const std::string& file) {
  return from_file<PeriodicSectionSpec>(root, file, kSection, "tube",
                                        [](const Keys& c, PeriodicSectionSpec& s) { read_section(c, s, true); });
}

HopperConveyorSpec hopper_conveyor_from_file(const toml::table& root, const std::string& file) {
  return from_file<HopperConveyorSpec>(root, file, kHopper, "u_trough", read_hopper);
}

PeriodicSectionSpec periodic_section_from_case(const Keys& k, bool fill_from_grid) {
  const Names section = fill_from_grid ? Names{"pitches"} : Names{"pitches", "fill"};
  Names geometry(kGeometry.begin() + 3, kGeometry.end());
  allow(k, {&geometry, &section, &kMaterial, &kPour, &kRun}, {"kind"});
  PeriodicSectionSpec s;
  read_geometry(k, s.geometry, "tube", false);
  read_section(k, s, !fill_from_grid);
  read_material(k, s.material);
  read_pour(k, s.pour);
  read_run(k, s, 0.01);
  return s;
}

HopperConveyorSpec hopper_conveyor_from_case(const Keys& k) {
  Names geometry(kGeometry.begin() + 3, kGeometry.end());
  Names hopper;
  for (const char* n : kHopper)
    if (std::string(n) != "speed_rpm" && std::string(n) != "schedule_rpm" && std::string(n) != "schedule_step_s")
      hopper.push_back(n);
  allow(k, {&geometry, &hopper, &kMaterial, &kPour, &kRun}, {"kind"});
  HopperConveyorSpec s;
  read_geometry(k, s.geometry, "u_trough", false);
  read_hopper(k, s);
  read_material(k, s.material);
  read_pour(k, s.pour);
  read_run(k, s, 0.01);
  return s;
}

}  // namespace auger::dem
