#include "auger/estimator/interpolate.hpp"

#include <cmath>

namespace auger {
namespace {

// Coordinates within 1e-9 of an edge (relative to the axis span) count as on the grid, so
// that values read back from text land inside.
constexpr double kEdgeTolerance = 1e-9;

}  // namespace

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
    const double lo = table.axis_value(a, 0);
    const double hi = table.axis_value(a, n - 1);
    const double tol = kEdgeTolerance * (n > 1 ? hi - lo : (std::fabs(lo) > 1.0 ? std::fabs(lo) : 1.0));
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

  const std::size_t channels = table.channel_count();
  for (std::size_t c = 0; c < channels; ++c) out[c] = 0.0;
  const std::size_t corners = std::size_t{1} << live;
  for (std::size_t corner = 0; corner < corners; ++corner) {
    double weight = 1.0;
    std::size_t offset = base;
    for (std::size_t k = 0; k < live; ++k) {
      if (corner & (std::size_t{1} << k)) {
        weight *= fraction[k];
        offset += table.stride(live_axis[k]);
      } else {
        weight *= 1.0 - fraction[k];
      }
    }
    if (weight == 0.0) continue;
    for (std::size_t c = 0; c < channels; ++c) out[c] += weight * table.value(offset, c);
  }
  if (clamped_axes != nullptr) *clamped_axes = clamped;
  return Status::kOk;
}

}  // namespace auger
