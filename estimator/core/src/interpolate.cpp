// Multilinear interpolation of every channel of a table at one point (interpolate.hpp), clamping
// or refusing outside the grid. No heap, no exceptions: the firmware runs it too.
#include "auger/estimator/interpolate.hpp"

#include <cmath>

namespace auger {
Status interpolate(const TableView& table, const double* point, OutOfRange mode, double* out,
                   std::uint32_t* clamped_axes) {
  if (!table.is_open() || point == nullptr || out == nullptr) return Status::kBadArgument;
  const std::size_t axes = table.axis_count();
  std::size_t base = 0;
  std::size_t live_axis[kMaxAxes];   // axes with a cell of two points
  double fraction[kMaxAxes];         // position inside that cell, 0..1
  std::size_t live = 0;
  std::uint32_t clamped = 0;

  for (std::size_t a = 0; a < axes; ++a) {
    const double x = point[a];
    if (std::isnan(x)) return Status::kBadArgument;
    const std::size_t n = table.axis_size(a);
    const double lo = table.axis_low(a);
    const double hi = table.axis_high(a);
    const double tol = table.axis_tolerance(a);
    double xc = x;
    if (x < lo - tol || x > hi + tol) {
      if (mode == OutOfRange::kRefuse) return Status::kOutOfRange;
      clamped |= 1u << a;
    }
    if (xc < lo) xc = lo;
    if (xc > hi) xc = hi;
    if (n == 1) continue;
    // Binary search for the cell [v_i, v_i+1] holding xc.
    std::size_t i = 0, j = n - 1;
    while (j - i > 1) {
      const std::size_t m = (i + j) / 2;
      if (table.axis_value(a, m) <= xc) i = m;
      else j = m;
    }
    const double v0 = table.axis_value(a, i);
    const double v1 = table.axis_value(a, i + 1);
    base += i * table.stride(a);
    live_axis[live] = a;
    fraction[live] = (xc - v0) / (v1 - v0);
    ++live;
  }

  // Corner weights and byte offsets, built one live axis at a time: after axis k the first
  // 2^(k+1) entries hold the corners of the first k+1 axes. 2^axes multiplications in all; the
  // arrays are what bounds the stack (kMaxAxes sets them: 24 bytes x 2^kMaxAxes).
  const std::size_t row_bytes = table.channel_count() * 8;
  double weight[std::size_t{1} << kMaxAxes];
  std::size_t offset[std::size_t{1} << kMaxAxes];
  weight[0] = 1.0;
  offset[0] = base * row_bytes;
  std::size_t corners = 1;
  for (std::size_t k = 0; k < live; ++k) {
    const double f = fraction[k];
    const std::size_t step = table.stride(live_axis[k]) * row_bytes;
    for (std::size_t j = 0; j < corners; ++j) {
      weight[j + corners] = weight[j] * f;
      offset[j + corners] = offset[j] + step;
      weight[j] *= 1.0 - f;
    }
    corners *= 2;
  }
  // Channel by channel, summing over the corners in a register: `out` might alias the table,
  // so accumulating through it would force a reload per corner.
  const std::uint8_t* values = table.value_row(0);
  const std::size_t channels = table.channel_count();
  for (std::size_t c = 0; c < channels; ++c) {
    double sum = 0.0;
    for (std::size_t j = 0; j < corners; ++j) sum += weight[j] * TableView::read_value(values + offset[j] + 8 * c);
    out[c] = sum;
  }
  if (clamped_axes != nullptr) *clamped_axes = clamped;
  return Status::kOk;
}

}  // namespace auger
