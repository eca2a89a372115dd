#pragma once
// An effect written as the text line that parse_effect reads ("name p1=v1 p2=v2"): on the
// workstation only, since it prints through snprintf, which the controller's core does not link.
#include <cstddef>

#include "auger/estimator/effects.hpp"

namespace auger {

/// Writes one effect line into `out` (capacity bytes, NUL-terminated): the required parameters
/// always, an optional one only when it differs from its neutral value, each with 17 significant
/// digits so that parse_effect reads back the same value. Returns false if `out` is too short.
bool format_effect(const Effect& effect, char* out, std::size_t capacity);

}  // namespace auger
