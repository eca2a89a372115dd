// The material table (material.hpp): materials checked and stored, each pair's effective moduli
// and law coefficients (through contact/registry.hpp), and the damping ratio and Rayleigh time.
#include "auger/dem/contact/material.hpp"

#include <cmath>
#include <stdexcept>

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"
#include "auger/units.hpp"

namespace auger::dem {

double damping_ratio_from_restitution(double e) {
  if (!(e > 0.0 && e <= 1.0))
    throw BadInput<std::invalid_argument>("restitution must be in (0, 1], got " + std::to_string(e));
  if (e == 1.0) return 0.0;
  const double l = std::log(e);
  return -l / std::sqrt(l * l + kPi * kPi);
}

double rayleigh_time(double radius_m, const Material& m) {
  return kPi * radius_m * std::sqrt(m.density_kg_m3 / m.shear_modulus) / (0.1631 * m.poisson + 0.8766);
}

MaterialIndex MaterialTable::add(const Material& m) {
  if (materials_.size() >= 255) throw OverLimit<std::invalid_argument>("too many materials (255 at most)");
  if (!(m.shear_modulus > 0.0))
    throw BadInput<std::invalid_argument>("material '" + m.name + "': shear_modulus must be > 0");
  if (!(m.poisson >= 0.0 && m.poisson < 0.5))
    throw BadInput<std::invalid_argument>("material '" + m.name + "': poisson must be in [0, 0.5)");
  if (!(m.density_kg_m3 > 0.0)) throw BadInput<std::invalid_argument>("material '" + m.name + "': density must be > 0");
  materials_.push_back(m);
  grow();
  return static_cast<MaterialIndex>(materials_.size() - 1);
}

void MaterialTable::grow() {
  const std::size_t n = materials_.size();
  std::vector<PairCoefficients> p(n * n);
  std::vector<PairProperties> q(n * n);
  std::vector<char> s(n * n, 0);
  for (std::size_t a = 0; a + 1 < n; ++a)
    for (std::size_t b = 0; b + 1 < n; ++b) {
      p[a * n + b] = pairs_[a * (n - 1) + b];
      q[a * n + b] = properties_[a * (n - 1) + b];
      s[a * n + b] = set_[a * (n - 1) + b];
    }
  pairs_ = std::move(p);
  properties_ = std::move(q);
  set_ = std::move(s);
}

void MaterialTable::set_pair(MaterialIndex a, MaterialIndex b, const PairProperties& p) {
  const std::size_t n = materials_.size();
  if (a >= n || b >= n) throw std::out_of_range("material pair index out of range");
  const Material& ma = materials_[a];
  const Material& mb = materials_[b];
  PairCoefficients c;
  c.E_star = 1.0 / ((1.0 - ma.poisson * ma.poisson) / ma.youngs_modulus() +
                    (1.0 - mb.poisson * mb.poisson) / mb.youngs_modulus());
  c.G_star = 1.0 / ((2.0 - ma.poisson) / ma.shear_modulus + (2.0 - mb.poisson) / mb.shear_modulus);
  contact::configure_laws(p, c);
  pairs_[a * n + b] = c;
  pairs_[b * n + a] = c;
  properties_[a * n + b] = properties_[b * n + a] = p;
  set_[a * n + b] = set_[b * n + a] = 1;
}

MaterialIndex MaterialTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < materials_.size(); ++i)
    if (materials_[i].name == name) return static_cast<MaterialIndex>(i);
  throw std::out_of_range("unknown material '" + name + "'");
}

bool MaterialTable::has_pair(MaterialIndex a, MaterialIndex b) const {
  const std::size_t n = materials_.size();
  return a < n && b < n && set_[a * n + b] != 0;
}

const PairCoefficients& MaterialTable::pair(MaterialIndex a, MaterialIndex b) const {
  if (!has_pair(a, b))
    throw std::logic_error("material pair (" + std::to_string(a) + ", " + std::to_string(b) + ") was never set");
  return pairs_[a * materials_.size() + b];
}

const PairProperties& MaterialTable::properties(MaterialIndex a, MaterialIndex b) const {
  pair(a, b);  // the same check
  return properties_[a * materials_.size() + b];
}

}  // namespace auger::dem
