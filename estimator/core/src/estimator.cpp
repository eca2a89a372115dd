// The estimator core (estimator.hpp): a table's axes and Q, P channels resolved with their units,
// predictions from the table with the fitted effects on top, the efficiencies and speed limits.
#include "auger/estimator/estimator.hpp"

#include <cstring>
#include <limits>

#include "auger/estimator/efficiency.hpp"
#include "auger/units.hpp"

namespace auger {
namespace {

struct UnitFactor {
  const char* unit;
  double to_si;
};

constexpr UnitFactor kUnits[] = {
    {"", 1.0},          {"m", 1.0},          {"mm", 1e-3},    {"rad_s", 1.0},
    {"rpm", 2.0 * kPi / 60.0},               {"kg_s", 1.0},   {"tph", 1000.0 / 3600.0},
    {"W", 1.0},         {"kW", 1e3},         {"s", 1.0},      {"h", 3600.0},
};

// True when `name` is `prefix` followed by "_" and the unit of the column (or equals prefix
// for a dimensionless column).
bool is_column(const char* name, const char* unit, const char* prefix) {
  const std::size_t p = std::strlen(prefix);
  if (std::strncmp(name, prefix, p) != 0) return false;
  if (unit[0] == '\0') return name[p] == '\0';
  return name[p] == '_' && std::strcmp(name + p + 1, unit) == 0;
}

bool base_predict(const void* context, double n_rpm, double* Q_tph, double* P_kW);

// The `bulk_density_kg_m3` metadata: *rho 0 when absent; false when it is not a number in range.
bool read_bulk_density(const TableView& table, double* rho) {
  const char* value = nullptr;
  std::size_t length = 0;
  double v = 0.0;
  if (table.metadata_value("bulk_density_kg_m3", &value, &length) &&
      (!read_decimal(value, length, &v) || !(v >= kMinBulkDensity_kg_m3 && v <= kMaxBulkDensity_kg_m3)))
    return false;
  if (rho != nullptr) *rho = v;
  return true;
}

struct BaseContext {
  const Estimator* estimator;
  const Query* query;
};

}  // namespace

bool unit_to_si_factor(const char* unit, double* factor) {
  for (const UnitFactor& u : kUnits) {
    if (std::strcmp(u.unit, unit) == 0) {
      *factor = u.to_si;
      return true;
    }
  }
  return false;
}

Status Estimator::open(const TableView* table) {
  *this = Estimator();
  if (table == nullptr || !table->is_open()) return Status::kBadArgument;
  static const char* const kGeometry[4] = {"D", "d", "s", "n"};
  for (std::size_t a = 0; a < table->axis_count(); ++a) {
    const char* name = table->axis_name(a);
    const char* unit = table->axis_unit(a);
    double factor = 1.0;
    if (!unit_to_si_factor(unit, &factor)) return Status::kBadUnit;
    to_table_[a] = 1.0 / factor;
    bool geometry = false;
    for (int g = 0; g < 4 && !geometry; ++g) {
      if (is_column(name, unit, kGeometry[g]) && unit[0] != '\0') {
        if (geometry_axis_[g] >= 0) return Status::kBadArgument;
        geometry_axis_[g] = static_cast<int>(a);
        geometry = true;
      }
    }
    if (!geometry) extra_axes_[extra_count_++] = a;
  }
  for (int g = 0; g < 4; ++g)
    if (geometry_axis_[g] < 0) return Status::kMissingAxis;
  for (std::size_t c = 0; c < table->channel_count(); ++c) {
    const char* name = table->channel_name(c);
    const char* unit = table->channel_unit(c);
    double factor = 1.0;
    if (flow_channel_ < 0 && unit[0] != '\0' && is_column(name, unit, "Q") &&
        unit_to_si_factor(unit, &factor)) {
      flow_channel_ = static_cast<int>(c);
      flow_to_si_ = factor;
    } else if (power_channel_ < 0 && unit[0] != '\0' && is_column(name, unit, "P") &&
               unit_to_si_factor(unit, &factor)) {
      power_channel_ = static_cast<int>(c);
      power_to_si_ = factor;
    }
  }
  if (flow_channel_ < 0 || power_channel_ < 0) return Status::kMissingChannel;
  // The bulk density of eta_v: a number in range, or the table is refused.
  if (!read_bulk_density(*table, nullptr)) {
    *this = Estimator();
    return Status::kBadMetadata;
  }

  // Effects of an extended model: "effect: name p=v ..." lines of the metadata.
  const char* meta = table->metadata();
  const std::size_t size = table->metadata_size();
  static const char kKey[] = "effect:";
  for (std::size_t pos = 0; pos < size;) {
    std::size_t end = pos;
    while (end < size && meta[end] != '\n') ++end;
    if (end - pos > sizeof kKey - 1 && std::memcmp(meta + pos, kKey, sizeof kKey - 1) == 0) {
      Effect effect;
      std::size_t b = pos + sizeof kKey - 1, e = end;
      while (e > b && (meta[e - 1] == ' ' || meta[e - 1] == '\r')) --e;
      Status s = parse_effect(meta + b, e - b, &effect);
      if (s == Status::kOk) s = effects_.add(effect);
      if (s != Status::kOk) {
        *this = Estimator();
        return Status::kBadEffect;
      }
    }
    pos = end + 1;
  }
  table_ = table;
  return Status::kOk;
}

Status Estimator::predict_base(const Query& query, OutOfRange mode, Prediction* out) const {
  if (table_ == nullptr || out == nullptr) return Status::kBadArgument;
  double point[kMaxAxes];
  const double si[4] = {query.outer_diameter_m, query.shaft_diameter_m, query.pitch_m,
                        query.speed_rad_s};
  for (int g = 0; g < 4; ++g) {
    const auto a = static_cast<std::size_t>(geometry_axis_[g]);
    point[a] = si[g] * to_table_[a];
  }
  for (std::size_t i = 0; i < extra_count_; ++i) point[extra_axes_[i]] = query.extra[i];
  Prediction& p = *out;  // filled in place: no temporary to clear and copy
  const Status status = interpolate(*table_, point, mode, p.channels, &p.clamped_axes);
  if (status != Status::kOk) return status;
  p.base_flow_kg_s = p.channels[flow_channel_] * flow_to_si_;
  p.base_power_W = p.channels[power_channel_] * power_to_si_;
  p.flow_kg_s = p.base_flow_kg_s;
  p.power_W = p.base_power_W;
  return Status::kOk;
}

double Estimator::bulk_density_kg_m3() const {
  double rho = 0.0;
  return table_ != nullptr && read_bulk_density(*table_, &rho) ? rho : 0.0;
}

Efficiency Estimator::efficiency(const Query& query, const Prediction& p) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Efficiency e;
  const double rho = bulk_density_kg_m3();
  const double plug = plug_flow_kg_s(rho, query.outer_diameter_m, query.shaft_diameter_m, query.pitch_m,
                                     query.speed_rad_s / (2.0 * kPi));
  e.eta_v = rho > 0.0 && plug != 0.0 ? p.flow_kg_s / plug : kNaN;
  e.specific_energy_J_per_kg = p.flow_kg_s > 0.0 ? p.power_W / p.flow_kg_s : kNaN;
  // The table's relative error at this point, carried over to the value with the effects.
  auto relative = [&](const char* value_name, const char* error_name) {
    const int value = table_ != nullptr ? table_->find_channel(value_name) : -1;
    const int error = table_ != nullptr ? table_->find_channel(error_name) : -1;
    if (value < 0 || error < 0) return kNaN;
    const double v = p.channels[value], err = p.channels[error];
    return v != 0.0 ? err / (v < 0.0 ? -v : v) : kNaN;
  };
  const double eta = e.eta_v < 0.0 ? -e.eta_v : e.eta_v;
  const double energy = e.specific_energy_J_per_kg < 0.0 ? -e.specific_energy_J_per_kg : e.specific_energy_J_per_kg;
  e.eta_v_std = relative("eta_v", "eta_v_std") * eta;
  e.specific_energy_std_J_per_kg = relative("E_kWh_per_t", "E_std_kWh_per_t") * energy;
  return e;
}

Status Estimator::predict(const Query& query, OutOfRange mode, Prediction* out) const {
  const Status status = predict_base(query, mode, out);
  if (status != Status::kOk) return status;
  Prediction& p = *out;
  if (effects_.count > 0) {
    EffectInputs in;
    in.n_rpm = rad_s_to_rpm(query.speed_rad_s);
    in.hopper_level = query.hopper_level;
    in.has_hopper_level = query.has_hopper_level;
    in.hours = query.hours;
    in.t_s = query.time_s;
    const BaseContext context{this, &query};
    const BaseModel base{&context, &base_predict};
    double Q_tph = 0.0, P_kW = 0.0;
    if (!apply_effects(effects_, base, in, kg_s_to_tph(p.base_flow_kg_s), W_to_kW(p.base_power_W),
                       &Q_tph, &P_kW))
      return Status::kOutOfRange;
    p.flow_kg_s = tph_to_kg_s(Q_tph);
    p.power_W = kW_to_W(P_kW);
  }
  return Status::kOk;
}

double Estimator::min_speed_rad_s() const {
  const auto a = static_cast<std::size_t>(geometry_axis_[3]);
  return table_->axis_value(a, 0) / to_table_[a];
}

double Estimator::max_speed_rad_s() const {
  const auto a = static_cast<std::size_t>(geometry_axis_[3]);
  return table_->axis_value(a, table_->axis_size(a) - 1) / to_table_[a];
}

namespace {

bool base_predict(const void* context, double n_rpm, double* Q_tph, double* P_kW) {
  const auto* c = static_cast<const BaseContext*>(context);
  Query q = *c->query;
  q.speed_rad_s = rpm_to_rad_s(n_rpm);
  Prediction p;
  if (c->estimator->predict_base(q, OutOfRange::kClamp, &p) != Status::kOk) return false;
  *Q_tph = kg_s_to_tph(p.flow_kg_s);
  *P_kW = W_to_kW(p.power_W);
  return true;
}

}  // namespace
}  // namespace auger
