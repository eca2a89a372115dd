// The layout of the contact-history store (core/contact_history.hpp): one range per law slot,
// sized from the registry rows of the laws chosen for the pairs that can meet.
#include "core/contact_history.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "auger/dem/contact/registry.hpp"
#include "auger/dem/errors.hpp"

namespace auger::dem::engine {

HistoryLayout HistoryLayout::for_pairs(const std::vector<const PairCoefficients*>& used) {
  constexpr auto kContact = static_cast<std::size_t>(contact::LawSlot::kContact);
  constexpr auto kRolling = static_cast<std::size_t>(contact::LawSlot::kRolling);
  constexpr auto kCohesion = static_cast<std::size_t>(contact::LawSlot::kCohesion);
  std::uint32_t doubles[3] = {0, 0, 0};  // the largest of each slot
  for (const PairCoefficients* c : used)
    for (std::size_t s = 0; s < 3; ++s) doubles[s] = std::max<std::uint32_t>(doubles[s], c->history_doubles[s]);
  // The contact law's history is the tangential spring, which the engine keeps on its own.
  if (doubles[kContact] > 3)
    throw BadInput<std::runtime_error>("the contact law in use keeps " + std::to_string(doubles[kContact]) +
                                       " doubles of history; the engine keeps 3 (the tangential spring)");
  auto blocks = [](std::uint32_t d) { return (d + 2) / 3; };
  HistoryLayout h;
  h.rolling = 0;
  h.rolling_blocks = blocks(doubles[kRolling]);
  h.cohesion = h.rolling + h.rolling_blocks;
  h.cohesion_blocks = blocks(doubles[kCohesion]);
  h.width = h.cohesion + h.cohesion_blocks;
  return h;
}

}  // namespace auger::dem::engine
