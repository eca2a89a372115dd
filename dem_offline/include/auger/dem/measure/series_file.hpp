#pragma once
/// Statistics of a time-series CSV, ours or another code's (the cross-code check reads both
/// codes' series through this one rule).
#include <cstddef>
#include <string>
#include <vector>

#include "auger/dem/measure/measure.hpp"

namespace auger::dem {

struct SeriesColumnStats {
  std::string name;
  SeriesStats stats;     ///< over the block means of the window
  double drift_z = 0.0;  ///< (second half's mean - first half's) / its standard error; |z| > 3: a trend
};

struct SeriesFileStats {
  double from_s = 0.0, to_s = 0.0;  ///< the window used (first and last row time in it), s
  std::size_t rows = 0, blocks = 0;
  std::vector<SeriesColumnStats> columns;  ///< every numeric column but t_s, in file order
  /// The column of that name; throws std::out_of_range naming it when absent.
  const SeriesColumnStats& column(const std::string& name) const;
};

/// Reads a CSV with '#' comment lines and one header line holding `t_s`; the columns that are
/// numbers in the first data row are analysed, the others (a phase label) skipped. Rows with
/// t_s >= from_s are averaged in consecutive blocks of block_s simulated seconds (a row at a
/// block's end belongs to it), and the block means give batch means over `batches`. O(rows).
/// Throws std::runtime_error naming the file and line on a malformed row, no t_s column, or
/// fewer than 2 x batches blocks in the window.
SeriesFileStats analyse_series_csv(const std::string& path, double from_s, double block_s, std::size_t batches);

}  // namespace auger::dem
