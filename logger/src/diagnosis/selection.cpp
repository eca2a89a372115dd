// Which effects the data support (selection.hpp): blocked cross-validation and the noise of a
// score difference, forward selection with flexible variants and pairs, the backward pass, and
// the alternatives within the noise, the most plausible named.
#include "auger/diagnosis/selection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "auger/diagnosis/effect_descriptor.hpp"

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
  return cross_validate(d, c, active, start, folds, nullptr);
}

double score_difference_error(const BlockSums& a, const BlockSums& b) {
  // Each block's own log ratio of the two models' residuals; the standard error of their mean.
  // Blocks differ in how much they hold (speed steps, level swings), so a leave-one-out of the
  // pooled score would see that, not whether the blocks agree on the gain.
  const std::size_t B = std::min(a.sq.size(), b.sq.size());
  std::vector<double> diff;
  for (std::size_t k = 0; k < B; ++k) {
    if (a.n[k] <= 0.0 || b.n[k] <= 0.0) continue;
    diff.push_back(0.5 * (std::log(std::max(a.sq[k], 1e-300) / std::max(b.sq[k], 1e-300)) +
                          std::log(std::max(a.sp[k], 1e-300) / std::max(b.sp[k], 1e-300))));
  }
  if (diff.size() < 3) return 0.0;
  double mean = 0.0;
  for (double x : diff) mean += x / static_cast<double>(diff.size());
  double ss = 0.0;
  for (double x : diff) ss += (x - mean) * (x - mean);
  return std::sqrt(ss / static_cast<double>(diff.size() - 1) / static_cast<double>(diff.size()));
}

double run_difference_error(const BlockSums& a, const BlockSums& b) {
  if (a.run.size() != a.sq.size() || b.run.size() != b.sq.size() || a.run != b.run) return score_difference_error(a, b);
  BlockSums ra, rb;
  for (std::size_t k = 0; k < a.sq.size(); ++k) {
    if (k == 0 || a.run[k] != a.run[k - 1]) {
      for (BlockSums* r : {&ra, &rb}) {
        r->sq.push_back(0.0);
        r->sp.push_back(0.0);
        r->n.push_back(0.0);
      }
    }
    ra.sq.back() += a.sq[k];
    ra.sp.back() += a.sp[k];
    ra.n.back() += a.n[k];
    rb.sq.back() += b.sq[k];
    rb.sp.back() += b.sp[k];
    rb.n.back() += b.n[k];
  }
  return ra.sq.size() < 4 ? score_difference_error(a, b) : score_difference_error(ra, rb);
}

double cross_validate(const FitData& d, const Candidate& c, const std::vector<std::uint8_t>& active,
                      const EffectSet& start, std::size_t folds, BlockSums* bs) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < d.size(); ++i)
    if (active[i]) idx.push_back(i);
  folds = std::max<std::size_t>(2, std::min(folds, idx.size() / 30));
  // Three contiguous blocks per fold, interleaved (block b belongs to fold b mod folds): every
  // fold trains on every part of the record, so a change late in the fit part is still seen
  // by the training data of the fold that holds part of it out.
  const std::size_t blocks = 3 * folds;
  double sq = 0.0, sp = 0.0, n = 0.0;
  if (bs != nullptr) {
    bs->sq.assign(blocks, 0.0);
    bs->sp.assign(blocks, 0.0);
    bs->n.assign(blocks, 0.0);
  }
  std::vector<std::size_t> block_of(d.size(), 0);
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t m = b * idx.size() / blocks; m < (b + 1) * idx.size() / blocks; ++m) block_of[idx[m]] = b;
  if (bs != nullptr) {
    std::vector<std::size_t> run_of(d.size(), 0);
    for (std::size_t i = 1; i < d.size(); ++i) run_of[i] = run_of[i - 1] + d.run_start[i];
    bs->run.assign(blocks, 0);
    for (std::size_t b = 0; b < blocks; ++b) bs->run[b] = run_of[idx[std::min(b * idx.size() / blocks, idx.size() - 1)]];
  }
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
      if (bs != nullptr) {
        bs->sq[block_of[i]] += eq * eq;
        bs->sp[block_of[i]] += ep * ep;
        bs->n[block_of[i]] += 1.0;
      }
    }
  }
  return 0.5 * (std::log(std::max(sq / n, 1e-16)) + std::log(std::max(sp / n, 1e-16)));
}

namespace {

double penalised_of(const SelectionOptions& o, double cv, const Candidate& c) {
  return cv + o.penalty_per_param * static_cast<double>(c.param_count());
}

double implausibility_of(const FitData& d, const FitResult& f) {
  double out = 0.0;
  for (const Term& t : f.candidate.terms) {
    const Effect* e = f.effects.find(t.kind);
    if (e != nullptr) out += implausibility(d, *e);
  }
  return out;
}

EffectSet without_kind(const EffectSet& set, EffectKind kind) {
  EffectSet out;
  for (std::size_t i = 0; i < set.count; ++i)
    if (set.items[i].kind != kind) out.add(set.items[i]);
  return out;
}

// How much a candidate changes what was chosen: the change of the prediction; for a pair, also
// the smallest of its members' own sizes in the joint fit (the change when each is taken out
// again): two effects that cancel over the record change the prediction little together.
double size_of(const FitData& d, const FitResult& fit, const FitResult& current,
               const std::vector<std::uint8_t>& active, bool pair) {
  if (!pair) return effect_size(d, fit.effects, current.effects, active);
  double smallest = std::numeric_limits<double>::infinity();
  for (const Term& t : fit.candidate.terms) {
    if (current.effects.find(t.kind) != nullptr) continue;
    smallest = std::min(smallest, effect_size(d, fit.effects, without_kind(fit.effects, t.kind), active));
  }
  return std::isfinite(smallest) ? smallest : effect_size(d, fit.effects, current.effects, active);
}

// The curved variant of an effect that is a line in the hours or the level (its row's bend
// parameter free).
bool is_bend_variant(const Term& t) { return (t.free_mask & effect_descriptor(t.kind).bend_mask) != 0; }

// A richer variant of an existing term: the same kind with more free parameters.
bool is_upgrade(const Term& from, const Term& to) {
  return from.kind == to.kind && (to.free_mask & from.free_mask) == from.free_mask && to.free_mask != from.free_mask;
}

}  // namespace

Selection select_effects(const FitData& d, const std::vector<std::uint8_t>& active,
                         const SelectionOptions& o) {
  Selection sel;
  Candidate current;
  FitResult current_fit;
  current_fit.ok = true;
  current_fit.candidate = current;
  current_fit.effects = d.fixed;
  weighted_mse(d, d.fixed, active, &current_fit.mse_Q, &current_fit.mse_P);
  BlockSums current_blocks;
  double current_cv = cross_validate(d, current, active, d.fixed, o.folds, &current_blocks);
  sel.cv_none = current_cv;
  // Each step either adds an effect or makes one already chosen more flexible (drive_losses
  // eta -> eta, P0; a curved wear): an effect is added only when it beats the flexible variant
  // of what is already there, so a mis-shaped form of a true effect does not bring in a second.
  for (std::size_t step = 1; step <= o.max_effects + 2; ++step) {
    struct Trial {
      FitResult fit;
      double size = 0.0;
      std::size_t log = 0;
      bool pair = false;  // two effects in place of what was chosen
    };
    std::vector<Trial> trials;
    // Every candidate screened with a quick fit; the ones cross-validated are refitted in full.
    auto try_candidate = [&](const Candidate& c, bool pair) {
      Trial t;
      t.pair = pair;
      // A new term whose quick fit is too rough to rank it (a lag: its delay is scanned on the
      // grid) is screened with a full fit.
      bool screen_full = false;
      for (const Term& term : c.terms)
        screen_full = screen_full ||
                      (effect_descriptor(term.kind).screen_in_full && current_fit.effects.find(term.kind) == nullptr);
      t.fit = fit_candidate(d, c, active, &current_fit.effects, !screen_full);
      if (!t.fit.ok) return;
      t.size = size_of(d, t.fit, current_fit, active, t.pair);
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
    };
    if (current.terms.size() < o.max_effects) {
      for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
        const auto kind = static_cast<EffectKind>(k);
        if (d.fixed.find(kind) != nullptr || current_fit.effects.find(kind) != nullptr || !applicable(d, kind)) continue;
        for (const Term& term : terms_of(kind)) {
          // A curved wear or head comes in only as the flexible variant of a straight one.
          if (is_bend_variant(term)) continue;
          Candidate c = current;
          c.terms.push_back(term);
          try_candidate(c, false);
        }
      }
    }
    // Two effects that cancel over the record, or together mimic a third, cannot be found one
    // at a time: while at most one is chosen, pairs are tried in its place. An effect found alone
    // (a lag: it shows in the dynamics, which no static effect mimics) is left out of the pairs.
    if (current.terms.size() <= 1 && o.max_effects >= 2) {
      // The pairs are made of the kinds whose single addition fitted best: a member of a pair
      // that explains the record shows alone too, if less clearly.
      std::vector<std::pair<double, EffectKind>> ranked;
      for (const Trial& t : trials) {
        const EffectKind kind = t.fit.candidate.terms.back().kind;
        if (!effect_descriptor(kind).in_pairs) continue;
        const double score = t.fit.score() + o.penalty_per_param * static_cast<double>(t.fit.candidate.param_count());
        auto it = std::find_if(ranked.begin(), ranked.end(), [&](const auto& r) { return r.second == kind; });
        if (it == ranked.end()) ranked.emplace_back(score, kind);
        else it->first = std::min(it->first, score);
      }
      std::sort(ranked.begin(), ranked.end());
      ranked.resize(std::min(ranked.size(), o.pair_kinds));
      std::vector<Term> base;
      for (const auto& r : ranked)
        for (const Term& term : terms_of(r.second))
          if (!is_bend_variant(term)) base.push_back(term);
      for (std::size_t a = 0; a < base.size(); ++a)
        for (std::size_t b = a + 1; b < base.size(); ++b) {
          if (base[a].kind == base[b].kind) continue;
          Candidate c;
          c.terms = {base[a], base[b]};
          try_candidate(c, true);
        }
    }
    for (std::size_t j = 0; j < current.terms.size(); ++j)
      for (const Term& term : terms_of(current.terms[j].kind)) {
        if (!is_upgrade(current.terms[j], term)) continue;
        Candidate c = current;
        c.terms[j] = term;
        try_candidate(c, false);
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
    const double current_total = penalised_of(o, current_cv, current);
    double best_total = current_total;
    BlockSums best_blocks;
    std::size_t checked = 0, checked_pairs = 0;
    // The pairs come second: a pair always fits at least as well as its better half, so where a
    // single step is accepted, a pair must beat that step as clearly as the step beat what was
    // there (its other half earns its place beside the better one).
    double bar_total = current_total;
    const BlockSums* bar_blocks = &current_blocks;
    BlockSums single_blocks;
    for (const bool pairs : {false, true})
    for (std::size_t r : order) {
      if (pairs && best != trials.size() && bar_blocks == &current_blocks) {
        bar_total = best_total;
        single_blocks = best_blocks;
        bar_blocks = &single_blocks;
      }
      Trial& t = trials[r];
      if (t.pair != pairs) continue;
      if (t.size < o.min_effect && t.fit.candidate.terms.size() > current.terms.size()) continue;
      std::size_t& used = t.pair ? checked_pairs : checked;
      if (used == (t.pair ? o.prescreen_pairs : o.prescreen)) continue;
      ++used;
      FitResult full = fit_candidate(d, t.fit.candidate, active, &t.fit.effects, false);
      if (full.ok && full.score() <= t.fit.score()) t.fit = std::move(full);
      t.size = size_of(d, t.fit, current_fit, active, t.pair);
      sel.tried[t.log].fit_score = t.fit.score();
      sel.tried[t.log].effect_size = t.size;
      if (t.size < o.min_effect && t.fit.candidate.terms.size() > current.terms.size()) continue;
      BlockSums blocks;
      const double cv = cross_validate(d, t.fit.candidate, active, t.fit.effects, o.folds, &blocks);
      sel.tried[t.log].cv_score = cv;
      const double total = penalised_of(o, cv, t.fit.candidate);
      // A more flexible variant of an effect already named must earn it three times as clearly,
      // and over the record's runs (the drift they share can bend a line as well): it is there to
      // take up a mis-shaped form, not to follow the drift.
      const bool upgrade = t.fit.candidate.terms.size() == current.terms.size();
      const double error = upgrade ? run_difference_error(blocks, *bar_blocks) : score_difference_error(blocks, *bar_blocks);
      if (total < best_total && bar_total - total > (upgrade ? 3.0 : 1.0) * o.significance * error) {
        best_total = total;
        best = r;
        best_blocks = std::move(blocks);
      }
    }
    if (best == trials.size()) break;
    sel.tried[trials[best].log].accepted = true;
    current = trials[best].fit.candidate;
    current_fit = trials[best].fit;
    current_cv = sel.tried[trials[best].log].cv_score;
    current_blocks = std::move(best_blocks);
  }
  // Backward: an effect chosen early can be made redundant by the ones added after it (a fill
  // factor by a weigher gain and drive losses, a mis-shaped form by its flexible variant). Each
  // one must still earn its place against the others as an added one would; the one that earns
  // it least goes, until every one does.
  while (!current.terms.empty()) {
    const double current_total = penalised_of(o, current_cv, current);
    double least_margin = std::numeric_limits<double>::infinity();
    Candidate drop_c;
    FitResult drop_fit;
    double drop_cv = 0.0;
    BlockSums drop_blocks;
    for (std::size_t j = 0; j < current.terms.size(); ++j) {
      Candidate c = current;
      c.terms.erase(c.terms.begin() + static_cast<std::ptrdiff_t>(j));
      const EffectSet rest = without_kind(current_fit.effects, current.terms[j].kind);
      FitResult f = fit_candidate(d, c, active, &rest, false);
      if (!f.ok) continue;
      BlockSums blocks;
      const double cv = cross_validate(d, c, active, f.effects, o.folds, &blocks);
      const double gain = penalised_of(o, cv, c) - current_total;
      const double size = effect_size(d, current_fit.effects, f.effects, active);
      const double margin = size < o.min_effect ? -1.0 : gain - o.significance * score_difference_error(blocks, current_blocks);
      if (margin < least_margin) {
        least_margin = margin;
        drop_c = c;
        drop_fit = std::move(f);
        drop_cv = cv;
        drop_blocks = std::move(blocks);
      }
    }
    if (!(least_margin <= 0.0)) break;
    CandidateScore cs;
    cs.step = sel.tried.empty() ? 0 : sel.tried.back().step + 1;
    cs.label = drop_c.label() + " (one removed)";
    cs.params = drop_c.param_count();
    cs.fit_score = drop_fit.score();
    cs.cv_score = drop_cv;
    cs.effect_size = effect_size(d, current_fit.effects, drop_fit.effects, active);
    cs.accepted = true;
    sel.tried.push_back(cs);
    current = drop_c;
    current_fit = std::move(drop_fit);
    current_cv = drop_cv;
    current_blocks = std::move(drop_blocks);
  }
  sel.best = current_fit;
  sel.cv_best = current_cv;
  sel.cv_best_penalised = penalised_of(o, current_cv, current);
  sel.best_implausibility = implausibility_of(d, current_fit);
  if (current.terms.empty()) return sel;

  // Alternatives: each chosen effect swapped for every other one the record can show, and each
  // of those near the best swapped once more (a fill factor is a weigher gain with drive losses
  // exactly, so two explanations can be two swaps apart). Those whose held-out score lies within
  // the noise of the best are said aloud; among them the most plausible is named.
  BlockSums best_blocks;
  cross_validate(d, current, active, current_fit.effects, o.folds, &best_blocks);
  struct Option {
    FitResult fit;
    double cv = 0.0, implausible = 0.0;
    BlockSums blocks;
  };
  std::vector<Option> options;
  options.push_back({current_fit, sel.cv_best_penalised, sel.best_implausibility, best_blocks});
  const double fit_bar = penalised_of(o, current_fit.score(), current) + 0.1;
  auto kinds_of = [](const Candidate& c) {
    std::vector<EffectKind> k;
    for (const Term& t : c.terms) k.push_back(t.kind);
    std::sort(k.begin(), k.end());
    return k;
  };
  auto known = [&](const Candidate& c) {
    return std::any_of(options.begin(), options.end(),
                       [&](const Option& op) { return kinds_of(op.fit.candidate) == kinds_of(c); });
  };
  // Of the quick fits in `here`, the two best not yet among the options, refitted and
  // cross-validated.
  auto add_best_of = [&](std::vector<FitResult>& here) {
    std::sort(here.begin(), here.end(), [&](const FitResult& a, const FitResult& b) {
      return penalised_of(o, a.score(), a.candidate) < penalised_of(o, b.score(), b.candidate);
    });
    for (std::size_t r = 0; r < here.size() && r < 2; ++r) {
      if (penalised_of(o, here[r].score(), here[r].candidate) > fit_bar) break;
      if (known(here[r].candidate)) continue;  // another variant of the same kinds came first
      FitResult f = fit_candidate(d, here[r].candidate, active, &here[r].effects, false);
      // Far worse on the fit itself: no need to cross-validate.
      if (!f.ok || penalised_of(o, f.score(), f.candidate) > fit_bar) continue;
      Option op;
      op.cv = penalised_of(o, cross_validate(d, f.candidate, active, f.effects, o.folds, &op.blocks), f.candidate);
      op.implausible = implausibility_of(d, f);
      op.fit = std::move(f);
      options.push_back(std::move(op));
    }
  };
  // Each member of `from` swapped for another kind (its straight form). `from` is a copy: the
  // options it may come from grow meanwhile.
  auto add_swaps_of = [&](const FitResult from) {
    for (std::size_t j = 0; j < from.candidate.terms.size(); ++j) {
      const EffectSet rest = without_kind(from.effects, from.candidate.terms[j].kind);
      std::vector<FitResult> here;
      for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
        const auto kind = static_cast<EffectKind>(k);
        if (d.fixed.find(kind) != nullptr || from.effects.find(kind) != nullptr || !applicable(d, kind)) continue;
        for (const Term& term : terms_of(kind)) {
          if (is_bend_variant(term)) continue;  // as in the forward pass: only as an upgrade
          Candidate c = from.candidate;
          c.terms[j] = term;
          if (known(c)) continue;
          FitResult f = fit_candidate(d, c, active, &rest, true);  // a quick screen; the best are refitted
          if (!f.ok || effect_size(d, f.effects, without_kind(f.effects, kind), active) < o.min_effect) continue;
          here.push_back(std::move(f));
        }
      }
      add_best_of(here);
    }
  };
  // Two members of `from` taken together by one effect, of another kind or the flexible
  // variant of one of them: a constant beside a straight wear is also a wear curve since hour
  // zero, a weigher gain with drive losses a fill factor.
  auto add_contractions_of = [&](const FitResult from) {
    const std::vector<Term>& terms = from.candidate.terms;
    for (std::size_t a = 0; a < terms.size(); ++a)
      for (std::size_t b = a + 1; b < terms.size(); ++b) {
        const EffectSet rest = without_kind(without_kind(from.effects, terms[a].kind), terms[b].kind);
        std::vector<FitResult> here;
        for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
          const auto kind = static_cast<EffectKind>(k);
          if (d.fixed.find(kind) != nullptr || rest.find(kind) != nullptr || !applicable(d, kind)) continue;
          const bool member = kind == terms[a].kind || kind == terms[b].kind;
          for (const Term& term : terms_of(kind)) {
            // A member itself only in a richer form (without it, this is the backward pass).
            if (member && !is_upgrade(kind == terms[a].kind ? terms[a] : terms[b], term)) continue;
            if (!member && is_bend_variant(term)) continue;
            Candidate c = from.candidate;
            c.terms.erase(c.terms.begin() + static_cast<std::ptrdiff_t>(b));
            c.terms[a] = term;
            if (known(c)) continue;
            FitResult f = fit_candidate(d, c, active, member ? &from.effects : &rest, true);
            if (!f.ok || effect_size(d, f.effects, without_kind(f.effects, kind), active) < o.min_effect) continue;
            here.push_back(std::move(f));
          }
        }
        add_best_of(here);
      }
  };
  auto near_of = [&](std::size_t top) {
    std::vector<std::size_t> near;
    for (std::size_t k = 0; k < options.size(); ++k) {
      // Within the noise; an option with more parameters that predicts the held-out blocks as
      // well is within it too (its penalty alone sets it apart).
      const double richer = static_cast<double>(options[k].fit.candidate.param_count()) -
                            static_cast<double>(options[top].fit.candidate.param_count());
      const double tol = std::max(o.penalty_per_param, 2.0 * score_difference_error(options[k].blocks, options[top].blocks)) +
                         o.penalty_per_param * std::max(richer, 0.0);
      if (options[k].cv - options[top].cv <= tol) near.push_back(k);
    }
    return near;
  };
  auto top_of = [&] {
    std::size_t top = 0;
    for (std::size_t k = 1; k < options.size(); ++k)
      if (options[k].cv < options[top].cv) top = k;
    return top;
  };
  add_swaps_of(current_fit);
  add_contractions_of(current_fit);
  const std::size_t first_round = options.size();
  for (std::size_t k : near_of(top_of()))
    if (k != 0 && k < first_round) add_swaps_of(options[k].fit);
  const std::size_t top = top_of();
  std::vector<std::size_t> near = near_of(top);
  double noise = o.penalty_per_param;
  for (std::size_t k : near)
    if (k != top) noise = std::max(noise, options[k].cv - options[top].cv);
  // The most plausible of the near ones (implausibility below 0.05 counts as none), then the
  // best scored.
  auto rank = [&](std::size_t k) { return options[k].implausible < 0.05 ? 0.0 : options[k].implausible; };
  std::size_t chosen = top;
  for (std::size_t k : near)
    if (rank(k) < rank(chosen) || (rank(k) == rank(chosen) && options[k].cv < options[chosen].cv)) chosen = k;
  sel.noise = noise;
  sel.chosen_by_plausibility = rank(chosen) < rank(top);
  sel.best = options[chosen].fit;
  sel.cv_best_penalised = options[chosen].cv;
  sel.cv_best = options[chosen].cv - o.penalty_per_param * static_cast<double>(options[chosen].fit.candidate.param_count());
  sel.best_implausibility = options[chosen].implausible;
  std::sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) { return options[a].cv < options[b].cv; });
  for (std::size_t k : near) {
    if (k == chosen || sel.alternatives.size() == 3) continue;
    sel.alternatives.push_back({options[k].fit, options[k].cv, options[k].implausible});
  }
  return sel;
}

}  // namespace auger::diagnosis
