#pragma once
/// Hidden-effect records: what a plant would log if the model were wrong in a known way.
/// A model (a SpeedCurve) plus hidden effects, in the catalogue's forms (applied with the
/// estimator's own apply_effects and LagFilter) or in other shapes (a smooth knee, a wear curve
/// that is not a line, a ramp instead of a step), with realistic operation and noise:
/// sessions of operation spread over the conveyor's life (operating hours run), speed steps with
/// ramps, a wandering hopper level, a slow process drift of the bulk density (Q and P together),
/// and white noise of the weigher (relative) and of the power meter (relative).
#include <cstdint>
#include <string>
#include <vector>

#include "auger/diagnosis/measured.hpp"
#include "auger/diagnosis/speed_curve.hpp"
#include "auger/estimator/effects.hpp"

namespace auger::diagnosis {

/// Effects whose shape is not the catalogue's, each named after the catalogue entry that should
/// still be named for it.
enum class ShapeKind {
  kSmoothKnee,  ///< "smooth_knee n_c_rpm= beta= width_rpm=": inlet_limit with a softplus knee
  kCurvedWear,  ///< "curved_wear w_per_kh= exponent= [h0=]": Q = Q_m (1 - w ((h - h0)/1000)^exponent)
  kRampChange,  ///< "ramp_change t0_s= m= ramp_s=": material_change ramping over ramp_s
  kCurvedShear, ///< "curved_shear c_kW= exponent=": hopper_shear P = P_m + c level^exponent
  kCurvedHead,  ///< "curved_head h_q= h_p= exponent=": feed_head with the level to a power
};

struct ShapedEffect {
  ShapeKind kind = ShapeKind::kSmoothKnee;
  double p[3] = {0.0, 0.0, 0.0};
};

/// Parses "smooth_knee n_c_rpm=52 beta=0.3 width_rpm=8" and the like; throws
/// std::invalid_argument naming the field.
ShapedEffect parse_shape(const std::string& text);
/// The catalogue name the shape stands for ("inlet_limit", "flight_wear", "material_change",
/// "hopper_shear", "feed_head").
const char* shape_catalogue_name(ShapeKind kind);

struct GeneratorConfig {
  std::uint64_t seed = 1;
  double D_mm = 0.0, d_mm = 0.0, s_mm = 0.0;  ///< written as geometry columns
  std::size_t sessions = 8;      ///< separate runs over the conveyor's life
  double session_s = 600.0;      ///< length of one run
  double gap_s = 86400.0;        ///< time between runs (t_s keeps counting)
  double rate_hz = 1.0;          ///< sampling rate
  double hours_start = 500.0;    ///< operating hours at the first sample
  double hours_span = 3000.0;    ///< operating hours from the first run to the last
  double n_min_rpm = 0.0;        ///< speed range of the steps; 0: 25 % of the table's top speed
  double n_max_rpm = 0.0;        ///< 0: the table's top speed
  double step_min_s = 40.0, step_max_s = 120.0;  ///< hold time of one speed
  double ramp_rpm_per_s = 10.0;  ///< drive acceleration between speeds
  double noise_Q = 0.005;        ///< weigher, relative standard deviation
  double noise_P = 0.02;         ///< power meter, relative standard deviation
  double drift = 0.005;          ///< bulk-density drift, relative standard deviation
  double drift_time_s = 900.0;   ///< its correlation time
  double outlier_fraction = 0.0; ///< samples with a weigher or power-meter spike (x 1.3 .. 3)
  std::size_t dropouts = 0;      ///< logging dropouts: chunks of 10 .. 60 s missing within runs
  bool write_level = true;       ///< false: the record has no hopper_level column
  bool write_hours = true;       ///< false: the record has no hours column
  EffectSet effects;             ///< hidden effects in the catalogue's forms
  std::vector<ShapedEffect> shapes;  ///< hidden effects of other shapes
};

/// Makes the record. Deterministic for a seed (own normal deviates, std::mt19937_64).
MeasuredRecord generate_measured(const SpeedCurve& model, const GeneratorConfig& config);

}  // namespace auger::diagnosis
