#pragma once
/// The contact-law registry (STYLE.md, extension points): each law is a parameter struct with a
/// pure evaluate() (contact/law.hpp), registered by one row: the contact law in
/// src/contact/registry.cpp, a rolling or cohesion law in its slot's list (contact/laws.hpp),
/// from which its registry row here is built. A pair chooses one law per slot by name
/// (PairProperties::contact_model, rolling_model, cohesion_model); MaterialTable::set_pair
/// looks them up here. evaluate() composes the chosen laws of a pair.
#include <cstdint>
#include <string>
#include <vector>

#include "auger/dem/contact/contact_state.hpp"
#include "auger/dem/contact/hertz_mindlin.hpp"
#include "auger/dem/contact/laws.hpp"
#include "auger/dem/contact/material.hpp"

namespace auger::dem::contact {

/// What part of the contact a law provides.
enum class LawSlot : std::uint8_t { kContact, kRolling, kCohesion };

/// One row of the registry.
struct LawEntry {
  LawSlot slot;
  const char* name;
  /// Factory: checks the properties the law reads and fills its part of the pair coefficients
  /// (for a listed law: its configure()). Throws std::invalid_argument naming the property and value.
  void (*configure)(const PairProperties& p, PairCoefficients& c);
  const char* properties;  ///< the PairProperties fields it reads, comma separated
  /// History it keeps per contact (pairs and walls), in doubles: the engine's history store is
  /// sized from it, and moves, carries over and saves it without law code (a pair seen from the
  /// other particle negates it: vectors in the contact frame). The contact law's is the
  /// tangential spring.
  int history_doubles;
  const char* summary;
};

/// All registered laws, in registry order.
const std::vector<LawEntry>& laws();
/// "contact", "rolling" or "cohesion".
const char* slot_name(LawSlot slot);
/// The names of a slot's laws, comma separated ("cdt, epsd").
std::string law_names(LawSlot slot);
/// The law of a slot by name. Throws std::invalid_argument for an unknown name; the message
/// lists the known names.
const LawEntry& find_law(LawSlot slot, const std::string& name);
/// Fills the law parts of c (damping ratio, friction, rolling and cohesion parameters) from the
/// three law names of p. Throws std::invalid_argument for an unknown name, a bad value, or a
/// non-zero property that none of the chosen laws reads.
void configure_laws(const PairProperties& p, PairCoefficients& c);

/// The chosen laws of a pair composed: Hertz-Mindlin, then the rolling law, then cohesion. The
/// flags say whether the system has any pair at all whose rolling law runs only in the full loop
/// (keeps history or reads I*, as EPSD: contact::needs_full_loop) or that is cohesive, so that the
/// contact loop is compiled once per combination and dispatched once per system;
/// evaluate<false, false> is exactly hertz_mindlin(). Updates `shear` and the rolling law's
/// history `roll`. O(1). Cohesion does not lower the Coulomb or rolling caps (LIGGGHTS
/// `tangential_reduce on`).
template <bool kFullRolling, bool kCohesion>
inline ContactResult evaluate(const ContactState& s, const PairCoefficients& c, Vec3& shear, Vec3& roll) {
  ContactResult r = hertz_mindlin_sliding(s, c, shear);
  add_rolling<kFullRolling>(c.rolling, s, r, roll);
  if constexpr (kCohesion) add_cohesion(c.cohesion, s, r);
  return r;
}

}  // namespace auger::dem::contact
