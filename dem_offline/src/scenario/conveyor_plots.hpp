#pragma once
// Output files of the conveyor scenario kinds: the fill profile CSV and the PNGs (time series,
// fill profile, velocity heat map) drawn by gnuplot from the CSVs. Private to dem_offline/src.
#include <iosfwd>
#include <string>
#include <vector>

#include "auger/dem/measure/fill_profile.hpp"
#include "auger/dem/measure/velocity_field.hpp"

namespace auger::dem {

/// s_m,mass_kg,mass_per_length_kg_m,fill_fraction per bin, fill against free_area_m2.
void write_fill_csv(const FillProfile& fill, double free_area_m2, const std::string& path, const std::string& comment);

/// From <prefix>.csv (Q in column q_col, torque in torque_col, time in column 1),
/// <prefix>_fill.csv and <prefix>_velocity.csv: <prefix>_series.png, <prefix>_fill.png and
/// <prefix>_velocity.png. Returns the PNGs written; none, with a line to `log`, when gnuplot is
/// missing or fails (the CSVs hold the numbers).
std::vector<std::string> plot_conveyor_outputs(const std::string& prefix, int q_col, int torque_col, std::ostream& log);

/// After a run whose time series <prefix>.csv is closed: the fill and velocity CSVs and, when
/// `png`, the plots. Returns every file of the run, the time series first.
std::vector<std::string> write_conveyor_outputs(const std::string& prefix, bool png, const FillProfile& fill,
                                                double free_area_m2, const std::string& fill_comment,
                                                const VelocityField& vel, int q_col, int torque_col,
                                                std::ostream& log);

}  // namespace auger::dem
