#pragma once
/// Capacities of the estimator core. Everything the query path touches is sized by these.
#include <cstddef>

namespace auger {

// A controller build may lower the axis limit (-DAUGER_MAX_AXES=5): the interpolation keeps
// 2^kMaxAxes corners on the stack, 24 bytes each, and the table view 5 words per axis.
#ifndef AUGER_MAX_AXES
#define AUGER_MAX_AXES 8
#endif
constexpr std::size_t kMaxAxes = AUGER_MAX_AXES;  ///< axes of one table (D, d, s, n and extras)
static_assert(kMaxAxes >= 4 && kMaxAxes <= 8, "a table has D, d, s, n and at most 4 more axes");
constexpr std::size_t kMaxChannels = 16;    ///< channels of one table (Q, P and extras)
constexpr std::size_t kMaxEffects = 8;      ///< effects of one extended model
constexpr std::size_t kMaxEffectParams = 4; ///< parameters of one effect
constexpr std::size_t kNameBytes = 24;      ///< axis or channel name, NUL-terminated
constexpr std::size_t kUnitBytes = 16;      ///< unit string, NUL-terminated

}  // namespace auger
