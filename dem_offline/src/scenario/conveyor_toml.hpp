#pragma once
// The conveyor scenario kinds from TOML: a scenario file's tables ([case], [material], [pour],
// [run], [output]) or a sweep's flat [case] table, where every key of those tables may appear.
// Private to dem_offline/src.
#include <string>

#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

/// Reads "periodic_section" from a scenario file. Throws std::runtime_error with file:line.
PeriodicSectionSpec periodic_section_from_file(const toml::table& root, const std::string& file);
/// Reads "hopper_conveyor" from a scenario file.
HopperConveyorSpec hopper_conveyor_from_file(const toml::table& root, const std::string& file);

/// From a sweep's [case] table (all keys in one table; the grid gives D, d, s, n and fill, so
/// D_mm, d_mm, s_mm, speed_rpm and, with fill_from_grid, fill are refused here).
PeriodicSectionSpec periodic_section_from_case(const tomlkeys::Keys& k, bool fill_from_grid);
HopperConveyorSpec hopper_conveyor_from_case(const tomlkeys::Keys& k);

}  // namespace auger::dem
