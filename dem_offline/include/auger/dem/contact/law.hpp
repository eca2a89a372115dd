#pragma once
/// What a rolling or cohesion law is made of: the description its registry row is built from
/// (LawInfo), what it gives back (RollingResult, CohesionResult) and the checks its configure
/// function uses. A law is one header with one struct:
///
///   struct MyRolling {                  // the parameters, trivially copyable
///     static constexpr LawInfo kInfo{"my_law", "rolling_friction", 0, false, "one line"};
///     double mu_r = 0.0;
///     static MyRolling configure(const PairProperties& p);   // checks what it reads, or throws
///     RollingResult evaluate(const ContactState& s, const NormalLoad& load, Vec3& history) const;
///   };
///
/// and one row, its type in the list of its slot (contact/laws.hpp). The registry row (name,
/// properties, history size, summary), the law's index (the pair's choice), its storage in
/// PairCoefficients, its branch in contact::evaluate and the contact loop it runs in are all
/// derived from that row. A cohesion law has `CohesionResult evaluate(const ContactState& s) const`.
#include <string>

#include "auger/dem/contact/contact_state.hpp"
#include "auger/dem/contact/pair_properties.hpp"
#include "auger/dem/errors.hpp"

namespace auger::dem::contact {

/// A law's registry row, but for its factory (contact/registry.hpp, LawEntry).
struct LawInfo {
  const char* name;        ///< the name pairs choose it by (PairProperties::rolling_model, ...)
  const char* properties;  ///< the PairProperties fields it reads, ", " separated
  /// History it keeps per contact, in doubles (at most 3 for a rolling law, none for a cohesion
  /// law: what the engine hands them, contact/laws.hpp). Sizes the engine's history store.
  int history_doubles;
  /// Whether it reads ContactState::I_star, which only the engine's full contact loop fills.
  bool reads_inertia;
  const char* summary;  ///< one line for the registry, the golden files and the docs
};

/// What a rolling law reads of the contact law's result this step (ContactResult::fn, kn).
struct NormalLoad {
  double fn = 0.0;  ///< normal force, N (> 0 repulsive; its dashpot included, cohesion not)
  double kn = 0.0;  ///< normal secant stiffness F_n,elastic / d, N/m
};

/// The torque a rolling law gives the particle (the other body gets minus it).
struct RollingResult {
  Vec3 torque;                ///< N m
  double dissipated_J = 0.0;  ///< during this step, J
  /// Stored in the rolling spring now, J. Counted only for a law that keeps history: a law
  /// without any has nothing to store energy in.
  double elastic_J = 0.0;
};

/// The cohesion of one contact.
struct CohesionResult {
  double force_N = 0.0;   ///< attractive, >= 0 (pulls the particle along n, toward the other body)
  double energy_J = 0.0;  ///< potential of the attraction, <= 0 (zero when the contact opens)
};

/// Throws std::invalid_argument ("pair <what> must be >= 0, got <v>") unless v >= 0.
inline void require_nonnegative(const char* what, double v) {
  if (!(v >= 0.0))
    throw BadInput<std::invalid_argument>(std::string("pair ") + what + " must be >= 0, got " + std::to_string(v));
}

}  // namespace auger::dem::contact
