// The fill along an axis (fill_profile.hpp): particle mass and solids volume summed into bins at
// each sample, optionally wrapped into a period, and their time averages as mass and fill fraction.
#include "auger/dem/measure/fill_profile.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

#include "auger/dem/errors.hpp"
#include "auger/units.hpp"

namespace auger::dem {

FillProfile::FillProfile(const Vec3& origin, const Vec3& axis, double length_m, std::size_t bins, double period_m)
    : origin_(origin), length_(length_m), period_(period_m) {
  const double l = norm(axis);
  if (!(l > 0.0)) throw BadInput<std::invalid_argument>("fill profile: axis is zero");
  if (!(length_m > 0.0)) throw BadInput<std::invalid_argument>("fill profile: length must be > 0");
  if (bins == 0) throw BadInput<std::invalid_argument>("fill profile: needs at least one bin");
  axis_ = axis * (1.0 / l);
  width_ = length_m / static_cast<double>(bins);
  mass_.assign(bins, 0.0);
  volume_.assign(bins, 0.0);
}

void FillProfile::sample(const Particles& p) {
  const double pi43 = 4.0 / 3.0 * kPi;
  const std::size_t nb = mass_.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    double s = dot(p.x[i] - origin_, axis_);
    if (period_ > 0.0) s -= period_ * std::floor(s / period_);
    if (s < 0.0 || s >= length_) continue;
    const auto k = std::min(nb - 1, static_cast<std::size_t>(s / width_));
    const double r = p.radius[i];
    mass_[k] += p.mass[i];
    volume_[k] += pi43 * r * r * r;
  }
  ++samples_;
}

void FillProfile::reset() {
  std::fill(mass_.begin(), mass_.end(), 0.0);
  std::fill(volume_.begin(), volume_.end(), 0.0);
  samples_ = 0;
}

std::vector<double> FillProfile::mass_kg() const {
  std::vector<double> out(mass_.size(), 0.0);
  if (samples_ == 0) return out;
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = mass_[k] / static_cast<double>(samples_);
  return out;
}

std::vector<double> FillProfile::fill_fraction(const std::function<double(double)>& free_area_m2) const {
  std::vector<double> out(volume_.size(), 0.0);
  if (samples_ == 0) return out;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const double a = free_area_m2(bin_centre_m(k));
    out[k] = a > 0.0 ? volume_[k] / static_cast<double>(samples_) / (a * width_) : 0.0;
  }
  return out;
}

std::vector<double> FillProfile::fill_fraction(double free_area_m2) const {
  return fill_fraction([free_area_m2](double) { return free_area_m2; });
}

void FillProfile::set_sums(std::vector<double> mass, std::vector<double> volume, std::size_t samples) {
  if (mass.size() != mass_.size() || volume.size() != volume_.size())
    throw BadInput<std::invalid_argument>("fill profile: " + std::to_string(mass.size()) + " bins restored, " +
                                          std::to_string(mass_.size()) + " configured");
  mass_ = std::move(mass);
  volume_ = std::move(volume);
  samples_ = samples;
}

}  // namespace auger::dem
