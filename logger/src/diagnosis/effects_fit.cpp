// Fitting effects to a record (effects_fit.hpp): the fit data, the Levenberg-Marquardt fit
// (Eigen's module, or our own on the same residuals) with a step time and a delay profiled on a
// grid, the 95 % intervals over clusters in time, and the implausibility of a fitted effect. What
// each effect needs (boxes, starts, variants, plausible ranges) is its row (effect_descriptor.hpp).
#include "auger/diagnosis/effects_fit.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "auger/diagnosis/effect_descriptor.hpp"

namespace auger::diagnosis {
namespace {

using Values = std::vector<std::array<double, kMaxEffectParams>>;

constexpr double kHuge = std::numeric_limits<double>::max();

bool is_grid(EffectKind kind, std::size_t index) {
  return index == 0 && effect_descriptor(kind).grid != GridParam::kNone;
}

struct Slot {
  std::size_t term;
  std::size_t index;
};

using Ranges = RecordRanges;

Ranges ranges_of(const FitData& d) {
  Ranges r;
  r.n_min = *std::min_element(d.n_rpm.begin(), d.n_rpm.end());
  r.n_max = std::max(*std::max_element(d.n_rpm.begin(), d.n_rpm.end()), 1e-6);
  r.h_max = d.h_span;
  r.t_min = d.t_s.front();
  r.t_max = d.t_s.back();
  return r;
}

// Box of a parameter and its typical size (for finite differences): the row's, in a box that
// is unbounded where the row leaves it.
void bounds(const FitData& d, const Ranges& r, EffectKind kind, std::size_t i, double* lo, double* hi,
            double* typical) {
  ParamBox box;
  box.lo = -kHuge;
  box.hi = kHuge;
  box.typical = 1.0;
  if (kind < EffectKind::kCount) effect_descriptor(kind).bounds(d, r, i, &box);
  *lo = box.lo;
  *hi = box.hi;
  *typical = box.typical;
}

EffectSet build_set(const FitData& d, const Candidate& c, const Values& v) {
  EffectSet set = d.fixed;
  for (std::size_t j = 0; j < c.terms.size(); ++j) {
    Effect e;
    e.kind = c.terms[j].kind;
    for (std::size_t i = 0; i < kMaxEffectParams; ++i) e.params[i] = v[j][i];
    set.add(e);
  }
  return set;
}

double t_quantile_975(std::size_t dof) {
  static const double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                    2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                    2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof == 0) return kTable[0];
  if (dof <= 30) return kTable[dof - 1];
  return 1.959963984540054 + 2.37 / static_cast<double>(dof);  // Cornish-Fisher, first term
}

class Problem {
 public:
  Problem(const FitData& d, const Candidate& c, const std::vector<std::uint8_t>& active)
      : d_(d), c_(c), active_(active), r_(ranges_of(d)) {
    for (std::size_t j = 0; j < c.terms.size(); ++j) {
      const EffectSpec& spec = effect_spec(c.terms[j].kind);
      for (std::size_t i = 0; i < spec.param_count; ++i) {
        if ((c.terms[j].free_mask & (1u << i)) == 0) continue;
        if (is_grid(c.terms[j].kind, i)) grid_.push_back({j, i});
        else cont_.push_back({j, i});
      }
    }
    for (std::size_t i = 0; i < d.size(); ++i)
      if (active[i]) idx_.push_back(i);
  }

  const std::vector<Slot>& cont() const { return cont_; }
  const std::vector<Slot>& grid() const { return grid_; }
  const std::vector<std::size_t>& idx() const { return idx_; }

  double& at(Values& v, const Slot& s) const { return v[s.term][s.index]; }
  void box(const Slot& s, double* lo, double* hi, double* typ) const {
    bounds(d_, r_, c_.terms[s.term].kind, s.index, lo, hi, typ);
  }

  void mse(const Values& v, double* mq, double* mp) const {
    predict_all(d_, build_set(d_, c_, v), &Q_, &P_);
    mse_of(Q_, P_, mq, mp);
  }
  void mse_of(const std::vector<double>& Q, const std::vector<double>& P, double* mq, double* mp) const {
    double sq = 0.0, sp = 0.0;
    for (std::size_t i : idx_) {
      const double eq = d_.w_Q[i] * (Q[i] - d_.Q_y[i]), ep = d_.w_P[i] * (P[i] - d_.P_y[i]);
      sq += eq * eq;
      sp += ep * ep;
    }
    const double n = std::max<double>(1.0, static_cast<double>(idx_.size()));
    *mq = std::max(sq / n, 1e-16);
    *mp = std::max(sp / n, 1e-16);
  }
  double cost(const Values& v, double sq2, double sp2) const {
    double mq = 0.0, mp = 0.0;
    mse(v, &mq, &mp);
    return mq / sq2 + mp / sp2;
  }

  // Residual vector (normalised by the channel scales) at v: [Q part; P part].
  void residuals(const Values& v, double sq, double sp, Eigen::VectorXd* r) const {
    predict_all(d_, build_set(d_, c_, v), &Q_, &P_);
    const std::size_t n = idx_.size();
    r->resize(static_cast<Eigen::Index>(2 * n));
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = idx_[k];
      (*r)(static_cast<Eigen::Index>(k)) = d_.w_Q[i] * (Q_[i] - d_.Q_y[i]) / sq;
      (*r)(static_cast<Eigen::Index>(n + k)) = d_.w_P[i] * (P_[i] - d_.P_y[i]) / sp;
    }
  }

  // Central-difference Jacobian of the residual vector over the continuous slots.
  void jacobian(const Values& v, double sq, double sp, Eigen::MatrixXd* J) const {
    const std::size_t n = idx_.size();
    J->resize(static_cast<Eigen::Index>(2 * n), static_cast<Eigen::Index>(cont_.size()));
    Eigen::VectorXd rp, rm;
    for (std::size_t s = 0; s < cont_.size(); ++s) {
      double lo, hi, typ;
      box(cont_[s], &lo, &hi, &typ);
      Values vp = v, vm = v;
      const double x = v[cont_[s].term][cont_[s].index];
      const double h = 1e-5 * std::max(std::fabs(x), typ);
      at(vp, cont_[s]) = x + h;
      at(vm, cont_[s]) = x - h;
      residuals(vp, sq, sp, &rp);
      residuals(vm, sq, sp, &rm);
      J->col(static_cast<Eigen::Index>(s)) = (rp - rm) / (2.0 * h);
    }
  }

  // Levenberg-Marquardt over the continuous slots with fixed channel scales; clamps to the box.
  void levenberg_marquardt(Values* v, double sq, double sp, int max_iter) const {
    if (cont_.empty()) return;
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    residuals(*v, sq, sp, &r);
    double c = r.squaredNorm();
    double lambda = 1e-3;
    for (int it = 0; it < max_iter; ++it) {
      jacobian(*v, sq, sp, &J);
      const Eigen::MatrixXd A = J.transpose() * J;
      const Eigen::VectorXd g = J.transpose() * r;
      bool improved = false;
      double c_new = c;
      while (lambda < 1e12) {
        Eigen::MatrixXd M = A;
        for (Eigen::Index k = 0; k < M.rows(); ++k) M(k, k) += lambda * std::max(A(k, k), 1e-12) + 1e-14;
        const Eigen::VectorXd step = M.ldlt().solve(-g);
        Values trial = *v;
        for (std::size_t s = 0; s < cont_.size(); ++s) {
          double lo, hi, typ;
          box(cont_[s], &lo, &hi, &typ);
          at(trial, cont_[s]) = std::clamp(at(trial, cont_[s]) + step(static_cast<Eigen::Index>(s)), lo, hi);
        }
        Eigen::VectorXd r_trial;
        residuals(trial, sq, sp, &r_trial);
        c_new = r_trial.squaredNorm();
        if (std::isfinite(c_new) && c_new < c) {
          *v = trial;
          r = r_trial;
          lambda = std::max(lambda / 4.0, 1e-9);
          improved = true;
          break;
        }
        lambda *= 5.0;
      }
      if (!improved) break;
      const double gain = (c - c_new) / std::max(c, 1e-300);
      c = c_new;
      if (gain < 1e-9) break;
    }
  }

  // The same fit on Eigen's Levenberg-Marquardt (MINPACK's lmder: a trust region on a pivoted
  // QR with column scaling), with the same residuals, Jacobian and iteration limit. The box by
  // projection rather than a smooth transform: many fits end on a bound (a drive's P0 = 0,
  // eta = 1), where a transform's derivative vanishes and the fit crawls. The residuals are those
  // of the parameters clamped to the box, x is clamped back after every step (which leaves the
  // residuals as they were), and a parameter held on its bound by a gradient pointing out gets a
  // zero Jacobian column (the projected problem's derivative), so that no step is spent on it.
  void eigen_levenberg_marquardt(Values* v, double sq, double sp, int max_iter) const {
    if (cont_.empty()) return;
    const auto p = static_cast<Eigen::Index>(cont_.size());
    Eigen::VectorXd lo(p), hi(p), x(p);
    for (Eigen::Index s = 0; s < p; ++s) {
      double typ;
      box(cont_[static_cast<std::size_t>(s)], &lo(s), &hi(s), &typ);
      x(s) = std::clamp(at(*v, cont_[static_cast<std::size_t>(s)]), lo(s), hi(s));
    }
    struct Functor : Eigen::DenseFunctor<double> {
      const Problem& pb;
      const Values& base;
      const Eigen::VectorXd &lo, &hi;
      double sq, sp;
      // The Jacobian is asked for where f was last evaluated (at the box's projection of x).
      mutable Eigen::VectorXd last_x, last_r;
      Functor(const Problem& pb_, const Values& base_, const Eigen::VectorXd& lo_, const Eigen::VectorXd& hi_,
              double sq_, double sp_)
          : Eigen::DenseFunctor<double>(static_cast<int>(lo_.size()), static_cast<int>(2 * pb_.idx().size())),
            pb(pb_), base(base_), lo(lo_), hi(hi_), sq(sq_), sp(sp_) {}
      Values values_at(const InputType& x) const {
        Values w = base;
        for (std::size_t s = 0; s < pb.cont().size(); ++s) {
          const auto k = static_cast<Eigen::Index>(s);
          pb.at(w, pb.cont()[s]) = std::clamp(x(k), lo(k), hi(k));
        }
        return w;
      }
      int operator()(const InputType& x, ValueType& f) const {
        pb.residuals(values_at(x), sq, sp, &f);
        last_x = x.cwiseMax(lo).cwiseMin(hi);
        last_r = f;
        return 0;
      }
      int df(const InputType& x, JacobianType& J) const {
        const Values w = values_at(x);
        pb.jacobian(w, sq, sp, &J);
        if (last_x.size() != x.size() || last_x != x.cwiseMax(lo).cwiseMin(hi)) (*this)(x, last_r);
        const Eigen::VectorXd g = J.transpose() * last_r;
        for (Eigen::Index k = 0; k < J.cols(); ++k)
          if ((x(k) <= lo(k) && g(k) > 0.0) || (x(k) >= hi(k) && g(k) < 0.0)) J.col(k).setZero();
        return 0;
      }
    };
    Functor f(*this, *v, lo, hi, sq, sp);
    Eigen::LevenbergMarquardt<Functor> lm(f);
    // Function evaluations beyond the Jacobians: a step rejected this often is no step.
    lm.setMaxfev(20 * (max_iter + 1));
    if (lm.minimizeInit(x) == Eigen::LevenbergMarquardtSpace::ImproperInputParameters) return;
    for (int it = 0; it < max_iter; ++it) {
      const auto status = lm.minimizeOneStep(x);
      x = x.cwiseMax(lo).cwiseMin(hi);
      if (status != Eigen::LevenbergMarquardtSpace::Running) break;
    }
    // MINPACK takes only steps that lower the cost: x is never worse than the (projected) start.
    *v = f.values_at(x);
  }

  // A step time (material_change t0): P is affine in m for a given t0, so every split point is
  // scored at once from suffix sums. Returns the profile (excess cost, normalised by sp^2) per
  // active sample.
  std::vector<double> profile_t0(Values* v, const Slot& slot, double sp) const {
    Values v1 = *v, v2 = *v;
    v1[slot.term][1] = 1.0;
    v2[slot.term][1] = 2.0;
    v2[slot.term][0] = -kHuge;
    std::vector<double> Q1, P1, Q2, P2;
    predict_all(d_, build_set(d_, c_, v1), &Q1, &P1);
    predict_all(d_, build_set(d_, c_, v2), &Q2, &P2);
    const std::size_t n = idx_.size();
    std::vector<double> s_de(n + 1, 0.0), s_dd(n + 1, 0.0);
    for (std::size_t k = n; k-- > 0;) {
      const std::size_t i = idx_[k];
      const double w2 = d_.w_P[i] * d_.w_P[i];
      const double dd = P2[i] - P1[i], e = d_.P_y[i] - P1[i];
      s_de[k] = s_de[k + 1] + w2 * dd * e;
      s_dd[k] = s_dd[k + 1] + w2 * dd * dd;
    }
    double m_lo, m_hi, typ;
    bounds(d_, r_, c_.terms[slot.term].kind, 1, &m_lo, &m_hi, &typ);
    const std::size_t margin = std::max<std::size_t>(5, n / 50);
    std::vector<double> red(n, -kHuge);
    std::size_t best = n;
    for (std::size_t k = margin; k + margin < n; ++k) {
      if (s_dd[k] <= 0.0) continue;
      const double dm = std::clamp(s_de[k] / s_dd[k], m_lo - 1.0, m_hi - 1.0);
      red[k] = 2.0 * dm * s_de[k] - dm * dm * s_dd[k];
      if (best == n || red[k] > red[best]) best = k;
    }
    std::vector<double> excess(n, kHuge);
    if (best == n) return excess;
    const std::size_t i = idx_[best];
    at(*v, slot) = i > 0 ? 0.5 * (d_.t_s[i - 1] + d_.t_s[i]) : d_.t_s[i];
    (*v)[slot.term][1] = 1.0 + std::clamp(s_de[best] / s_dd[best], m_lo - 1.0, m_hi - 1.0);
    const double n_act = static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k)
      if (red[k] > -kHuge) excess[k] = (red[best] - red[k]) / (n_act * sp * sp) * n_act;
    return excess;
  }

  // A delay (scale_lag tau): it lives on the sample grid, so it is scanned; returns the excess
  // cost (normalised by sq^2) per grid step j (tau = j dt).
  std::vector<double> profile_tau(Values* v, const Slot& slot, double sq, bool refine_T, bool local = false) const {
    Values v0 = *v;
    v0[slot.term][0] = 0.0;
    v0[slot.term][1] = 0.0;
    EffectSet set = build_set(d_, c_, v0);
    std::vector<double> Qs, Ps;
    predict_all(d_, set, &Qs, &Ps);  // with a zero lag: the static flow
    double lo, hi, typ;
    box(slot, &lo, &hi, &typ);
    const auto steps = static_cast<std::size_t>(std::floor(hi / d_.dt_s + 1e-9));
    auto sse_of = [&](double tau, double T) {
      LagFilter f;
      std::size_t k = 0;
      double s = 0.0;
      for (std::size_t i = 0; i < d_.size(); ++i) {
        if (d_.run_start[i]) f.reset(tau, T, Qs[i]);
        const double q = f.step(d_.t_s[i], Qs[i]);
        if (k < idx_.size() && idx_[k] == i) {
          const double e = d_.w_Q[i] * (q - d_.Q_y[i]);
          s += e * e;
          ++k;
        }
      }
      return s;
    };
    // Coarse scan at the current T, then T refitted (golden section) for the delays near the
    // best: delay and filter trade against each other along a ridge.
    double T_best = (*v)[slot.term][1];
    std::vector<double> sse(steps + 1, 0.0), T_of(steps + 1, T_best);
    std::size_t best = 0;
    // A local scan (near the current delay) when the delay is already known from a fit.
    const auto j_now = static_cast<std::size_t>(std::lround(std::max(0.0, at(*v, slot)) / d_.dt_s));
    const std::size_t scan_lo = local ? (j_now >= 4 ? j_now - 4 : 0) : 0;
    const std::size_t scan_hi = local ? std::min(steps, j_now + 4) : steps;
    std::fill(sse.begin(), sse.end(), kHuge);
    best = scan_lo;
    for (std::size_t j = scan_lo; j <= scan_hi; ++j) {
      sse[j] = sse_of(static_cast<double>(j) * d_.dt_s, T_best);
      if (sse[j] < sse[best]) best = j;
    }
    double T_lo_box, T_hi_box, T_typ;
    bounds(d_, r_, c_.terms[slot.term].kind, 1, &T_lo_box, &T_hi_box, &T_typ);
    const double T_hi = std::min(T_hi_box, std::max(120.0, 4.0 * T_best));
    const std::size_t reach = refine_T ? 3 : 0;
    const std::size_t j_lo = best >= reach ? best - reach : 0, j_hi = std::min(steps, best + reach);
    for (std::size_t j = j_lo; refine_T && j <= j_hi; ++j) {
      const double tau = static_cast<double>(j) * d_.dt_s;
      const double phi = 0.6180339887498949;
      double a = 0.0, b = T_hi;
      double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
      double f1 = sse_of(tau, x1), f2 = sse_of(tau, x2);
      for (int it = 0; it < 22; ++it) {
        if (f1 < f2) {
          b = x2; x2 = x1; f2 = f1; x1 = b - phi * (b - a); f1 = sse_of(tau, x1);
        } else {
          a = x1; x1 = x2; f1 = f2; x2 = a + phi * (b - a); f2 = sse_of(tau, x2);
        }
      }
      const double T = f1 < f2 ? x1 : x2, f = std::min(f1, f2);
      if (f < sse[j]) {
        sse[j] = f;
        T_of[j] = T;
      }
    }
    for (std::size_t j = 0; j <= steps; ++j)
      if (sse[j] < sse[best]) best = j;
    (*v)[slot.term][1] = T_of[best];
    at(*v, slot) = static_cast<double>(best) * d_.dt_s;
    std::vector<double> excess(steps + 1);
    for (std::size_t j = 0; j <= steps; ++j) excess[j] = sse[j] >= kHuge ? kHuge : (sse[j] - sse[best]) / (sq * sq);
    return excess;
  }

 private:
  const FitData& d_;
  const Candidate& c_;
  const std::vector<std::uint8_t>& active_;
  Ranges r_;
  std::vector<Slot> cont_, grid_;
  std::vector<std::size_t> idx_;
  mutable std::vector<double> Q_, P_;
};

Values neutral_values(const Candidate& c) {
  Values v(c.terms.size());
  for (std::size_t j = 0; j < c.terms.size(); ++j) {
    const EffectSpec& spec = effect_spec(c.terms[j].kind);
    v[j].fill(0.0);
    for (std::size_t i = 0; i < spec.param_count; ++i) v[j][i] = spec.neutral[i];
  }
  return v;
}

double quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(k), x.end());
  return x[k];
}

}  // namespace

FitData make_fit_data(const MeasuredRecord& rec, const SpeedCurve& curve, const EffectSet& fixed,
                      std::size_t first, std::size_t last, std::size_t stride) {
  FitData d;
  d.curve = &curve;
  d.fixed = fixed;
  stride = std::max<std::size_t>(stride, 1);
  last = std::min(last, rec.size());
  for (std::size_t i = first; i < last; i += stride) {
    d.t_s.push_back(rec.t_s[i]);
    d.n_rpm.push_back(rec.n_rpm[i]);
    d.level.push_back(rec.hopper_level[i]);
    d.hours.push_back(rec.hours[i]);
    d.Q_y.push_back(rec.Q_tph[i]);
    d.P_y.push_back(rec.P_kW[i]);
    double Q = 0.0, P = 0.0;
    curve.predict(rec.n_rpm[i], &Q, &P);
    d.Q_m.push_back(Q);
    d.P_m.push_back(P);
  }
  const std::size_t n = d.size();
  if (n < 2) throw MeasuredError(rec.source + ": too few samples to diagnose");
  std::vector<double> dts;
  dts.reserve(n);
  for (std::size_t i = 1; i < n; ++i) dts.push_back(d.t_s[i] - d.t_s[i - 1]);
  d.dt_s = std::max(quantile(dts, 0.5), 1e-6);
  d.run_start.assign(n, 0);
  d.run_start[0] = 1;
  for (std::size_t i = 1; i < n; ++i)
    if (d.t_s[i] - d.t_s[i - 1] > 5.0 * d.dt_s) d.run_start[i] = 1;
  double sq = 0.0, sp = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sq += d.Q_m[i];
    sp += d.P_m[i];
  }
  d.has_level = rec.has_hopper_level;
  d.has_hours = rec.has_hours;
  d.h_first = d.hours.front();
  d.h_span = *std::max_element(d.hours.begin(), d.hours.end()) - d.h_first;
  d.mean_Q_tph = sq / static_cast<double>(n);
  d.mean_P_kW = sp / static_cast<double>(n);
  d.w_Q.resize(n);
  d.w_P.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.w_Q[i] = 1.0 / std::max(std::fabs(d.Q_m[i]), std::max(0.1 * std::fabs(d.mean_Q_tph), 1e-12));
    d.w_P[i] = 1.0 / std::max(std::fabs(d.P_m[i]), std::max(0.1 * std::fabs(d.mean_P_kW), 1e-12));
  }
  return d;
}

std::size_t Candidate::param_count() const {
  std::size_t n = 0;
  for (const Term& t : terms)
    for (std::size_t i = 0; i < kMaxEffectParams; ++i) n += (t.free_mask >> i) & 1u;
  return n;
}

std::string Candidate::label() const {
  if (terms.empty()) return "none";
  std::string s;
  for (const Term& t : terms) {
    if (!s.empty()) s += " + ";
    const EffectSpec& spec = effect_spec(t.kind);
    s += spec.name;
    s += "(";
    bool first = true;
    for (std::size_t i = 0; i < spec.param_count; ++i) {
      if ((t.free_mask & (1u << i)) == 0) continue;
      if (!first) s += ",";
      s += spec.params[i];
      first = false;
    }
    s += ")";
  }
  return s;
}

double FitResult::score() const { return 0.5 * (std::log(mse_Q) + std::log(mse_P)); }

std::vector<Term> terms_of(EffectKind kind) {
  std::vector<Term> out;
  if (kind >= EffectKind::kCount) return out;
  for (const unsigned mask : effect_descriptor(kind).variants)
    if (mask != 0) out.push_back({kind, mask});
  return out;
}

void predict_all(const FitData& d, const EffectSet& effects, std::vector<double>* Q_out,
                 std::vector<double>* P_out) {
  const std::size_t n = d.size();
  Q_out->resize(n);
  P_out->resize(n);
  const BaseModel base = d.curve->base_model();
  const Effect* lag = effects.find(EffectKind::kScaleLag);
  LagFilter filter;
  double* Q = Q_out->data();
  double* P = P_out->data();
  if (effects.count == 0) {
    std::copy(d.Q_m.begin(), d.Q_m.end(), Q);
    std::copy(d.P_m.begin(), d.P_m.end(), P);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    EffectInputs in;
    in.n_rpm = d.n_rpm[i];
    in.hopper_level = d.level[i];
    in.has_hopper_level = d.has_level;
    in.hours = d.hours[i];
    in.t_s = d.t_s[i];
    apply_effects(effects, base, in, d.Q_m[i], d.P_m[i], &Q[i], &P[i]);
    if (lag != nullptr) {
      if (d.run_start[i]) filter.reset(lag->params[0], lag->params[1], Q[i]);
      Q[i] = filter.step(d.t_s[i], Q[i]);
    }
  }
}

void weighted_mse(const FitData& d, const EffectSet& effects, const std::vector<std::uint8_t>& active,
                  double* mse_Q, double* mse_P) {
  std::vector<double> Q, P;
  predict_all(d, effects, &Q, &P);
  double sq = 0.0, sp = 0.0, n = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!active[i]) continue;
    const double eq = d.w_Q[i] * (Q[i] - d.Q_y[i]), ep = d.w_P[i] * (P[i] - d.P_y[i]);
    sq += eq * eq;
    sp += ep * ep;
    n += 1.0;
  }
  *mse_Q = std::max(sq / std::max(n, 1.0), 1e-16);
  *mse_P = std::max(sp / std::max(n, 1.0), 1e-16);
}

FitResult fit_candidate(const FitData& d, const Candidate& c, const std::vector<std::uint8_t>& active,
                        const EffectSet* start, bool quick, Solver solver) {
  Problem pb(d, c, active);
  FitResult best;
  best.candidate = c;
  if (pb.idx().size() < 4) return best;
  std::vector<Values> starts;
  Values v_init = neutral_values(c);
  std::vector<std::size_t> knees;
  for (std::size_t j = 0; j < c.terms.size(); ++j) {
    const Effect* e = start != nullptr ? start->find(c.terms[j].kind) : nullptr;
    if (e != nullptr) {
      for (std::size_t i = 0; i < kMaxEffectParams; ++i) v_init[j][i] = e->params[i];
      continue;
    }
    const EffectDescriptor& row = effect_descriptor(c.terms[j].kind);
    if (row.start != nullptr) row.start(d, v_init[j].data());
    if (row.speed_starts) knees.push_back(j);
  }
  if (knees.empty()) {
    starts.push_back(v_init);
  } else {
    std::vector<double> n_act;
    for (std::size_t i : pb.idx()) n_act.push_back(d.n_rpm[i]);
    for (double q : {0.2, 0.4, 0.6, 0.8}) {
      Values s = v_init;
      for (std::size_t j : knees) s[j][0] = quantile(n_act, q);
      starts.push_back(s);
    }
  }
  // A row's further start (a wear curve since hour zero) is made from each of the starts so far.
  const Ranges r = ranges_of(d);
  for (std::size_t j = 0; j < c.terms.size(); ++j) {
    const EffectDescriptor& row = effect_descriptor(c.terms[j].kind);
    if (row.extra_start == nullptr) continue;
    const std::size_t before = starts.size();
    for (std::size_t k = 0; k < before; ++k) {
      Values v = starts[k];
      if (!row.extra_start(d, r, c.terms[j].free_mask, v[j].data())) break;
      starts.push_back(v);
    }
  }
  const bool warm = quick;
  const bool has_grid = !pb.grid().empty();
  const int rounds = warm ? 2 : (has_grid ? 4 : 3);
  const int max_iter = warm ? 8 : 30;
  double best_score = kHuge;
  for (Values v : starts) {
    double mq = 0.0, mp = 0.0;
    pb.mse(v, &mq, &mp);
    for (int round = 0; round < rounds; ++round) {
      for (const Slot& g : pb.grid()) {
        // A delay already known from the start is scanned near it only.
        const EffectKind kind = c.terms[g.term].kind;
        const bool known = start != nullptr && start->find(kind) != nullptr;
        if (effect_descriptor(kind).grid == GridParam::kStepTime) pb.profile_t0(&v, g, std::sqrt(mp));
        else pb.profile_tau(&v, g, std::sqrt(mq), !warm && !known, known);
      }
      if (solver == Solver::kEigen) pb.eigen_levenberg_marquardt(&v, std::sqrt(mq), std::sqrt(mp), max_iter);
      else pb.levenberg_marquardt(&v, std::sqrt(mq), std::sqrt(mp), max_iter);
      pb.mse(v, &mq, &mp);
    }
    const double score = 0.5 * (std::log(mq) + std::log(mp));
    if (score < best_score) {
      best_score = score;
      best.ok = true;
      best.effects = build_set(d, c, v);
      best.mse_Q = mq;
      best.mse_P = mp;
      best.params.clear();
      for (std::size_t j = 0; j < c.terms.size(); ++j) {
        const EffectSpec& spec = effect_spec(c.terms[j].kind);
        for (std::size_t i = 0; i < spec.param_count; ++i) {
          if ((c.terms[j].free_mask & (1u << i)) == 0) continue;
          ParamEstimate p;
          p.kind = c.terms[j].kind;
          p.index = i;
          p.value = p.lo = p.hi = v[j][i];
          best.params.push_back(p);
        }
      }
    }
  }
  return best;
}

void compute_intervals(const FitData& d, const std::vector<std::uint8_t>& active, FitResult* fit) {
  if (!fit->ok) return;
  const Candidate& c = fit->candidate;
  Problem pb(d, c, active);
  Values v = neutral_values(c);
  for (std::size_t j = 0; j < c.terms.size(); ++j) {
    const Effect* e = fit->effects.find(c.terms[j].kind);
    for (std::size_t i = 0; i < kMaxEffectParams; ++i) v[j][i] = e->params[i];
  }
  const double sq = std::sqrt(fit->mse_Q), sp = std::sqrt(fit->mse_P);
  const std::size_t n = pb.idx().size();
  // Clusters for the sandwich: the runs of the record when there are enough of them (the
  // process drift is shared within a run), else contiguous blocks in time.
  std::vector<std::size_t> cluster_of(n, 0);
  std::size_t runs = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k == 0 || d.run_start[pb.idx()[k]] || pb.idx()[k] != pb.idx()[k - 1] + 1) ++runs;
    cluster_of[k] = runs - 1;
  }
  std::size_t clusters = 0;
  if (runs >= 4) {
    clusters = std::min<std::size_t>(runs, 16);
    for (std::size_t k = 0; k < n; ++k) cluster_of[k] = cluster_of[k] * clusters / runs;
  } else {
    clusters = std::clamp<std::size_t>(n / 50, 2, 16);
    for (std::size_t k = 0; k < n; ++k) cluster_of[k] = k * clusters / n;
  }
  const double tq = t_quantile_975(clusters - 1);
  auto find = [&](EffectKind kind, std::size_t index) -> ParamEstimate* {
    for (ParamEstimate& p : fit->params)
      if (p.kind == kind && p.index == index) return &p;
    return nullptr;
  };
  double inflation = 1.0;
  if (!pb.cont().empty()) {
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    pb.residuals(v, sq, sp, &r);
    pb.jacobian(v, sq, sp, &J);
    const Eigen::MatrixXd H = J.transpose() * J;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
    const Eigen::VectorXd ev = es.eigenvalues();
    const double cutoff = 1e-12 * std::max(ev.maxCoeff(), 1e-300);
    Eigen::VectorXd inv = ev;
    for (Eigen::Index k = 0; k < ev.size(); ++k) inv(k) = ev(k) > cutoff ? 1.0 / ev(k) : 1.0 / cutoff;
    const Eigen::MatrixXd Hinv = es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
    // Scores summed per contiguous block (both channels of a sample in the same block).
    const auto p = static_cast<Eigen::Index>(pb.cont().size());
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(p, p);
    std::vector<Eigen::VectorXd> g(clusters, Eigen::VectorXd::Zero(p));
    std::vector<double> leverage(clusters, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::VectorXd& gc = g[cluster_of[k]];
      for (const std::size_t row : {k, n + k}) {
        const Eigen::VectorXd j = J.row(static_cast<Eigen::Index>(row)).transpose();
        gc += j * r(static_cast<Eigen::Index>(row));
        leverage[cluster_of[k]] += j.dot(Hinv * j);
      }
    }
    // A cluster that pulls the fit towards itself leaves a residual smaller than its error: with
    // a handful of runs and an effect that changes only between them (wear over the hours), the
    // plain sandwich is several times too narrow. Each cluster's score is scaled up by its
    // leverage (the scalar form of the CR2 correction, Bell and McCaffrey 2002).
    for (std::size_t k = 0; k < clusters; ++k) {
      const double keep = 1.0 - std::min(leverage[k], 0.9);
      B += g[k] * g[k].transpose() / keep;
    }
    const Eigen::MatrixXd robust = Hinv * B * Hinv;
    // The same clusters as a random effect (white noise plus a level shared within a cluster,
    // each channel its own): its variance is pooled over every cluster, also those that say
    // nothing about the parameter, so with a handful of runs it is far steadier than the
    // sandwich, whose few cluster scores can all be small by chance.
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(p, p);
    for (std::size_t ch = 0; ch < 2; ++ch) {
      std::vector<double> sum(clusters, 0.0), count(clusters, 0.0);
      std::vector<Eigen::VectorXd> jsum(clusters, Eigen::VectorXd::Zero(p));
      Eigen::MatrixXd JJ = Eigen::MatrixXd::Zero(p, p);
      for (std::size_t k = 0; k < n; ++k) {
        const auto row = static_cast<Eigen::Index>(ch * n + k);
        sum[cluster_of[k]] += r(row);
        count[cluster_of[k]] += 1.0;
        jsum[cluster_of[k]] += J.row(row).transpose();
        JJ += J.row(row).transpose() * J.row(row);
      }
      double within = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const double e = r(static_cast<Eigen::Index>(ch * n + k)) - sum[cluster_of[k]] / count[cluster_of[k]];
        within += e * e;
      }
      const double var_w = within / std::max(1.0, static_cast<double>(n) - static_cast<double>(clusters));
      double excess = 0.0, weight = 0.0;
      for (std::size_t k = 0; k < clusters; ++k) {
        excess += sum[k] * sum[k] - count[k] * var_w;
        weight += count[k] * count[k];
      }
      const double var_u = weight > 0.0 ? std::max(0.0, excess / weight) : 0.0;
      M += var_w * JJ;
      for (std::size_t k = 0; k < clusters; ++k) M += var_u * jsum[k] * jsum[k].transpose();
    }
    const Eigen::MatrixXd shared = Hinv * M * Hinv;
    double ratio_sum = 0.0;
    for (std::size_t s = 0; s < pb.cont().size(); ++s) {
      const auto k = static_cast<Eigen::Index>(s);
      const double var = std::max({robust(k, k), shared(k, k), Hinv(k, k)});
      ratio_sum += Hinv(k, k) > 0.0 ? var / Hinv(k, k) : 1.0;
      ParamEstimate* pe = find(c.terms[pb.cont()[s].term].kind, pb.cont()[s].index);
      const double half = tq * std::sqrt(var);
      pe->lo = pe->value - half;
      pe->hi = pe->value + half;
    }
    inflation = std::max(1.0, ratio_sum / static_cast<double>(pb.cont().size()));
  }
  // Profile-likelihood intervals for the grid parameters, widened by the same inflation.
  const double limit = 3.841458820694124 * inflation;
  for (const Slot& g : pb.grid()) {
    ParamEstimate* pe = find(c.terms[g.term].kind, g.index);
    Values w = v;
    if (effect_descriptor(c.terms[g.term].kind).grid == GridParam::kStepTime) {
      const std::vector<double> excess = pb.profile_t0(&w, g, sp);
      double lo = pe->value, hi = pe->value;
      for (std::size_t k = 0; k < excess.size(); ++k) {
        if (excess[k] > limit) continue;
        const std::size_t i = pb.idx()[k];
        const double before = i > 0 ? d.t_s[i - 1] : d.t_s[i];
        lo = std::min(lo, before);
        hi = std::max(hi, d.t_s[i]);
      }
      pe->lo = lo;
      pe->hi = hi;
    } else {
      const std::vector<double> excess = pb.profile_tau(&w, g, sq, true);
      double lo = pe->value, hi = pe->value;
      for (std::size_t j = 0; j < excess.size(); ++j) {
        if (excess[j] > limit) continue;
        lo = std::min(lo, (static_cast<double>(j) - 1.0) * d.dt_s);
        hi = std::max(hi, static_cast<double>(j) * d.dt_s);
      }
      pe->lo = std::max(lo, 0.0);
      pe->hi = hi;
    }
  }
}

bool applicable(const FitData& d, EffectKind kind) {
  if (kind >= EffectKind::kCount) return false;
  const unsigned needs = effect_descriptor(kind).needs;
  if ((needs & kNeedsLevel) != 0 && !d.has_level) return false;
  if ((needs & kNeedsHours) != 0 && !(d.has_hours && d.h_span > 0.0)) return false;
  return true;
}

bool plausible_range(const FitData& d, EffectKind kind, std::size_t i, double* lo, double* hi) {
  if (kind >= EffectKind::kCount) return false;
  const EffectDescriptor& row = effect_descriptor(kind);
  return row.plausible != nullptr && row.plausible(d, i, lo, hi);
}

double implausibility(const FitData& d, const Effect& e) {
  const EffectSpec& spec = effect_spec(e.kind);
  double out = 0.0;
  for (std::size_t i = 0; i < spec.param_count; ++i) {
    double lo = 0.0, hi = 0.0;
    if (!plausible_range(d, e.kind, i, &lo, &hi)) continue;
    const double width = std::max(hi - lo, 1e-12), x = e.params[i];
    if (x < lo) out += (lo - x) / width;
    if (x > hi) out += (x - hi) / width;
  }
  const EffectDescriptor& row = effect_descriptor(e.kind);
  if (row.extra_implausibility != nullptr) out += row.extra_implausibility(e);
  return out;
}

}  // namespace auger::diagnosis
