// The material table (material.hpp): a pair's effective moduli, the damping ratio from the
// restitution, REF-160's Rayleigh time and the refusal of bad materials.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <variant>

#include "auger/dem/contact/material.hpp"

using namespace auger::dem;

TEST_CASE("effective moduli of a pair") {
  MaterialTable t;
  const auto a = t.add({"a", 2000, 1e7, 0.25});
  const auto b = t.add({"b", 7800, 8e10, 0.3});
  t.set_pair(a, b, {0.5, 0.4, 0.1});
  const double Ea = 2 * 1e7 * 1.25, Eb = 2 * 8e10 * 1.3;
  const auto& c = t.pair(b, a);
  CHECK(c.E_star == doctest::Approx(1.0 / ((1 - 0.0625) / Ea + (1 - 0.09) / Eb)));
  CHECK(c.G_star == doctest::Approx(1.0 / ((2 - 0.25) / 1e7 + (2 - 0.3) / 8e10)));
  CHECK(c.friction == 0.4);
  CHECK(std::get<contact::CdtRolling>(c.rolling).mu_r == 0.1);
  CHECK_THROWS_AS(t.pair(a, a), std::logic_error);
}

TEST_CASE("damping ratio from restitution") {
  CHECK(damping_ratio_from_restitution(1.0) == 0.0);
  const double e = 0.5, l = std::log(e);
  CHECK(damping_ratio_from_restitution(e) == doctest::Approx(-l / std::sqrt(l * l + 9.8696044010893586)));
  CHECK_THROWS_AS(damping_ratio_from_restitution(0.0), std::invalid_argument);
  CHECK_THROWS_AS(damping_ratio_from_restitution(1.2), std::invalid_argument);
}

TEST_CASE("Rayleigh time of the REF-160 particle is 1.330e-4 s (README)") {
  CHECK(rayleigh_time(0.003, {"cement", 1675, 1e7, 0.25}) == doctest::Approx(1.330e-4).epsilon(1e-3));
}

TEST_CASE("bad materials are refused") {
  MaterialTable t;
  CHECK_THROWS_AS(t.add({"x", 1000, -1, 0.2}), std::invalid_argument);
  CHECK_THROWS_AS(t.add({"x", 1000, 1e7, 0.5}), std::invalid_argument);
  CHECK_THROWS_AS(t.find("nope"), std::out_of_range);
}
