#pragma once
// Shared set-up for the DEM tests: the REF-160 cement model (README table) and scratch files.
#include <fstream>
#include <string>

#include "auger/dem/contact/material.hpp"

namespace auger::dem::testing {

/// Materials: 0 = particles (REF-160 cement), 1 = wall; pairs with the given properties.
inline MaterialTable cement_materials(double e, double mu_pp, double mur_pp, double mu_pw, double mur_pw) {
  MaterialTable t;
  Material p{"cement", 1675.0, 1.0e7, 0.25};
  Material w{"steel", 7800.0, 1.0e7, 0.25};
  t.add(p);
  t.add(w);
  t.set_pair(0, 0, {e, mu_pp, mur_pp});
  t.set_pair(0, 1, {e, mu_pw, mur_pw});
  t.set_pair(1, 1, {e, mu_pw, mur_pw});
  return t;
}

/// Writes `text` to NAME in the build folder (AUGER_BINARY_DIR) and returns its path.
inline std::string write_scratch(const std::string& name, const std::string& text) {
  const std::string path = std::string(AUGER_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace auger::dem::testing
