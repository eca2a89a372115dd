// Min/max-per-bucket downsampling of the plant page's series (see downsample.hpp).
#include "auger/logger/web/downsample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auger::logger::web {

namespace {

constexpr double kGap = std::numeric_limits<double>::quiet_NaN();

void push_gap(std::vector<SeriesPoint>* out, double t_s) {
  if (!out->empty() && std::isfinite(out->back().v)) out->push_back(SeriesPoint{t_s, kGap});
}

}  // namespace

std::vector<SeriesPoint> downsample_minmax(const std::vector<double>& t_s, const std::vector<double>& v,
                                           double from_s, double to_s, std::size_t max_points) {
  std::vector<SeriesPoint> out;
  const std::size_t n = std::min(t_s.size(), v.size());
  if (max_points < 2) max_points = 2;
  const auto first = static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.begin() + static_cast<long>(n), from_s) - t_s.begin());
  const auto last = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.begin() + static_cast<long>(n), to_s) - t_s.begin());
  std::size_t finite = 0;
  for (std::size_t i = first; i < last; ++i) finite += std::isfinite(v[i]) ? 1 : 0;
  if (finite <= max_points) {
    out.reserve(last - first);
    for (std::size_t i = first; i < last; ++i) {
      if (std::isfinite(v[i])) {
        out.push_back(SeriesPoint{t_s[i], v[i]});
      } else {
        push_gap(&out, t_s[i]);
      }
    }
    if (!out.empty() && !std::isfinite(out.back().v)) out.pop_back();
    return out;
  }
  const std::size_t buckets = max_points / 2;
  const double span = to_s - from_s;
  out.reserve(max_points + 16);
  std::size_t i = first;
  for (std::size_t b = 0; b < buckets && i < last; ++b) {
    // Bucket b covers [from + b*span/buckets, from + (b+1)*span/buckets); the last one is closed.
    const double end = b + 1 == buckets ? std::numeric_limits<double>::infinity()
                                        : from_s + span * static_cast<double>(b + 1) / static_cast<double>(buckets);
    std::size_t lo = last, hi = last;
    for (; i < last && t_s[i] < end; ++i) {
      if (!std::isfinite(v[i])) continue;
      if (lo == last || v[i] < v[lo]) lo = i;
      if (hi == last || v[i] > v[hi]) hi = i;
    }
    if (lo == last) {
      push_gap(&out, from_s + span * static_cast<double>(b) / static_cast<double>(buckets));
      continue;
    }
    const std::size_t a = std::min(lo, hi), c = std::max(lo, hi);
    out.push_back(SeriesPoint{t_s[a], v[a]});
    if (c != a) out.push_back(SeriesPoint{t_s[c], v[c]});
  }
  if (!out.empty() && !std::isfinite(out.back().v)) out.pop_back();
  return out;
}

std::size_t finite_points(const std::vector<SeriesPoint>& points) {
  std::size_t n = 0;
  for (const SeriesPoint& p : points) n += std::isfinite(p.v) ? 1 : 0;
  return n;
}

}  // namespace auger::logger::web
