// Output files of the conveyor scenario kinds (conveyor_plots.hpp): the fill-profile CSV and the
// PNGs that gnuplot draws from the CSVs; a missing gnuplot costs the plots, never the numbers.
#include "scenario/conveyor_plots.hpp"

#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "auger/dem/errors.hpp"
#include "auger/estimator/plot.hpp"

namespace auger::dem {

void write_fill_csv(const FillProfile& fill, double area, const std::string& path, const std::string& comment) {
  std::ofstream f(path);
  if (!f) throw IoFailure(path + ": cannot open for writing");
  const std::vector<double> m = fill.mass_kg();
  const std::vector<double> ff = fill.fill_fraction(area);
  f << "# " << comment << "; " << fill.samples() << " samples; free cross-section " << area
    << " m^2; fill_fraction = solids volume / free volume of the bin\n"
    << "s_m,mass_kg,mass_per_length_kg_m,fill_fraction\n"
    << std::setprecision(8);
  for (std::size_t b = 0; b < fill.bins(); ++b)
    f << fill.bin_centre_m(b) << "," << m[b] << "," << m[b] / fill.bin_width_m() << "," << ff[b] << "\n";
}

std::vector<std::string> plot_conveyor_outputs(const std::string& prefix, int q_col, int torque_col, std::ostream& log) {
  std::vector<std::string> out;
  if (!gnuplot_available()) {
    log << "gnuplot not found: no PNGs (the CSVs hold the numbers)\n";
    return out;
  }
  const std::string head = "set datafile separator ','\nset datafile commentschars '#'\nset terminal png size 1000,600\n";
  auto one = [&](const std::string& name, const std::string& body) {
    try {
      run_gnuplot(head + "set output '" + prefix + name + "'\n" + body, prefix + name);
      out.push_back(prefix + name);
    } catch (const std::exception& e) {
      log << "plot " << prefix + name << " failed: " << e.what() << "\n";
    }
  };
  std::ostringstream series;
  series << "set multiplot layout 2,1\nset grid\nset ylabel 'Q (t/h)'\nplot '" << prefix << ".csv' every ::1 using 1:"
         << q_col << " with lines title 'Q'\nset xlabel 't (s)'\nset ylabel 'torque (N m)'\nplot '" << prefix
         << ".csv' every ::1 using 1:" << torque_col << " with lines title 'torque'\nunset multiplot\n";
  one("_series.png", series.str());
  one("_fill.png", "set grid\nset xlabel 'x (m)'\nset ylabel 'fill fraction (solids volume / free volume)'\nplot '" +
                       prefix + "_fill.csv' every ::1 using 1:4 with linespoints title 'fill'\n");
  one("_velocity.png", "set xlabel 'y (m)'\nset ylabel 'z (m)'\nset size ratio -1\nset cblabel 'mean v_x (m/s)'\n"
                       "set palette defined (-1 'blue', 0 'white', 1 'red')\nplot '" +
                           prefix + "_velocity.csv' every ::1 using 1:2:4 with image title ''\n");
  return out;
}

std::vector<std::string> write_conveyor_outputs(const std::string& prefix, bool png, const FillProfile& fill,
                                                double free_area_m2, const std::string& fill_comment,
                                                const VelocityField& vel, int q_col, int torque_col,
                                                std::ostream& log) {
  std::vector<std::string> files{prefix + ".csv", prefix + "_fill.csv", prefix + "_velocity.csv"};
  write_fill_csv(fill, free_area_m2, files[1], fill_comment);
  vel.write_csv(files[2], "mean axial velocity in a cross-section slice");
  if (png) {
    const auto pngs = plot_conveyor_outputs(prefix, q_col, torque_col, log);
    files.insert(files.end(), pngs.begin(), pngs.end());
  }
  return files;
}

}  // namespace auger::dem
