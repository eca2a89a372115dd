// The speed suggestion (suggest.hpp): uniform samples, bisection to where the flow meets the
// requirement, then a golden-section refinement of the least P/Q. No heap: the controller runs it.
#include "auger/estimator/suggest.hpp"

#include <cmath>

namespace auger {
namespace {

constexpr double kTieTolerance = 1e-9;   // relative, on the specific energy
constexpr int kBisectSteps = 60;
constexpr int kGoldenSteps = 60;

struct Point {
  double w = 0.0;  // rad/s
  double Q = 0.0;  // kg/s
  double P = 0.0;  // W
  bool ok = false;
};

class Search {
 public:
  Search(const Estimator& estimator, const Query& geometry, double required)
      : estimator_(estimator), query_(geometry), required_(required) {}

  Status status() const { return status_; }

  Point eval(double w) {
    Point p;
    p.w = w;
    query_.speed_rad_s = w;
    Prediction pr;
    const Status s = estimator_.predict(query_, OutOfRange::kRefuse, &pr);
    if (s != Status::kOk) {
      if (status_ == Status::kOk) status_ = s;
      return p;
    }
    p.Q = pr.flow_kg_s;
    p.P = pr.power_W;
    p.ok = std::isfinite(p.Q) && std::isfinite(p.P);
    if (p.ok && (!have_max_ || p.Q > max_.Q)) {
      max_ = p;
      have_max_ = true;
    }
    return p;
  }

  bool feasible(const Point& p) const {
    // A relative tolerance so that a crossing found by bisection counts as delivering.
    return p.ok && p.Q > 0.0 && p.Q >= required_ * (1.0 - 1e-12);
  }

  // Keeps `p` when it is feasible and better than the best so far. With `ties_to_lower`, a
  // lower speed of equal specific energy (within kTieTolerance) also wins; the refinement
  // passes false, so that it moves the point only for a real gain.
  void consider(const Point& p, bool ties_to_lower = true) {
    if (!feasible(p)) return;
    const double e = p.P / p.Q;
    if (have_best_) {
      const double eb = best_.P / best_.Q;
      const double tol = kTieTolerance * std::fabs(eb);
      if (e > eb + tol) return;
      if (e >= eb - tol && (!ties_to_lower || p.w >= best_.w)) return;
    }
    best_ = p;
    have_best_ = true;
  }

  // Between a feasible and an infeasible sample, the feasible end of the crossing.
  Point crossing(Point a, Point b) {
    // Invariant: a feasible, b not.
    for (int i = 0; i < kBisectSteps; ++i) {
      const Point m = eval(0.5 * (a.w + b.w));
      if (!m.ok) break;
      // Strictly at or above the requirement, so that the speed returned never delivers less.
      if (feasible(m) && m.Q >= required_) a = m;
      else b = m;
      if (std::fabs(a.w - b.w) <= 1e-12 * (std::fabs(a.w) + 1.0)) break;
    }
    return a;
  }

  // Golden-section search of P/Q over [lo, hi]; infeasible points count as worst.
  void refine(double lo, double hi) {
    constexpr double g = 0.61803398874989484820;
    auto cost = [&](const Point& p) {
      return feasible(p) ? p.P / p.Q : HUGE_VAL;
    };
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    Point p1 = eval(x1), p2 = eval(x2);
    for (int i = 0; i < kGoldenSteps && hi - lo > 1e-12 * (std::fabs(hi) + 1.0); ++i) {
      if (cost(p1) <= cost(p2)) {
        hi = x2;
        x2 = x1;
        p2 = p1;
        x1 = hi - g * (hi - lo);
        p1 = eval(x1);
      } else {
        lo = x1;
        x1 = x2;
        p1 = p2;
        x2 = lo + g * (hi - lo);
        p2 = eval(x2);
      }
      consider(p1, false);
      consider(p2, false);
    }
  }

  bool have_best() const { return have_best_; }
  const Point& best() const { return best_; }
  bool have_max() const { return have_max_; }
  const Point& max() const { return max_; }

 private:
  const Estimator& estimator_;
  Query query_;
  double required_;
  Status status_ = Status::kOk;
  Point best_, max_;
  bool have_best_ = false, have_max_ = false;
};

}  // namespace

Status suggest_speed(const Estimator& estimator, const Query& geometry, double required_flow_kg_s,
                     double min_speed_rad_s, double max_speed_rad_s, SpeedSuggestion* out) {
  if (out == nullptr || estimator.flow_channel() < 0) return Status::kBadArgument;
  if (!std::isfinite(required_flow_kg_s) || required_flow_kg_s < 0.0) return Status::kBadArgument;
  if (std::isnan(min_speed_rad_s) || std::isnan(max_speed_rad_s) ||
      min_speed_rad_s > max_speed_rad_s)
    return Status::kBadArgument;
  const double lo = std::fmax(min_speed_rad_s, estimator.min_speed_rad_s());
  const double hi = std::fmin(max_speed_rad_s, estimator.max_speed_rad_s());
  if (lo > hi) return Status::kOutOfRange;

  Search search(estimator, geometry, required_flow_kg_s);
  const std::size_t n = hi > lo ? kSuggestSamples : 0;
  const double h = n > 0 ? (hi - lo) / static_cast<double>(n) : 0.0;
  Point prev;
  std::size_t best_sample = 0;
  for (std::size_t i = 0; i <= n; ++i) {
    const double w = i == n ? hi : lo + h * static_cast<double>(i);
    const Point p = search.eval(w);
    if (search.status() != Status::kOk) return search.status();
    const bool had = search.have_best();
    const double before = had ? search.best().w : 0.0;
    search.consider(p);
    if (i > 0 && search.feasible(p) != search.feasible(prev)) {
      const Point c = search.feasible(p) ? search.crossing(p, prev) : search.crossing(prev, p);
      search.consider(c);
    }
    if (search.have_best() && (!had || search.best().w != before)) best_sample = i;
    prev = p;
  }
  if (search.status() != Status::kOk) return search.status();

  if (search.have_best() && n > 0) {
    // The neighbourhood of the best sample: one interval either side.
    const double a = lo + h * static_cast<double>(best_sample == 0 ? 0 : best_sample - 1);
    const double b = best_sample + 1 >= n ? hi : lo + h * static_cast<double>(best_sample + 1);
    search.refine(a, b);
    if (search.status() != Status::kOk) return search.status();
  }

  SpeedSuggestion s;
  if (search.have_max()) {
    s.max_flow_kg_s = search.max().Q;
    s.max_flow_speed_rad_s = search.max().w;
  }
  const Point& chosen = search.have_best() ? search.best() : search.max();
  s.speed_rad_s = chosen.w;
  s.flow_kg_s = chosen.Q;
  s.power_W = chosen.P;
  s.specific_energy_J_per_kg = chosen.Q > 0.0 ? chosen.P / chosen.Q : 0.0;
  *out = s;
  return search.have_best() ? Status::kOk : Status::kUnreachable;
}

}  // namespace auger
