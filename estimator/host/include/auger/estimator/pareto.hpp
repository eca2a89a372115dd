#pragma once
/// Pareto front of (construction, speed) points for least power and most flow, its knee point,
/// and the specific energy P/Q of each point. Workstation side: allocates and throws.
///
/// Why not the paper's Eq. 9: it picks the construction with the largest ratio power / flow,
/// i.e. the most energy per tonne, and compares constructions at one ratio each although the
/// ratio changes with speed. We keep every point that no other point beats on both power and
/// flow (the paper's own definition of Pareto optimality, its section 5), and rank those by
/// specific energy (kWh/t), which is what the plant pays for. See docs/theory.md.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "auger/estimator/table.hpp"

namespace auger {

/// One (construction, speed) operating point, SI.
struct DesignPoint {
  double outer_diameter_m = 0.0;
  double shaft_diameter_m = 0.0;
  double pitch_m = 0.0;
  double speed_rad_s = 0.0;
  std::vector<double> extra;  ///< values of the table's extra axes, in the table's units
  double flow_kg_s = 0.0;
  double power_W = 0.0;
  double specific_energy_J_per_kg = 0.0;  ///< P / Q
  double specific_energy_std_J_per_kg = 0.0;  ///< its standard error (NaN: the table has none)
  double eta_v = 0.0;      ///< volumetric efficiency (NaN: the table names no bulk density)
  double eta_v_std = 0.0;  ///< its standard error (NaN: the table has none)
};

/// Relative tolerance below which two powers or two flows count as equal (so that rounding,
/// e.g. D150 s100 at 60 rpm against D150 s150 at 40 rpm, does not split a tie).
constexpr double kParetoTolerance = 1e-9;

/// True when `a` dominates `b`: no more power, no less flow, and better in one of them
/// (each comparison within kParetoTolerance).
bool dominates(const DesignPoint& a, const DesignPoint& b);

/// Indices of the non-dominated points (least power, most flow), sorted by power ascending
/// (so flow ascending too). Of points equal in power and flow (within kParetoTolerance) one
/// is kept. Points with no flow (Q <= 0) or non-finite values are never on the front: a
/// standing screw is no design. O(N log N).
std::vector<std::size_t> pareto_front(const std::vector<DesignPoint>& points);

/// The knee of a front (indices as pareto_front returns them): the point farthest above the
/// chord from the least-power end to the most-flow end, with power and flow each scaled to
/// 0..1 over the front; ties (and fronts of one or two points) go to the least specific
/// energy. Returns an index into `points`; `points.size()` for an empty front.
std::size_t knee_point(const std::vector<DesignPoint>& points, const std::vector<std::size_t>& front);

struct ParetoOptions {
  double min_speed_rad_s = -std::numeric_limits<double>::infinity();  ///< clipped to the table
  double max_speed_rad_s = std::numeric_limits<double>::infinity();
  double min_outer_diameter_m = -std::numeric_limits<double>::infinity();
  double max_outer_diameter_m = std::numeric_limits<double>::infinity();
  double min_pitch_m = -std::numeric_limits<double>::infinity();
  double max_pitch_m = std::numeric_limits<double>::infinity();
  /// Speeds evaluated inside each cell of the table's speed axis besides its grid speeds
  /// (interpolated, so between the grid), e.g. 4 adds 3 speeds per cell.
  std::size_t speeds_per_cell = 4;
};

struct ParetoResult {
  std::vector<std::string> extra_names;  ///< names of the extra axes of DesignPoint::extra
  std::vector<DesignPoint> candidates;   ///< every point evaluated
  std::vector<std::size_t> front;        ///< indices into candidates, power ascending
  std::size_t knee = 0;                  ///< index into candidates
  std::size_t least_specific_energy = 0; ///< index into candidates: the front's least P/Q
};

/// Evaluates the table (with its effects, if it is an extended model) at every grid
/// construction (D, d, s and any extra axes) whose D and s lie within the options' ranges, at
/// the grid speeds and `speeds_per_cell` speeds per speed cell within the speed limits (and
/// at the limits themselves), and returns the front. Throws std::invalid_argument when no
/// construction or speed lies within the ranges, TableError for a table the estimator cannot
/// open.
ParetoResult pareto_from_table(const Table& table, const ParetoOptions& options);

}  // namespace auger
