// The rows of the contact-law registry (contact/registry.hpp): the contact law's, written here,
// and the rolling and cohesion laws', built from their lists (contact/laws.hpp); the lookup by
// name, and the check that every non-zero property is read by one of a pair's chosen laws.
#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"

#include <cstring>
#include <stdexcept>
#include <utility>

namespace auger::dem::contact {

namespace {

void configure_hertz_mindlin(const PairProperties& p, PairCoefficients& c) {
  require_nonnegative("friction", p.friction);
  c.beta = damping_ratio_from_restitution(p.restitution);
  c.friction = p.friction;
}

template <class L>
void configure_rolling(const PairProperties& p, PairCoefficients& c) {
  c.rolling = L::configure(p);
}

template <class L>
void configure_cohesion(const PairProperties& p, PairCoefficients& c) {
  c.cohesion = L::configure(p);
}

template <class L>
LawEntry row_of(LawSlot slot, void (*configure)(const PairProperties&, PairCoefficients&)) {
  return {slot, L::kInfo.name, configure, L::kInfo.properties, L::kInfo.history_doubles, L::kInfo.summary};
}

template <std::size_t... I>
void add_rolling_rows(std::vector<LawEntry>& t, std::index_sequence<I...>) {
  (t.push_back(row_of<std::variant_alternative_t<I, RollingLaw>>(
       LawSlot::kRolling, configure_rolling<std::variant_alternative_t<I, RollingLaw>>)),
   ...);
}

template <std::size_t... I>
void add_cohesion_rows(std::vector<LawEntry>& t, std::index_sequence<I...>) {
  (t.push_back(row_of<std::variant_alternative_t<I, CohesionLaw>>(
       LawSlot::kCohesion, configure_cohesion<std::variant_alternative_t<I, CohesionLaw>>)),
   ...);
}

std::vector<LawEntry> make_table() {
  std::vector<LawEntry> t = {
      {LawSlot::kContact, "hertz_mindlin", configure_hertz_mindlin, "restitution, friction", 3,
       "Hertz normal, Mindlin no-slip tangential spring with Coulomb cap, dashpots from restitution"},
  };
  add_rolling_rows(t, std::make_index_sequence<std::variant_size_v<RollingLaw>>{});
  add_cohesion_rows(t, std::make_index_sequence<std::variant_size_v<CohesionLaw>>{});
  return t;
}

// Whether `name` is one of the ", " separated names of `list`.
bool lists(const char* list, const char* name) {
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool starts = p == list || p[-1] == ' ' || p[-1] == ',';
    const bool ends = p[n] == '\0' || p[n] == ',';
    if (starts && ends) return true;
  }
  return false;
}

}  // namespace

const std::vector<LawEntry>& laws() {
  static const std::vector<LawEntry> table = make_table();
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
  } optional[] = {{"rolling_friction", p.rolling_friction},
                  {"rolling_damping", p.rolling_damping},
                  {"cohesion_energy_density_J_m3", p.cohesion_energy_density_J_m3}};
  for (const auto& o : optional) {
    if (o.value == 0.0) continue;
    bool read = false;
    for (const LawEntry* e : chosen) read |= lists(e->properties, o.name);
    if (!read)
      throw BadInput<std::invalid_argument>(std::string("pair property ") + o.name + " = " + std::to_string(o.value) +
                                            " is read by none of the chosen laws (" + p.contact_model + ", " + p.rolling_model +
                                            ", " + p.cohesion_model + ")");
  }
  for (const LawEntry* e : chosen) e->configure(p, c);
  for (const LawEntry* e : chosen) c.history_doubles[static_cast<int>(e->slot)] = static_cast<std::uint8_t>(e->history_doubles);
}

}  // namespace auger::dem::contact
