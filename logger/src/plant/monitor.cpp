// The live comparison (monitor.hpp): plant roles bound to DBC signals with their units checked,
// bus-error events, the sample grid across gaps, predictions, residual band alarms (by the
// estimator core's residual monitor), the suggested speed and its frame, and frames stamped far
// ahead set aside as time outliers.
#include "auger/logger/plant/monitor.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "auger/estimator/table.hpp"
#include "auger/units.hpp"

namespace auger::logger {

namespace {

std::string lower_unit(std::string u) {
  std::string out;
  for (char c : u) {
    if (c == ' ' || c == '\t') continue;
    out += static_cast<char>((c >= 'A' && c <= 'Z') ? c - 'A' + 'a' : c);
  }
  return out;
}

struct UnitRow {
  const char* unit;
  double factor;
};

// Units a plant's DBC may use for each role, and the factor to the role's internal unit.
const UnitRow kSpeedUnits[] = {{"rpm", 2.0 * kPi / 60.0}, {"1/min", 2.0 * kPi / 60.0},
                               {"u/min", 2.0 * kPi / 60.0}, {"min-1", 2.0 * kPi / 60.0},
                               {"rad/s", 1.0}, {"hz", 2.0 * kPi}, {"rps", 2.0 * kPi}, {"1/s", 2.0 * kPi}};
const UnitRow kPowerUnits[] = {{"kw", 1e3}, {"w", 1.0}, {"mw", 1e6}};
const UnitRow kTorqueUnits[] = {{"nm", 1.0}, {"n.m", 1.0}, {"n*m", 1.0}, {"knm", 1e3}};
const UnitRow kFlowUnits[] = {{"t/h", 1.0 / 3.6}, {"tph", 1.0 / 3.6}, {"kg/s", 1.0},
                              {"kg/h", 1.0 / 3600.0}, {"kg/min", 1.0 / 60.0}};
const UnitRow kLevelUnits[] = {{"%", 0.01}, {"", 1.0}, {"1", 1.0}, {"-", 1.0}};
const UnitRow kHoursUnits[] = {{"h", 1.0}, {"hours", 1.0}, {"min", 1.0 / 60.0}, {"s", 1.0 / 3600.0}};

template <std::size_t N>
bool unit_factor(const UnitRow (&rows)[N], const std::string& unit, double* factor) {
  const std::string u = lower_unit(unit);
  for (const UnitRow& r : rows) {
    if (u == r.unit) {
      *factor = r.factor;
      return true;
    }
  }
  return false;
}

template <std::size_t N>
std::string unit_list(const UnitRow (&rows)[N]) {
  std::string s;
  for (const UnitRow& r : rows) {
    if (!s.empty()) s += ", ";
    s += r.unit[0] ? std::string("'") + r.unit + "'" : std::string("'' (fraction)");
  }
  return s;
}

template <std::size_t N>
RoleBinding bind(const PlantConfig& plant, const DbcDatabase& dbc, const SignalRef& ref,
                 const char* key, const UnitRow (&units)[N]) {
  RoleBinding b;
  if (ref.empty()) return b;
  const std::string where = plant.path + ":" + std::to_string(ref.line) + ": " + key + ": ";
  const DbcMessage* m = dbc.find(ref.message);
  if (m == nullptr) throw PlantError(where + "message '" + ref.message + "' is not in " + dbc.source);
  const int i = m->find_signal(ref.signal);
  if (i < 0) {
    throw PlantError(where + "message " + ref.message + " of " + dbc.source + " has no signal '" +
                     ref.signal + "'");
  }
  const DbcSignal& s = m->signals[static_cast<std::size_t>(i)];
  if (!unit_factor(units, s.unit, &b.to_internal)) {
    throw PlantError(where + "DBC signal " + ref.text() + " has unit '" + s.unit + "', expected " +
                     unit_list(units));
  }
  b.message = m;
  b.signal = i;
  return b;
}

}  // namespace

SignalRoles resolve_roles(const PlantConfig& plant, const DbcDatabase& dbc) {
  SignalRoles r;
  auto at = [&r](Role role) -> RoleBinding& { return r.role[static_cast<std::size_t>(role)]; };
  at(Role::kSpeed) = bind(plant, dbc, plant.speed, "signals.speed", kSpeedUnits);
  at(Role::kPower) = bind(plant, dbc, plant.power, "signals.power", kPowerUnits);
  at(Role::kTorque) = bind(plant, dbc, plant.torque, "signals.torque", kTorqueUnits);
  at(Role::kFlow) = bind(plant, dbc, plant.flow, "signals.flow", kFlowUnits);
  at(Role::kHopperLevel) = bind(plant, dbc, plant.hopper_level, "signals.hopper_level", kLevelUnits);
  at(Role::kHours) = bind(plant, dbc, plant.hours, "signals.hours", kHoursUnits);
  if (!plant.suggestion_signal.empty()) {
    r.suggestion = bind(plant, dbc, plant.suggestion_signal, "suggestion.signal", kSpeedUnits);
  }
  return r;
}

bool BusWatcher::on_frame(const CanFrame& frame, Event* event) {
  if (!frame.error()) return false;
  ++error_frames_;
  const ErrorFrameInfo info = decode_error_frame(frame);
  event->t_s = frame.ts_s;
  event->detail = info.text;
  if (info.bus_off) {
    event->kind = "bus_off";
    bus_off_ = true;
  } else if (info.restarted) {
    event->kind = "restart";
    bus_off_ = false;
  } else if (info.error_passive) {
    event->kind = "error_passive";
  } else if (info.error_warning) {
    event->kind = "error_warning";
  } else if (info.back_to_active) {
    event->kind = "error_active";
  } else {
    event->kind = "bus_error";
  }
  return true;
}

Monitor::Monitor(const PlantConfig& plant, const DbcDatabase& dbc, const Estimator& estimator)
    : plant_(plant), dbc_(dbc), estimator_(estimator), roles_(resolve_roles(plant, dbc)) {
  double table_length = 0.0;
  if (plant_.length_m > 0.0 && table_length_m(estimator_.table(), &table_length)) {
    // Drive power of a screw conveyor grows in proportion to its length (the material's
    // progress resistance, CEMA 350 / DIN 15262 form P = Q L g lambda); the table holds one length.
    length_factor_ = plant_.length_m / table_length;
  }
  lag_effect_ = estimator_.effects().find(EffectKind::kScaleLag);
  update_suggestion(0.0, 0.0, 0.0);
}

bool Monitor::predict(double speed_rad_s, double hopper_level, double hours, double t_s,
                      double* flow_kg_s, double* power_W) const {
  Query q;
  q.outer_diameter_m = plant_.outer_diameter_m;
  q.shaft_diameter_m = plant_.shaft_diameter_m;
  q.pitch_m = plant_.pitch_m;
  q.speed_rad_s = speed_rad_s;
  set_hopper_level(q, hopper_level);
  q.hours = std::isfinite(hours) ? hours : 0.0;
  q.time_s = t_s;
  Prediction p;
  if (estimator_.predict(q, OutOfRange::kClamp, &p) != Status::kOk) return false;
  *flow_kg_s = p.flow_kg_s;
  *power_W = p.power_W * length_factor_;
  return true;
}

bool Monitor::update_suggestion(double hopper_level, double hours, double t_s) {
  Query g;
  g.outer_diameter_m = plant_.outer_diameter_m;
  g.shaft_diameter_m = plant_.shaft_diameter_m;
  g.pitch_m = plant_.pitch_m;
  set_hopper_level(g, hopper_level);
  g.hours = std::isfinite(hours) ? hours : 0.0;
  g.time_s = t_s;
  const double before = suggestion_.speed_rad_s;
  SpeedSuggestion s;
  suggestion_status_ = suggest_speed(estimator_, g, plant_.required_flow_kg_s, plant_.min_speed_rad_s,
                                     plant_.max_speed_rad_s, &s);
  s.power_W *= length_factor_;
  s.specific_energy_J_per_kg *= length_factor_;
  suggestion_ = s;
  return std::fabs(rad_s_to_rpm(s.speed_rad_s - before)) > 0.1;
}

bool Monitor::suggestion_frame(double t_s, CanFrame* out) const {
  if (!roles_.suggestion.bound()) return false;
  const DbcMessage& m = *roles_.suggestion.message;
  const DbcSignal& s = m.signals[static_cast<std::size_t>(roles_.suggestion.signal)];
  CanFrame f;
  f.ts_s = t_s;
  f.id = m.id;
  f.flags = m.extended ? kFrameExtended : 0;
  if (m.size > 8) f.flags |= kFrameFd;
  f.len = static_cast<std::uint8_t>(m.size);
  const double phys = suggestion_.speed_rad_s / roles_.suggestion.to_internal;
  if (!insert_raw(s, physical_to_raw(s, phys), f.data, f.len)) return false;
  *out = f;
  return true;
}

double Monitor::fresh(const Latest& v, double t_s) const {
  return (t_s - v.t_s) <= plant_.stale_s ? v.value : kNaN;
}

// One step of a residual's band timer (residual_monitor.hpp): an event when it reaches the
// alarm, another when it comes back in band after one.
void Monitor::watch_band(BandTimer* band, double t_s, double dt_s, double smoothed, double limit,
                         const char* what, const char* unit, double to_unit, std::vector<Event>* events) {
  const BandState before = band->state(plant_.band_hold_s);
  const BandState now = band->step(outside_band(smoothed, limit), dt_s, plant_.band_hold_s);
  char buf[256];
  if (now == BandState::kAlarm && before != BandState::kAlarm) {
    std::snprintf(buf, sizeof buf, "smoothed %s residual %+.3f %s outside +/-%.3f %s for %.1f s",
                  what, smoothed * to_unit, unit, limit * to_unit, unit, band->out_s());
    events->push_back(Event{t_s, std::string(what) + "_out_of_band", buf});
    ++counters_.events;
  } else if (now == BandState::kInBand && before == BandState::kAlarm) {
    std::snprintf(buf, sizeof buf, "smoothed %s residual %+.3f %s back within +/-%.3f %s", what,
                  smoothed * to_unit, unit, limit * to_unit, unit);
    events->push_back(Event{t_s, std::string(what) + "_back_in_band", buf});
    ++counters_.events;
  }
}

void Monitor::emit_sample(double t_s, std::vector<Sample>* samples, std::vector<Event>* events) {
  auto value = [this, t_s](Role r) { return fresh(latest_[static_cast<std::size_t>(r)], t_s); };
  const double n = value(Role::kSpeed);
  double power = kNaN;
  if (roles_.role[static_cast<std::size_t>(Role::kPower)].bound()) {
    power = value(Role::kPower);
  } else {
    power = value(Role::kTorque) * n;  // P = M omega
  }
  const double flow = value(Role::kFlow);
  const double level = value(Role::kHopperLevel);
  const double hours = value(Role::kHours);

  speed_history_.emplace_back(t_s, n);
  const double delayed_t = t_s - plant_.flow_delay_s;
  while (speed_history_.size() > 1 && speed_history_[1].first <= delayed_t + 1e-9) speed_history_.pop_front();
  const double n_delayed =
      speed_history_.front().first <= delayed_t + 1e-9 ? speed_history_.front().second : kNaN;

  if (t_s - last_suggest_s_ >= plant_.suggestion_period_s) {
    last_suggest_s_ = t_s;
    update_suggestion(level, hours, t_s);
  }

  Sample s;
  s.t_s = t_s;
  s.n_rpm = rad_s_to_rpm(n);
  s.P_kW = W_to_kW(power);
  s.Q_tph = kg_s_to_tph(flow);
  s.hopper_level = level;
  s.hours = hours;
  // One query at the present speed gives the power, and the flow that a scale_lag delays.
  double q_now = kNaN, q_pred = kNaN, p_pred = kNaN, unused = 0.0;
  const bool now = std::isfinite(n) && predict(n, level, hours, t_s, &q_now, &p_pred);
  if (lag_effect_ != nullptr) {
    // The flow at the present speed, delayed by tau_s and smoothed over T_s (scale_lag).
    if (now) {
      const double tau = lag_effect_->params[0];
      if (!lag_started_) {
        lag_.reset(tau, lag_effect_->params[1], kg_s_to_tph(q_now));
        lag_started_ = true;
        lag_fed_s_ = -1e300;
      }
      if (t_s - lag_fed_s_ >= LagFilter::feed_period_s(tau)) {
        lag_out_tph_ = lag_.step(t_s, kg_s_to_tph(q_now));
        lag_fed_s_ = t_s;
      }
    }
    q_pred = tph_to_kg_s(lag_out_tph_);
  } else if (std::isfinite(n_delayed)) {
    predict(n_delayed, level, hours, t_s, &q_pred, &unused);
  }
  s.Q_pred_tph = kg_s_to_tph(q_pred);
  s.P_pred_kW = W_to_kW(p_pred);
  s.Q_resid_tph = s.Q_tph - s.Q_pred_tph;
  s.P_resid_kW = s.P_kW - s.P_pred_kW;
  s.n_suggested_rpm = suggestion_status_ == Status::kOk ? rad_s_to_rpm(suggestion_.speed_rad_s) : kNaN;

  // One step of the residual monitor per sample, dt the time since the previous sample (0 at the
  // first; a gap in the record counts its length, as the grid restarts after it).
  const double dt_s = std::isfinite(last_sample_s_) ? t_s - last_sample_s_ : 0.0;
  last_sample_s_ = t_s;
  const double weight = smoothing_weight(dt_s, plant_.smoothing_s);
  q_filter_.step(flow - q_pred, weight);
  p_filter_.step(power - p_pred, weight);
  watch_band(&q_band_, t_s, dt_s, q_filter_.value, plant_.flow_band_kg_s, "Q", "t/h", 3.6, events);
  watch_band(&p_band_, t_s, dt_s, p_filter_.value, plant_.power_band_W, "P", "kW", 1e-3, events);
  samples->push_back(s);
  ++counters_.samples;
}

void Monitor::on_frame(const CanFrame& frame, std::vector<Sample>* samples, std::vector<Event>* events) {
  const double t = frame.ts_s;
  if (have_held_) {
    have_held_ = false;
    if (std::isfinite(t) && t < held_.ts_s - plant_.stale_s) {
      ++counters_.frames;
      ++counters_.time_outliers;
      char buf[200];
      std::snprintf(buf, sizeof buf, "frame id 0x%X stamped %.6f s, %.3f s ahead of the record, left out",
                    static_cast<unsigned>(held_.id), held_.ts_s, held_.ts_s - last_frame_s_);
      events->push_back(Event{last_frame_s_, "time_outlier", buf});
      ++counters_.events;
    } else {
      process(held_, samples, events);
    }
  }
  if (clock_started_ && std::isfinite(t) && t - last_frame_s_ > plant_.stale_s) {
    held_ = frame;
    have_held_ = true;
    return;
  }
  process(frame, samples, events);
}

void Monitor::process(const CanFrame& frame, std::vector<Sample>* samples, std::vector<Event>* events) {
  ++counters_.frames;
  const double t = frame.ts_s;
  if (!std::isfinite(t)) return;
  // Finish the samples whose time has come, with the values from before this frame.
  // The sample grid is k * sample_period_s with an integer k, so that it does not drift.
  const double period = plant_.sample_period_s;
  if (!clock_started_) {
    clock_started_ = true;
    next_sample_index_ = static_cast<long long>(std::ceil(t / period - 1e-9));
  } else if (t > last_frame_s_) {
    if (t - static_cast<double>(next_sample_index_) * period > plant_.stale_s) {
      // A gap in the record: no samples of made-up values across it.
      next_sample_index_ = static_cast<long long>(std::ceil(t / period - 1e-9));
      speed_history_.clear();
      lag_started_ = false;  // a new run: the lag starts from its flow, as the diagnosis resets it
      lag_out_tph_ = kNaN;
    }
    while (static_cast<double>(next_sample_index_) * period <= t) {
      emit_sample(static_cast<double>(next_sample_index_) * period, samples, events);
      ++next_sample_index_;
    }
  }
  if (t > last_frame_s_) last_frame_s_ = t;

  if (frame.error() || frame.remote()) return;
  const DbcMessage* m = dbc_.find(frame.id, frame.extended());
  if (m == nullptr) {
    ++counters_.unknown_ids;
    return;
  }
  ++counters_.decoded_frames;
  if (frame.len != m->size) ++counters_.wrong_length;
  bool wanted = false;
  for (const RoleBinding& b : roles_.role) wanted = wanted || b.message == m;
  if (!wanted) return;
  decode_frame(*m, frame, &decoded_);
  for (std::size_t r = 0; r < static_cast<std::size_t>(Role::kCount); ++r) {
    const RoleBinding& b = roles_.role[r];
    if (b.message != m) continue;
    const DbcSignal* sig = &m->signals[static_cast<std::size_t>(b.signal)];
    const DecodedSignal* d = nullptr;
    for (const DecodedSignal& x : decoded_) {
      if (x.signal == sig) d = &x;
    }
    if (d == nullptr) {
      // Either another multiplexer page or a frame too short for the signal.
      std::uint64_t raw = 0;
      if (!extract_raw(*sig, frame.data, frame.len, &raw)) ++counters_.cut_off_signals;
      continue;
    }
    const double v = d->physical;
    const bool has_range = sig->maximum > sig->minimum;
    if (!std::isfinite(v) || (has_range && (v < sig->minimum - 1e-9 * std::fabs(sig->minimum) - 1e-12 ||
                                            v > sig->maximum + 1e-9 * std::fabs(sig->maximum) + 1e-12))) {
      ++counters_.bad_values;
      continue;
    }
    latest_[r].value = v * b.to_internal;
    latest_[r].t_s = t;
  }
}

}  // namespace auger::logger
