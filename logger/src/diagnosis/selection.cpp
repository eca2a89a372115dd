#include "auger/diagnosis/selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace auger::diagnosis {

double effect_size(const FitData& d, const EffectSet& a, const EffectSet& b,
                   const std::vector<std::uint8_t>& active) {
  std::vector<double> Qa, Pa, Qb, Pb;
  predict_all(d, a, &Qa, &Pa);
  predict_all(d, b, &Qb, &Pb);
  double sq = 0.0, sp = 0.0, n = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!active[i]) continue;
    const double eq = d.w_Q[i] * (Qa[i] - Qb[i]), ep = d.w_P[i] * (Pa[i] - Pb[i]);
    sq += eq * eq;
    sp += ep * ep;
    n += 1.0;
  }
  if (n == 0.0) return 0.0;
  return std::sqrt(std::max(sq, sp) / n);
}

double cross_validate(const FitData& d, const Candidate& c, const std::vector<std::uint8_t>& active,
                      const EffectSet& start, std::size_t folds) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (active[i]) idx.push_back(i);
  folds = std::max<std::size_t>(2, std::min(folds, idx.size() / 30));
  // Three contiguous blocks per fold, interleaved (block b belongs to fold b mod folds): every
  // fold trains on every part of the record, so a change late in the fit part is still seen
  // by the training data of the fold that holds part of it out.
  const std::size_t blocks = 3 * folds;
  double sq = 0.0, sp = 0.0, n = 0.0;
  std::vector<double> Q, P;
  for (std::size_t k = 0; k < folds; ++k) {
    std::vector<std::uint8_t> train = active;
    std::vector<std::size_t> held;
    for (std::size_t b = k; b < blocks; b += folds)
      for (std::size_t m = b * idx.size() / blocks; m < (b + 1) * idx.size() / blocks; ++m) {
        train[idx[m]] = 0;
        held.push_back(idx[m]);
      }
    EffectSet fitted = start;
    if (!c.terms.empty()) {
      const FitResult f = fit_candidate(d, c, train, &start, true);
      if (!f.ok) return std::numeric_limits<double>::infinity();
      fitted = f.effects;
    }
    predict_all(d, fitted, &Q, &P);
    for (std::size_t i : held) {
      const double eq = d.w_Q[i] * (Q[i] - d.Q_y[i]), ep = d.w_P[i] * (P[i] - d.P_y[i]);
      sq += eq * eq;
      sp += ep * ep;
      n += 1.0;
    }
  }
  return 0.5 * (std::log(std::max(sq / n, 1e-16)) + std::log(std::max(sp / n, 1e-16)));
}

Selection select_effects(const FitData& d, const std::vector<std::uint8_t>& active,
                         const SelectionOptions& o) {
  Selection sel;
  Candidate current;
  FitResult current_fit;
  current_fit.ok = true;
  current_fit.candidate = current;
  current_fit.effects = d.fixed;
  weighted_mse(d, d.fixed, active, &current_fit.mse_Q, &current_fit.mse_P);
  double current_cv = cross_validate(d, current, active, d.fixed, o.folds);
  sel.cv_none = current_cv;
  for (std::size_t step = 1; step <= o.max_effects; ++step) {
    struct Trial {
      FitResult fit;
      double size = 0.0;
      std::size_t log = 0;
    };
    std::vector<Trial> trials;
    for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
      const auto kind = static_cast<EffectKind>(k);
      if (d.fixed.find(kind) != nullptr || current_fit.effects.find(kind) != nullptr) continue;
      for (const Term& term : terms_of(kind)) {
        Candidate c = current;
        c.terms.push_back(term);
        Trial t;
        t.fit = fit_candidate(d, c, active, &current_fit.effects, false);
        if (!t.fit.ok) continue;
        t.size = effect_size(d, t.fit.effects, current_fit.effects, active);
        CandidateScore cs;
        cs.step = step;
        cs.label = c.label();
        cs.params = c.param_count();
        cs.fit_score = t.fit.score();
        cs.cv_score = std::numeric_limits<double>::quiet_NaN();
        cs.effect_size = t.size;
        t.log = sel.tried.size();
        sel.tried.push_back(cs);
        trials.push_back(std::move(t));
      }
    }
    // Cross-validate only the most promising ones among those big enough to matter.
    std::vector<std::size_t> order(trials.size());
    std::iota(order.begin(), order.end(), 0);
    auto penalised = [&](const Trial& t) {
      return t.fit.score() + o.penalty_per_param * static_cast<double>(t.fit.candidate.param_count());
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return penalised(trials[a]) < penalised(trials[b]); });
    std::size_t best = trials.size();
    double best_total = current_cv + o.penalty_per_param * static_cast<double>(current.param_count());
    std::size_t checked = 0;
    for (std::size_t r : order) {
      if (checked == o.prescreen) break;
      Trial& t = trials[r];
      if (t.size < o.min_effect) continue;
      ++checked;
      const double cv = cross_validate(d, t.fit.candidate, active, t.fit.effects, o.folds);
      sel.tried[t.log].cv_score = cv;
      const double total = cv + o.penalty_per_param * static_cast<double>(t.fit.candidate.param_count());
      if (total < best_total) {
        best_total = total;
        best = r;
      }
    }
    if (best == trials.size()) break;
    sel.tried[trials[best].log].accepted = true;
    current = trials[best].fit.candidate;
    current_fit = trials[best].fit;
    current_cv = sel.tried[trials[best].log].cv_score;
  }
  sel.best = current_fit;
  sel.cv_best = current_cv;
  return sel;
}

}  // namespace auger::diagnosis
