#pragma once
/// The rolling and cohesion laws of the engine, one row each: the law's header included here and
/// its type in the list of its slot. A law is a struct of contact/law.hpp; from the lists come
/// its registry row (contact/registry.cpp), its index (what a pair chooses), its storage in
/// PairCoefficients (the list is a std::variant of the parameter structs), its branch in
/// contact::evaluate (add_rolling, add_cohesion below) and the contact loop it runs in
/// (kDefaultLoop). The checks below say at compile time what the engine cannot hand a law.
#include <cstddef>
#include <type_traits>
#include <variant>

#include "auger/dem/contact/cohesion.hpp"
#include "auger/dem/contact/rolling.hpp"
#include "auger/dem/contact/viscous_rolling.hpp"

namespace auger::dem::contact {

/// The rolling laws, in registry order (the order of the names in messages): a pair's rolling
/// law and its parameters. The first is the default.
using RollingLaw = std::variant<
    CdtRolling,         // "cdt"
    CdtElasticRolling,  // "cdt_elastic"
    EpsdRolling,        // "epsd"
    ViscousRolling      // "viscous"
    >;

/// The cohesion laws, in registry order; the first, "none", is never evaluated.
using CohesionLaw = std::variant<
    NoCohesion,   // "none"
    SjkrCohesion  // "sjkr"
    >;

/// Whether the engine's default contact loop runs rolling law L: one that keeps no history and
/// reads no ContactState::I_star. Any other (EPSD) runs in the full loop, compiled as well and
/// chosen for a system when a pair that can meet uses such a law (core/forces.cpp).
template <class L>
constexpr bool kDefaultLoop = L::kInfo.history_doubles == 0 && !L::kInfo.reads_inertia;

namespace detail {

constexpr bool same_name(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}

template <class List, std::size_t... I>
constexpr bool names_unique(std::index_sequence<I...>) {
  const char* names[] = {std::variant_alternative_t<I, List>::kInfo.name...};
  for (std::size_t a = 0; a < sizeof...(I); ++a)
    for (std::size_t b = a + 1; b < sizeof...(I); ++b)
      if (same_name(names[a], names[b])) return false;
  return true;
}

template <class List, std::size_t... I>
constexpr bool all_trivial(std::index_sequence<I...>) {
  return (std::is_trivially_copyable_v<std::variant_alternative_t<I, List>> && ...);
}

template <std::size_t... I>
constexpr bool rolling_history_fits(std::index_sequence<I...>) {
  return ((std::variant_alternative_t<I, RollingLaw>::kInfo.history_doubles >= 0 &&
           std::variant_alternative_t<I, RollingLaw>::kInfo.history_doubles <= 3) &&
          ...);
}

template <std::size_t... I>
constexpr bool cohesion_needs_nothing(std::index_sequence<I...>) {
  return ((std::variant_alternative_t<I, CohesionLaw>::kInfo.history_doubles == 0 &&
           !std::variant_alternative_t<I, CohesionLaw>::kInfo.reads_inertia) &&
          ...);
}

template <class List>
using Indices = std::make_index_sequence<std::variant_size_v<List>>;

}  // namespace detail

static_assert(detail::names_unique<RollingLaw>(detail::Indices<RollingLaw>{}), "two rolling laws share a name");
static_assert(detail::names_unique<CohesionLaw>(detail::Indices<CohesionLaw>{}), "two cohesion laws share a name");
static_assert(detail::all_trivial<RollingLaw>(detail::Indices<RollingLaw>{}) &&
                  detail::all_trivial<CohesionLaw>(detail::Indices<CohesionLaw>{}),
              "a law's parameters are copied with the pair table: trivially copyable only");
// The engine hands a rolling law one block of 3 doubles of history (core/forces.cpp) and a
// cohesion law none, nor I*: a law that needs more needs engine work (ARCHITECTURE.md, "A contact law").
static_assert(detail::rolling_history_fits(detail::Indices<RollingLaw>{}),
              "a rolling law keeps at most 3 doubles of history (ARCHITECTURE.md, \"A contact law\")");
static_assert(detail::cohesion_needs_nothing(detail::Indices<CohesionLaw>{}),
              "a cohesion law gets no history and no I* from the engine (ARCHITECTURE.md, \"A contact law\")");
static_assert(std::is_same_v<std::variant_alternative_t<0, CohesionLaw>, NoCohesion>,
              "the first cohesion law is none: add_cohesion skips it");

namespace detail {

// Whether the loop (kAll: the full one) runs rolling law I.
template <bool kAll, std::size_t I>
constexpr bool kRuns = kAll || kDefaultLoop<std::variant_alternative_t<I, RollingLaw>>;

// Whether a law the loop runs keeps history (and so may hold energy).
template <bool kAll, std::size_t... I>
constexpr bool runs_history(std::index_sequence<I...>) {
  return ((kRuns<kAll, I> && std::variant_alternative_t<I, RollingLaw>::kInfo.history_doubles > 0) || ...);
}

// Whether the pair's law is law I. The first law is the default, the one to expect: laid out
// as the fall-through (GCC, Clang: 0.9 % fewer instructions in the REF-160 pair loop).
template <std::size_t I>
inline bool is_law(std::size_t index) {
#if defined(__GNUC__)
  return __builtin_expect(index == I, I == 0);
#else
  return index == I;
#endif
}

// add_rolling's body. One result, assigned by the law that runs, and one use of it: GCC 12 keeps
// it in registers so (an early return per law, or a result passed up a chain of calls, puts it
// on the stack: 13 instructions more per contact on REF-160). A pair whose law the loop does
// not run gets the zero result, which leaves r as it was: its torque is zero already, and
// r.dissipated_J is never -0 (a sum of products of non-negative factors).
template <bool kAll, std::size_t... I>
inline void add_rolling(const RollingLaw& law, const ContactState& s, ContactResult& r, Vec3& history,
                        std::index_sequence<I...>) {
  const NormalLoad load{r.fn, r.kn};
  RollingResult rr;
  (void)((kRuns<kAll, I> && is_law<I>(law.index()) &&
          (rr = std::get_if<I>(&law)->evaluate(s, load, history), true)) ||
         ...);
  r.rolling_torque = rr.torque;
  r.dissipated_J += rr.dissipated_J;
  if constexpr (runs_history<kAll>(std::index_sequence<I...>{})) r.elastic_J += rr.elastic_J;
}

}  // namespace detail

/// Adds the pair's rolling law to r (the contact law's result): its torque, its dissipation and,
/// where the loop runs a law with history, the stored energy. kAll: any law of the list (the full
/// contact loop); else only the kDefaultLoop ones, and a pair with another law is left as it is.
/// `history` is the law's history block of the contact (unused by a law without). O(1).
template <bool kAll>
inline void add_rolling(const RollingLaw& law, const ContactState& s, ContactResult& r, Vec3& history) {
  detail::add_rolling<kAll>(law, s, r, history, detail::Indices<RollingLaw>{});
}

/// Adds the pair's cohesion law to r: the attraction along n (F_n falls by it) and its potential.
/// "none" adds nothing. O(1).
template <std::size_t I = 1>
inline void add_cohesion(const CohesionLaw& law, const ContactState& s, ContactResult& r) {
  if constexpr (I < std::variant_size_v<CohesionLaw>) {
    if (law.index() == I) {
      const CohesionResult cr = std::get_if<I>(&law)->evaluate(s);
      r.force += cr.force_N * s.n;
      r.fn -= cr.force_N;
      r.elastic_J += cr.energy_J;
      return;
    }
    add_cohesion<I + 1>(law, s, r);
  }
}

/// Whether the rolling law runs only in the full contact loop (it keeps history or reads I*).
inline bool needs_full_loop(const RollingLaw& law) {
  return std::visit([](const auto& l) { return !kDefaultLoop<std::decay_t<decltype(l)>>; }, law);
}

/// Whether the cohesion law is one (not "none").
inline bool is_cohesive(const CohesionLaw& law) { return law.index() != 0; }

}  // namespace auger::dem::contact
