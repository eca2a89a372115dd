#pragma once
/// The fill along an axis: particle mass (and solids fraction of a free cross-section) in bins
/// along a line, averaged over the samples taken.
#include <cstdint>
#include <functional>
#include <vector>

#include "auger/dem/core/particles.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

class FillProfile {
 public:
  /// Bins of equal width over s in [0, length_m), s = (x - origin) . axis (axis normalised).
  /// period_m > 0 wraps s into [0, period_m) first (a periodic section along the axis).
  /// Throws std::invalid_argument on a zero axis, length <= 0 or no bins.
  FillProfile(const Vec3& origin, const Vec3& axis, double length_m, std::size_t bins, double period_m = 0.0);

  /// Adds one sample: each particle's mass and volume to the bin of its centre. O(particles).
  void sample(const Particles& p);
  /// Forgets the samples taken.
  void reset();

  std::size_t bins() const { return mass_.size(); }
  std::size_t samples() const { return samples_; }
  double bin_width_m() const { return width_; }
  /// Centre of bin k along the axis (s), m.
  double bin_centre_m(std::size_t k) const { return (static_cast<double>(k) + 0.5) * width_; }
  /// Time-averaged particle mass in each bin, kg (zeros before the first sample).
  std::vector<double> mass_kg() const;
  /// Time-averaged solids fraction: particle volume over free_area(s) x bin width, with the free
  /// cross-section area (m^2) at the bin centre s (m).
  std::vector<double> fill_fraction(const std::function<double(double s_m)>& free_area_m2) const;
  /// The same for a constant free cross-section, m^2.
  std::vector<double> fill_fraction(double free_area_m2) const;

  /// Raw sums (for a runner's checkpoint): per bin mass and volume summed over samples.
  const std::vector<double>& mass_sum() const { return mass_; }
  const std::vector<double>& volume_sum() const { return volume_; }
  /// Sets the raw sums back (from mass_sum(), volume_sum(), samples()). Throws on a size mismatch.
  void set_sums(std::vector<double> mass, std::vector<double> volume, std::size_t samples);

 private:
  Vec3 origin_, axis_;
  double length_ = 0.0, width_ = 0.0, period_ = 0.0;
  std::vector<double> mass_, volume_;
  std::size_t samples_ = 0;
};

}  // namespace auger::dem
