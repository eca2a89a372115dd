#pragma once
// The golden contact histories of the DEM contact laws (README.md): for each law of the registry,
// a pair that chooses it and a set of scripted contact histories, evaluated step by step through
// contact::evaluate<kFullRolling, kCohesion>, the entry point of the engine's force loop.
#include <string>
#include <vector>

#include "auger/dem/contact/registry.hpp"
#include "golden_file.hpp"

namespace auger::test::golden {

/// One phase of a scripted contact history: `steps` steps at constant rates in the contact frame
/// (n toward the other body, t1 and t2 spanning the tangent plane).
struct Phase {
  int steps = 0;
  double vn_m_s = 0.0;                      ///< approach speed (> 0 closing): the overlap grows vn dt a step
  double vt1_m_s = 0.0, vt2_m_s = 0.0;      ///< sliding velocity along t1 and t2
  double wr1_rad_s = 0.0, wr2_rad_s = 0.0;  ///< rolling: relative spin about t1 and t2
  double twist_rad_s = 0.0;                 ///< relative spin about n
  double turn_rad = 0.0;                    ///< the normal turns toward t1 by about this much a step
};

/// A scripted contact history.
struct History {
  std::string name;
  std::string what;  ///< which branches of the laws it drives, in words (written to the file)
  double overlap0_m = 0.0;
  std::vector<Phase> phases;
};

/// The golden of one registry law: the pair that chooses it and the histories it runs.
struct LawGolden {
  std::string law;  ///< the registry name; the file is contact/<law>.csv
  dem::contact::LawSlot slot;
  dem::PairProperties pair;
  std::vector<History> histories;
  /// The law's own coefficients as provenance lines ("coefficient <law>.<name> = <value>"),
  /// written after those of the first laws (which every file holds); none when null.
  std::vector<std::string> (*coefficients)(const dem::PairCoefficients& c) = nullptr;
};

/// One instantiation of contact::evaluate<kFullRolling, kCohesion> (registry.hpp): the engine
/// compiles its contact loop for each and runs one per system (core/forces.cpp).
struct Variant {
  bool full_rolling = false;  ///< the loop of the rolling laws with history or I* (EPSD)
  bool cohesion = false;
};
/// "evaluate<true, false>" and the like.
std::string variant_name(const Variant& v);

/// The goldens, one per registry law but the cohesion law "none" (what all the others but
/// "sjkr" run). Throws std::logic_error for a registry law without one.
std::vector<LawGolden> contact_goldens();
/// The pair coefficients of a golden, from the material table (MaterialTable::set_pair, so
/// through contact::configure_laws) as the engine gets them.
dem::PairCoefficients golden_coefficients(const LawGolden& g);
/// The instantiations the engine can run the pair with: the first is the one a system of that
/// pair alone runs (what the file is written with); the others run it beside EPSD or cohesive
/// pairs, and must give the same numbers.
std::vector<Variant> engine_variants(const dem::PairCoefficients& c);

/// The golden table of a law, computed with variant v; the first of `comments` is "made by" with
/// the given commit.
Table contact_table(const LawGolden& g, const Variant& v, const std::string& commit);

/// The number of leading columns of a contact table that are inputs (case, step, the state and
/// the history before the step); the rest are outputs.
int contact_input_columns(const Table& t);
/// The outputs of one row recomputed from its own inputs (the row's state and history before
/// the step, as parsed from the cells) with variant v, formatted as the table's output cells.
/// Throws std::runtime_error for a cell that is not a number.
std::vector<std::string> recompute_row(const LawGolden& g, const Variant& v, const Table& t, std::size_t row);

/// The command that regenerates the golden files, from the checkout's root.
extern const char* const kRegenerateCommand;

}  // namespace auger::test::golden
