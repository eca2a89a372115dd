// The Pareto front of (construction, speed) points for least power and most flow, its knee, and
// the front of a whole table (pareto.hpp). Not the paper's Eq. 9: docs/theory.md says why.
#include "auger/estimator/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "auger/estimator/estimator.hpp"
#include "auger/units.hpp"

namespace auger {
namespace {

bool usable(const DesignPoint& p) {
  return std::isfinite(p.flow_kg_s) && std::isfinite(p.power_W) && p.flow_kg_s > 0.0;
}

double specific_energy(const DesignPoint& p) { return p.power_W / p.flow_kg_s; }

}  // namespace

bool dominates(const DesignPoint& a, const DesignPoint& b) {
  const double t = kParetoTolerance;
  const bool no_worse = a.power_W <= b.power_W + t * std::fabs(b.power_W) &&
                        a.flow_kg_s >= b.flow_kg_s - t * std::fabs(b.flow_kg_s);
  const bool better = a.power_W < b.power_W - t * std::fabs(b.power_W) ||
                      a.flow_kg_s > b.flow_kg_s + t * std::fabs(b.flow_kg_s);
  return no_worse && better;
}

std::vector<std::size_t> pareto_front(const std::vector<DesignPoint>& points) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (usable(points[i])) order.push_back(i);
  // Power ascending, flow descending among equal power, then input order: a sweep that keeps
  // each point with more flow than every point of no more power is then the front.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (points[a].power_W != points[b].power_W) return points[a].power_W < points[b].power_W;
    return points[a].flow_kg_s > points[b].flow_kg_s;
  });
  const double t = kParetoTolerance;
  std::vector<std::size_t> front;
  for (std::size_t i : order) {
    if (!front.empty() && points[i].flow_kg_s <= points[front.back()].flow_kg_s * (1.0 + t)) continue;
    // A point of equal power (within the tolerance) and more flow beats the ones before it.
    while (!front.empty() && points[front.back()].power_W >= points[i].power_W * (1.0 - t))
      front.pop_back();
    front.push_back(i);
  }
  return front;
}

std::size_t knee_point(const std::vector<DesignPoint>& points, const std::vector<std::size_t>& front) {
  if (front.empty()) return points.size();
  const DesignPoint& first = points[front.front()];
  const DesignPoint& last = points[front.back()];
  const double dP = last.power_W - first.power_W;
  const double dQ = last.flow_kg_s - first.flow_kg_s;
  std::size_t best = front.front();
  double best_gap = -HUGE_VAL;
  for (std::size_t i : front) {
    const DesignPoint& p = points[i];
    const double gap = (dQ > 0.0 && dP > 0.0)
                           ? (p.flow_kg_s - first.flow_kg_s) / dQ - (p.power_W - first.power_W) / dP
                           : 0.0;
    const double tol = 1e-12;
    if (gap > best_gap + tol ||
        (gap >= best_gap - tol && specific_energy(p) < specific_energy(points[best]))) {
      best_gap = std::max(gap, best_gap);
      best = i;
    }
  }
  return best;
}

ParetoResult pareto_from_table(const Table& table, const ParetoOptions& options) {
  const std::vector<std::uint8_t> blob = encode_augtab(table);
  TableView view;
  Status s = view.open(blob.data(), blob.size());
  if (s != Status::kOk) throw TableError(std::string("pareto: table: ") + status_message(s));
  Estimator estimator;
  s = estimator.open(&view);
  if (s != Status::kOk) throw TableError(std::string("pareto: table: ") + status_message(s));

  const int aD = table.find_axis("D_mm"), ad = table.find_axis("d_mm"),
            as = table.find_axis("s_mm"), an = table.find_axis("n_rpm");
  if (aD < 0 || ad < 0 || as < 0 || an < 0)
    throw TableError("pareto: the table needs the axes D_mm, d_mm, s_mm and n_rpm");

  ParetoResult result;
  for (std::size_t i = 0; i < estimator.extra_axis_count(); ++i)
    result.extra_names.push_back(table.axes[estimator.extra_axis(i)].name);

  // Speeds: grid speeds within the limits, the limits, and speeds_per_cell - 1 between.
  const std::vector<double>& grid_n = table.axes[static_cast<std::size_t>(an)].values;
  const double lo = std::max(rad_s_to_rpm(options.min_speed_rad_s), grid_n.front());
  const double hi = std::min(rad_s_to_rpm(options.max_speed_rad_s), grid_n.back());
  if (!(lo <= hi))
    throw std::invalid_argument("pareto: the speed limits miss the table's speeds (" +
                                std::to_string(grid_n.front()) + " to " +
                                std::to_string(grid_n.back()) + " rpm)");
  std::vector<double> speeds_rpm{lo};
  const std::size_t sub = std::max<std::size_t>(options.speeds_per_cell, 1);
  for (std::size_t i = 0; i + 1 < grid_n.size(); ++i) {
    for (std::size_t k = 0; k <= sub; ++k) {
      const double n = grid_n[i] + (grid_n[i + 1] - grid_n[i]) * static_cast<double>(k) /
                                       static_cast<double>(sub);
      if (n > lo && n < hi) speeds_rpm.push_back(n);
    }
  }
  if (hi > lo) speeds_rpm.push_back(hi);
  std::sort(speeds_rpm.begin(), speeds_rpm.end());
  speeds_rpm.erase(std::unique(speeds_rpm.begin(), speeds_rpm.end(),
                               [](double a, double b) { return std::fabs(a - b) <= 1e-9 * (std::fabs(b) + 1.0); }),
                   speeds_rpm.end());

  // Constructions: every grid combination of the axes other than n.
  std::vector<std::size_t> others;
  for (std::size_t a = 0; a < table.axes.size(); ++a)
    if (static_cast<int>(a) != an) others.push_back(a);
  std::vector<std::size_t> index(others.size(), 0);
  std::size_t constructions = 0;
  for (bool more = true; more;) {
    std::vector<double> at(table.axes.size(), 0.0);
    for (std::size_t k = 0; k < others.size(); ++k) at[others[k]] = table.axes[others[k]].values[index[k]];
    const double D_m = mm_to_m(at[static_cast<std::size_t>(aD)]);
    const double s_m = mm_to_m(at[static_cast<std::size_t>(as)]);
    if (D_m >= options.min_outer_diameter_m && D_m <= options.max_outer_diameter_m &&
        s_m >= options.min_pitch_m && s_m <= options.max_pitch_m) {
      ++constructions;
      Query q;
      q.outer_diameter_m = D_m;
      q.shaft_diameter_m = mm_to_m(at[static_cast<std::size_t>(ad)]);
      q.pitch_m = s_m;
      std::vector<double> extra;
      for (std::size_t i = 0; i < estimator.extra_axis_count(); ++i) {
        q.extra[i] = at[estimator.extra_axis(i)];
        extra.push_back(q.extra[i]);
      }
      for (double n : speeds_rpm) {
        q.speed_rad_s = rpm_to_rad_s(n);
        Prediction pr;
        s = estimator.predict(q, OutOfRange::kClamp, &pr);
        if (s != Status::kOk) throw TableError(std::string("pareto: prediction: ") + status_message(s));
        DesignPoint p;
        p.outer_diameter_m = q.outer_diameter_m;
        p.shaft_diameter_m = q.shaft_diameter_m;
        p.pitch_m = q.pitch_m;
        p.speed_rad_s = q.speed_rad_s;
        p.extra = extra;
        p.flow_kg_s = pr.flow_kg_s;
        p.power_W = pr.power_W;
        p.specific_energy_J_per_kg = pr.flow_kg_s > 0.0 ? pr.power_W / pr.flow_kg_s : 0.0;
        const Efficiency e = estimator.efficiency(q, pr);
        p.specific_energy_std_J_per_kg = e.specific_energy_std_J_per_kg;
        p.eta_v = e.eta_v;
        p.eta_v_std = e.eta_v_std;
        result.candidates.push_back(std::move(p));
      }
    }
    more = false;
    for (std::size_t k = others.size(); k-- > 0;) {
      if (++index[k] < table.axes[others[k]].values.size()) {
        more = true;
        break;
      }
      index[k] = 0;
    }
  }
  if (constructions == 0)
    throw std::invalid_argument("pareto: no construction of the table lies within the D and s ranges");
  result.front = pareto_front(result.candidates);
  if (result.front.empty()) throw std::invalid_argument("pareto: no point delivers any flow");
  result.knee = knee_point(result.candidates, result.front);
  result.least_specific_energy = result.front.front();
  for (std::size_t i : result.front)
    if (result.candidates[i].specific_energy_J_per_kg <
        result.candidates[result.least_specific_energy].specific_energy_J_per_kg)
      result.least_specific_energy = i;
  return result;
}

}  // namespace auger
