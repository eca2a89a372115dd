// The steady-state detector (steady_state.hpp): block means fed in time order, warm-up until the
// halves of the latest window agree, then measurement until every channel's error is small enough.
#include "auger/dem/measure/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace auger::dem {

void validate(const SteadyStateOptions& o, std::size_t channels) {
  auto bad = [](const char* field, double v, const char* want) {
    char msg[160];
    std::snprintf(msg, sizeof(msg), "steady state: %s = %g, must be %s", field, v, want);
    throw InvalidSteadyState(field, msg);
  };
  if (!(o.block_s > 0)) bad("block_s", o.block_s, "> 0");
  if (o.window_blocks < 4 || o.window_blocks % 2 != 0) bad("window_blocks", static_cast<double>(o.window_blocks), "even and >= 4");
  if (!(o.rel_tol >= 0)) bad("rel_tol", o.rel_tol, ">= 0");
  if (!(o.target_rel_se > 0)) bad("target_rel_se", o.target_rel_se, "> 0");
  if (!(o.max_s > o.min_warmup_s + o.min_measure_s)) bad("max_s", o.max_s, "above min_warmup_s + min_measure_s");
  if (o.batches < 2) bad("batches", static_cast<double>(o.batches), ">= 2");
  if (!o.abs_tol.empty() && o.abs_tol.size() != channels) bad("abs_tol entries", static_cast<double>(o.abs_tol.size()), "one per channel");
  if (!o.abs_se.empty() && o.abs_se.size() != channels) bad("abs_se entries", static_cast<double>(o.abs_se.size()), "one per channel");
}

SteadyStateDetector::SteadyStateDetector(SteadyStateOptions options, std::size_t channels)
    : o_(std::move(options)), channels_(channels), blocks_(channels) {
  validate(o_, channels);
  if (o_.abs_tol.empty()) o_.abs_tol.assign(channels, 0.0);
  if (o_.abs_se.empty()) o_.abs_se.assign(channels, 0.0);
}

void SteadyStateDetector::add_block(double t_end_s, const std::vector<double>& means) {
  if (means.size() != channels_) throw std::invalid_argument("steady state: a block needs one mean per channel");
  for (std::size_t c = 0; c < channels_; ++c) blocks_[c].push_back(means[c]);
  t_end_.push_back(t_end_s);
  const std::size_t n = t_end_.size();
  if (settled()) {
    // A trend the first window's noise hid shows once the measurement is long: before calling
    // it done, its own halves must agree too, else the older half is dropped as warm-up.
    // Three standard errors here: the check runs every block, and a false alarm costs time.
    const double measured = t_end_s - (onset_block_ == 0 ? t_end_[0] - o_.block_s : t_end_[onset_block_ - 1]);
    if (measured + 1e-12 >= o_.min_measure_s && !halves_agree(onset_block_, n, 3.0))
      onset_block_ += (n - onset_block_) / 2;
    return;
  }
  if (n < o_.window_blocks) return;
  const std::size_t first = n - o_.window_blocks;
  const double window_start = first == 0 ? t_end_[0] - o_.block_s : t_end_[first - 1];
  if (window_start + 1e-12 < o_.min_warmup_s) return;
  // The first half was the reference; measurement starts with the second.
  if (halves_agree(first, n, 2.0)) onset_block_ = first + o_.window_blocks / 2;
}

// The halves of blocks [first, end) agree within the tolerance plus z times the noise of their
// difference: a trend larger than the noise keeps the run in warm-up. The noise comes from
// successive differences of the blocks, which a smooth trend hardly inflates.
bool SteadyStateDetector::halves_agree(std::size_t first, std::size_t end, double z) const {
  const std::size_t h = (end - first) / 2, n = first + 2 * h;
  if (h < 2) return true;
  for (std::size_t c = 0; c < channels_; ++c) {
    const auto& b = blocks_[c];
    double m1 = 0, m2 = 0, dd = 0;
    for (std::size_t k = 0; k < h; ++k) {
      m1 += b[n - 2 * h + k];
      m2 += b[n - h + k];
    }
    for (std::size_t k = n - 2 * h + 1; k < n; ++k) dd += (b[k] - b[k - 1]) * (b[k] - b[k - 1]);
    m1 /= static_cast<double>(h);
    m2 /= static_cast<double>(h);
    const double var = dd / (2.0 * static_cast<double>(2 * h - 1));
    const double se_diff = std::sqrt(2.0 * var / static_cast<double>(h));
    const double tol = std::max(o_.rel_tol * std::abs(0.5 * (m1 + m2)), o_.abs_tol[c]);
    if (std::abs(m2 - m1) > tol + z * se_diff) return false;
  }
  return true;
}

SeriesStats SteadyStateDetector::stats(std::size_t c) const {
  const auto& b = blocks_[c];
  const std::vector<double> measured(b.begin() + static_cast<std::ptrdiff_t>(onset_block_), b.end());
  return batch_means(measured, o_.batches);
}

bool SteadyStateDetector::precise() const {
  if (!settled()) return false;
  for (std::size_t c = 0; c < channels_; ++c) {
    const SeriesStats s = stats(c);
    if (s.batches < o_.batches) return false;
    if (s.stderr_ > std::max(o_.target_rel_se * std::abs(s.mean), o_.abs_se[c])) return false;
  }
  return true;
}

bool SteadyStateDetector::done() const {
  const double t = t_end_.empty() ? 0.0 : t_end_.back();
  // Half a block of slack: block ends are sums of timesteps and fall just short of round times.
  if (t + 0.5 * o_.block_s >= o_.max_s) return true;
  if (!settled()) return false;
  const double onset = onset_block_ == 0 ? t_end_[0] - o_.block_s : t_end_[onset_block_ - 1];
  return t - onset + 1e-12 >= o_.min_measure_s && precise();
}

SteadyStateResult SteadyStateDetector::result() const {
  SteadyStateResult r;
  r.total_s = t_end_.empty() ? 0.0 : t_end_.back();
  r.settled = settled();
  if (!r.settled) return r;
  r.onset_s = onset_block_ == 0 ? t_end_[0] - o_.block_s : t_end_[onset_block_ - 1];
  r.measure_s = r.total_s - r.onset_s;
  r.precise = precise();
  for (std::size_t c = 0; c < channels_; ++c) {
    r.channels.push_back(stats(c));
    r.measured.emplace_back(blocks_[c].begin() + static_cast<std::ptrdiff_t>(onset_block_), blocks_[c].end());
  }
  r.batches = o_.batches;
  return r;
}

SeriesStats SteadyStateResult::ratio(std::size_t num, std::size_t den) const {
  if (num >= measured.size() || den >= measured.size())
    throw std::invalid_argument("steady state: no measured channel " + std::to_string(std::max(num, den)));
  return ratio_of_means(measured[num], measured[den], batches);
}

std::string SteadyStateResult::describe(const std::vector<std::string>& names) const {
  char buf[256];
  if (!settled) {
    std::snprintf(buf, sizeof(buf), "not steady after %.2f s (the halves of the last window still differ)", total_s);
    return buf;
  }
  std::string s;
  std::snprintf(buf, sizeof(buf), "steady from %.2f s, measured %.2f s%s", onset_s, measure_s,
                precise ? "" : " (standard-error target not reached)");
  s = buf;
  for (std::size_t c = 0; c < channels.size() && c < names.size(); ++c) {
    const double rel = channels[c].mean != 0.0 ? channels[c].stderr_ / std::abs(channels[c].mean) : 0.0;
    std::snprintf(buf, sizeof(buf), "; %s se %.2f %%", names[c].c_str(), 100.0 * rel);
    s += buf;
  }
  return s;
}

}  // namespace auger::dem
