#pragma once
/// The mean axial velocity of the particles in a cross-section (the paper's Fig. 7): particles
/// whose centre lies in a slice lo <= x < hi are binned on a (y, z) grid and their v_x averaged
/// over all the samples taken.
#include <cstddef>
#include <string>
#include <vector>

#include "auger/dem/core/particles.hpp"

namespace auger::dem {

class VelocityField {
 public:
  /// Slice x in [x_lo_m, x_hi_m) (wrapped into [0, period_m) first when period_m > 0), grid of
  /// ny x nz bins over y in [y_lo_m, y_hi_m), z in [z_lo_m, z_hi_m). Throws std::invalid_argument
  /// on empty ranges or no bins.
  VelocityField(double x_lo_m, double x_hi_m, double y_lo_m, double y_hi_m, double z_lo_m, double z_hi_m,
                std::size_t ny, std::size_t nz, double period_m = 0.0);

  /// Adds one sample of every particle in the slice. O(particles).
  void sample(const Particles& p);
  std::size_t samples() const { return samples_; }
  std::size_t ny() const { return ny_; }
  std::size_t nz() const { return nz_; }
  double y_centre_m(std::size_t j) const { return y_lo_ + (static_cast<double>(j) + 0.5) * dy_; }
  double z_centre_m(std::size_t k) const { return z_lo_ + (static_cast<double>(k) + 0.5) * dz_; }
  /// Mean v_x of the particle visits of bin (j, k), m/s; 0 where no particle came.
  double mean_vx_m_s(std::size_t j, std::size_t k) const;
  /// Particle visits of bin (j, k) per sample.
  double occupancy(std::size_t j, std::size_t k) const;
  /// The raw sums (for a checkpoint) and setting them back. set_sums throws
  /// std::invalid_argument when the bin count differs.
  const std::vector<double>& vx_sum() const { return vx_sum_; }
  const std::vector<double>& visits() const { return visits_; }
  void set_sums(std::vector<double> vx_sum, std::vector<double> visits, std::size_t samples);
  /// Writes y_m,z_m,occupancy,vx_mean_m_s (one row per bin). Throws std::runtime_error on I/O.
  void write_csv(const std::string& path, const std::string& comment) const;

 private:
  double x_lo_, x_hi_, y_lo_, z_lo_, dy_, dz_, period_;
  std::size_t ny_, nz_, samples_ = 0;
  std::vector<double> vx_sum_;
  std::vector<double> visits_;
};

}  // namespace auger::dem
