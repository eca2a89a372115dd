#pragma once
/// PNG plots through gnuplot (Debian's gnuplot-nox), run as a process with a generated script
/// on its standard input; the pngcairo terminal where this gnuplot has it, else png.
/// Workstation side: allocates and throws std::runtime_error (gnuplot missing or failing).
#include <string>
#include <vector>

#include "auger/estimator/pareto.hpp"
#include "auger/estimator/table.hpp"

namespace auger {

/// Q and P of one construction over speed, in the units of the plot's axes.
struct SpeedCurve {
  std::string label;           ///< e.g. "D160 d70 s75"
  std::vector<double> n_rpm;
  std::vector<double> Q_tph;
  std::vector<double> P_kW;
};

/// True when a `gnuplot` program is on the PATH.
bool gnuplot_available();

/// Two panels side by side, Q (t/h) and P (kW) versus speed (rpm), one line per curve, written
/// to `png_path` (width x height pixels). Throws std::invalid_argument for no curves or
/// curves whose vectors differ in length; std::runtime_error when gnuplot is missing, fails or
/// leaves no PNG.
void plot_speed_curves(const std::vector<SpeedCurve>& curves, const std::string& png_path,
                       const std::string& title, int width = 1200, int height = 500);

/// One curve per grid construction of a table (every combination of its axes other than
/// n_rpm), at its grid speeds, labelled with those axes' values.
std::vector<SpeedCurve> speed_curves_from_table(const Table& table);

/// The Pareto front in the (P kW, Q t/h) plane: every candidate as a dot, the front as a line,
/// the knee and the least specific energy marked. Throws as plot_speed_curves.
void plot_pareto(const ParetoResult& result, const std::string& png_path,
                 const std::string& title, int width = 900, int height = 650);

/// Runs gnuplot on `script` (which must set its own output). Throws std::runtime_error when
/// gnuplot is missing or exits with an error; `what` names the plot in the message.
void run_gnuplot(const std::string& script, const std::string& what);

}  // namespace auger
