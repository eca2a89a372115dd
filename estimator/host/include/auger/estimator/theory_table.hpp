#pragma once
/// A theory as a table: the paper's methods evaluated over a grid of constructions and speeds,
/// in the CSV / .augtab table format, so that a theory can stand wherever a DEM table can
/// (prediction, suggestion, Pareto front, diagnosis). Workstation side: allocates and throws.
#include <string>
#include <vector>

#include "auger/estimator/table.hpp"
#include "auger/estimator/theory.hpp"

namespace auger {

/// Evaluates `p` at every grid point of D_mm x d_mm x s_mm x n_rpm (values in mm and rpm, in
/// any order; they are sorted and duplicates dropped). Channels: Q_tph, P_kW and the method's
/// parts: basic P_H_kW; ISO 7119 P_H_kW, P_N_kW, P_St_kW; CEMA P_friction_kW, P_material_kW,
/// P_lift_kW, P_shaft_kW, P_motor_kW, Fo and e (P_kW is the power that p.cema_power names).
/// Metadata: source ("theory <method> <coefficients>", see theory_source()), L_m,
/// bulk_density_kg_m3, inclination_deg, theory_method.
/// Throws std::invalid_argument naming the axis or the grid point and the field when an input
/// is invalid (an empty axis, d >= D, a bad coefficient).
Table make_theory_table(const TheoryParams& p, const std::vector<double>& D_mm,
                        const std::vector<double>& d_mm, const std::vector<double>& s_mm,
                        const std::vector<double>& n_rpm);

/// "theory <method> <name>=<value> ..." with every coefficient the method uses, for the
/// table's provenance and for messages.
std::string theory_source(const TheoryParams& p);

/// Names of the part channels of a method, in table order (after Q_tph and P_kW).
std::vector<std::string> theory_part_channels(TheoryMethod method);

/// Values of those part channels for one result, in kW (Fo and e dimensionless), same order.
std::vector<double> theory_part_values(TheoryMethod method, const TheoryResult& r);

}  // namespace auger
