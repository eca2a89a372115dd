// The effect forms of the extended model, written once because the controller applies them
// (effects.hpp): the catalogue, applying an effect set in order, the scale-lag filter, and the
// text form of an effect parsed and checked. No heap, no exceptions.
#include "auger/estimator/effects.hpp"

#include <cmath>
#include <cstring>

#include "auger/estimator/efficiency.hpp"

namespace auger {
namespace {

// One row per catalogue entry (DESIGN.md), in EffectKind order.
const EffectSpec kSpecs[] = {
    {"fill_level", 1, {"f"}, {1.0}, 1},
    {"inlet_limit", 2, {"n_c_rpm", "beta"}, {1e9, 1.0}, 2},
    // h0: the operating hours at which the model was right (the first of the fitted record);
    // files older than it carry only w_per_kh, i.e. wear since hour zero.
    // bend: the wear curve's exponent less 1 (0: the catalogue's straight line).
    {"flight_wear", 3, {"w_per_kh", "h0", "bend"}, {0.0, 0.0, 0.0}, 1},
    {"aeration", 1, {"a_per_rpm"}, {0.0}, 1},
    // bend: the level's exponent less 1 (0: the catalogue's straight line in the level).
    {"feed_head", 3, {"h_q", "h_p", "bend"}, {0.0, 0.0, 0.0}, 2},
    // bend: the level's exponent less 1 (0: the catalogue's straight line in the level).
    {"hopper_shear", 2, {"c_kW", "bend"}, {0.0, 0.0}, 1},
    {"material_change", 2, {"t0_s", "m"}, {0.0, 1.0}, 2},
    {"drive_losses", 3, {"eta", "P0_kW", "k_kW_per_rpm"}, {1.0, 0.0, 0.0}, 3},
    {"scale_gain", 2, {"g", "b_tph"}, {1.0, 0.0}, 2},
    {"scale_lag", 2, {"tau_s", "T_s"}, {0.0, 0.0}, 2},
};
static_assert(sizeof kSpecs / sizeof kSpecs[0] == static_cast<std::size_t>(EffectKind::kCount),
              "one catalogue row per effect kind");

double param(const Effect& e, std::size_t i) { return e.params[i]; }

}  // namespace

const EffectSpec& effect_spec(EffectKind kind) { return kSpecs[static_cast<std::size_t>(kind)]; }

bool effect_kind_from_name(const char* name, std::size_t length, EffectKind* kind) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(EffectKind::kCount); ++k) {
    if (std::strlen(kSpecs[k].name) == length && std::memcmp(kSpecs[k].name, name, length) == 0) {
      *kind = static_cast<EffectKind>(k);
      return true;
    }
  }
  return false;
}

Status EffectSet::add(const Effect& effect) {
  if (effect.kind >= EffectKind::kCount) return Status::kBadArgument;
  for (std::size_t i = 0; i < count; ++i) {
    if (items[i].kind == effect.kind) {
      items[i] = effect;
      return Status::kOk;
    }
  }
  if (count == kMaxEffects) return Status::kBadArgument;
  std::size_t pos = count;  // keep application order: insertion into a sorted array
  while (pos > 0 && items[pos - 1].kind > effect.kind) {
    items[pos] = items[pos - 1];
    --pos;
  }
  items[pos] = effect;
  ++count;
  return Status::kOk;
}

const Effect* EffectSet::find(EffectKind kind) const {
  for (std::size_t i = 0; i < count; ++i)
    if (items[i].kind == kind) return &items[i];
  return nullptr;
}

bool apply_effects(const EffectSet& effects, const BaseModel& base, const EffectInputs& in,
                   double Q_m_tph, double P_m_kW, double* Q_tph, double* P_kW) {
  double Q = Q_m_tph, P = P_m_kW;
  for (std::size_t i = 0; i < effects.count; ++i) {
    const Effect& e = effects.items[i];
    switch (e.kind) {
      case EffectKind::kFillLevel:
        Q *= param(e, 0);
        P *= param(e, 0);
        break;
      case EffectKind::kInletLimit: {
        const double n_c = param(e, 0), beta = param(e, 1);
        if (in.n_rpm > n_c) {
          double Q_c = 0.0, P_c = 0.0;
          if (base.predict == nullptr || !base.predict(base.context, n_c, &Q_c, &P_c)) return false;
          // The form acts on the base model; the earlier effects scale it by Q/Q_m.
          const double scale = Q_m_tph != 0.0 ? Q / Q_m_tph : 1.0;
          const double Q_new = scale * (Q_c + beta * (Q_m_tph - Q_c));
          P = Q != 0.0 ? P * Q_new / Q : P;
          Q = Q_new;
        }
        break;
      }
      case EffectKind::kFlightWear: {
        const double x = (in.hours - param(e, 1)) / 1000.0;
        // A wear curve that is not a line (bend != 0) grows from h0 on; before h0 it is nil.
        Q *= 1.0 - param(e, 0) * (param(e, 2) == 0.0 ? x : (x > 0.0 ? std::pow(x, 1.0 + param(e, 2)) : 0.0));
        break;
      }
      case EffectKind::kFeedHead: {
        // The head of material over the inlet: flow and power rise with the hopper level, the
        // power by more (DESIGN.md, feed_head). Without a level sensor the head is a constant.
        // A head that is not a line in the level (bend != 0): the level to the power 1 + bend.
        const double level = in.has_hopper_level ? in.hopper_level : 1.0;
        const double L = param(e, 2) == 0.0 ? level : (level > 0.0 ? std::pow(level, 1.0 + param(e, 2)) : 0.0);
        Q *= 1.0 + param(e, 0) * L;
        P *= 1.0 + param(e, 1) * L;
        break;
      }
      case EffectKind::kAeration: {
        const double k = 1.0 - param(e, 0) * in.n_rpm;
        Q *= k;
        P *= k;
        break;
      }
      case EffectKind::kHopperShear:
        if (in.has_hopper_level) {
          const double level = in.hopper_level;
          P += param(e, 0) * (param(e, 1) == 0.0 ? level : (level > 0.0 ? std::pow(level, 1.0 + param(e, 1)) : 0.0));
        }
        break;
      case EffectKind::kMaterialChange:
        if (in.t_s >= param(e, 0)) P *= param(e, 1);
        break;
      case EffectKind::kDriveLosses:
        P = P / param(e, 0) + param(e, 1) + param(e, 2) * in.n_rpm;
        break;
      case EffectKind::kScaleGain:
        Q = param(e, 0) * Q + param(e, 1);
        break;
      case EffectKind::kScaleLag:  // dynamic: LagFilter
      case EffectKind::kCount:
        break;
    }
  }
  *Q_tph = Q;
  *P_kW = P;
  return true;
}

void LagFilter::reset(double tau_s, double T_s, double initial_tph) {
  *this = LagFilter();
  tau_s_ = tau_s > 0.0 ? tau_s : 0.0;
  T_s_ = T_s > 0.0 ? T_s : 0.0;
  initial_ = initial_tph;
  state_ = initial_tph;
}

double LagFilter::step(double t_s, double Q_tph) {
  if (size_ == kCapacity) {  // delay line full: drop the oldest sample
    head_ = (head_ + 1) % kCapacity;
    --size_;
  }
  times_[(head_ + size_) % kCapacity] = t_s;
  flows_[(head_ + size_) % kCapacity] = Q_tph;
  ++size_;
  // The delayed input is the latest sample at least tau old; before there is one, the start.
  const double due = t_s - tau_s_ + 1e-9;
  double input = initial_;
  if (times_[head_] <= due) {
    while (size_ > 1 && times_[(head_ + 1) % kCapacity] <= due) {
      head_ = (head_ + 1) % kCapacity;
      --size_;
    }
    input = flows_[head_];
  }
  const double dt = started_ ? t_s - last_t_ : 0.0;
  started_ = true;
  last_t_ = t_s;
  // Exact discretisation of dQ/dt = (u - Q)/T for an input held over the step.
  const double alpha = T_s_ > 0.0 ? 1.0 - std::exp(-dt / T_s_) : 1.0;
  state_ += alpha * (input - state_);
  return state_;
}

Status parse_effect(const char* text, std::size_t length, Effect* effect) {
  std::size_t pos = 0;
  while (pos < length && text[pos] == ' ') ++pos;
  std::size_t end = pos;
  while (end < length && text[end] != ' ') ++end;
  EffectKind kind;
  if (!effect_kind_from_name(text + pos, end - pos, &kind)) return Status::kBadEffect;
  const EffectSpec& spec = effect_spec(kind);
  Effect e;
  e.kind = kind;
  for (std::size_t i = 0; i < spec.param_count; ++i) e.params[i] = spec.neutral[i];
  bool seen[kMaxEffectParams] = {};
  pos = end;
  while (pos < length) {
    while (pos < length && text[pos] == ' ') ++pos;
    if (pos >= length) break;
    std::size_t eq = pos;
    while (eq < length && text[eq] != '=' && text[eq] != ' ') ++eq;
    if (eq >= length || text[eq] != '=') return Status::kBadEffect;
    std::size_t p = 0;
    while (p < spec.param_count &&
           !(std::strlen(spec.params[p]) == eq - pos &&
             std::memcmp(spec.params[p], text + pos, eq - pos) == 0))
      ++p;
    if (p == spec.param_count) return Status::kBadEffect;
    std::size_t vend = eq + 1;
    while (vend < length && text[vend] != ' ') ++vend;
    double v = 0.0;
    if (!read_decimal(text + eq + 1, vend - eq - 1, &v)) return Status::kBadEffect;
    e.params[p] = v;
    seen[p] = true;
    pos = vend;
  }
  for (std::size_t i = 0; i < spec.required_count; ++i)
    if (!seen[i]) return Status::kBadEffect;
  if (effect_problem(e) != nullptr) return Status::kBadEffect;
  *effect = e;
  return Status::kOk;
}

const char* effect_problem(const Effect& e) {
  if (e.kind >= EffectKind::kCount) return "not a catalogue effect";
  const EffectSpec& spec = effect_spec(e.kind);
  for (std::size_t i = 0; i < spec.param_count; ++i)
    if (!(e.params[i] - e.params[i] == 0.0)) return "a parameter is not finite";
  const double* p = e.params;
  switch (e.kind) {
    case EffectKind::kFillLevel: return p[0] > 0.0 ? nullptr : "f must be > 0 (a trough cannot hold less than nothing)";
    case EffectKind::kInletLimit:
      if (!(p[0] >= 0.0)) return "n_c_rpm must be >= 0";
      return p[1] >= 0.0 ? nullptr : "beta must be >= 0";
    case EffectKind::kMaterialChange: return p[1] > 0.0 ? nullptr : "m must be > 0";
    case EffectKind::kFlightWear: return p[2] > -1.0 ? nullptr : "bend must be > -1 (the exponent 1 + bend > 0)";
    case EffectKind::kFeedHead:
      if (!(p[0] > -1.0)) return "h_q must be > -1 (a full hopper cannot stop the flow)";
      if (!(p[1] > -1.0)) return "h_p must be > -1";
      return p[2] > -1.0 ? nullptr : "bend must be > -1 (the exponent 1 + bend > 0)";
    case EffectKind::kHopperShear: return p[1] > -1.0 ? nullptr : "bend must be > -1 (the exponent 1 + bend > 0)";
    case EffectKind::kDriveLosses: return p[0] > 0.0 ? nullptr : "eta must be > 0";
    case EffectKind::kScaleGain: return p[0] > 0.0 ? nullptr : "g must be > 0";
    case EffectKind::kScaleLag:
      if (!(p[0] >= 0.0)) return "tau_s must be >= 0";
      return p[1] >= 0.0 ? nullptr : "T_s must be >= 0";
    default: return nullptr;
  }
}

}  // namespace auger
