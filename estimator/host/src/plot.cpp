// PNG plots drawn by gnuplot fed a generated script (plot.hpp): Q and P over speed and the
// Pareto front, with the checks that gnuplot is there and that the PNG was written.
#include "auger/estimator/plot.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "auger/estimator/table.hpp"
#include "auger/units.hpp"

namespace auger {
namespace {

// A gnuplot single-quoted string: a quote is written twice.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

std::string terminal(const std::string& png_path, int width, int height) {
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  return "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
         "  set terminal pngcairo noenhanced font 'sans,10'" +
         size +
         "\n"
         "} else {\n"
         "  set terminal png noenhanced" +
         size +
         "\n"
         "}\n"
         "set output " +
         quoted(png_path) + "\n";
}

// Fails early, with the path, when the PNG cannot be written at all.
void check_writable(const std::string& path, const std::string& what) {
  std::ofstream probe(path, std::ios::binary | std::ios::trunc);
  if (!probe) throw std::runtime_error(what + ": cannot write " + path);
  probe.close();
  std::remove(path.c_str());  // so that a PNG left from before cannot pass the check after
}

void check_png(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  if (!in.read(sig, sizeof sig) || std::string(sig, 8) != "\x89PNG\r\n\x1a\n")
    throw std::runtime_error(what + ": gnuplot wrote no PNG to " + path);
}

}  // namespace

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void run_gnuplot(const std::string& script, const std::string& what) {
  if (!gnuplot_available()) throw std::runtime_error(what + ": gnuplot is not installed (Debian package gnuplot-nox)");
  // gnuplot writes the PNG to its standard output when it cannot open the file: keep that off
  // the user's terminal; its messages on standard error stay.
  std::FILE* pipe = popen("gnuplot >/dev/null", "w");
  if (pipe == nullptr) throw std::runtime_error(what + ": cannot start gnuplot");
  const std::size_t written = std::fwrite(script.data(), 1, script.size(), pipe);
  const int status = pclose(pipe);
  if (written != script.size() || status != 0)
    throw std::runtime_error(what + ": gnuplot failed (exit status " + std::to_string(status) +
                             "); its messages are above");
}

void plot_speed_curves(const std::vector<SpeedCurve>& curves, const std::string& png_path, const std::string& title,
                       int width, int height) {
  if (curves.empty()) throw std::invalid_argument("plot " + png_path + ": no curves to plot");
  std::ostringstream gp;
  gp << terminal(png_path, width, height);
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const SpeedCurve& k = curves[c];
    if (k.n_rpm.size() != k.Q_tph.size() || k.n_rpm.size() != k.P_kW.size() || k.n_rpm.empty())
      throw std::invalid_argument("plot " + png_path + ": curve '" + k.label +
                                  "' has no points or vectors of different lengths");
    gp << "$C" << c << " << EOD\n";
    for (std::size_t i = 0; i < k.n_rpm.size(); ++i)
      gp << format_number(k.n_rpm[i]) << " " << format_number(k.Q_tph[i]) << " " << format_number(k.P_kW[i]) << "\n";
    gp << "EOD\n";
  }
  gp << "set multiplot layout 1,2 title " << quoted(title) << "\n"
     << "set grid\nset key left top\nset xlabel 'speed n (rpm)'\n";
  const char* panels[2][2] = {{"mass flow Q (t/h)", "2"}, {"power P (kW)", "3"}};
  for (const auto& panel : panels) {
    gp << "set ylabel '" << panel[0] << "'\nset yrange [0:*]\nplot ";
    for (std::size_t c = 0; c < curves.size(); ++c)
      gp << (c ? ", " : "") << "$C" << c << " using 1:" << panel[1] << " with linespoints lw 2 pt 7 ps 0.6 title "
         << quoted(curves[c].label);
    gp << "\n";
  }
  gp << "unset multiplot\nset output\n";
  check_writable(png_path, "plot " + png_path);
  run_gnuplot(gp.str(), "plot " + png_path);
  check_png(png_path, "plot " + png_path);
}

std::vector<SpeedCurve> speed_curves_from_table(const Table& table) {
  const int an = table.find_axis("n_rpm");
  const int aQ = table.find_channel("Q_tph");
  const int aP = table.find_channel("P_kW");
  if (an < 0 || aQ < 0 || aP < 0)
    throw std::invalid_argument("plot: the table needs the axis n_rpm and the channels Q_tph, P_kW");
  const std::size_t speed_axis = static_cast<std::size_t>(an);
  std::vector<std::size_t> others;
  for (std::size_t a = 0; a < table.axes.size(); ++a)
    if (a != speed_axis) others.push_back(a);
  std::vector<SpeedCurve> curves;
  std::vector<std::size_t> index(table.axes.size(), 0);
  for (bool more = true; more;) {
    SpeedCurve c;
    for (std::size_t k = 0; k < others.size(); ++k) {
      const TableAxis& axis = table.axes[others[k]];
      std::string name = axis.name;
      if (!axis.unit.empty() && name.size() > axis.unit.size() + 1)
        name = name.substr(0, name.size() - axis.unit.size() - 1);
      c.label += (k ? " " : "") + name + format_number(axis.values[index[others[k]]]);
    }
    for (std::size_t i = 0; i < table.axes[speed_axis].values.size(); ++i) {
      index[speed_axis] = i;
      const std::size_t flat = table.flat_index(index);
      c.n_rpm.push_back(table.axes[speed_axis].values[i]);
      c.Q_tph.push_back(table.at(flat, static_cast<std::size_t>(aQ)));
      c.P_kW.push_back(table.at(flat, static_cast<std::size_t>(aP)));
    }
    index[speed_axis] = 0;
    curves.push_back(std::move(c));
    more = false;
    for (std::size_t k = others.size(); k-- > 0;) {
      if (++index[others[k]] < table.axes[others[k]].values.size()) {
        more = true;
        break;
      }
      index[others[k]] = 0;
    }
  }
  return curves;
}

void plot_pareto(const ParetoResult& result, const std::string& png_path, const std::string& title, int width,
                 int height) {
  if (result.front.empty()) throw std::invalid_argument("plot " + png_path + ": empty Pareto front");
  auto row = [](const DesignPoint& p) {
    return format_number(W_to_kW(p.power_W)) + " " + format_number(kg_s_to_tph(p.flow_kg_s));
  };
  auto label = [](const DesignPoint& p) {
    return "D" + format_number(m_to_mm(p.outer_diameter_m)) + " s" + format_number(m_to_mm(p.pitch_m)) + " n" +
           format_number(std::round(rad_s_to_rpm(p.speed_rad_s) * 10.0) / 10.0);
  };
  std::ostringstream gp;
  gp << terminal(png_path, width, height);
  gp << "$ALL << EOD\n";
  for (const DesignPoint& p : result.candidates) gp << row(p) << "\n";
  gp << "EOD\n$FRONT << EOD\n";
  for (std::size_t i : result.front) gp << row(result.candidates[i]) << "\n";
  gp << "EOD\n";
  const DesignPoint& knee = result.candidates[result.knee];
  const DesignPoint& least = result.candidates[result.least_specific_energy];
  gp << "$KNEE << EOD\n" << row(knee) << "\nEOD\n$LEAST << EOD\n" << row(least) << "\nEOD\n";
  gp << "set title " << quoted(title) << "\nset grid\nset key right bottom\n"
     << "set xlabel 'power P (kW), to minimise'\nset ylabel 'mass flow Q (t/h), to maximise'\n"
     << "plot $ALL using 1:2 with points pt 7 ps 0.5 lc rgb '#b0b0b0' title 'candidates', "
     << "$FRONT using 1:2 with linespoints lw 2 pt 7 ps 0.8 lc rgb '#1f77b4' title 'Pareto front', "
     << "$KNEE using 1:2 with points pt 9 ps 2.5 lc rgb '#d62728' title " << quoted("knee: " + label(knee)) << ", "
     << "$LEAST using 1:2 with points pt 5 ps 1.8 lc rgb '#2ca02c' title " << quoted("least kWh/t: " + label(least))
     << "\n"
     << "set output\n";
  check_writable(png_path, "plot " + png_path);
  run_gnuplot(gp.str(), "plot " + png_path);
  check_png(png_path, "plot " + png_path);
}

}  // namespace auger
