// Reading the plant file (plant.hpp) with toml++: each key checked for type and range with its
// line, unknown keys refused (a misspelt one is no silent default), relative paths from its folder.
#include "auger/logger/plant/plant.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <toml++/toml.h>

#include "auger/toml_check.hpp"
#include "auger/units.hpp"

namespace auger::logger {

namespace {

std::string folder_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string resolve(const std::string& base_file, const std::string& p) {
  if (p.empty() || p[0] == '/') return p;
  return folder_of(base_file) + p;
}

class Reader {
 public:
  Reader(const toml::table& root, const std::string& path) : root_(root), path_(path) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& key, const std::string& what) const {
    std::string where = path_;
    if (node != nullptr && node->source().begin.line > 0) {
      where += ":" + std::to_string(node->source().begin.line);
    }
    throw PlantError(where + ": " + key + ": " + what);
  }

  const toml::node* find(const std::string& key) const {
    return root_.at_path(key).node();
  }

  std::size_t line_of(const std::string& key) const {
    const toml::node* n = find(key);
    return n ? static_cast<std::size_t>(n->source().begin.line) : 0;
  }

  double number(const std::string& key, bool required, double fallback, double min_exclusive) const {
    const toml::node* n = find(key);
    if (n == nullptr) {
      if (required) throw PlantError(path_ + ": " + key + ": missing (a number is required)");
      return fallback;
    }
    double v = 0.0;
    // The node's kind first: value<int64_t>() of a large float casts it out of range (UB).
    if (n->is_integer()) {
      v = static_cast<double>(*n->value<std::int64_t>());
    } else if (n->is_floating_point()) {
      v = *n->value<double>();
    } else {
      fail(n, key, "must be a number");
    }
    if (!std::isfinite(v)) fail(n, key, "must be finite");
    if (!(v > min_exclusive)) {
      fail(n, key, "must be greater than " + std::to_string(min_exclusive) + " (is " + std::to_string(v) + ")");
    }
    return v;
  }

  /// A number within [lo, hi] (documented limits: docs/logger.md).
  double bounded(const std::string& key, double fallback, double lo, double hi, const char* unit) const {
    const double v = number(key, false, fallback, -1e300);
    if (v < lo || v > hi) {
      std::ostringstream os;
      os << "must be within " << lo << " .. " << hi << " " << unit << " (is " << v << ")";
      fail(find(key), key, os.str());
    }
    return v;
  }

  std::string text(const std::string& key, bool required) const {
    const toml::node* n = find(key);
    if (n == nullptr) {
      if (required) throw PlantError(path_ + ": " + key + ": missing (a string is required)");
      return {};
    }
    auto s = n->value<std::string>();
    if (!s || !n->is_string()) fail(n, key, "must be a string");
    return *s;
  }

  bool boolean(const std::string& key, bool fallback) const {
    const toml::node* n = find(key);
    if (n == nullptr) return fallback;
    auto b = n->value<bool>();
    if (!b || !n->is_boolean()) fail(n, key, "must be true or false");
    return *b;
  }

  SignalRef signal(const std::string& key) const {
    const std::string t = text(key, false);
    SignalRef ref;
    if (t.empty()) return ref;
    const std::size_t dot = t.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == t.size() || t.find('.', dot + 1) != std::string::npos) {
      fail(find(key), key, "must be \"Message.Signal\" (is \"" + t + "\")");
    }
    ref.message = t.substr(0, dot);
    ref.signal = t.substr(dot + 1);
    ref.line = line_of(key);
    return ref;
  }

 private:
  const toml::table& root_;
  const std::string& path_;
};

}  // namespace

PlantConfig parse_plant(const std::string& text, const std::string& path) {
  toml_check::refuse_unparseable<PlantError>(text, path);
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw PlantError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  // Unknown keys and sections are errors, as in the DEM scenario files: a misspelt
  // `flow_dealy_s` or `[monitr]` would otherwise be silently replaced by a default.
  using Known = std::set<std::string>;
  toml_check::unknown_keys<PlantError>(root, path, "the top level",
                                       Known{"name", "dbc", "table", "geometry", "operation", "signals", "monitor",
                                             "suggestion"});
  const std::pair<const char*, Known> sections[] = {
      {"geometry", {"D_mm", "d_mm", "s_mm", "L_m"}},
      {"operation", {"required_flow_tph", "min_speed_rpm", "max_speed_rpm"}},
      {"signals", {"speed", "power", "torque", "flow", "hopper_level", "hours"}},
      {"monitor", {"sample_period_s", "flow_delay_s", "smoothing_s", "Q_band_tph", "P_band_kW", "band_hold_s", "stale_s"}},
      {"suggestion", {"send", "signal", "period_s"}},
  };
  for (const auto& [name, known] : sections) {
    const toml::node* n = root.get(name);
    if (n == nullptr) continue;
    const toml::table* t = n->as_table();
    if (t == nullptr) throw PlantError(toml_check::where(path, *n) + ": " + name + " must be a section ([" + name + "])");
    toml_check::unknown_keys<PlantError>(*t, path, std::string("[") + name + "]", known);
  }
  Reader r(root, path);
  PlantConfig c;
  c.path = path;
  c.name = r.text("name", false);
  c.dbc_path = resolve(path, r.text("dbc", false));
  c.table_path = resolve(path, r.text("table", true));
  c.outer_diameter_m = mm_to_m(r.number("geometry.D_mm", true, 0, 0));
  c.shaft_diameter_m = mm_to_m(r.number("geometry.d_mm", true, 0, -1e-300));
  c.pitch_m = mm_to_m(r.number("geometry.s_mm", true, 0, 0));
  c.length_m = r.number("geometry.L_m", false, 0, -1e-300);
  if (c.shaft_diameter_m >= c.outer_diameter_m) {
    r.fail(r.find("geometry.d_mm"), "geometry.d_mm", "shaft diameter must be below D_mm");
  }
  c.required_flow_kg_s = tph_to_kg_s(r.number("operation.required_flow_tph", true, 0, 0));
  c.min_speed_rad_s = rpm_to_rad_s(r.number("operation.min_speed_rpm", true, 0, -1e-300));
  c.max_speed_rad_s = rpm_to_rad_s(r.number("operation.max_speed_rpm", true, 0, 0));
  if (c.max_speed_rad_s <= c.min_speed_rad_s) {
    r.fail(r.find("operation.max_speed_rpm"), "operation.max_speed_rpm", "must be above min_speed_rpm");
  }
  c.speed = r.signal("signals.speed");
  c.power = r.signal("signals.power");
  c.torque = r.signal("signals.torque");
  c.flow = r.signal("signals.flow");
  c.hopper_level = r.signal("signals.hopper_level");
  c.hours = r.signal("signals.hours");
  if (c.speed.empty()) throw PlantError(path + ": signals.speed: missing (\"Message.Signal\")");
  if (c.flow.empty()) throw PlantError(path + ": signals.flow: missing (\"Message.Signal\")");
  if (c.power.empty() && c.torque.empty()) {
    throw PlantError(path + ": signals: needs power, or torque (with speed)");
  }
  // The times size the sample grid and the monitor's history: limits keep a replay's memory and
  // time bounded (a 1e-9 s period would make 1e9 samples per second of log).
  c.sample_period_s = r.bounded("monitor.sample_period_s", 0.1, kMinSamplePeriod_s, kMaxPlantTime_s, "s");
  c.flow_delay_s = r.bounded("monitor.flow_delay_s", 0.0, 0.0, kMaxPlantTime_s, "s");
  c.smoothing_s = r.bounded("monitor.smoothing_s", 2.0, 0.0, kMaxPlantTime_s, "s");
  c.flow_band_kg_s = tph_to_kg_s(r.number("monitor.Q_band_tph", false, 0.0, -1e-300));
  c.power_band_W = kW_to_W(r.number("monitor.P_band_kW", false, 0.0, -1e-300));
  c.band_hold_s = r.bounded("monitor.band_hold_s", 5.0, 0.0, kMaxPlantTime_s, "s");
  c.stale_s = r.bounded("monitor.stale_s", 2.0, kMinSamplePeriod_s, kMaxStale_s, "s");
  if (c.stale_s < c.sample_period_s) {
    r.fail(r.find("monitor.stale_s"), "monitor.stale_s", "must be at least sample_period_s");
  }
  if (c.stale_s / c.sample_period_s > kMaxSamplesPerGap) {
    r.fail(r.find("monitor.stale_s"), "monitor.stale_s",
           "must be at most " + std::to_string(static_cast<long long>(kMaxSamplesPerGap)) +
               " sample periods (a gap shorter than stale_s is filled with samples)");
  }
  if (c.flow_delay_s / c.sample_period_s > kMaxDelaySamples) {
    r.fail(r.find("monitor.flow_delay_s"), "monitor.flow_delay_s",
           "must be at most " + std::to_string(static_cast<long long>(kMaxDelaySamples)) + " sample periods");
  }
  c.send_suggestion = r.boolean("suggestion.send", false);
  c.suggestion_signal = r.signal("suggestion.signal");
  c.suggestion_period_s = r.bounded("suggestion.period_s", 1.0, kMinSamplePeriod_s, kMaxPlantTime_s, "s");
  if (c.send_suggestion && c.suggestion_signal.empty()) {
    throw PlantError(path + ": suggestion.signal: needed when suggestion.send = true");
  }
  return c;
}

PlantConfig load_plant(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PlantError(path + ": cannot open plant file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plant(text.str(), path);
}

}  // namespace auger::logger
