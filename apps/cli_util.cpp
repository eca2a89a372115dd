// The option helpers the `auger` commands share (cli_util.hpp): value lists and ranges such as
// 20:70:10, single numbers, the guard against an output that would overwrite an input, and the
// efficiency columns and number formats of their text and JSON output.
#include "cli_util.hpp"

#include "auger/estimator/efficiency.hpp"
#include "auger/estimator/table.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace auger::cli {
namespace {

constexpr std::size_t kMaxValues = 100000;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

double number(const std::string& field, const std::string& text) {
  const std::string f = trim(field);
  double v = 0.0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
    throw std::invalid_argument("'" + text + "': '" + f + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  return out;
}

void append_item(const std::string& item, const std::string& text, std::vector<double>& out) {
  const std::vector<std::string> parts = split(item, ':');
  if (parts.size() == 1) {
    out.push_back(number(parts[0], text));
  } else if (parts.size() == 2) {
    out.push_back(number(parts[0], text));
    out.push_back(number(parts[1], text));
  } else if (parts.size() == 3) {
    const double start = number(parts[0], text);
    const double stop = number(parts[1], text);
    const double step = number(parts[2], text);
    if (step == 0.0) throw std::invalid_argument("'" + text + "': the step is zero");
    if ((stop - start) * step < 0.0)
      throw std::invalid_argument("'" + text + "': the step walks away from the stop value");
    const double count = std::floor((stop - start) / step + 1e-9);
    if (count + 1.0 + static_cast<double>(out.size()) > static_cast<double>(kMaxValues))
      throw std::invalid_argument("'" + text + "': more than " + std::to_string(kMaxValues) + " values");
    const auto n = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i <= n; ++i) {
      double v = start + step * static_cast<double>(i);
      if (i == n && std::fabs(v - stop) <= 1e-9 * std::fabs(step)) v = stop;  // exact end
      out.push_back(v);
    }
  } else {
    throw std::invalid_argument("'" + text + "': expected a value, start:stop or start:stop:step");
  }
}

}  // namespace

std::vector<double> parse_range(const std::string& text) {
  if (trim(text).empty()) throw std::invalid_argument("empty value list");
  std::vector<double> out;
  for (const std::string& item : split(text, ',')) append_item(item, text, out);
  return out;
}

std::vector<double> parse_range(const std::string& text, const std::string& option) {
  try {
    return parse_range(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(option + ": " + e.what());
  }
}

double parse_number(const std::string& text, const std::string& what) {
  try {
    return number(text, text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(what + ": '" + trim(text) + "' is not a number");
  }
}

void refuse_overwriting_inputs(const std::string& output, const std::string& out_flag,
                               const std::vector<std::pair<std::string, std::string>>& inputs) {
  if (output.empty()) return;
  namespace fs = std::filesystem;
  for (const auto& [flag, path] : inputs) {
    if (path.empty()) continue;
    std::error_code ec;
    bool same = fs::weakly_canonical(output, ec) == fs::weakly_canonical(path, ec) && !ec;
    if (!same && fs::exists(output, ec) && fs::exists(path, ec)) same = fs::equivalent(output, path, ec) && !ec;
    if (same || output == path)
      throw std::invalid_argument(out_flag + " '" + output + "' is the " + flag + " file: an input is not overwritten");
  }
}

TableEfficiency efficiency_of(const Estimator& estimator, const Query& query, const Prediction& p) {
  const Efficiency e = estimator.efficiency(query, p);
  return {e.eta_v, e.eta_v_std, J_per_kg_to_kWh_per_t(e.specific_energy_J_per_kg),
          J_per_kg_to_kWh_per_t(e.specific_energy_std_J_per_kg)};
}

bool is_efficiency_channel(const std::string& name) {
  return name == "eta_v" || name == "eta_v_std" || name == "E_kWh_per_t" || name == "E_std_kWh_per_t";
}

std::string with_error(double value, double error, int decimals) {
  if (!std::isfinite(value)) return "-";
  char buf[64];
  if (std::isfinite(error))
    std::snprintf(buf, sizeof buf, "%.*f +- %.*f", decimals, value, decimals, error);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

nlohmann::ordered_json json_number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace auger::cli
