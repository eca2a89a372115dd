#pragma once
/// `auger-dem run FILE`: which case kind a scenario file holds, and the runner of the kinds
/// other than REF-160 (general, periodic_section, hopper_conveyor).
#include <iosfwd>
#include <string>
#include <vector>

#include "auger/dem/scenario_general.hpp"

namespace auger::dem {

/// The [case] kind of a scenario file ("ref160" when none is given). Throws std::runtime_error
/// with file and line on a syntax error.
std::string scenario_file_kind(const std::string& path);

/// Runs a general, periodic_section or hopper_conveyor scenario file with the overrides
/// (measure_s and warmup_s fix a conveyor kind's steady-state window: min_warmup_s = warmup,
/// min_measure_s = measure, max_s = their sum; csv sets the output prefix), printing progress
/// to `progress`. Returns the summary, one line per figure. Throws on bad input.
std::vector<std::string> run_scenario_file(const std::string& path, const ScenarioOverrides& o, std::ostream& progress);

}  // namespace auger::dem
