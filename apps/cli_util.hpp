#pragma once
// Small helpers shared by the `auger` commands.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "auger/estimator/estimator.hpp"

namespace auger::cli {

/// Parses a value list for options such as --n:
///   "40"           -> {40}
///   "20:70:10"     -> {20, 30, 40, 50, 60, 70}   start:stop:step, stop included when the
///                     steps land on it (within 1e-9 of a step); a negative step counts down
///   "150:200"      -> {150, 200}                 the two ends of a range (for --D-range)
///   "150,200,250"  -> {150, 200, 250}            a list; each item may itself be a range
/// Throws std::invalid_argument naming the text and what is wrong (not a number, a zero step,
/// a step that walks away from stop, more than 100000 values).
std::vector<double> parse_range(const std::string& text);

/// parse_range() with the option's name in front of the error message ("--n: '20:x': ...").
std::vector<double> parse_range(const std::string& text, const std::string& option);

/// One finite number; throws std::invalid_argument "<what>: '<text>' is not a number".
double parse_number(const std::string& text, const std::string& what);

/// Throws std::invalid_argument "<out_flag> '<output>' is the <flag> file: an input is not
/// overwritten" when `output` names the same file as one of `inputs` ({flag, path}; empty paths
/// are skipped). Same file: the same path, or std::filesystem::equivalent when both exist.
void refuse_overwriting_inputs(const std::string& output, const std::string& out_flag,
                               const std::vector<std::pair<std::string, std::string>>& inputs);

/// A prediction's volumetric efficiency and energy per tonne with their standard errors, in the
/// units of the tables (eta_v, E_kWh_per_t); NaN where the model cannot give one.
struct TableEfficiency {
  double eta_v, eta_v_std, E_kWh_per_t, E_std_kWh_per_t;
};
TableEfficiency efficiency_of(const Estimator& estimator, const Query& query, const Prediction& p);

/// True for the table channels that Efficiency stands for (eta_v, E_kWh_per_t and their _std).
bool is_efficiency_channel(const std::string& name);

/// "0.612 +- 0.008" with `decimals` places, "0.612" without an error, "-" for NaN.
std::string with_error(double value, double error, int decimals);

/// The number, or JSON null for NaN or infinity.
nlohmann::ordered_json json_number(double value);

}  // namespace auger::cli
