#pragma once
/// The estimator: Q and P of a screw conveyor from a table (a DEM sweep, a theory, or an
/// extended model = a table plus fitted effects). SI in and out; no heap, no exceptions.
#include <cstdint>

#include "auger/estimator/effects.hpp"
#include "auger/estimator/interpolate.hpp"
#include "auger/estimator/table_view.hpp"

namespace auger {

struct Query {
  double outer_diameter_m = 0.0;
  double shaft_diameter_m = 0.0;
  double pitch_m = 0.0;
  double speed_rad_s = 0.0;
  /// Values of the axes beyond D, d, s, n, in the table's units, in the order of extra_axis().
  double extra[kMaxAxes] = {};
  double hopper_level = 0.0;  ///< for effects
  bool has_hopper_level = true;  ///< false: no level sensor (EffectInputs::has_hopper_level)
  double hours = 0.0;         ///< for effects
  double time_s = 0.0;        ///< for effects
};

/// The one rule for a hopper-level reading, for every caller that has one (the logger's monitor,
/// the firmware): a number is the level; a missing reading (NaN or infinite: no sensor, or none
/// fresh) is no level, and the effects take their form without a sensor (EffectInputs::
/// has_hopper_level: feed_head's level 1, no hopper_shear), as the diagnosis fits a record
/// without a level. Range checks are the caller's.
inline void set_hopper_level(Query& q, double level) {
  q.has_hopper_level = level - level == 0.0;  // finite (NaN - NaN and inf - inf are NaN)
  q.hopper_level = q.has_hopper_level ? level : 0.0;
}

struct Prediction {
  double flow_kg_s = 0.0;   ///< with the model's effects
  double power_W = 0.0;     ///< with the model's effects
  double base_flow_kg_s = 0.0;
  double base_power_W = 0.0;
  double channels[kMaxChannels] = {};  ///< every channel as interpolated, in the table's units
  std::uint32_t clamped_axes = 0;      ///< bit per table axis that was clamped
};

/// How well a prediction uses the screw's size and its power (Estimator::efficiency).
struct Efficiency {
  /// Volumetric efficiency of the predicted flow (efficiency.hpp, plug_flow_kg_s): NaN when
  /// the table names no bulk density (`bulk_density_kg_m3` metadata) or the speed is 0.
  double eta_v = 0.0;
  /// Specific energy power / flow, J/kg: NaN where the flow is not positive.
  double specific_energy_J_per_kg = 0.0;
  /// Standard errors of the two: the table's relative error at this point (its eta_v_std over
  /// eta_v, E_std_kWh_per_t over E_kWh_per_t, as interpolated) times the value; NaN when the
  /// table has no such channels (a theory table, a table made before them).
  double eta_v_std = 0.0;
  double specific_energy_std_J_per_kg = 0.0;
};

class Estimator {
 public:
  /// Resolves the axes (D, d, s, n by name prefix, any unit it knows) and the channels (Q, P),
  /// and reads the effects from the metadata ("effect: name p=v ..."). The view must outlive
  /// the estimator.
  Status open(const TableView* table);

  /// Predicts one operating point. kOutOfRange outside the grid unless mode is kClamp.
  Status predict(const Query& query, OutOfRange mode, Prediction* out) const;

  /// The table alone, without the effects (flow_kg_s == base_flow_kg_s).
  Status predict_base(const Query& query, OutOfRange mode, Prediction* out) const;

  const TableView& table() const { return *table_; }
  const EffectSet& effects() const { return effects_; }
  /// Disables or replaces the effects (the base table stays).
  void set_effects(const EffectSet& effects) { effects_ = effects; }

  std::size_t extra_axis_count() const { return extra_count_; }
  /// Table axis index of the i-th extra axis.
  std::size_t extra_axis(std::size_t i) const { return extra_axes_[i]; }
  int flow_channel() const { return flow_channel_; }
  int power_channel() const { return power_channel_; }
  /// The table's bulk density (`bulk_density_kg_m3` metadata, checked by open), kg/m3; 0 when
  /// it names none. Reads the metadata: O(its length).
  double bulk_density_kg_m3() const;
  /// The efficiency of a prediction `p` this estimator made at `query` (its flow and power,
  /// effects included). Looks up the table's channels and metadata each time (nothing is kept,
  /// so the state a controller holds does not grow): O(channels + metadata), no heap.
  Efficiency efficiency(const Query& query, const Prediction& p) const;

  /// Range of the speed axis in rad/s.
  double min_speed_rad_s() const;
  double max_speed_rad_s() const;

 private:
  const TableView* table_ = nullptr;
  int geometry_axis_[4] = {-1, -1, -1, -1};  // D, d, s, n
  double to_table_[kMaxAxes] = {};           // SI -> table unit factor per axis
  std::size_t extra_axes_[kMaxAxes] = {};
  std::size_t extra_count_ = 0;
  int flow_channel_ = -1, power_channel_ = -1;
  double flow_to_si_ = 1.0, power_to_si_ = 1.0;
  EffectSet effects_;
};

/// Factor from a unit to SI ("mm" -> 1e-3, "rpm" -> 2 pi / 60, "tph" -> 1/3.6, "kW" -> 1e3,
/// "" -> 1). False for a unit it does not know.
bool unit_to_si_factor(const char* unit, double* factor);

}  // namespace auger
