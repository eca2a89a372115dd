#pragma once
/// Server-side downsampling for the plant page: a day at 10 Hz (864,000 samples) becomes a
/// few thousand points that still show every peak. Min/max per bucket: the time range is cut
/// into max_points/2 equal buckets and each bucket keeps its smallest and largest finite value,
/// in time order, at the times they occurred. Unlike averaging or LTTB this never hides a spike
/// or a dip (the events a plant engineer looks for) and is O(n) with no state between buckets.
#include <cstddef>
#include <vector>

namespace auger::logger::web {

/// One plotted point; v is NaN for a gap (the line breaks there).
struct SeriesPoint {
  double t_s = 0.0;
  double v = 0.0;
};

/// Downsamples one series given by `t_s` (ascending, seconds) and `v` (same length; NaN where
/// the value is missing) over [from_s, to_s]. Returns at most `max_points` points (max_points
/// >= 2); when the range holds no more finite values than that they come back unchanged.
/// A run of missing values (or of empty buckets) becomes one NaN point, so the plot shows a gap;
/// gap points are not counted against max_points beyond one per data point. O(n).
std::vector<SeriesPoint> downsample_minmax(const std::vector<double>& t_s, const std::vector<double>& v,
                                           double from_s, double to_s, std::size_t max_points);

/// Number of finite (non-gap) points.
std::size_t finite_points(const std::vector<SeriesPoint>& points);

}  // namespace auger::logger::web
