#pragma once
/// Multilinear interpolation over every axis of a table. No heap, no exceptions.
#include <cstdint>

#include "auger/estimator/table_view.hpp"

namespace auger {

enum class OutOfRange : std::uint8_t {
  kRefuse,  ///< a coordinate outside its axis' range is an error (the default)
  kClamp,   ///< clamp to the nearest edge of the grid and report which axes were clamped
};

/// Interpolates all channels at `point` (one coordinate per axis, in the table's own units).
/// Axes with a single value accept only that value (or clamp to it). `out` receives
/// channel_count() values; `clamped_axes` (optional) gets a bit per axis that was clamped.
/// Cost: O(2^axes x channels) plus a binary search per axis.
Status interpolate(const TableView& table, const double* point, OutOfRange mode, double* out,
                   std::uint32_t* clamped_axes = nullptr);

}  // namespace auger
