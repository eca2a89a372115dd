// extern "C" shim of auger_fw.h over the estimator core. No heap, no exceptions, no RTTI, no
// global mutable state: everything lives in the caller's auger_fw_t (and auger_fw_lag_t).
#include "auger_fw.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "auger/estimator/effects.hpp"
#include "auger/estimator/estimator.hpp"
#include "auger/estimator/limits.hpp"
#include "auger/estimator/residual_monitor.hpp"
#include "auger/estimator/table_view.hpp"
#include "auger/status.hpp"
#include "auger/units.hpp"
#if AUGER_FW_HAVE_SUGGEST
#include "auger/estimator/suggest.hpp"
#endif

namespace {

using auger::BandState;
using auger::BandTimer;
using auger::Estimator;
using auger::LagFilter;
using auger::ResidualSmoother;
using auger::Status;
using auger::TableView;

constexpr std::uint32_t kMagic = 0x46474155u;  // "AUGF"

// One flat struct, widest members first so that it packs without padding: on a 32-bit
// controller it stays under 1 KB (docs/firmware.md), and the static_assert below keeps it so.
struct State {
  TableView table;
  Estimator estimator;  // points at `table` above: the state must not be moved
  // Settings from the configuration.
  double geometry_m[3] = {};  // D, d, s
  double extra[AUGER_FW_MAX_EXTRA_AXES] = {};
  double residual_T_s = 0.0;
  double flow_band_kg_s = 0.0;
  double power_band_W = 0.0;
  double alarm_delay_s = 0.0;
  // Monitor. Residual smoothing and band timer: the estimator core's (residual_monitor.hpp),
  // which the logger's monitor uses too; here one timer watches both bands.
  std::uint64_t time_us = 0;
  BandTimer band;
  std::uint64_t lag_last_push_us = 0;
  double last_speed_rad_s = 0.0;
  double predicted_flow_kg_s = 0.0;  // with scale_lag: held between feedings of the delay line
  double predicted_power_W = 0.0;
  ResidualSmoother flow_residual;    // kg/s; NaN (no residual yet) folds the flag into the value
  ResidualSmoother power_residual;   // W
  auger_fw_counters_t counters = {};
  LagFilter* lag = nullptr;  // caller's delay line, when the model has scale_lag
  std::uint32_t magic = 0;
  std::uint32_t max_step_us = 0;
  std::uint8_t state = AUGER_FW_MON_NO_MODEL;
  bool clamp_to_grid = false;
  bool have_speed = false;
  bool have_prediction = false;
  bool lag_started = false;
};

static_assert(sizeof(State) <= AUGER_FW_STORAGE_BYTES, "AUGER_FW_STORAGE_BYTES too small");
static_assert(alignof(State) <= alignof(auger_fw_t), "auger_fw_t under-aligned");
static_assert(std::is_trivially_copyable<State>::value && std::is_trivially_destructible<State>::value,
              "the state is created in raw caller storage");
static_assert(sizeof(LagFilter) <= AUGER_FW_LAG_STORAGE_BYTES, "AUGER_FW_LAG_STORAGE_BYTES too small");
static_assert(alignof(LagFilter) <= alignof(auger_fw_lag_t), "auger_fw_lag_t under-aligned");
static_assert(std::is_trivially_copyable<LagFilter>::value &&
                  std::is_trivially_destructible<LagFilter>::value,
              "the delay line is created in raw caller storage");
// The core may be built with fewer axes (AUGER_MAX_AXES) than the API has room for.
static_assert(AUGER_FW_MAX_EXTRA_AXES <= auger::kMaxAxes, "Query::extra must hold the API's extra axes");
static_assert(LagFilter::kCapacity > 2, "delay line too short");
// The band timer's states are the monitor's.
static_assert(static_cast<int>(BandState::kInBand) == AUGER_FW_MON_OK &&
                  static_cast<int>(BandState::kOutOfBand) == AUGER_FW_MON_OUT_OF_BAND &&
                  static_cast<int>(BandState::kAlarm) == AUGER_FW_MON_ALARM,
              "band states");

// The C codes 0..16 are auger::Status values.
static_assert(AUGER_FW_E_TRUNCATED == static_cast<int>(Status::kTruncated), "status map");
static_assert(AUGER_FW_E_BAD_MAGIC == static_cast<int>(Status::kBadMagic), "status map");
static_assert(AUGER_FW_E_BAD_VERSION == static_cast<int>(Status::kBadVersion), "status map");
static_assert(AUGER_FW_E_BAD_CHECKSUM == static_cast<int>(Status::kBadChecksum), "status map");
static_assert(AUGER_FW_E_BAD_LAYOUT == static_cast<int>(Status::kBadLayout), "status map");
static_assert(AUGER_FW_E_TOO_MANY_AXES == static_cast<int>(Status::kTooManyAxes), "status map");
static_assert(AUGER_FW_E_TOO_MANY_CHANNELS == static_cast<int>(Status::kTooManyChannels), "status map");
static_assert(AUGER_FW_E_NOT_MONOTONIC == static_cast<int>(Status::kNotMonotonic), "status map");
static_assert(AUGER_FW_E_NON_FINITE == static_cast<int>(Status::kNonFinite), "status map");
static_assert(AUGER_FW_E_MISSING_AXIS == static_cast<int>(Status::kMissingAxis), "status map");
static_assert(AUGER_FW_E_MISSING_CHANNEL == static_cast<int>(Status::kMissingChannel), "status map");
static_assert(AUGER_FW_E_BAD_UNIT == static_cast<int>(Status::kBadUnit), "status map");
static_assert(AUGER_FW_E_BAD_EFFECT == static_cast<int>(Status::kBadEffect), "status map");
static_assert(AUGER_FW_E_OUT_OF_RANGE == static_cast<int>(Status::kOutOfRange), "status map");
static_assert(AUGER_FW_E_BAD_ARGUMENT == static_cast<int>(Status::kBadArgument), "status map");
static_assert(AUGER_FW_E_UNREACHABLE == static_cast<int>(Status::kUnreachable), "status map");
static_assert(AUGER_FW_E_BAD_METADATA == static_cast<int>(Status::kBadMetadata), "status map");

auger_fw_status_t to_c(Status status) { return static_cast<auger_fw_status_t>(static_cast<int>(status)); }

// The caller's storage holds only implicit-lifetime objects (trivially copyable and
// destructible, see the static_asserts), created by zeroing the bytes: no placement allocation.
State* raw_state(auger_fw_t* self) { return reinterpret_cast<State*>(self->opaque.bytes); }

// The state of an initialised, unmoved self, or null.
const State* live_state(const auger_fw_t* self) {
  if (self == nullptr) return nullptr;
  const auto* s = reinterpret_cast<const State*>(self->opaque.bytes);
  // A copied auger_fw_t still points at the original's table view: refuse it.
  if (s->magic != kMagic || &s->estimator.table() != &s->table) return nullptr;
  return s;
}

State* live_state(auger_fw_t* self) {
  return const_cast<State*>(live_state(static_cast<const auger_fw_t*>(self)));
}

// By the exponent bits: on a controller without a double FPU this is two integer operations
// instead of a library call.
bool is_finite(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits & 0x7FF0000000000000ull) != 0x7FF0000000000000ull;
}

void count(std::uint32_t* counter) {
  if (*counter != UINT32_MAX) ++*counter;
}

auger_fw_status_t check_config(const auger_fw_config_t& c) {
  if (!is_finite(c.outer_diameter_m) || !is_finite(c.shaft_diameter_m) || !is_finite(c.pitch_m) ||
      c.outer_diameter_m <= 0.0 || c.shaft_diameter_m < 0.0 || c.pitch_m <= 0.0 ||
      c.shaft_diameter_m >= c.outer_diameter_m)
    return AUGER_FW_E_BAD_CONFIG;
  for (double e : c.extra)
    if (!is_finite(e)) return AUGER_FW_E_BAD_CONFIG;
  if (c.clamp_to_grid > 1u) return AUGER_FW_E_BAD_CONFIG;
  if (!is_finite(c.residual_time_constant_s) || c.residual_time_constant_s < 0.0)
    return AUGER_FW_E_BAD_CONFIG;
  if (!is_finite(c.flow_band_kg_s) || !is_finite(c.power_band_W)) return AUGER_FW_E_BAD_CONFIG;
  if (!is_finite(c.alarm_delay_s) || c.alarm_delay_s < 0.0 || c.alarm_delay_s > 1e9)
    return AUGER_FW_E_BAD_CONFIG;
  return AUGER_FW_OK;
}

// Not inlined: four callers, and each copy costs flash on a controller.
__attribute__((noinline)) auger::Query make_query(const State& s, double speed_rad_s,
                                                  double hopper_level, double hours, double time_s) {
  auger::Query q;
  q.outer_diameter_m = s.geometry_m[0];
  q.shaft_diameter_m = s.geometry_m[1];
  q.pitch_m = s.geometry_m[2];
  q.speed_rad_s = speed_rad_s;
  for (std::size_t i = 0; i < AUGER_FW_MAX_EXTRA_AXES; ++i) q.extra[i] = s.extra[i];
  auger::set_hopper_level(q, hopper_level);
  q.hours = hours;
  q.time_s = time_s;
  return q;
}

auger::OutOfRange mode_of(const State& s) {
  return s.clamp_to_grid ? auger::OutOfRange::kClamp : auger::OutOfRange::kRefuse;
}

void zero_monitor_out(auger_fw_monitor_out_t* out) { std::memset(out, 0, sizeof *out); }

// The checks and the prediction of auger_fw_predict and auger_fw_predict_efficiency.
auger_fw_status_t predict_point(const auger_fw_t* self, double speed_rad_s, const auger_fw_conditions_t* conditions,
                                auger::Query* q, auger::Prediction* p) {
  const State* s = live_state(self);
  if (s == nullptr) return AUGER_FW_E_NOT_INITIALISED;
  if (!is_finite(speed_rad_s)) return AUGER_FW_E_BAD_ARGUMENT;
  auger_fw_conditions_t c = {0.0, 0.0, 0.0};
  if (conditions != nullptr) c = *conditions;
  if (!is_finite(c.hopper_level) || !is_finite(c.hours) || !is_finite(c.time_s)) return AUGER_FW_E_BAD_ARGUMENT;
  *q = make_query(*s, speed_rad_s, c.hopper_level, c.hours, c.time_s);
  const Status status = s->estimator.predict(*q, mode_of(*s), p);
  return status == Status::kOk ? AUGER_FW_OK : to_c(status);
}

}  // namespace

extern "C" {

void auger_fw_config_default(auger_fw_config_t* cfg) {
  if (cfg == nullptr) return;
  std::memset(cfg, 0, sizeof *cfg);
  cfg->clamp_to_grid = 0u;
  cfg->residual_time_constant_s = 5.0;
  cfg->flow_band_kg_s = 0.0;
  cfg->power_band_W = 0.0;
  cfg->alarm_delay_s = 10.0;
  cfg->max_step_us = 1000000u;
  cfg->lag_storage = nullptr;
  cfg->lag_storage_bytes = 0u;
}

auger_fw_status_t auger_fw_init(auger_fw_t* self, const auger_fw_config_t* cfg,
                                const uint8_t* table_blob, size_t table_len) {
  if (self == nullptr) return AUGER_FW_E_BAD_ARGUMENT;
  std::memset(self->opaque.bytes, 0, sizeof self->opaque.bytes);
  if (cfg == nullptr || table_blob == nullptr) return AUGER_FW_E_BAD_ARGUMENT;
  auger_fw_status_t result = check_config(*cfg);
  if (result != AUGER_FW_OK) return result;

  State* s = raw_state(self);
  s->geometry_m[0] = cfg->outer_diameter_m;
  s->geometry_m[1] = cfg->shaft_diameter_m;
  s->geometry_m[2] = cfg->pitch_m;
  for (std::size_t i = 0; i < AUGER_FW_MAX_EXTRA_AXES; ++i) s->extra[i] = cfg->extra[i];
  s->residual_T_s = cfg->residual_time_constant_s;
  s->flow_band_kg_s = cfg->flow_band_kg_s;
  s->power_band_W = cfg->power_band_W;
  s->alarm_delay_s = cfg->alarm_delay_s;
  s->max_step_us = cfg->max_step_us;
  s->clamp_to_grid = cfg->clamp_to_grid != 0u;
  Status status = s->table.open(table_blob, table_len);
  if (status == Status::kOk) status = s->estimator.open(&s->table);
  if (status != Status::kOk) {
    std::memset(self->opaque.bytes, 0, sizeof self->opaque.bytes);
    return to_c(status);
  }
  if (s->estimator.extra_axis_count() > AUGER_FW_MAX_EXTRA_AXES) result = AUGER_FW_E_TOO_MANY_AXES;

  // The geometry must lie on the grid unless clamping was asked for.
  if (result == AUGER_FW_OK) {
    auger::Prediction p;
    const auger::Query q = make_query(*s, s->estimator.min_speed_rad_s(), 0.0, 0.0, 0.0);
    status = s->estimator.predict(q, mode_of(*s), &p);
    if (status != Status::kOk) result = to_c(status);
  }

  const auger::Effect* lag = s->estimator.effects().find(auger::EffectKind::kScaleLag);
  if (result == AUGER_FW_OK && lag != nullptr) {
    const double tau = lag->params[0], T = lag->params[1];
    if (!is_finite(tau) || !is_finite(T) || tau < 0.0 || T < 0.0) {
      result = AUGER_FW_E_BAD_EFFECT;
    } else if (cfg->lag_storage == nullptr || cfg->lag_storage_bytes < AUGER_FW_LAG_STORAGE_BYTES ||
               reinterpret_cast<std::uintptr_t>(cfg->lag_storage) % alignof(LagFilter) != 0u) {
      result = AUGER_FW_E_NEED_LAG_STORAGE;
    } else {
      std::memset(cfg->lag_storage, 0, sizeof(LagFilter));
      s->lag = static_cast<LagFilter*>(cfg->lag_storage);
    }
  }
  if (result != AUGER_FW_OK) {
    std::memset(self->opaque.bytes, 0, sizeof self->opaque.bytes);
    return result;
  }
  // The zeroed bytes hold the other members' initial values (a zeroed BandTimer is in band).
  s->flow_residual.reset();
  s->power_residual.reset();
  s->state = AUGER_FW_MON_NO_MODEL;
  s->magic = kMagic;
  return AUGER_FW_OK;
}

auger_fw_status_t auger_fw_get_info(const auger_fw_t* self, auger_fw_info_t* out) {
  if (out == nullptr) return AUGER_FW_E_BAD_ARGUMENT;
  const State* s = live_state(self);
  if (s == nullptr) return AUGER_FW_E_NOT_INITIALISED;
  auger_fw_info_t info;
  std::memset(&info, 0, sizeof info);
  info.min_speed_rad_s = s->estimator.min_speed_rad_s();
  info.max_speed_rad_s = s->estimator.max_speed_rad_s();
  info.axis_count = static_cast<uint32_t>(s->table.axis_count());
  info.extra_axis_count = static_cast<uint32_t>(s->estimator.extra_axis_count());
  info.channel_count = static_cast<uint32_t>(s->table.channel_count());
  info.effect_count = static_cast<uint32_t>(s->estimator.effects().count);
  info.has_scale_lag = s->lag != nullptr ? 1u : 0u;
  info.table_bytes = s->table.blob_size();
  *out = info;
  return AUGER_FW_OK;
}

auger_fw_status_t auger_fw_predict(const auger_fw_t* self, double speed_rad_s,
                                   const auger_fw_conditions_t* conditions,
                                   auger_fw_prediction_t* out) {
  if (out == nullptr) return AUGER_FW_E_BAD_ARGUMENT;
  auger::Query q;
  auger::Prediction p;
  const auger_fw_status_t status = predict_point(self, speed_rad_s, conditions, &q, &p);
  if (status != AUGER_FW_OK) return status;
  out->flow_kg_s = p.flow_kg_s;
  out->power_W = p.power_W;
  out->base_flow_kg_s = p.base_flow_kg_s;
  out->base_power_W = p.base_power_W;
  out->clamped_axes = p.clamped_axes;
  return AUGER_FW_OK;
}

auger_fw_status_t auger_fw_predict_efficiency(const auger_fw_t* self, double speed_rad_s,
                                              const auger_fw_conditions_t* conditions,
                                              auger_fw_efficiency_t* out) {
  if (out == nullptr) return AUGER_FW_E_BAD_ARGUMENT;
  auger::Query q;
  auger::Prediction p;
  const auger_fw_status_t status = predict_point(self, speed_rad_s, conditions, &q, &p);
  if (status != AUGER_FW_OK) return status;
  const auger::Estimator& estimator = live_state(self)->estimator;
  const auger::Efficiency e = estimator.efficiency(q, p);
  out->volumetric_efficiency = e.eta_v;
  out->volumetric_efficiency_std = e.eta_v_std;
  out->specific_energy_J_per_kg = e.specific_energy_J_per_kg;
  out->specific_energy_std_J_per_kg = e.specific_energy_std_J_per_kg;
  out->bulk_density_kg_m3 = estimator.bulk_density_kg_m3();
  return AUGER_FW_OK;
}

auger_fw_status_t auger_fw_suggest(const auger_fw_t* self, double required_flow_kg_s,
                                   double min_speed_rad_s, double max_speed_rad_s,
                                   auger_fw_suggestion_t* out) {
  if (out == nullptr) return AUGER_FW_E_BAD_ARGUMENT;
  const State* s = live_state(self);
  if (s == nullptr) return AUGER_FW_E_NOT_INITIALISED;
#if AUGER_FW_HAVE_SUGGEST
  auger::SpeedSuggestion r;
  const Status status = auger::suggest_speed(s->estimator, make_query(*s, 0.0, 0.0, 0.0, 0.0),
                                             required_flow_kg_s, min_speed_rad_s, max_speed_rad_s, &r);
  if (status != Status::kOk && status != Status::kUnreachable) return to_c(status);
  out->speed_rad_s = r.speed_rad_s;
  out->flow_kg_s = r.flow_kg_s;
  out->power_W = r.power_W;
  out->specific_energy_J_per_kg = r.specific_energy_J_per_kg;
  out->max_flow_kg_s = r.max_flow_kg_s;
  out->max_flow_speed_rad_s = r.max_flow_speed_rad_s;
  return to_c(status);
#else
  (void)required_flow_kg_s;
  (void)min_speed_rad_s;
  (void)max_speed_rad_s;
  return AUGER_FW_E_UNSUPPORTED;
#endif
}

void auger_fw_monitor_step(auger_fw_t* self, const auger_fw_measurement_t* in, uint32_t dt_us,
                           auger_fw_monitor_out_t* out) {
  if (out == nullptr) return;
  zero_monitor_out(out);
  State* s = live_state(self);
  if (s == nullptr) {
    out->quality = AUGER_FW_Q_NOT_INITIALISED;
    out->state = AUGER_FW_MON_NO_MODEL;
    return;
  }
  std::uint32_t quality = 0u;
  count(&s->counters.steps);

  // Time, kept in integer microseconds so that it does not drift.
  if (dt_us == 0u) {
    quality |= AUGER_FW_Q_DT_ZERO;
  } else if (s->max_step_us != 0u && dt_us > s->max_step_us) {
    quality |= AUGER_FW_Q_DT_CLAMPED;
    dt_us = s->max_step_us;
  }
  s->time_us += dt_us;
  const double dt_s = static_cast<double>(dt_us) / 1e6;
  const double t_s = static_cast<double>(s->time_us) / 1e6;

  // Readings: a missing one (NULL or non-finite) is flagged and not used.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auger_fw_measurement_t r = in != nullptr ? *in : auger_fw_measurement_t{nan, nan, nan, nan, nan};
  if (is_finite(r.speed_rad_s)) {
    s->last_speed_rad_s = r.speed_rad_s;
    s->have_speed = true;
  } else {
    quality |= AUGER_FW_Q_SPEED_INVALID;
  }
  double hopper = r.hopper_level;  // missing (NaN): no level (auger::set_hopper_level)
  if (is_finite(hopper) && (hopper < 0.0 || hopper > 1.0)) {
    quality |= AUGER_FW_Q_INPUT_CLAMPED;
    hopper = hopper < 0.0 ? 0.0 : 1.0;
  }
  double hours = r.hours;
  if (!is_finite(hours) || hours < 0.0) {
    quality |= AUGER_FW_Q_INPUT_CLAMPED;
    hours = 0.0;
  }

  // Model at the measured speed; the monitor always clamps to the grid and says so.
  const auger::Effect* lag_effect =
      s->lag != nullptr ? s->estimator.effects().find(auger::EffectKind::kScaleLag) : nullptr;
  if (s->have_speed) {
    auger::Prediction p;
    const Status status = s->estimator.predict(make_query(*s, s->last_speed_rad_s, hopper, hours, t_s),
                                               auger::OutOfRange::kClamp, &p);
    if (status == Status::kOk && is_finite(p.flow_kg_s) && is_finite(p.power_W)) {
      if (p.clamped_axes != 0u) quality |= AUGER_FW_Q_SPEED_CLAMPED;
      if (lag_effect == nullptr) {
        s->predicted_flow_kg_s = p.flow_kg_s;
      } else {
        // The delay line holds LagFilter::kCapacity samples; fed at most every tau / (capacity
        // - 2) it always spans tau, whatever the cycle time. Between feedings the output holds.
        const double tau = lag_effect->params[0];
        const double period_s = LagFilter::feed_period_s(tau);
        const double since_s = static_cast<double>(s->time_us - s->lag_last_push_us) / 1e6;
        const double q_tph = auger::kg_s_to_tph(p.flow_kg_s);
        bool push = false;
        if (!s->lag_started) {
          s->lag->reset(tau, lag_effect->params[1], q_tph);
          s->lag_started = true;
          push = true;
        } else {
          push = since_s >= period_s && (dt_us != 0u || period_s > 0.0);
        }
        if (push) {
          s->predicted_flow_kg_s = auger::tph_to_kg_s(s->lag->step(t_s, q_tph));
          s->lag_last_push_us = s->time_us;
        }
      }
      s->predicted_power_W = p.power_W;
      s->have_prediction = true;
    } else {
      quality |= AUGER_FW_Q_MODEL_ERROR;
    }
  }
  if (lag_effect != nullptr && t_s < lag_effect->params[0]) quality |= AUGER_FW_Q_LAG_WARMUP;

  // Residuals, smoothed by auger::ResidualSmoother (residual_monitor.hpp): first order, exact
  // for a residual held over the step, from 0 at the first residual; a bad reading leaves its
  // smoothed residual as it was. One exp() for both.
  const double weight = auger::smoothing_weight(dt_s, s->residual_T_s);
  double flow_residual = 0.0, power_residual = 0.0;
  if (!is_finite(r.power_W)) {
    quality |= AUGER_FW_Q_POWER_INVALID;
  } else if (s->have_prediction) {
    power_residual = r.power_W - s->predicted_power_W;
    s->power_residual.step(power_residual, weight);
  }
  if (!is_finite(r.flow_kg_s)) {
    quality |= AUGER_FW_Q_FLOW_INVALID;
  } else if (s->have_prediction) {
    flow_residual = r.flow_kg_s - s->predicted_flow_kg_s;
    s->flow_residual.step(flow_residual, weight);
  }

  // Band and out-of-band timer (auger::BandTimer): one for the conveyor, out of band when either
  // smoothed residual is; the time counts from the first step out of band.
  if (!s->have_prediction) {
    s->state = AUGER_FW_MON_NO_MODEL;
    s->band.reset();
  } else {
    const bool out_of_band = auger::outside_band(s->flow_residual.value, s->flow_band_kg_s) ||
                             auger::outside_band(s->power_residual.value, s->power_band_W);
    const BandState now = s->band.step(out_of_band, dt_s, s->alarm_delay_s);
    if (now == BandState::kAlarm && s->state != AUGER_FW_MON_ALARM) count(&s->counters.alarms);
    if (now != BandState::kInBand) count(&s->counters.out_of_band_steps);
    s->state = static_cast<std::uint8_t>(now);
  }

  auger_fw_counters_t& c = s->counters;
  static constexpr struct {
    std::uint32_t flags;
    std::uint32_t auger_fw_counters_t::*counter;
  } kCounted[] = {
      {AUGER_FW_Q_SPEED_INVALID, &auger_fw_counters_t::speed_invalid},
      {AUGER_FW_Q_POWER_INVALID, &auger_fw_counters_t::power_invalid},
      {AUGER_FW_Q_FLOW_INVALID, &auger_fw_counters_t::flow_invalid},
      {AUGER_FW_Q_SPEED_CLAMPED, &auger_fw_counters_t::clamped},
      {AUGER_FW_Q_INPUT_CLAMPED, &auger_fw_counters_t::input_clamped},
      {AUGER_FW_Q_DT_ZERO | AUGER_FW_Q_DT_CLAMPED, &auger_fw_counters_t::dt_faults},
      {AUGER_FW_Q_MODEL_ERROR, &auger_fw_counters_t::model_errors},
  };
  for (const auto& k : kCounted)
    if ((quality & k.flags) != 0u) count(&(c.*k.counter));

  out->time_s = t_s;
  out->predicted_flow_kg_s = s->predicted_flow_kg_s;
  out->predicted_power_W = s->predicted_power_W;
  out->flow_residual_kg_s = flow_residual;
  out->power_residual_W = power_residual;
  out->flow_residual_smooth_kg_s = s->flow_residual.value_or_zero();  // 0 before the first residual
  out->power_residual_smooth_W = s->power_residual.value_or_zero();
  out->out_of_band_s = s->band.out_s();
  out->quality = quality;
  out->state = static_cast<auger_fw_monitor_state_t>(s->state);
  out->counters = c;
}

void auger_fw_get_counters(const auger_fw_t* self, auger_fw_counters_t* out) {
  if (out == nullptr) return;
  const State* s = live_state(self);
  if (s == nullptr) {
    std::memset(out, 0, sizeof *out);
    return;
  }
  *out = s->counters;
}

const char* auger_fw_status_text(auger_fw_status_t status) {
  const int code = static_cast<int>(status);
  if (code >= 0 && code <= static_cast<int>(Status::kBadMetadata))
    return auger::status_message(static_cast<Status>(code));
  switch (status) {
    case AUGER_FW_E_NOT_INITIALISED: return "not initialised by a successful auger_fw_init";
    case AUGER_FW_E_NEED_LAG_STORAGE: return "the model has scale_lag: lag storage needed";
    case AUGER_FW_E_BAD_CONFIG: return "configuration value out of range";
    case AUGER_FW_E_UNSUPPORTED: return "not available in this build";
    default: return "unknown status";
  }
}

}  // extern "C"
