// `auger-dem calibrate` (dem_calibrate_cmd.hpp): the options checked, and the outputs probed,
// before minutes of heap runs; then the evaluation table, the fitted values, JSON and report.
#include "dem_calibrate_cmd.hpp"

#include <iostream>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "auger/dem/calibration/calibrate.hpp"
#include "auger/dem/errors.hpp"
#include "auger/estimator/plot.hpp"
#include "auger/number_text.hpp"
#include "cli_util.hpp"

namespace auger::dem_cli {

namespace {

void require(bool ok, const std::string& option, double value, const std::string& rule) {
  if (!ok) throw dem::BadInput<std::invalid_argument>(option + ": " + format_number(value) + " " + rule);
}

}  // namespace

CalibrateCommand::CalibrateCommand(CLI::App& app) {
  sub_ = app.add_subcommand("calibrate",
                            "fit rolling resistance and friction to a measured angle of repose (heap test) and report "
                            "the bulk density (container fill)");
  auto* s = sub_;
  s->add_option("--angle-deg", angle_deg_, "measured angle of repose, deg (paper Table 2: 35.9)");
  s->add_option("--bulk-density", bulk_density_, "measured bulk density, kg/m3 (paper Table 2: 1050)");
  s->add_option("--wall-friction", wall_friction_, "particle-wall sliding friction (paper Table 2: 0.52)");
  s->add_option("--wall-rolling", wall_rolling_, "particle-wall rolling resistance (paper Table 3: 0.01)");
  s->add_option("--particle-density", particle_density_, "particle density, kg/m3 (paper Table 3: 1675)");
  s->add_option("--particles", particles_, "spheres per heap test (radius 3 mm)");
  s->add_option("--fill-particles", fill_particles_, "spheres in the container fill (0: no fill)");
  s->add_option("--budget", budget_, "heap runs for the search (each evaluation costs --seeds runs)");
  s->add_option("--seeds", seeds_, "heap runs per evaluation, averaged (seeds --seed, --seed + 1, ...)");
  s->add_option("--seed", seed_, "first seed");
  s->add_option("--tolerance-deg", tolerance_deg_, "stop when the angle is this close to the target, deg");
  s->add_option("--friction", friction_, "particle-particle sliding friction held while mu_r is searched");
  s->add_option("--friction-min", friction_min_, "lower bound of the friction");
  s->add_option("--friction-max", friction_max_, "upper bound of the friction");
  s->add_option("--rolling-min", rolling_min_, "lower bound of the rolling resistance");
  s->add_option("--rolling-max", rolling_max_, "upper bound of the rolling resistance");
  s->add_option("--grid", grid_, "coarse grid points over the rolling resistance bounds (>= 2)");
  s->add_option("--angle", angle_measure_, "angle matched: cone (atan H/R_b, steadier on small heaps) or line (flank fit)");
  s->add_option("--floor", floor_, "heap floor: bed (particle-particle pair) or wall (the wall values)");
  s->add_flag("--no-table3", no_table3_, "do not run the paper's Table 3 values");
  s->add_option("--json", json_, "write the report as JSON to this file");
  s->add_option("--report", report_, "write a Markdown report (and a PNG plot beside it) to this file");
  s->add_option("--threads", threads_, "OpenMP threads per run");
  sub_->callback([this] { run(std::cout, std::cerr); });
}

void CalibrateCommand::run(std::ostream& out, std::ostream& progress) const {
  require(angle_deg_ > 0.0 && angle_deg_ < 90.0, "--angle-deg", angle_deg_, "must be in (0, 90)");
  require(bulk_density_ > 0.0, "--bulk-density", bulk_density_, "must be > 0");
  require(wall_friction_ >= 0.0, "--wall-friction", wall_friction_, "must be >= 0");
  require(wall_rolling_ >= 0.0, "--wall-rolling", wall_rolling_, "must be >= 0");
  require(particle_density_ > 0.0, "--particle-density", particle_density_, "must be > 0");
  require(particles_ >= 50, "--particles", static_cast<double>(particles_), "must be >= 50");
  require(fill_particles_ == 0 || fill_particles_ >= 200, "--fill-particles", static_cast<double>(fill_particles_),
          "must be 0 or >= 200");
  require(seeds_ >= 1, "--seeds", static_cast<double>(seeds_), "must be >= 1");
  require(budget_ >= seeds_, "--budget", static_cast<double>(budget_), "must be >= --seeds (one evaluation)");
  require(tolerance_deg_ > 0.0, "--tolerance-deg", tolerance_deg_, "must be > 0");
  require(friction_min_ >= 0.0, "--friction-min", friction_min_, "must be >= 0");
  require(friction_max_ >= friction_min_, "--friction-max", friction_max_, "must be >= --friction-min");
  require(friction_ >= friction_min_ && friction_ <= friction_max_, "--friction", friction_,
          "must lie in [--friction-min, --friction-max]");
  require(rolling_min_ >= 0.0, "--rolling-min", rolling_min_, "must be >= 0");
  require(rolling_max_ > rolling_min_, "--rolling-max", rolling_max_, "must be > --rolling-min");
  require(grid_ >= 2, "--grid", static_cast<double>(grid_), "must be >= 2");
  require(threads_ >= 1, "--threads", threads_, "must be >= 1");
  require(threads_ <= 1024, "--threads", threads_, "must be at most 1024");
  if (angle_measure_ != "cone" && angle_measure_ != "line")
    throw dem::BadInput<std::invalid_argument>("--angle: '" + angle_measure_ + "' is not cone or line");
  if (floor_ != "bed" && floor_ != "wall")
    throw dem::BadInput<std::invalid_argument>("--floor: '" + floor_ + "' is not bed or wall");
  // Fail on an unwritable output before minutes of simulation, not after.
  for (const auto& [opt, path] : {std::pair{"--json", json_}, std::pair{"--report", report_}}) {
    if (path.empty()) continue;
    std::ofstream probe(path, std::ios::app);
    if (!probe) throw dem::IoFailure(std::string(opt) + ": cannot write '" + path + "'");
  }

  dem::CalibrationConfig c;
  c.target_angle_deg = angle_deg_;
  c.target_bulk_density_kg_m3 = bulk_density_;
  c.wall_friction = wall_friction_;
  c.wall_rolling_friction = wall_rolling_;
  c.heap.particle.density_kg_m3 = particle_density_;
  c.heap.particles = particles_;
  c.heap.seed = seed_;
  c.heap.threads = threads_;
  c.heap.max_settle_s = 0.6;  // as the heap validation test: the slow creep after that moves the angle little
  c.floor_bed = floor_ == "bed";
  c.angle = angle_measure_ == "cone" ? dem::AngleMeasure::kCone : dem::AngleMeasure::kLine;
  c.seeds = seeds_;
  c.budget = budget_;
  c.search.tolerance_deg = tolerance_deg_;
  c.search.friction_start = friction_;
  c.search.friction_min = friction_min_;
  c.search.friction_max = friction_max_;
  c.search.rolling_min = rolling_min_;
  c.search.rolling_max = rolling_max_;
  c.search.grid = grid_;
  c.evaluate_table3 = !no_table3_;
  c.fill.particles = fill_particles_;
  c.fill.seed = seed_;
  c.log = [&progress](const std::string& line) { progress << line << std::endl; };

  const dem::CalibrationReport r = dem::run_calibration(c);

  const double bulk_fit = r.has_fill ? r.fill_fitted.bulk_density_kg_m3 : r.fitted.bulk_density_kg_m3;
  out << "evaluations (" << r.search.evaluations.size() << ", " << r.heap_runs << " heap runs in all):\n"
      << "   #  stage      mu     mu_r   angle  (line   cone)  tube bulk kg/m3\n";
  auto row = [&](const std::string& id, const dem::HeapEvaluation& e) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%4s  %-8s %6.3f %7.4f %7.2f (%6.2f %6.2f)  %7.1f\n", id.c_str(), e.stage.c_str(),
                  e.friction, e.rolling_friction, e.angle_deg, e.angle_line_deg, e.angle_cone_deg, e.bulk_density_kg_m3);
    out << buf;
  };
  for (std::size_t i = 0; i < r.search.evaluations.size(); ++i) row(std::to_string(i + 1), r.search.evaluations[i]);
  if (r.has_table3) row("T3", r.table3);
  out << "search: " << r.search.stop_reason << "\n"
      << "fitted: mu " << format_fixed(r.fitted.friction, 4) << ", mu_r " << format_fixed(r.fitted.rolling_friction, 4)
      << ": angle " << format_fixed(r.fitted.angle_deg, 2) << " deg (target " << format_fixed(angle_deg_, 2)
      << ", residual " << format_fixed(r.angle_residual_deg, 2) << " deg"
      << (r.search.converged ? ", within tolerance" : ", NOT within tolerance") << ")\n"
      << "bulk density (" << (r.has_fill ? "container core" : "heap tube") << "): " << format_fixed(bulk_fit, 1)
      << " kg/m3 (target " << format_fixed(bulk_density_, 1) << ", residual " << format_fixed(r.bulk_residual_kg_m3, 1)
      << " kg/m3, " << format_fixed(100.0 * r.bulk_residual_kg_m3 / bulk_density_, 1) << " %), solid fraction "
      << format_fixed(r.fitted_solid_fraction, 3) << "\n"
      << "particle density for the target bulk density at this packing: "
      << format_fixed(r.fitted_particle_density_kg_m3, 0) << " kg/m3 (given " << format_fixed(particle_density_, 0)
      << ")\n";
  if (r.has_table3) {
    out << "Table 3 (mu 0.25, mu_r 0.1): angle " << format_fixed(r.table3.angle_deg, 2) << " deg";
    if (r.has_fill)
      out << ", bulk density (container core) " << format_fixed(r.fill_table3.bulk_density_kg_m3, 1)
          << " kg/m3 (solid fraction " << format_fixed(r.fill_table3.solid_fraction, 3) << ")";
    out << ", in the heap tube " << format_fixed(r.table3.bulk_density_kg_m3, 1) << " kg/m3\n";
  }
  if (!json_.empty()) {
    std::ofstream f(json_);
    dem::write_calibration_json(r, f);
    if (!f) throw dem::IoFailure("--json: cannot write '" + json_ + "'");
    out << "json: " << json_ << "\n";
  }
  if (!report_.empty()) {
    std::string png = report_;
    const auto dot = png.rfind('.');
    const auto slash = png.find_last_of('/');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) png.erase(dot);
    png += ".png";
    std::string link = slash == std::string::npos ? png : png.substr(png.find_last_of('/') + 1);
    if (gnuplot_available()) {
      dem::plot_calibration(r, png);
      out << "plot: " << png << "\n";
    } else {
      progress << "calibrate: gnuplot not found, the report has no plot\n";
      link.clear();
    }
    std::ofstream f(report_);
    dem::write_calibration_markdown(r, f, link);
    if (!f) throw dem::IoFailure("--report: cannot write '" + report_ + "'");
    out << "report: " << report_ << "\n";
  }
}

}  // namespace auger::dem_cli
