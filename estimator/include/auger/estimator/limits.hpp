#pragma once
/// Capacities of the estimator core. Everything the query path touches is sized by these.
#include <cstddef>

namespace auger {

constexpr std::size_t kMaxAxes = 8;         ///< axes of one table (D, d, s, n and extras)
constexpr std::size_t kMaxChannels = 16;    ///< channels of one table (Q, P and extras)
constexpr std::size_t kMaxEffects = 8;      ///< effects of one extended model
constexpr std::size_t kMaxEffectParams = 4; ///< parameters of one effect
constexpr std::size_t kNameBytes = 24;      ///< axis or channel name, NUL-terminated
constexpr std::size_t kUnitBytes = 16;      ///< unit string, NUL-terminated

}  // namespace auger
