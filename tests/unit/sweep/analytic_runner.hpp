#pragma once
// A case runner with a closed-form answer: the paper's basic method (Eq. 1 and 2) with psi 0.9,
// c0 5.5 and cement 1050 kg/m3, plus a fill that rises with pitch.
#include <ostream>

#include "auger/dem/sweep/sweep.hpp"

namespace auger::test {

inline dem::CaseResult analytic_case(const dem::SweepSpec& spec, const dem::SweepCase& c, std::ostream&) {
  const double D = c.D_mm / 1000.0, s = c.s_mm / 1000.0;
  dem::CaseResult r;
  r.Q_tph = 60.0 * 3.14159265358979 * D * D / 4.0 * c.n_rpm * s * 0.9 * 1.05;
  r.P_kW = 5.5 * r.Q_tph * spec.length_m / 367.0;
  r.Q_std_tph = 0.01 * r.Q_tph;
  r.P_std_kW = 0.02 * r.P_kW;
  r.fill = 0.5 + s;
  r.run_s = 1.0 + c.n_rpm / 100.0;
  r.steps = r.run_s / 2.66e-5;
  // psi over the annulus share of D^2, and the basic method's c0 g L / 3.6e6 per tonne.
  r.eta_v = 0.9 * D * D / (D * D - 0.06 * 0.06);
  r.eta_v_std = 0.01 * r.eta_v;
  r.E_kWh_per_t = r.P_kW / r.Q_tph;
  r.E_std_kWh_per_t = 0.015 * r.E_kWh_per_t;
  return r;
}

}  // namespace auger::test
