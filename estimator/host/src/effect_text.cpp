// Effects written as text (effect_text.hpp), the inverse of parse_effect in the core.
#include "auger/estimator/effect_text.hpp"

#include <cstdio>

namespace auger {

bool format_effect(const Effect& effect, char* out, std::size_t capacity) {
  if (effect.kind >= EffectKind::kCount || capacity == 0) return false;
  const EffectSpec& spec = effect_spec(effect.kind);
  int used = std::snprintf(out, capacity, "%s", spec.name);
  for (std::size_t i = 0; i < spec.param_count && used >= 0 && static_cast<std::size_t>(used) < capacity; ++i) {
    if (i >= spec.required_count && effect.params[i] == spec.neutral[i]) continue;
    used += std::snprintf(out + used, capacity - static_cast<std::size_t>(used), " %s=%.17g",
                          spec.params[i], effect.params[i]);
  }
  return used >= 0 && static_cast<std::size_t>(used) < capacity;
}

}  // namespace auger
