// The golden contact histories (contact_golden.hpp): each law's pair and scripted histories, the
// table of inputs and outputs step by step, and one row recomputed from its own inputs.
#include "contact_golden.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>
#include <variant>

#include "auger/units.hpp"

namespace auger::test::golden {

using namespace auger::dem;
using contact::ContactResult;
using contact::ContactState;
using contact::LawSlot;

const char* const kRegenerateCommand =
    "cmake --build build --target dem_golden_write && build/tests/golden/dem_golden_write --update-golden tests/golden "
    "--commit \"$(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo -dirty)\"";

namespace {

// A 3 mm REF-160 cement sphere on a steel wall (the engine's wall contact, core/forces.cpp:
// R* = R, m* = m, I* = I + m R^2 = 1.4 m R^2) at the REF-160 timestep.
const Material kSphere{"cement", 1675.0, 1.0e7, 0.25};
const Material kWall{"steel", 7800.0, 7.9e10, 0.3};
constexpr double kRadius_m = 3.0e-3;
constexpr double kDt_s = 2.66e-5;

double sphere_mass_kg() { return kSphere.density_kg_m3 * (4.0 / 3.0) * kPi * kRadius_m * kRadius_m * kRadius_m; }
double sphere_rolling_inertia() { return 1.4 * sphere_mass_kg() * kRadius_m * kRadius_m; }

// The histories; each law runs some of them (contact_goldens()).
History load_unload() {
  return {"load_unload",
          "head-on approach at 0.2 m/s from first touch (Hertz force and dashpot), 2 steps at rest, unloading at "
          "0.2 m/s to separation (the dashpot's pull leaves a negative normal force near the end), open steps",
          1e-7,
          {{8, 0.2}, {2, 0.0}, {12, -0.2}}};
}
History stick_slip() {
  Phase a{12, 0.0, 0.05}, b{12, 0.0, -0.05}, rest{3}, c{6, 0.0, 0.0, 0.05};
  return {"stick_slip",
          "constant overlap 2e-5 m, sliding at 0.05 m/s along t1: the tangential spring builds up (dashpot on), "
          "reaches mu F_n and slides (Coulomb cap, history scaled back); reversed: it unloads through zero and slides "
          "the other way; 3 steps at rest (the spring holds); sliding along t2: the capped spring turns",
          2e-5,
          {a, b, rest, c}};
}
History slide_unload() {
  Phase load{8, 0.1, 0.03, 0.02}, unload{10, -0.1, 0.03, 0.02}, again{5, 0.1, 0.03, 0.02};
  return {"slide_unload",
          "loading at 0.1 m/s while sliding at (0.03, 0.02) m/s, then unloading at 0.1 m/s while sliding: the cap "
          "falls under the spring, which slides back with it; separation, open steps (no force, history forgotten) "
          "and a new contact that starts from no history",
          1e-7,
          {load, unload, again}};
}
History turning() {
  Phase load{3, 0.0, 0.05}, turn{8, 0.0, 0.0, 0.01};
  turn.turn_rad = 0.02;
  return {"turning",
          "constant overlap 2e-5 m, the spring loaded along t1 for 3 steps, then the normal turns 0.02 rad a step "
          "toward t1 while sliding at 0.01 m/s along t2: the history is laid into each new tangent plane at its length",
          2e-5,
          {load, turn}};
}
History roll_elastic() {
  Phase roll{6}, stop{2}, back{3};
  roll.wr1_rad_s = 20.0;
  back.wr1_rad_s = -20.0;
  return {
      "roll_elastic",
      "constant overlap 2e-5 m, rolling at 20 rad/s about t1: CDT at its constant torque, the EPSD spring under "
      "its cap (with its damping); stopped: no CDT torque (|w| <= 1e-12), the EPSD spring holds; reversed at 20 rad/s",
      2e-5,
      {roll, stop, back}};
}
History roll_cap() {
  Phase load{8, 0.1}, roll{8}, twist{3}, both{3}, unload{18, -0.05};
  load.wr2_rad_s = roll.wr2_rad_s = both.wr2_rad_s = unload.wr2_rad_s = 150.0;
  twist.twist_rad_s = both.twist_rad_s = 100.0;
  return {
      "roll_cap",
      "approach at 0.1 m/s from first touch while rolling at 150 rad/s about t2, then rolling at constant overlap: "
      "the damped EPSD torque is clipped at mu_r R* F_n, then the spring reaches the cap and rolls on it (plastic); "
      "twisting only (100 rad/s about n): CDT resists it, its LIGGGHTS form and EPSD do not; rolling and twisting; "
      "unloading at 0.05 m/s while rolling: the cap falls with F_n, the dashpot's pull leaves none and EPSD "
      "forgets its spring; open steps",
      1e-7,
      {load, roll, twist, both, unload}};
}
History cohesive_hold() {
  Phase slide{4, 0.0, 0.01};
  return {"cohesive_hold",
          "a small overlap 5e-7 m at which cohesion outweighs the Hertz force (a net pull, F_n < 0); sliding at "
          "0.01 m/s: the Coulomb cap stays mu times the Hertz force (cohesion does not lower it, registry.hpp), "
          "reached in the first step",
          5e-7,
          {slide}};
}

PairProperties pair_of(const char* rolling, double mu_r, double rolling_damping, const char* cohesion, double k) {
  PairProperties p;
  p.restitution = 0.5;
  p.friction = 0.4;
  p.rolling_friction = mu_r;
  p.contact_model = "hertz_mindlin";
  p.rolling_model = rolling;
  p.rolling_damping = rolling_damping;
  p.cohesion_model = cohesion;
  p.cohesion_energy_density_J_m3 = k;
  return p;
}

Vec3 unit(const Vec3& v) { return v * (1.0 / norm(v)); }

// One step of a history: the state the law sees and the history carried into it.
struct StepInput {
  ContactState s;
  Vec3 shear, roll;
};

struct StepOutput {
  ContactResult r;
  Vec3 shear, roll;
};

ContactResult dispatch(const Variant& v, const ContactState& s, const PairCoefficients& c, Vec3& shear, Vec3& roll) {
  if (v.full_rolling)
    return v.cohesion ? contact::evaluate<true, true>(s, c, shear, roll)
                      : contact::evaluate<true, false>(s, c, shear, roll);
  return v.cohesion ? contact::evaluate<false, true>(s, c, shear, roll)
                    : contact::evaluate<false, false>(s, c, shear, roll);
}

// A step as the engine runs it: a contact that does not overlap is not evaluated (the pair
// screen's !(r^2 >= (Ri + Rj)^2), the wall detection's overlap > 0), has no force and
// forgets its history.
StepOutput run_step(const StepInput& in, const PairCoefficients& c, const Variant& v) {
  StepOutput out;
  if (!(in.s.overlap > 0.0)) return out;
  ContactState s = in.s;
  if (!v.full_rolling) s.I_star = 0.0;  // the engine fills it only in the full rolling loop (EPSD)
  out.shear = in.shear;
  out.roll = in.roll;
  out.r = dispatch(v, s, c, out.shear, out.roll);
  return out;
}

// The history blocks of a pair, named by slot, from the registry rows (PairCoefficients::history_doubles).
struct HistoryColumns {
  bool shear = false, roll = false;
};

HistoryColumns history_columns(const PairCoefficients& c) {
  HistoryColumns h;
  for (int slot = 0; slot < 3; ++slot) {
    const int n = c.history_doubles[slot];
    if (n != 0 && n != 3)
      throw std::logic_error(std::string("golden: the ") + contact::slot_name(static_cast<LawSlot>(slot)) +
                             " law keeps " + std::to_string(n) +
                             " doubles of history; the golden tables know 3-vectors only");
    if (n == 3 && slot == static_cast<int>(LawSlot::kCohesion))
      throw std::logic_error("golden: a cohesion law with history; add its columns to contact_golden.cpp");
  }
  h.shear = c.history_doubles[static_cast<int>(LawSlot::kContact)] == 3;
  h.roll = c.history_doubles[static_cast<int>(LawSlot::kRolling)] == 3;
  return h;
}

void add_vec_columns(std::vector<std::string>& cols, const std::string& name) {
  for (const char* a : {".x", ".y", ".z"}) cols.push_back(name + a);
}

std::vector<std::string> input_columns(const HistoryColumns& h) {
  std::vector<std::string> cols = {"case", "step", "overlap"};
  add_vec_columns(cols, "n");
  add_vec_columns(cols, "v_rel");
  add_vec_columns(cols, "w_rel");
  if (h.shear) add_vec_columns(cols, "shear_in");
  if (h.roll) add_vec_columns(cols, "roll_in");
  return cols;
}

std::vector<std::string> output_columns(const HistoryColumns& h) {
  std::vector<std::string> cols;
  add_vec_columns(cols, "force");
  add_vec_columns(cols, "tangential");
  add_vec_columns(cols, "rolling_torque");
  for (const char* c : {"fn", "kn", "dissipated_J", "elastic_J"}) cols.push_back(c);
  if (h.shear) add_vec_columns(cols, "shear_out");
  if (h.roll) add_vec_columns(cols, "roll_out");
  return cols;
}

void add_vec(std::vector<std::string>& cells, const Vec3& v) {
  for (int k = 0; k < 3; ++k) cells.push_back(format_number(v[k]));
}

std::vector<std::string> output_cells(const StepOutput& o, const HistoryColumns& h) {
  std::vector<std::string> cells;
  add_vec(cells, o.r.force);
  add_vec(cells, o.r.tangential);
  add_vec(cells, o.r.rolling_torque);
  for (double x : {o.r.fn, o.r.kn, o.r.dissipated_J, o.r.elastic_J}) cells.push_back(format_number(x));
  if (h.shear) add_vec(cells, o.shear);
  if (h.roll) add_vec(cells, o.roll);
  return cells;
}

ContactState base_state() {
  ContactState s;
  s.R_star = kRadius_m;
  s.m_star = sphere_mass_kg();
  s.I_star = sphere_rolling_inertia();
  s.dt = kDt_s;
  return s;
}

std::string material_text(const Material& m) {
  return m.name + " (density " + format_number(m.density_kg_m3) + " kg/m3, G " + format_number(m.shear_modulus) +
         " Pa, nu " + format_number(m.poisson) + ")";
}

// The coefficients of the first laws, as every golden file holds them (PairCoefficients kept
// them in fields of their own then): the CDT coefficient (cdt, cdt_elastic; 0 for another rolling
// law) and the parameters of EPSD and SJKR (0 when not chosen).
double cdt_mu_r(const PairCoefficients& c) {
  if (const auto* l = std::get_if<contact::CdtRolling>(&c.rolling)) return l->mu_r;
  if (const auto* l = std::get_if<contact::CdtElasticRolling>(&c.rolling)) return l->mu_r;
  return 0.0;
}

template <class L, class List>
L chosen_or_zero(const List& law) {
  const L* l = std::get_if<L>(&law);
  return l != nullptr ? *l : L{};
}

std::vector<std::string> provenance(const LawGolden& g, const PairCoefficients& c, const Variant& v,
                                    const std::string& commit) {
  const contact::LawEntry& e = contact::find_law(g.slot, g.law);
  const PairProperties& p = g.pair;
  std::vector<std::string> lines = {
      "made by: this engine (auger), git " + commit +
          ", tests/golden/contact_golden.cpp through tests/golden/write_golden.cpp",
      "regenerate (from the checkout's root): " + std::string(kRegenerateCommand),
      "checked by: ctest -R dem_golden_contact (tests/golden/test_golden_contact.cpp); bit for bit on x86-64, "
      "relative 1e-12 elsewhere",
      std::string("law: ") + contact::slot_name(g.slot) + " law '" + g.law + "' (contact/registry.cpp: " + e.summary +
          ")",
      "pair: contact_model " + p.contact_model + ", rolling_model " + p.rolling_model + ", cohesion_model " +
          p.cohesion_model + "; restitution " + format_number(p.restitution) + ", friction " +
          format_number(p.friction) + ", rolling_friction " + format_number(p.rolling_friction) + ", rolling_damping " +
          format_number(p.rolling_damping) + ", cohesion_energy_density_J_m3 " +
          format_number(p.cohesion_energy_density_J_m3),
      "materials: " + material_text(kSphere) + " on " + material_text(kWall) +
          "; coefficients by MaterialTable::set_pair (contact::configure_laws)",
      "entry point: contact::" + variant_name(v) +
          " (registry.hpp), as the engine's contact loop calls it; the test also runs every other instantiation "
          "the engine can run this pair with",
      "coefficient E_star = " + format_number(c.E_star),
      "coefficient G_star = " + format_number(c.G_star),
      "coefficient beta = " + format_number(c.beta),
      "coefficient friction = " + format_number(c.friction),
      "coefficient rolling_friction = " + format_number(cdt_mu_r(c)),
      "coefficient epsd.mu_r = " + format_number(chosen_or_zero<contact::EpsdRolling>(c.rolling).mu_r),
      "coefficient epsd.damping = " + format_number(chosen_or_zero<contact::EpsdRolling>(c.rolling).damping),
      "coefficient sjkr.energy_density_J_m3 = " +
          format_number(chosen_or_zero<contact::SjkrCohesion>(c.cohesion).energy_density_J_m3),
  };
  if (g.coefficients != nullptr)
    for (std::string& line : g.coefficients(c)) lines.push_back(std::move(line));
  lines.push_back("coefficient history_doubles = " + std::to_string(c.history_doubles[0]) + " " +
                  std::to_string(c.history_doubles[1]) + " " + std::to_string(c.history_doubles[2]));
  lines.push_back(
      "state: a 3 mm sphere on a wall (core/forces.cpp wall contact: R* = R, m* = m, I* = 1.4 m R^2; I* is passed "
      "only to the EPSD loop), every step");
  const ContactState s = base_state();
  lines.push_back("state R_star = " + format_number(s.R_star));
  lines.push_back("state m_star = " + format_number(s.m_star));
  lines.push_back("state I_star = " + format_number(s.I_star));
  lines.push_back("state dt = " + format_number(s.dt));
  lines.push_back(
      "histories: scripted in the contact frame (n toward the wall, starting along (1, 2, 2)/3; t1, t2 the tangent "
      "plane); v_rel = vn n + vt, overlap grows vn dt a step; a step that does not overlap is open: not evaluated "
      "(no force) and its history forgotten, as in the engine");
  for (const History& h : g.histories) lines.push_back("case " + h.name + ": " + h.what);
  lines.push_back(
      "columns: case, step, the inputs (overlap m, n, v_rel m/s, w_rel rad/s, the history before the step), "
      "then the outputs (force N, tangential N, rolling_torque N m, fn N, kn N/m, dissipated_J, elastic_J, "
      "the history after); histories: shear m (tangential spring), roll N m (EPSD spring); %.17g");
  return lines;
}

}  // namespace

std::string variant_name(const Variant& v) {
  return std::string("evaluate<") + (v.full_rolling ? "true" : "false") + ", " + (v.cohesion ? "true" : "false") + ">";
}

std::vector<LawGolden> contact_goldens() {
  const std::vector<History> contact_cases = {load_unload(), stick_slip(), slide_unload(), turning()};
  const std::vector<History> rolling_cases = {roll_elastic(), roll_cap()};
  const std::vector<History> cohesion_cases = {load_unload(), slide_unload(), cohesive_hold()};
  std::vector<LawGolden> all = {
      {"hertz_mindlin", LawSlot::kContact, pair_of("cdt", 0.0, 0.0, "none", 0.0), contact_cases},
      {"cdt", LawSlot::kRolling, pair_of("cdt", 0.1, 0.0, "none", 0.0), rolling_cases},
      {"cdt_elastic", LawSlot::kRolling, pair_of("cdt_elastic", 0.1, 0.0, "none", 0.0), rolling_cases},
      {"epsd", LawSlot::kRolling, pair_of("epsd", 0.1, 0.3, "none", 0.0), rolling_cases},
      {"sjkr", LawSlot::kCohesion, pair_of("cdt", 0.0, 0.0, "sjkr", 1.0e5), cohesion_cases},
      // mu_r 2 s/m: at 20 rad/s on a 3 mm sphere the viscous torque is 1.2 times CDT's at mu_r 0.1.
      {"viscous", LawSlot::kRolling, pair_of("viscous", 2.0, 0.0, "none", 0.0), rolling_cases,
       [](const PairCoefficients& c) {
         return std::vector<std::string>{"coefficient viscous.mu_r = " +
                                         format_number(std::get<contact::ViscousRolling>(c.rolling).mu_r)};
       }},
  };
  for (const contact::LawEntry& e : contact::laws()) {
    if (e.slot == LawSlot::kCohesion && std::string(e.name) == "none") continue;
    bool found = false;
    for (const LawGolden& g : all) found |= g.slot == e.slot && g.law == e.name;
    if (!found)
      throw std::logic_error(
          std::string("registry law '") + e.name +
          "' has no golden: add its pair and histories to contact_goldens() (tests/golden/contact_golden.cpp)");
  }
  return all;
}

PairCoefficients golden_coefficients(const LawGolden& g) {
  MaterialTable t;
  const MaterialIndex a = t.add(kSphere);
  const MaterialIndex b = t.add(kWall);
  t.set_pair(a, b, g.pair);
  return t.pair(a, b);
}

std::vector<Variant> engine_variants(const PairCoefficients& c) {
  const bool full = contact::needs_full_loop(c.rolling);
  const bool cohesion = contact::is_cohesive(c.cohesion);
  std::vector<Variant> out;
  for (bool ce : {full, true})
    for (bool cc : {cohesion, true}) {
      const Variant v{ce, cc};
      bool seen = false;
      for (const Variant& o : out) seen |= o.full_rolling == v.full_rolling && o.cohesion == v.cohesion;
      if (!seen) out.push_back(v);
    }
  return out;
}

Table contact_table(const LawGolden& g, const Variant& v, const std::string& commit) {
  const PairCoefficients c = golden_coefficients(g);
  const HistoryColumns hc = history_columns(c);
  Table t;
  t.comments = provenance(g, c, v, commit);
  t.columns = input_columns(hc);
  for (const std::string& col : output_columns(hc)) t.columns.push_back(col);
  for (const History& h : g.histories) {
    Vec3 n = unit({1.0, 2.0, 2.0});
    Vec3 t1 = unit(cross(n, {0.0, 0.0, 1.0}));
    Vec3 t2 = cross(n, t1);
    double d = h.overlap0_m;
    Vec3 shear{}, roll{};
    int step = 0;
    for (const Phase& ph : h.phases)
      for (int k = 0; k < ph.steps; ++k, ++step) {
        StepInput in;
        in.s = base_state();
        in.s.overlap = d;
        in.s.n = n;
        in.s.v_rel = ph.vn_m_s * n + ph.vt1_m_s * t1 + ph.vt2_m_s * t2;
        in.s.w_rel = ph.wr1_rad_s * t1 + ph.wr2_rad_s * t2 + ph.twist_rad_s * n;
        in.shear = shear;
        in.roll = roll;
        const StepOutput out = run_step(in, c, v);
        std::vector<std::string> row = {h.name, std::to_string(step), format_number(d)};
        add_vec(row, n);
        add_vec(row, in.s.v_rel);
        add_vec(row, in.s.w_rel);
        if (hc.shear) add_vec(row, in.shear);
        if (hc.roll) add_vec(row, in.roll);
        for (std::string& cell : output_cells(out, hc)) row.push_back(std::move(cell));
        t.rows.push_back(std::move(row));
        shear = out.shear;
        roll = out.roll;
        d += ph.vn_m_s * kDt_s;
        if (ph.turn_rad != 0.0) {
          n = unit(n + ph.turn_rad * t1);
          t1 = unit(t1 - dot(t1, n) * n);
          t2 = cross(n, t1);
        }
      }
  }
  return t;
}

int contact_input_columns(const Table& t) {
  int k = 0;
  while (k < static_cast<int>(t.columns.size()) && t.columns[static_cast<std::size_t>(k)] != "force.x") ++k;
  return k;
}

std::vector<std::string> recompute_row(const LawGolden& g, const Variant& v, const Table& t, std::size_t row) {
  const PairCoefficients c = golden_coefficients(g);
  const HistoryColumns hc = history_columns(c);
  const std::vector<std::string>& cells = t.rows.at(row);
  auto num = [&](const std::string& col) {
    const int k = column_index(t, col);
    double x = 0.0;
    if (k < 0 || !parse_number(cells[static_cast<std::size_t>(k)], x))
      throw std::runtime_error("golden " + g.law + ": row " + std::to_string(row) + " column '" + col +
                               "' is missing or not a number");
    return x;
  };
  auto vec = [&](const std::string& name) { return Vec3{num(name + ".x"), num(name + ".y"), num(name + ".z")}; };
  StepInput in;
  in.s = base_state();
  in.s.overlap = num("overlap");
  in.s.n = vec("n");
  in.s.v_rel = vec("v_rel");
  in.s.w_rel = vec("w_rel");
  if (hc.shear) in.shear = vec("shear_in");
  if (hc.roll) in.roll = vec("roll_in");
  return output_cells(run_step(in, c, v), hc);
}

}  // namespace auger::test::golden
