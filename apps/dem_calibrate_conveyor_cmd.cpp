// `auger-dem calibrate-conveyor FILE` (dem_calibrate_conveyor_cmd.hpp): the journals named, each
// point printed as it comes, then the best point with its uncertainty and targets, checks, JSON.
#include "dem_calibrate_conveyor_cmd.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "auger/dem/calibration/calibrate_conveyor.hpp"
#include "auger/dem/errors.hpp"
#include "auger/number_text.hpp"
#include "cli_util.hpp"

namespace auger::dem_cli {

namespace {

using auger::dem::BulkResult;
using auger::dem::BulkTarget;
using auger::dem::CalibrationPoint;
using auger::dem::ConveyorCalibrationSpec;
using auger::dem::ConveyorTarget;
using auger::dem::SectionResult;

// Six significant digits: a point is min + u (max - min) with u a binary fraction, whose
// shortest exact text may carry rounding noise (0.30500000000000005).
std::string values_text(const ConveyorCalibrationSpec& spec, const std::vector<double>& v) {
  std::string s;
  for (std::size_t j = 0; j < v.size(); ++j)
    s += (j ? ", " : "") + spec.parameters[j].key + " " + format_significant(v[j], 6);
  return s;
}

// One line per target: measured, model, ratio.
void print_targets(std::ostream& out, const std::vector<ConveyorTarget>& targets, const std::vector<SectionResult>& r) {
  char buf[200];
  for (std::size_t i = 0; i < targets.size(); ++i) {
    std::snprintf(buf, sizeof buf, "  %5.1f rpm   Q %.3f +- %.3f t/h (target %.3f, x%.2f)   P %.4f +- %.4f kW (target %.4f, x%.2f)\n",
                  targets[i].speed_rpm, r[i].Q_tph, r[i].Q_se_tph, targets[i].Q_tph, r[i].Q_tph / targets[i].Q_tph,
                  r[i].P_kW, r[i].P_se_kW, targets[i].P_kW, r[i].P_kW / targets[i].P_kW);
    out << buf;
  }
}

void print_bulk(std::ostream& out, const std::vector<BulkTarget>& targets, const std::vector<BulkResult>& r) {
  char buf[200];
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const bool angle = targets[i].test == BulkTarget::Test::kAngleOfRepose;
    std::snprintf(buf, sizeof buf, "  %s %.4g +- %.2g %s (target %.4g +- %.2g, %zu spheres)\n",
                  auger::dem::bulk_target_name(targets[i]).c_str(), r[i].value, r[i].se, angle ? "deg" : "kg/m3",
                  targets[i].value, targets[i].tolerance, targets[i].particles);
    out << buf;
  }
}

nlohmann::ordered_json bulk_json(const std::vector<BulkTarget>& targets, const std::vector<BulkResult>& r) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < targets.size(); ++i)
    a.push_back({{"test", auger::dem::bulk_target_name(targets[i])}, {"value", r[i].value}, {"se", r[i].se},
                 {"target", targets[i].value}, {"tolerance", targets[i].tolerance}, {"particles", targets[i].particles}});
  return a;
}

// The bulk tests' journal beside the runs' journal: NAME.journal.csv -> NAME.journal.bulk.csv.
std::string bulk_journal(const std::string& journal) {
  const std::string ext = ".csv";
  if (journal.size() > ext.size() && journal.compare(journal.size() - ext.size(), ext.size(), ext) == 0)
    return journal.substr(0, journal.size() - ext.size()) + ".bulk.csv";
  return journal + ".bulk.csv";
}

nlohmann::ordered_json results_json(const std::vector<ConveyorTarget>& targets, const std::vector<SectionResult>& r) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < targets.size(); ++i)
    a.push_back({{"speed_rpm", targets[i].speed_rpm}, {"Q_tph", r[i].Q_tph}, {"Q_se_tph", r[i].Q_se_tph},
                 {"Q_target_tph", targets[i].Q_tph}, {"P_kW", r[i].P_kW}, {"P_se_kW", r[i].P_se_kW},
                 {"P_target_kW", targets[i].P_kW}});
  return a;
}

}  // namespace

CalibrateConveyorCommand::CalibrateConveyorCommand(CLI::App& app) {
  sub_ = app.add_subcommand("calibrate-conveyor",
                            "fit material keys of a periodic-section scenario to measured flow and power at several "
                            "speeds, then check the fit at held-out speeds (resumable through its journal)");
  sub_->add_option("file", file_, "calibration .toml ([calibration], [[parameter]], [[target]], [[bulk_target]], [[check]])")
      ->required();
  sub_->add_option("--journal", journal_,
                   "journal of every run (default: FILE's name .journal.csv in the current folder; the bulk tests "
                   "beside it as .journal.bulk.csv)");
  sub_->add_option("--json", json_, "write the result as JSON to this file");
  sub_->add_flag("--check", check_, "read the calibration file and its scenario, report faults, run nothing");
  sub_->callback([this] { run(std::cout, std::cerr); });
}

void CalibrateConveyorCommand::run(std::ostream& out, std::ostream& progress) const {
  const ConveyorCalibrationSpec spec = auger::dem::load_conveyor_calibration(file_);
  if (check_) {
    out << file_ << ": ok (" << spec.parameters.size() << " parameters, " << spec.targets.size() << " targets, "
        << spec.bulk_targets.size() << " bulk targets, " << spec.checks.size() << " checks; scenario " << spec.scenario << ")\n";
    return;
  }
  const std::string journal =
      journal_.empty() ? std::filesystem::path(file_).stem().string() + ".journal.csv" : journal_;
  const auto eval = auger::dem::section_evaluator(spec, journal, progress);
  const auto bulk_eval = spec.bulk_targets.empty() ? auger::dem::BulkEvaluator{}
                                                   : auger::dem::bulk_evaluator(spec, bulk_journal(journal), progress);
  std::size_t n = 0;
  const auto r = auger::dem::calibrate_conveyor(spec, eval, bulk_eval, [&](const CalibrationPoint& p) {
    progress << "point " << ++n << ": " << values_text(spec, p.values) << "  misfit " << format_significant(p.misfit, 6)
             << "\n" << std::flush;
  });

  out << "calibration " << file_ << " (scenario " << spec.scenario << ", journal " << journal << ")\n";
  out << "points evaluated: " << r.points.size() << "; stopped: " << r.stop_reason << "\n";
  for (std::size_t i = 0; i < r.points.size(); ++i)
    out << (i == r.best ? "* " : "  ") << values_text(spec, r.points[i].values) << "   misfit "
        << format_significant(r.points[i].misfit, 6) << "\n";
  const CalibrationPoint& best = r.points[r.best];
  out << "best: " << values_text(spec, best.values)
      << (r.matched ? " (every target within " : " (not every target within ") << format_number(100.0 * spec.tolerance)
      << " %)\n";
  for (std::size_t j = 0; j < spec.parameters.size(); ++j)
    out << "  " << spec.parameters[j].key << " in [" << format_number(spec.parameters[j].min) << ", "
        << format_number(spec.parameters[j].max) << "]: " << format_significant(best.values[j], 6)
        << (std::isfinite(r.uncertainty[j]) ? " +- " + format_significant(r.uncertainty[j], 6) + " (misfit + 1)"
                                            : std::string(" (uncertainty not bracketed by the search)"))
        << "\n";
  out << "fitted targets:\n";
  print_targets(out, spec.targets, best.results);
  print_bulk(out, spec.bulk_targets, best.bulk);
  if (!spec.checks.empty()) {
    out << "held-out checks (not fitted), misfit " << format_significant(r.check_misfit, 6) << ":\n";
    print_targets(out, spec.checks, r.checks);
  }
  for (const std::string& c : r.conflicts) out << "targets pull against each other: " << c << "\n";

  if (!json_.empty()) {
    nlohmann::ordered_json j;
    j["file"] = file_;
    j["scenario"] = spec.scenario;
    j["tolerance"] = spec.tolerance;
    j["stop_reason"] = r.stop_reason;
    j["matched"] = r.matched;
    j["points"] = nlohmann::ordered_json::array();
    for (const CalibrationPoint& p : r.points) {
      nlohmann::ordered_json pj;
      for (std::size_t k = 0; k < p.values.size(); ++k) pj["parameters"][spec.parameters[k].key] = p.values[k];
      pj["misfit"] = p.misfit;
      pj["targets"] = results_json(spec.targets, p.results);
      pj["bulk_targets"] = bulk_json(spec.bulk_targets, p.bulk);
      j["points"].push_back(pj);
    }
    j["best"] = r.best;
    for (std::size_t k = 0; k < spec.parameters.size(); ++k)
      j["parameters"][spec.parameters[k].key] = {{"value", best.values[k]},
                                                 {"min", spec.parameters[k].min},
                                                 {"max", spec.parameters[k].max},
                                                 {"uncertainty", cli::json_number(r.uncertainty[k])}};
    j["checks"] = results_json(spec.checks, r.checks);
    j["check_misfit"] = r.check_misfit;
    j["conflicts"] = r.conflicts;
    std::ofstream f(json_);
    if (!(f << j.dump(2) << "\n")) throw dem::IoFailure(json_ + ": cannot write");
    progress << "wrote " << json_ << "\n";
  }
}

}  // namespace auger::dem_cli
