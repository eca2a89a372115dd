#pragma once
/// `auger-dem run FILE`: which case kind a scenario file holds, and the runner of the kinds
/// other than REF-160 (general, periodic_section, hopper_conveyor).
#include <iosfwd>
#include <string>
#include <vector>

#include "auger/dem/measure/contact_census.hpp"
#include "auger/dem/io/liggghts_export.hpp"
#include "auger/dem/scenario/scenario_general.hpp"

namespace auger::dem {

/// The [case] kind of a scenario file ("ref160" when none is given). Throws std::runtime_error
/// with file and line on a syntax error.
std::string scenario_file_kind(const std::string& path);

/// Runs a general, periodic_section or hopper_conveyor scenario file with the overrides
/// (measure_s and warmup_s fix a conveyor kind's steady-state window: min_warmup_s = warmup,
/// min_measure_s = measure, max_s = their sum; csv sets the output prefix), printing progress
/// to `progress`. Returns the summary, one line per figure. Throws on bad input.
std::vector<std::string> run_scenario_file(const std::string& path, const ScenarioOverrides& o, std::ostream& progress);

/// Reads and checks a scenario file of any kind without running it; returns its kind. Throws
/// std::runtime_error naming file, line and key on the first fault.
std::string check_scenario_file(const std::string& path);

/// A case written for LIGGGHTS, and what both codes need to run and compare it.
struct ExportedCase {
  std::string kind;
  LiggghtsDeck deck;
  double start_s = 0.0;      ///< simulated time when the screw starts turning (after a pour), s
  double run_s = 0.0;        ///< simulated time the deck runs from there, s
  double warmup_s = 0.0;     ///< of run_s, the warm-up before measuring, s
  double speed_rpm = 0.0;
  double dt_s = 0.0;
  double section_length_m = 0.0;
  std::size_t particles = 0;
  CensusGeometry census;     ///< the screw and trough, for census_of_contacts on either code's contacts
};

/// `auger-dem export liggghts FILE -o DIR`: builds the scenario as its runner does, up to the
/// moment the screw starts turning (ref160: the shared start state; periodic_section: after
/// the pour, the same seed giving the same state), and writes it with write_liggghts_deck.
/// The deck runs the scenario's warm-up plus measurement (or the overrides' warmup_s and
/// measure_s). hopper_conveyor (inlet and outlet) and general are refused by name.
/// o.contacts_every_steps > 0 with a non-empty o.contacts also writes the screw's contacts
/// (contacts.dump) that often.
ExportedCase export_scenario_liggghts(const std::string& path, const ScenarioOverrides& o, const std::string& dir,
                                      std::ostream& progress);

}  // namespace auger::dem
