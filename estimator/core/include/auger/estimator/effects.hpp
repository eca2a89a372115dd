#pragma once
/// The effect forms of the extended model (DESIGN.md, effects catalogue): what each named
/// physical cause does to a model's prediction. They live here, once, because the controller
/// applies them; the diagnosis only fits their parameters.
///
/// Units follow the catalogue's parameter names: n in rpm, Q in t/h, P in kW, t in s.
/// No heap, no exceptions.
#include <cstddef>
#include <cstdint>

#include "auger/estimator/limits.hpp"
#include "auger/status.hpp"

namespace auger {

/// In the order in which they are applied: the process first, then the drive (what the power
/// meter sees), then the weighing unit (what the scale sees).
enum class EffectKind : std::uint8_t {
  kFillLevel,
  kInletLimit,
  kFlightWear,
  kAeration,
  kFeedHead,
  kHopperShear,
  kMaterialChange,
  kDriveLosses,
  kScaleGain,
  kScaleLag,
  kCount
};

struct EffectSpec {
  const char* name;                            ///< catalogue name, e.g. "inlet_limit"
  std::size_t param_count;
  const char* params[kMaxEffectParams];        ///< parameter names with units
  double neutral[kMaxEffectParams];            ///< values for which the effect does nothing
  /// Parameters an effect line must give; the later ones may be left out (their neutral value)
  /// and are not written when neutral, so that older model files still load.
  std::size_t required_count;
};

/// The catalogue's entry for a kind.
const EffectSpec& effect_spec(EffectKind kind);
/// Kind of a catalogue name; false when the name is unknown ("none" is not a kind).
bool effect_kind_from_name(const char* name, std::size_t length, EffectKind* kind);

struct Effect {
  EffectKind kind = EffectKind::kCount;
  double params[kMaxEffectParams] = {};
};

/// The effects of one extended model, kept sorted in application order.
struct EffectSet {
  Effect items[kMaxEffects];
  std::size_t count = 0;

  /// Adds or replaces the effect of the same kind. kBadArgument when full.
  Status add(const Effect& effect);
  const Effect* find(EffectKind kind) const;
};

/// Conditions of one sample besides the speed.
struct EffectInputs {
  double n_rpm = 0.0;
  double hopper_level = 0.0;  ///< 0..1
  /// False when the plant measures no hopper level: feed_head then takes the level as 1 (the
  /// head over the inlet is whatever it is, constant) and hopper_shear as 0.
  bool has_hopper_level = true;
  double hours = 0.0;         ///< operating hours
  double t_s = 0.0;           ///< time of the sample
};

/// The base model at another speed (inlet_limit needs Q_m(n_c)). Returns false on failure.
struct BaseModel {
  const void* context;
  bool (*predict)(const void* context, double n_rpm, double* Q_tph, double* P_kW);
};

/// Applies the static effects (all but scale_lag, which needs a history: see LagFilter) to
/// the base prediction Q_m, P_m at in.n_rpm. Returns false only when the base model fails.
bool apply_effects(const EffectSet& effects, const BaseModel& base, const EffectInputs& in,
                   double Q_m_tph, double P_m_kW, double* Q_tph, double* P_kW);

/// scale_lag: Q(t) = first-order(T) of Q(t - tau). Holds a ring of delayed samples in storage
/// given by the caller. Feed samples in time order.
class LagFilter {
 public:
  static constexpr std::size_t kCapacity = 256;  ///< delay-line samples
  /// The longest feeding period that still spans tau_s: a caller that steps faster feeds the
  /// line at most this often and holds the output between (the firmware and the monitor).
  static constexpr double feed_period_s(double tau_s) { return tau_s / static_cast<double>(kCapacity - 2); }
  void reset(double tau_s, double T_s, double initial_tph);
  /// Adds the undelayed flow at time t_s and returns the delayed and filtered flow.
  double step(double t_s, double Q_tph);

 private:
  double tau_s_ = 0.0, T_s_ = 0.0, initial_ = 0.0, state_ = 0.0, last_t_ = 0.0;
  bool started_ = false;
  double times_[kCapacity] = {};
  double flows_[kCapacity] = {};
  std::size_t head_ = 0, size_ = 0;
};

/// Reads effect lines "name p1=v1 p2=v2" (the value of an "effect" metadata key).
Status parse_effect(const char* text, std::size_t length, Effect* effect);
/// Why an effect's parameters cannot be (a static sentence: "f must be > 0"), or nullptr when
/// they can: every parameter finite; f, eta, g, m > 0; n_c_rpm, beta, tau_s, T_s >= 0.
/// parse_effect refuses such an effect (kBadEffect). O(1), no allocation.
const char* effect_problem(const Effect& effect);

}  // namespace auger
