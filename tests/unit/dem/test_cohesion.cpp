// The SJKR cohesion law (cohesion.hpp) on its own.
#include <doctest/doctest.h>

#include <initializer_list>

#include "auger/dem/contact/cohesion.hpp"

using namespace auger::dem;
using namespace auger::dem::contact;

TEST_CASE("SJKR: F = k 2 pi R* d, and F is minus the derivative of its potential") {
  const SjkrCohesion law{2e5};
  ContactState s;
  s.R_star = 1.5e-3;
  for (double d : {1e-7, 1e-6, 1e-5}) {
    s.overlap = d;
    const CohesionResult r = law.evaluate(s);
    CHECK(r.force_N == doctest::Approx(2e5 * 2.0 * 3.14159265358979323846 * 1.5e-3 * d));
    const double h = 1e-4 * d;
    s.overlap = d + h;
    const double up = law.evaluate(s).energy_J;
    s.overlap = d - h;
    const double dn = law.evaluate(s).energy_J;
    // Attractive: the energy falls as the overlap grows.
    CHECK(r.force_N == doctest::Approx(-(up - dn) / (2 * h)).epsilon(1e-6));
    CHECK(r.energy_J < 0.0);
  }
}
