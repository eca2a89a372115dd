// The mean axial velocity in a cross-section slice (velocity_field.hpp): particle visits and v_x
// summed per (y, z) bin, their means and occupancy, and the CSV the plots read.
#include "auger/dem/measure/velocity_field.hpp"
#include "auger/dem/errors.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <utility>

namespace auger::dem {

VelocityField::VelocityField(double x_lo, double x_hi, double y_lo, double y_hi, double z_lo, double z_hi,
                             std::size_t ny, std::size_t nz, double period)
    : x_lo_(x_lo), x_hi_(x_hi), y_lo_(y_lo), z_lo_(z_lo), period_(period), ny_(ny), nz_(nz) {
  if (!(x_hi > x_lo) || !(y_hi > y_lo) || !(z_hi > z_lo))
    throw BadInput<std::invalid_argument>("velocity field: empty range");
  if (ny == 0 || nz == 0) throw BadInput<std::invalid_argument>("velocity field: no bins");
  dy_ = (y_hi - y_lo) / static_cast<double>(ny);
  dz_ = (z_hi - z_lo) / static_cast<double>(nz);
  vx_sum_.assign(ny * nz, 0.0);
  visits_.assign(ny * nz, 0.0);
}

void VelocityField::sample(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    double x = p.x[i].x;
    if (period_ > 0.0) x -= period_ * std::floor(x / period_);
    if (x < x_lo_ || x >= x_hi_) continue;
    const double fj = std::floor((p.x[i].y - y_lo_) / dy_), fk = std::floor((p.x[i].z - z_lo_) / dz_);
    if (fj < 0 || fk < 0 || fj >= static_cast<double>(ny_) || fk >= static_cast<double>(nz_)) continue;
    const std::size_t b = static_cast<std::size_t>(fj) * nz_ + static_cast<std::size_t>(fk);
    vx_sum_[b] += p.v[i].x;
    visits_[b] += 1.0;
  }
  ++samples_;
}

double VelocityField::mean_vx_m_s(std::size_t j, std::size_t k) const {
  const std::size_t b = j * nz_ + k;
  return visits_[b] > 0 ? vx_sum_[b] / visits_[b] : 0.0;
}

double VelocityField::occupancy(std::size_t j, std::size_t k) const {
  return samples_ ? visits_[j * nz_ + k] / static_cast<double>(samples_) : 0.0;
}

void VelocityField::write_csv(const std::string& path, const std::string& comment) const {
  std::ofstream f(path);
  if (!f) throw IoFailure(path + ": cannot open for writing");
  f << "# " << comment << "\n# " << samples_ << " samples, slice x in [" << x_lo_ << ", " << x_hi_
    << ") m\ny_m,z_m,occupancy,vx_mean_m_s\n"
    << std::setprecision(6);
  for (std::size_t j = 0; j < ny_; ++j)
    for (std::size_t k = 0; k < nz_; ++k)
      f << y_centre_m(j) << "," << z_centre_m(k) << "," << occupancy(j, k) << "," << mean_vx_m_s(j, k) << "\n";
}

void VelocityField::set_sums(std::vector<double> vx_sum, std::vector<double> visits, std::size_t samples) {
  if (vx_sum.size() != vx_sum_.size() || visits.size() != visits_.size())
    throw BadInput<std::invalid_argument>("velocity field: " + std::to_string(vx_sum.size()) + " bins restored, " +
                                          std::to_string(vx_sum_.size()) + " configured");
  vx_sum_ = std::move(vx_sum);
  visits_ = std::move(visits);
  samples_ = samples;
}

}  // namespace auger::dem
