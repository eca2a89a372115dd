// Hidden-effect records (generator.hpp): the shaped effects' parser, and the generator of
// sessions, speed steps, level, drift, noise, spikes and dropouts (a seed gives one record).
#include "auger/diagnosis/generator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace auger::diagnosis {
namespace {

struct ShapeSpec {
  const char* name;
  const char* params[3];
};
constexpr int kShapeCount = 5;
const ShapeSpec kShapes[kShapeCount] = {
    {"smooth_knee", {"n_c_rpm", "beta", "width_rpm"}},
    {"curved_wear", {"w_per_kh", "exponent", "h0"}},
    {"ramp_change", {"t0_s", "m", "ramp_s"}},
    {"curved_shear", {"c_kW", "exponent", nullptr}},
    {"curved_head", {"h_q", "h_p", "exponent"}},
};

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return (static_cast<double>(gen_() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal() {  // Box-Muller, one of the pair
    const double u1 = uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::mt19937_64 gen_;
};

double softplus(double x) { return x > 30.0 ? x : std::log1p(std::exp(x)); }

}  // namespace

const char* shape_catalogue_name(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kSmoothKnee: return "inlet_limit";
    case ShapeKind::kCurvedWear: return "flight_wear";
    case ShapeKind::kRampChange: return "material_change";
    case ShapeKind::kCurvedShear: return "hopper_shear";
    case ShapeKind::kCurvedHead: return "feed_head";
  }
  return "none";
}

ShapedEffect parse_shape(const std::string& text) {
  std::istringstream in(text);
  std::string name;
  in >> name;
  int k = 0;
  while (k < kShapeCount && name != kShapes[k].name) ++k;
  if (k == kShapeCount)
    throw std::invalid_argument("shape '" + name +
                                "': unknown (smooth_knee, curved_wear, ramp_change, curved_shear, curved_head)");
  ShapedEffect s;
  s.kind = static_cast<ShapeKind>(k);
  bool seen[3] = {false, false, false};
  std::string item;
  while (in >> item) {
    const std::size_t eq = item.find('=');
    int p = 0;
    while (p < 3 && (kShapes[k].params[p] == nullptr || item.substr(0, eq) != kShapes[k].params[p])) ++p;
    if (eq == std::string::npos || p == 3)
      throw std::invalid_argument("shape '" + name + "': unknown field '" + item.substr(0, eq) + "'");
    try {
      std::size_t used = 0;
      s.p[p] = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("shape '" + name + "': field '" + item.substr(0, eq) +
                                  "' is not a number");
    }
    seen[p] = true;
  }
  for (int p = 0; p < 3; ++p)
    if (kShapes[k].params[p] != nullptr && !seen[p] && !(s.kind == ShapeKind::kCurvedWear && p == 2))
      throw std::invalid_argument("shape '" + name + "': missing field '" + kShapes[k].params[p] + "'");
  return s;
}

MeasuredRecord generate_measured(const SpeedCurve& model, const GeneratorConfig& c) {
  if (c.sessions == 0 || c.session_s <= 0.0 || c.rate_hz <= 0.0)
    throw std::invalid_argument("generator: sessions, session_s and rate_hz must be positive");
  Rng rng(c.seed);
  MeasuredRecord r;
  r.source = "generator seed " + std::to_string(c.seed);
  r.has_hopper_level = c.write_level;
  r.has_hours = c.write_hours;
  r.has_geometry = true;
  r.D_mm = c.D_mm;
  r.d_mm = c.d_mm;
  r.s_mm = c.s_mm;
  const double n_hi = c.n_max_rpm > 0.0 ? c.n_max_rpm : model.max_rpm();
  const double n_lo = c.n_min_rpm > 0.0 ? c.n_min_rpm : std::max(model.min_rpm(), 0.25 * n_hi);
  const double dt = 1.0 / c.rate_hz;
  const auto per_session = static_cast<std::size_t>(std::floor(c.session_s * c.rate_hz));
  const BaseModel base = model.base_model();
  const Effect* lag_effect = c.effects.find(EffectKind::kScaleLag);
  LagFilter lag;
  r.t_s.reserve(c.sessions * per_session);
  double drift = c.drift * rng.normal();
  for (std::size_t k = 0; k < c.sessions; ++k) {
    const double t_start = static_cast<double>(k) * (c.session_s + c.gap_s);
    const double h_start = c.hours_start + (c.sessions > 1 ? c.hours_span * static_cast<double>(k) /
                                                                 static_cast<double>(c.sessions - 1)
                                                           : 0.0);
    // Between runs the density has had time to wander: a fresh draw after a long gap.
    const double gap_decay = std::exp(-c.gap_s / c.drift_time_s);
    drift = drift * gap_decay + c.drift * std::sqrt(1.0 - gap_decay * gap_decay) * rng.normal();
    double n = rng.uniform(n_lo, n_hi), n_target = n;
    double hold_until = rng.uniform(c.step_min_s, c.step_max_s);
    double level = rng.uniform(0.3, 0.9);
    bool lag_started = false;
    // Logging dropouts of this run (the plant ran on; nothing was stored).
    std::vector<std::pair<double, double>> dropout_windows;
    for (std::size_t g = 0; g < c.dropouts; ++g) {
      if (rng.uniform() > 1.0 / static_cast<double>(c.sessions) * 2.0) continue;
      const double at = rng.uniform(0.1, 0.8) * c.session_s;
      dropout_windows.emplace_back(at, at + rng.uniform(10.0, 60.0));
    }
    for (std::size_t i = 0; i < per_session; ++i) {
      const double tau = static_cast<double>(i) * dt;
      if (tau >= hold_until) {
        n_target = rng.uniform(n_lo, n_hi);
        hold_until = tau + rng.uniform(c.step_min_s, c.step_max_s);
      }
      const double step = c.ramp_rpm_per_s * dt;
      n = n_target > n ? std::min(n_target, n + step) : std::max(n_target, n - step);
      const double a = std::exp(-dt / c.drift_time_s);
      drift = drift * a + c.drift * std::sqrt(1.0 - a * a) * rng.normal();
      const double la = std::exp(-dt / 300.0);
      level = 0.6 + (level - 0.6) * la + 0.15 * std::sqrt(1.0 - la * la) * rng.normal();
      level = std::clamp(level, 0.05, 1.0);
      const double t = t_start + tau;
      const double h = h_start + tau / 3600.0;

      double Qm = 0.0, Pm = 0.0;
      model.predict(n, &Qm, &Pm);
      EffectInputs in;
      in.n_rpm = n;
      in.hopper_level = level;
      in.hours = h;
      in.t_s = t;
      double Q = Qm, P = Pm;
      apply_effects(c.effects, base, in, Qm, Pm, &Q, &P);
      for (const ShapedEffect& s : c.shapes) {
        switch (s.kind) {
          case ShapeKind::kSmoothKnee: {
            // Q_m(n_c) + beta (Q_m(n) - Q_m(n_c)) above the knee, blended by a softplus of width w.
            double Qc = 0.0, Pc = 0.0;
            const double w = std::max(s.p[2], 1e-6);
            const double n_eff = n - (1.0 - s.p[1]) * w * softplus((n - s.p[0]) / w);
            model.predict(std::max(n_eff, 0.0), &Qc, &Pc);
            const double ratio = Qm > 0.0 ? Qc / Qm : 1.0;
            Q *= ratio;
            P *= ratio;
            break;
          }
          case ShapeKind::kCurvedWear:
            Q *= 1.0 - s.p[0] * std::pow(std::max(h - s.p[2], 0.0) / 1000.0, s.p[1]);
            break;
          case ShapeKind::kCurvedShear:
            P += s.p[0] * std::pow(level, s.p[1]);
            break;
          case ShapeKind::kCurvedHead: {
            const double L = c.write_level ? std::pow(level, s.p[2]) : 1.0;
            Q *= 1.0 + s.p[0] * L;
            P *= 1.0 + s.p[1] * L;
            break;
          }
          case ShapeKind::kRampChange: {
            const double u = s.p[2] > 0.0 ? std::clamp((t - s.p[0]) / s.p[2], 0.0, 1.0) : (t >= s.p[0] ? 1.0 : 0.0);
            P *= 1.0 + (s.p[1] - 1.0) * u;
            break;
          }
        }
      }
      Q *= 1.0 + drift;
      P *= 1.0 + drift;
      if (lag_effect != nullptr) {
        if (!lag_started) {
          lag.reset(lag_effect->params[0], lag_effect->params[1], Q);
          lag_started = true;
        }
        Q = lag.step(t, Q);
      }
      double Q_meas = Q * (1.0 + c.noise_Q * rng.normal());
      double P_meas = P * (1.0 + c.noise_P * rng.normal());
      if (c.outlier_fraction > 0.0 && rng.uniform() < c.outlier_fraction) {
        // A spike on one channel: a knock on the weigher, a glitch of the power meter.
        const double factor = rng.uniform() < 0.5 ? rng.uniform(1.3, 3.0) : rng.uniform(0.0, 0.5);
        if (rng.uniform() < 0.5) Q_meas *= factor;
        else P_meas *= factor;
      }
      bool dropped = false;
      for (const auto& gap : dropout_windows)
        dropped = dropped || (tau >= gap.first && tau < gap.second);
      if (!dropped) r.push(t, n, P_meas, Q_meas, c.write_level ? level : 0.0, c.write_hours ? h : 0.0);
    }
  }
  return r;
}

}  // namespace auger::diagnosis
