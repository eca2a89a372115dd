#pragma once
// Small tables built in code for the estimator tests.
#include <functional>
#include <vector>

#include "auger/estimator/table.hpp"

namespace auger::test {

/// A table over D, d, s, n (mm, mm, mm, rpm) whose channels Q_tph and P_kW are given by `f`.
inline Table make_table(const std::vector<double>& D, const std::vector<double>& d,
                        const std::vector<double>& s, const std::vector<double>& n,
                        const std::function<void(double, double, double, double, double*, double*)>& f) {
  Table t;
  t.axes = {{"D_mm", "mm", D}, {"d_mm", "mm", d}, {"s_mm", "mm", s}, {"n_rpm", "rpm", n}};
  t.channels = {{"Q_tph", "tph"}, {"P_kW", "kW"}};
  t.metadata = {{"L_m", "4"}, {"source", "test"}};
  for (double a : D)
    for (double b : d)
      for (double c : s)
        for (double e : n) {
          double Q = 0, P = 0;
          f(a, b, c, e, &Q, &P);
          t.values.push_back(Q);
          t.values.push_back(P);
        }
  return t;
}

/// Q and P linear in every axis: multilinear interpolation must reproduce them exactly.
inline void linear_model(double D, double d, double s, double n, double* Q, double* P) {
  *Q = 0.01 * D - 0.02 * d + 0.03 * s + 0.05 * n + 1.0;
  *P = 0.001 * D + 0.002 * d + 0.0005 * s + 0.004 * n;
}

}  // namespace auger::test
