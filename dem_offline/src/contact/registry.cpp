// The rows of the contact-law registry (contact/registry.hpp) and each law's factory, which checks
// the pair properties it reads; a property that none of a pair's chosen laws reads is refused.
#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"

#include <cstring>
#include <stdexcept>

namespace auger::dem::contact {

namespace {

void check_nonnegative(const char* what, double v) {
  if (!(v >= 0.0))
    throw BadInput<std::invalid_argument>(std::string("pair ") + what + " must be >= 0, got " + std::to_string(v));
}

void configure_hertz_mindlin(const PairProperties& p, PairCoefficients& c) {
  check_nonnegative("friction", p.friction);
  c.beta = damping_ratio_from_restitution(p.restitution);
  c.friction = p.friction;
}

void configure_cdt(const PairProperties& p, PairCoefficients& c) {
  check_nonnegative("rolling_friction", p.rolling_friction);
  c.rolling_model = RollingModel::kCdt;
  c.rolling_friction = p.rolling_friction;
}

void configure_cdt_elastic(const PairProperties& p, PairCoefficients& c) {
  configure_cdt(p, c);
  c.rolling_model = RollingModel::kCdtElastic;
}

void configure_epsd(const PairProperties& p, PairCoefficients& c) {
  check_nonnegative("rolling_friction", p.rolling_friction);
  check_nonnegative("rolling_damping", p.rolling_damping);
  c.rolling_model = RollingModel::kEpsd;
  c.rolling_friction = 0.0;  // the CDT torque stays off
  c.epsd = EpsdRolling{p.rolling_friction, p.rolling_damping};
}

void configure_no_cohesion(const PairProperties&, PairCoefficients& c) { c.cohesion_model = CohesionModel::kNone; }

void configure_sjkr(const PairProperties& p, PairCoefficients& c) {
  if (!(p.cohesion_energy_density_J_m3 > 0.0))
    throw BadInput<std::invalid_argument>("cohesion 'sjkr' needs cohesion_energy_density_J_m3 > 0, got " +
                                          std::to_string(p.cohesion_energy_density_J_m3));
  c.cohesion_model = CohesionModel::kSjkr;
  c.sjkr = SjkrCohesion{p.cohesion_energy_density_J_m3};
}

}  // namespace

const std::vector<LawEntry>& laws() {
  static const std::vector<LawEntry> table = {
      {LawSlot::kContact, "hertz_mindlin", configure_hertz_mindlin, "restitution, friction", 3,
       "Hertz normal, Mindlin no-slip tangential spring with Coulomb cap, dashpots from restitution"},
      {LawSlot::kRolling, "cdt", configure_cdt, "rolling_friction", 0,
       "constant directional torque mu_r R* F_n (Ai et al. 2011 model A)"},
      {LawSlot::kRolling, "cdt_elastic", configure_cdt_elastic, "rolling_friction", 0,
       "CDT on the elastic normal force, twist left free (LIGGGHTS 3.8 rolling_friction cdt)"},
      {LawSlot::kRolling, "epsd", configure_epsd, "rolling_friction, rolling_damping", 3,
       "elastic-plastic spring-dashpot, k_r = 2.25 k_n mu_r^2 R*^2 (Ai et al. 2011 model C)"},
      {LawSlot::kCohesion, "none", configure_no_cohesion, "", 0, "no cohesion"},
      {LawSlot::kCohesion, "sjkr", configure_sjkr, "cohesion_energy_density_J_m3", 0,
       "simplified JKR, F = k 2 pi R* d while overlapping"},
  };
  return table;
}

const char* slot_name(LawSlot slot) {
  switch (slot) {
    case LawSlot::kContact: return "contact";
    case LawSlot::kRolling: return "rolling";
    case LawSlot::kCohesion: return "cohesion";
  }
  return "?";
}

std::string law_names(LawSlot slot) {
  std::string s;
  for (const LawEntry& e : laws())
    if (e.slot == slot) {
      if (!s.empty()) s += ", ";
      s += e.name;
    }
  return s;
}

const LawEntry& find_law(LawSlot slot, const std::string& name) {
  for (const LawEntry& e : laws())
    if (e.slot == slot && name == e.name) return e;
  throw BadInput<std::invalid_argument>(std::string("unknown ") + slot_name(slot) + " law '" + name + "' (known: " +
                                        law_names(slot) + ")");
}

void configure_laws(const PairProperties& p, PairCoefficients& c) {
  const LawEntry* chosen[] = {&find_law(LawSlot::kContact, p.contact_model), &find_law(LawSlot::kRolling, p.rolling_model),
                              &find_law(LawSlot::kCohesion, p.cohesion_model)};
  // A property that no chosen law reads is a mistake in the setup, not something to ignore.
  const struct {
    const char* name;
    double value;
  } optional[] = {{"rolling_damping", p.rolling_damping},
                  {"cohesion_energy_density_J_m3", p.cohesion_energy_density_J_m3}};
  for (const auto& o : optional) {
    if (o.value == 0.0) continue;
    bool read = false;
    for (const LawEntry* e : chosen) read |= std::strstr(e->properties, o.name) != nullptr;
    if (!read)
      throw BadInput<std::invalid_argument>(std::string("pair property ") + o.name + " = " + std::to_string(o.value) +
                                            " is read by none of the chosen laws (" + p.contact_model + ", " + p.rolling_model +
                                            ", " + p.cohesion_model + ")");
  }
  for (const LawEntry* e : chosen) e->configure(p, c);
  for (const LawEntry* e : chosen) c.history_doubles[static_cast<int>(e->slot)] = static_cast<std::uint8_t>(e->history_doubles);
}

}  // namespace auger::dem::contact
