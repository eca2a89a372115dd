// The model at one geometry over speed (speed_curve.hpp): the table sampled through the
// estimator at its speed nodes, its own effects dropped, then interpolated linearly in speed.
#include "auger/diagnosis/speed_curve.hpp"

#include <algorithm>
#include <cstdio>

#include "auger/estimator/estimator.hpp"
#include "auger/units.hpp"

namespace auger::diagnosis {
namespace {

bool curve_predict(const void* context, double n_rpm, double* Q_tph, double* P_kW) {
  static_cast<const SpeedCurve*>(context)->predict(n_rpm, Q_tph, P_kW);
  return true;
}

}  // namespace

SpeedCurve SpeedCurve::from_table(const Table& table, double D_mm, double d_mm, double s_mm) {
  Table base = table;
  base.metadata.erase(std::remove_if(base.metadata.begin(), base.metadata.end(),
                                     [](const auto& kv) { return kv.first == "effect"; }),
                      base.metadata.end());
  const std::vector<std::uint8_t> blob = encode_augtab(base);
  TableView view;
  Status s = view.open(blob.data(), blob.size());
  Estimator est;
  if (s == Status::kOk) s = est.open(&view);
  if (s != Status::kOk) throw TableError(std::string("model table: ") + status_message(s));
  const char* const names[3] = {"D_mm", "d_mm", "s_mm"};
  const double geometry[3] = {D_mm, d_mm, s_mm};
  for (int g = 0; g < 3; ++g) {
    const int a = table.find_axis(names[g]);
    if (a < 0) continue;
    const auto& v = table.axes[static_cast<std::size_t>(a)].values;
    const double tol = 1e-9 * std::max(1.0, v.back());
    if (geometry[g] < v.front() - tol || geometry[g] > v.back() + tol) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "geometry %s = %g is outside the table's range %g..%g", names[g],
                    geometry[g], v.front(), v.back());
      throw TableError(msg);
    }
  }
  const int n_axis = table.find_axis("n_rpm");
  if (n_axis < 0) throw TableError("model table: no n_rpm axis");
  SpeedCurve c;
  c.n_ = table.axes[static_cast<std::size_t>(n_axis)].values;
  Query q;
  q.outer_diameter_m = mm_to_m(D_mm);
  q.shaft_diameter_m = mm_to_m(d_mm);
  q.pitch_m = mm_to_m(s_mm);
  for (std::size_t i = 0; i < est.extra_axis_count(); ++i)
    q.extra[i] = table.axes[est.extra_axis(i)].values.front();
  for (double n : c.n_) {
    q.speed_rad_s = rpm_to_rad_s(n);
    Prediction p;
    s = est.predict(q, OutOfRange::kClamp, &p);
    if (s != Status::kOk) throw TableError(std::string("model table: ") + status_message(s));
    c.Q_.push_back(kg_s_to_tph(p.base_flow_kg_s));
    c.P_.push_back(W_to_kW(p.base_power_W));
  }
  if (c.n_.size() == 1) {  // one speed: extend as proportional to speed through the origin
    throw TableError("model table has one speed only; diagnosis needs a speed axis");
  }
  return c;
}

void SpeedCurve::predict(double n_rpm, double* Q_tph, double* P_kW) const {
  const std::size_t last = n_.size() - 1;
  if (n_rpm <= n_.front()) {
    *Q_tph = Q_.front();
    *P_kW = P_.front();
    return;
  }
  if (n_rpm >= n_[last]) {
    *Q_tph = Q_[last];
    *P_kW = P_[last];
    return;
  }
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(n_.begin(), n_.end(), n_rpm) - n_.begin());
  const std::size_t lo = hi - 1;
  const double u = (n_rpm - n_[lo]) / (n_[hi] - n_[lo]);
  *Q_tph = Q_[lo] + u * (Q_[hi] - Q_[lo]);
  *P_kW = P_[lo] + u * (P_[hi] - P_[lo]);
}

BaseModel SpeedCurve::base_model() const { return BaseModel{this, &curve_predict}; }

}  // namespace auger::diagnosis
