#pragma once
/// A model at one geometry as a function of speed: Q_m(n), P_m(n). Multilinear interpolation
/// is a tensor product of linear ones, so sampling the table at its own speed nodes for the
/// record's geometry and interpolating linearly in n gives exactly what the estimator gives,
/// at a fraction of the cost (the fits evaluate the model millions of times).
#include <string>
#include <vector>

#include "auger/estimator/effects.hpp"
#include "auger/estimator/table.hpp"

namespace auger::diagnosis {

class SpeedCurve {
 public:
  /// Samples `table` (its effects ignored: this is the base model) at D, d, s in mm for every
  /// speed node. Extra axes take their first value. Throws TableError when the geometry is
  /// outside the table (naming the axis and the range).
  static SpeedCurve from_table(const Table& table, double D_mm, double d_mm, double s_mm);

  /// Base prediction at n_rpm (linear, clamped to the speed range).
  void predict(double n_rpm, double* Q_tph, double* P_kW) const;
  /// The C-style hook that apply_effects needs for inlet_limit; valid while *this lives.
  BaseModel base_model() const;

  double min_rpm() const { return n_.front(); }
  double max_rpm() const { return n_.back(); }
  const std::vector<double>& nodes_rpm() const { return n_; }

 private:
  std::vector<double> n_, Q_, P_;
};

}  // namespace auger::diagnosis
