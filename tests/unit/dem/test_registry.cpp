// The contact-law registry (contact/registry.hpp): the laws of each slot, unknown names and
// unread or missing properties refused, and the default pair's composed laws.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>
#include <variant>

#include "auger/dem/contact/registry.hpp"

using namespace auger::dem;
using namespace auger::dem::contact;

namespace {

std::string error_of(const PairProperties& p) {
  MaterialTable t;
  t.add({"m", 1675, 1e7, 0.25});
  try {
    t.set_pair(0, 0, p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("registry: every slot's laws by name, with history sizes") {
  CHECK(law_names(LawSlot::kContact) == "hertz_mindlin");
  CHECK(law_names(LawSlot::kRolling) == "cdt, cdt_elastic, epsd, viscous");
  CHECK(law_names(LawSlot::kCohesion) == "none, sjkr");
  CHECK(find_law(LawSlot::kRolling, "epsd").history_doubles == 3);
  CHECK(find_law(LawSlot::kRolling, "cdt").history_doubles == 0);
  CHECK(find_law(LawSlot::kRolling, "cdt_elastic").history_doubles == 0);
  CHECK(find_law(LawSlot::kRolling, "viscous").history_doubles == 0);
  CHECK(std::string(find_law(LawSlot::kRolling, "viscous").properties) == "rolling_friction");
  CHECK(find_law(LawSlot::kContact, "hertz_mindlin").history_doubles == 3);
  CHECK(std::string(find_law(LawSlot::kCohesion, "sjkr").properties) == "cohesion_energy_density_J_m3");
}

TEST_CASE("registry: an unknown law name is refused with the list of known names") {
  PairProperties p;
  p.rolling_model = "epsd9";
  CHECK(error_of(p) == "unknown rolling law 'epsd9' (known: cdt, cdt_elastic, epsd, viscous)");
  p = PairProperties{};
  p.cohesion_model = "jkr";
  CHECK(error_of(p) == "unknown cohesion law 'jkr' (known: none, sjkr)");
  p = PairProperties{};
  p.contact_model = "hooke";
  CHECK(error_of(p) == "unknown contact law 'hooke' (known: hertz_mindlin)");
  CHECK_THROWS_AS(find_law(LawSlot::kRolling, "CDT"), std::invalid_argument);  // names are exact
}

TEST_CASE("registry: a property that no chosen law reads, or a missing one, is refused") {
  PairProperties p;
  p.rolling_damping = 0.3;  // read only by epsd
  CHECK(error_of(p).find("rolling_damping") != std::string::npos);
  p.rolling_model = "epsd";
  CHECK(error_of(p).empty());
  p = PairProperties{};
  p.cohesion_energy_density_J_m3 = 1e5;  // read only by sjkr
  CHECK(error_of(p).find("cohesion_energy_density_J_m3") != std::string::npos);
  p.cohesion_model = "sjkr";
  CHECK(error_of(p).empty());
  p.cohesion_energy_density_J_m3 = 0.0;  // sjkr needs it
  CHECK(error_of(p).find("needs cohesion_energy_density_J_m3") != std::string::npos);
  p = PairProperties{};
  p.rolling_friction = -0.1;
  CHECK(!error_of(p).empty());
}

TEST_CASE("registry: the default pair is Hertz-Mindlin with CDT and no cohesion, the composed laws included") {
  MaterialTable t;
  t.add({"m", 1675, 1e7, 0.25});
  t.set_pair(0, 0, {0.5, 0.3, 0.1});
  const PairCoefficients& c = t.pair(0, 0);
  CHECK(std::holds_alternative<CdtRolling>(c.rolling));
  CHECK(std::get<CdtRolling>(c.rolling).mu_r == 0.1);
  CHECK(std::holds_alternative<NoCohesion>(c.cohesion));
  CHECK(!needs_full_loop(c.rolling));
  ContactState s;
  s.overlap = 2e-5;
  s.n = {0, 0, 1};
  s.v_rel = {0.01, -0.02, 0.03};
  s.w_rel = {3.0, 1.0, -2.0};
  s.R_star = 1.5e-3;
  s.m_star = 1e-4;
  s.dt = 1e-6;
  Vec3 sh0{1e-7, 0, 0}, sh1 = sh0, sh2 = sh0, roll{};
  const ContactResult a = hertz_mindlin(s, c, sh0);
  const ContactResult b = evaluate<false, false>(s, c, sh1, roll);
  const ContactResult d = evaluate<true, true>(s, c, sh2, roll);  // the EPSD/cohesion build, default pair
  for (const ContactResult* r : {&b, &d}) {
    CHECK(r->force.x == a.force.x);
    CHECK(r->force.z == a.force.z);
    CHECK(r->rolling_torque.x == a.rolling_torque.x);
    CHECK(r->rolling_torque.z == a.rolling_torque.z);
    CHECK(r->dissipated_J == a.dissipated_J);
  }
  CHECK(sh1.x == sh0.x);
  CHECK(sh2.y == sh0.y);
  CHECK(norm(roll) == 0.0);
}
