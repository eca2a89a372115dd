// Calibration on the conveyor's own flow and power (calibrate_conveyor.hpp): the file, the
// compass search, what the best point says, and the journaled section and bulk-test runs.
#include "auger/dem/calibration/calibrate_conveyor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "auger/dem/scenario/conveyor_scenario.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/calibration/heap_test.hpp"
#include "auger/dem/scenario/section_run.hpp"
#include "auger/estimator/table.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "scenario/conveyor_toml.hpp"
#include "scenario/toml_keys.hpp"

namespace auger::dem {

namespace {

using tomlkeys::Keys;

ConveyorTarget read_target(const toml::table& t, const std::string& file, const std::string& section) {
  const Keys k(t, file, section);
  k.allow({"speed_rpm", "Q_tph", "P_kW"});
  return {k.positive("speed_rpm"), k.positive("Q_tph"), k.positive("P_kW")};
}

BulkTarget read_bulk_target(const toml::table& t, const std::string& file, const std::string& section) {
  const Keys k(t, file, section);
  k.allow({"angle_deg", "tolerance_deg", "measure", "bulk_density_kg_m3", "tolerance_kg_m3", "particles", "seeds"});
  BulkTarget b;
  if (k.has("angle_deg") == k.has("bulk_density_kg_m3"))
    k.fail("angle_deg", "or bulk_density_kg_m3: give exactly one of the two (the heap's angle or a container's bulk density)");
  if (k.has("angle_deg")) {
    if (k.has("tolerance_kg_m3")) k.fail("tolerance_kg_m3", "belongs to a bulk density target; an angle takes tolerance_deg");
    b.value = k.positive("angle_deg");
    if (b.value >= 90.0) k.fail("angle_deg", "must be below 90");
    b.tolerance = k.positive("tolerance_deg", 1.0);
    b.measure = k.choice("measure", "cone", {"cone", "line"}) == "line" ? AngleMeasure::kLine : AngleMeasure::kCone;
  } else {
    if (k.has("tolerance_deg") || k.has("measure")) k.fail("measure", "and tolerance_deg belong to an angle target");
    b.test = BulkTarget::Test::kBulkDensity;
    b.value = k.positive("bulk_density_kg_m3");
    b.tolerance = k.positive("tolerance_kg_m3", 0.02 * b.value);
    b.particles = 1500;
  }
  // A heap or a container beyond 20,000 spheres costs hours a point; fewer than 200 has no flank or core.
  b.particles = static_cast<std::size_t>(k.integer("particles", static_cast<std::int64_t>(b.particles), 200));
  if (b.particles > 20000) k.fail("particles", "must be at most 20000 (each point runs the test again)");
  b.seeds = static_cast<std::size_t>(k.integer("seeds", 1, 1));
  if (b.seeds > 8) k.fail("seeds", "must be at most 8");
  return b;
}

double square(double x) { return x * x; }

// A point in the search's [0, 1] coordinates as parameter values.
std::vector<double> values_at(const ConveyorCalibrationSpec& spec, const std::vector<double>& u) {
  std::vector<double> v(u.size());
  for (std::size_t j = 0; j < u.size(); ++j) {
    const CalibrationParameter& p = spec.parameters[j];
    v[j] = p.min + u[j] * (p.max - p.min);
  }
  return v;
}

// The signed residuals of a point in units of their tolerance (within it: |x| <= 1): Q then P
// of each target, then each bulk target.
std::vector<double> residuals(const ConveyorCalibrationSpec& spec, const CalibrationPoint& p) {
  std::vector<double> out;
  for (std::size_t i = 0; i < spec.targets.size(); ++i) {
    out.push_back((p.results[i].Q_tph / spec.targets[i].Q_tph - 1.0) / spec.tolerance);
    out.push_back((p.results[i].P_kW / spec.targets[i].P_kW - 1.0) / spec.tolerance);
  }
  for (std::size_t i = 0; i < spec.bulk_targets.size(); ++i)
    out.push_back((p.bulk[i].value - spec.bulk_targets[i].value) / spec.bulk_targets[i].tolerance);
  return out;
}

// Every channel within its tolerance.
bool within_tolerance(const ConveyorCalibrationSpec& spec, const CalibrationPoint& p) {
  const std::vector<double> res = residuals(spec, p);
  return std::all_of(res.begin(), res.end(), [](double x) { return std::abs(x) <= 1.0; });
}

// The scenario with the parameters at `values` written into its [material] table.
toml::table with_values(const toml::table& scenario, const ConveyorCalibrationSpec& spec,
                        const std::vector<double>& values) {
  toml::table root = scenario;
  if (!root.contains("material")) root.insert("material", toml::table{});
  for (std::size_t j = 0; j < values.size(); ++j)
    root["material"].as_table()->insert_or_assign(spec.parameters[j].key, values[j]);
  return root;
}

std::string channel_name(const ConveyorCalibrationSpec& spec, std::size_t c) {
  if (c >= 2 * spec.targets.size()) return bulk_target_name(spec.bulk_targets[c - 2 * spec.targets.size()]);
  return std::string(c % 2 == 0 ? "Q" : "P") + " at " + format_number(spec.targets[c / 2].speed_rpm) + " rpm";
}

// The nearest evaluated neighbours of the best point along parameter j, below and above.
void neighbours(const ConveyorCalibrationResult& r, std::size_t j, int* below, int* above) {
  *below = *above = -1;
  const std::vector<double>& b = r.points[r.best].values;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const std::vector<double>& v = r.points[i].values;
    bool same_elsewhere = true;
    for (std::size_t k = 0; k < v.size(); ++k)
      if (k != j && v[k] != b[k]) same_elsewhere = false;
    if (!same_elsewhere || v[j] == b[j]) continue;
    int& slot = v[j] < b[j] ? *below : *above;
    if (slot < 0 || std::abs(v[j] - b[j]) < std::abs(r.points[static_cast<std::size_t>(slot)].values[j] - b[j]))
      slot = static_cast<int>(i);
  }
}

void describe_best(const ConveyorCalibrationSpec& spec, ConveyorCalibrationResult& r) {
  const CalibrationPoint& best = r.points[r.best];
  const std::vector<double> res = residuals(spec, best);
  r.matched = within_tolerance(spec, best);
  for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
    int lo = -1, hi = -1;
    neighbours(r, j, &lo, &hi);
    double sigma = std::numeric_limits<double>::quiet_NaN();
    if (lo >= 0 && hi >= 0) {
      // Parabola through three points: its second derivative is 2a, and misfit + 1 lies 1/sqrt(a) away.
      const double x0 = r.points[static_cast<std::size_t>(lo)].values[j], x1 = best.values[j],
                   x2 = r.points[static_cast<std::size_t>(hi)].values[j];
      const double f0 = r.points[static_cast<std::size_t>(lo)].misfit, f1 = best.misfit,
                   f2 = r.points[static_cast<std::size_t>(hi)].misfit;
      const double a = ((f2 - f1) / (x2 - x1) - (f1 - f0) / (x1 - x0)) / (x2 - x0);
      if (a > 0.0) sigma = 1.0 / std::sqrt(a);
    }
    r.uncertainty.push_back(sigma);
    // Which way each residual outside the tolerance wants parameter j, from the nearest neighbour.
    const int nb = hi >= 0 ? hi : lo;
    if (nb < 0) continue;
    const CalibrationPoint& other = r.points[static_cast<std::size_t>(nb)];
    const std::vector<double> res_nb = residuals(spec, other);
    const double dx = other.values[j] - best.values[j];
    std::vector<std::size_t> up, down;
    for (std::size_t c = 0; c < res.size(); ++c) {
      if (std::abs(res[c]) <= 1.0) continue;
      const double slope = (res_nb[c] - res[c]) / dx;
      if (slope == 0.0) continue;
      (res[c] * slope < 0.0 ? up : down).push_back(c);
    }
    if (up.empty() || down.empty()) continue;
    auto names = [&](const std::vector<std::size_t>& cs) {
      std::string s;
      for (std::size_t c : cs) s += (s.empty() ? "" : ", ") + channel_name(spec, c);
      return s;
    };
    r.conflicts.push_back("to meet " + names(up) + ", " + spec.parameters[j].key + " must rise; to meet " +
                          names(down) + ", it must fall (at " + format_significant(best.values[j], 6) + ")");
  }
}

}  // namespace

ConveyorCalibrationSpec load_conveyor_calibration(const std::string& path) {
  const toml::table root = tomlkeys::parse_file(path);
  const Keys top(root, path, "top level");
  top.allow({"calibration", "parameter", "target", "bulk_target", "check"});
  const toml::table* c = top.table("calibration");
  if (c == nullptr) throw BadInput<std::runtime_error>(path + ": missing [calibration] (scenario, L_m, ...)");
  const Keys k(*c, path, "[calibration]");
  k.allow({"scenario", "L_m", "tolerance", "budget", "start_step", "min_step", "threads"});
  ConveyorCalibrationSpec s;
  s.source = path;
  s.scenario = k.string("scenario");
  if (std::filesystem::path(s.scenario).is_relative())
    s.scenario = (std::filesystem::path(path).parent_path() / s.scenario).lexically_normal().string();
  s.length_m = k.positive("L_m", s.length_m);
  s.tolerance = k.positive("tolerance", s.tolerance);
  s.budget = static_cast<std::size_t>(k.integer("budget", static_cast<std::int64_t>(s.budget), 1));
  s.start_step = k.positive("start_step", s.start_step);
  s.min_step = k.positive("min_step", s.min_step);
  if (s.start_step > 1.0) k.fail("start_step", "must be at most 1 (a fraction of each parameter's range)");
  s.threads = k.threads("threads");
  const auto params = top.tables("parameter");
  if (params.empty() || params.size() > 4)
    throw BadInput<std::runtime_error>(path + ": give one to four [[parameter]] tables");
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Keys p(*params[i], path, "[[parameter]] #" + std::to_string(i + 1));
    p.allow({"key", "min", "max", "start"});
    CalibrationParameter cp{p.string("key"), p.number("min"), p.number("max"), 0.0};
    if (!(cp.max > cp.min)) p.fail("max", "must be above min");
    cp.start = p.number("start", 0.5 * (cp.min + cp.max));
    if (cp.start < cp.min || cp.start > cp.max) p.fail("start", "must lie within min .. max");
    for (const CalibrationParameter& other : s.parameters)
      if (other.key == cp.key) p.fail("key", "'" + cp.key + "' is given twice");
    s.parameters.push_back(cp);
  }
  const auto targets = top.tables("target");
  if (targets.empty())
    throw BadInput<std::runtime_error>(path + ": give at least one [[target]] (speed_rpm, Q_tph, P_kW)");
  for (std::size_t i = 0; i < targets.size(); ++i)
    s.targets.push_back(read_target(*targets[i], path, "[[target]] #" + std::to_string(i + 1)));
  const auto bulk = top.tables("bulk_target");
  for (std::size_t i = 0; i < bulk.size(); ++i)
    s.bulk_targets.push_back(read_bulk_target(*bulk[i], path, "[[bulk_target]] #" + std::to_string(i + 1)));
  const auto checks = top.tables("check");
  for (std::size_t i = 0; i < checks.size(); ++i)
    s.checks.push_back(read_target(*checks[i], path, "[[check]] #" + std::to_string(i + 1)));
  // The scenario must read, with every parameter as one of its [material] keys.
  const toml::table scenario = tomlkeys::parse_file(s.scenario);
  if (tomlkeys::case_kind(scenario, s.scenario) != "periodic_section")
    throw BadInput<std::runtime_error>(s.scenario + ": the calibration runs a periodic_section scenario");
  std::vector<double> starts;
  for (const CalibrationParameter& p : s.parameters) starts.push_back(p.start);
  periodic_section_from_file(with_values(scenario, s, starts), s.scenario);
  return s;
}

double conveyor_misfit(const ConveyorCalibrationSpec& spec, const std::vector<ConveyorTarget>& targets,
                       const std::vector<SectionResult>& results) {
  double m = 0.0;
  const double tol2 = square(spec.tolerance);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const ConveyorTarget& t = targets[i];
    const SectionResult& r = results[i];
    m += square(r.Q_tph / t.Q_tph - 1.0) / (tol2 + square(r.Q_se_tph / t.Q_tph));
    m += square(r.P_kW / t.P_kW - 1.0) / (tol2 + square(r.P_se_kW / t.P_kW));
  }
  return m;
}

double bulk_misfit(const std::vector<BulkTarget>& targets, const std::vector<BulkResult>& results) {
  double m = 0.0;
  for (std::size_t i = 0; i < targets.size(); ++i)
    m += square(results[i].value - targets[i].value) / (square(targets[i].tolerance) + square(results[i].se));
  return m;
}

std::string bulk_target_name(const BulkTarget& t) {
  if (t.test == BulkTarget::Test::kBulkDensity) return "bulk density";
  return t.measure == AngleMeasure::kCone ? "angle of repose (cone)" : "angle of repose (line)";
}

ConveyorCalibrationResult calibrate_conveyor(const ConveyorCalibrationSpec& spec, const SectionEvaluator& eval,
                                             const BulkEvaluator& bulk_eval,
                                             const std::function<void(const CalibrationPoint&)>& progress) {
  if (spec.parameters.empty() || spec.targets.empty() || spec.budget < 1)
    throw BadInput<std::invalid_argument>("calibration: needs at least one parameter, one target and a budget of one point");
  if (!spec.bulk_targets.empty() && !bulk_eval)
    throw std::invalid_argument("calibration: bulk targets need a bulk evaluator");
  for (const BulkTarget& b : spec.bulk_targets)
    if (!(b.tolerance > 0.0))
      throw BadInput<std::invalid_argument>("calibration: a bulk target needs a positive tolerance");
  for (const CalibrationParameter& p : spec.parameters)
    if (!(p.max > p.min) || p.start < p.min || p.start > p.max)
      throw BadInput<std::invalid_argument>("calibration: parameter " + p.key + " needs min < max and start within them");
  ConveyorCalibrationResult r;
  std::map<std::vector<double>, std::size_t> seen;  // u -> index into r.points
  // Evaluates u (cached); false when the budget is spent before it could be.
  auto evaluate = [&](const std::vector<double>& u, std::size_t* index) {
    if (auto it = seen.find(u); it != seen.end()) {
      *index = it->second;
      return true;
    }
    if (r.points.size() >= spec.budget) return false;
    CalibrationPoint p;
    p.values = values_at(spec, u);
    for (const ConveyorTarget& t : spec.targets) p.results.push_back(eval(p.values, t));
    for (const BulkTarget& b : spec.bulk_targets) p.bulk.push_back(bulk_eval(p.values, b));
    p.misfit = conveyor_misfit(spec, spec.targets, p.results) + bulk_misfit(spec.bulk_targets, p.bulk);
    r.points.push_back(p);
    *index = seen[u] = r.points.size() - 1;
    if (progress) progress(p);
    return true;
  };
  std::vector<double> u;
  for (const CalibrationParameter& p : spec.parameters) u.push_back((p.start - p.min) / (p.max - p.min));
  std::size_t here = 0;
  evaluate(u, &here);
  r.best = here;
  double step = spec.start_step;
  bool spent = false;
  while (!spent && step >= spec.min_step) {
    if (within_tolerance(spec, r.points[r.best])) break;
    bool moved = false;
    for (std::size_t j = 0; j < u.size() && !moved && !spent; ++j) {
      for (double dir : {+1.0, -1.0}) {
        std::vector<double> trial = u;
        trial[j] = std::clamp(u[j] + dir * step, 0.0, 1.0);
        if (trial[j] == u[j]) continue;
        std::size_t at = 0;
        if (!evaluate(trial, &at)) {
          spent = true;
          break;
        }
        if (r.points[at].misfit < r.points[r.best].misfit) {
          u = trial;
          r.best = at;
          moved = true;
          break;
        }
      }
    }
    if (!moved) step *= 0.5;
  }
  r.stop_reason = within_tolerance(spec, r.points[r.best]) ? "every target within the tolerance"
                  : spent ? "the budget of " + std::to_string(spec.budget) + " points is spent"
                          : "the step fell below " + format_number(spec.min_step) + " of the ranges";
  describe_best(spec, r);
  for (const ConveyorTarget& t : spec.checks) r.checks.push_back(eval(r.points[r.best].values, t));
  if (!spec.checks.empty()) r.check_misfit = conveyor_misfit(spec, spec.checks, r.checks);
  return r;
}

SectionEvaluator section_evaluator(const ConveyorCalibrationSpec& spec, const std::string& journal,
                                   std::ostream& progress) {
  // The journal: one line per run, parameter values then speed and the four results, written
  // as the shortest text that reads back exactly (so a key matches what was run).
  auto cache = std::make_shared<std::map<std::vector<double>, SectionResult>>();
  std::string header;
  for (const CalibrationParameter& p : spec.parameters) header += p.key + ",";
  header += "speed_rpm,Q_tph,Q_se_tph,P_kW,P_se_kW";
  std::size_t n = 0;  // lines read from an existing journal
  if (std::ifstream in(journal); in) {
    std::string line;
    while (std::getline(in, line)) {
      ++n;
      if (n == 1) {
        if (line != header)
          throw BadInput<std::runtime_error>(journal + ":1: the journal of another calibration (columns " + line +
                                             "); move it away to start over");
        continue;
      }
      std::vector<double> v;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) {
        char* end = nullptr;
        v.push_back(std::strtod(cell.c_str(), &end));
        if (end == cell.c_str() || *end != '\0') v.clear();
        if (v.empty()) break;
      }
      if (v.size() != spec.parameters.size() + 5) continue;  // a line cut by a stop: run it again
      const std::vector<double> key(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(spec.parameters.size() + 1));
      const std::size_t at = spec.parameters.size() + 1;
      (*cache)[key] = SectionResult{v[at], v[at + 1], v[at + 2], v[at + 3]};
    }
  }
  if (n == 0) {  // no journal yet, or an empty one
    std::ofstream out(journal);
    if (!(out << header << "\n")) throw IoFailure(journal + ": cannot write the calibration journal");
  }
  const toml::table scenario = tomlkeys::parse_file(spec.scenario);
  return [spec, journal, cache, scenario, &progress](const std::vector<double>& values, const ConveyorTarget& t) {
    std::vector<double> key = values;
    key.push_back(t.speed_rpm);
    if (auto it = cache->find(key); it != cache->end()) return it->second;
    std::string what;
    for (std::size_t j = 0; j < values.size(); ++j)
      what += (what.empty() ? "" : ", ") + spec.parameters[j].key + " " + format_significant(values[j], 6);
    PeriodicSectionSpec s = periodic_section_from_file(with_values(scenario, spec, values), spec.scenario);
    s.speed_rpm = t.speed_rpm;
    s.outputs.prefix.clear();  // no files per run: the journal holds what the search needs
    if (spec.threads > 0) s.threads = spec.threads;
    progress << "calibration run: " << what << " at " << format_number(t.speed_rpm) << " rpm\n" << std::flush;
    const ConveyorResult run = run_periodic_section(s, progress);
    if (!run.steady.settled)
      throw std::runtime_error(spec.scenario + ": the run at " + what + " did not reach steady state (raise [run] max_s)");
    const double scale = spec.length_m / run.section_length_m;
    const SectionResult out{kg_s_to_tph(run.steady.channels[kFlow].mean), kg_s_to_tph(run.steady.channels[kFlow].stderr_),
                            W_to_kW(run.steady.channels[kPower].mean * scale),
                            W_to_kW(run.steady.channels[kPower].stderr_ * scale)};
    std::ofstream j(journal, std::ios::app);
    for (double v : key) j << format_number(v) << ",";
    j << format_number(out.Q_tph) << "," << format_number(out.Q_se_tph) << "," << format_number(out.P_kW) << ","
      << format_number(out.P_se_kW) << "\n";
    if (!j.flush()) throw IoFailure(journal + ": cannot write the calibration journal (disk full?)");
    (*cache)[key] = out;
    return out;
  };
}

namespace {

// The text of everything a bulk test reads (no commas: it is the journal's first column), so
// that a point which changes only the screw or the trough's floor reuses the run.
std::string pair_text(const PairProperties& p) {
  return format_number(p.restitution) + "/" + format_number(p.friction) + "/" + format_number(p.rolling_friction) + "/" +
         p.contact_model + "/" + p.rolling_model + "/" + format_number(p.rolling_damping) + "/" + p.cohesion_model + "/" +
         format_number(p.cohesion_energy_density_J_m3);
}

std::string material_text(const Material& m) {
  return format_number(m.density_kg_m3) + "/" + format_number(m.shear_modulus) + "/" + format_number(m.poisson);
}

// The heap test's radius and spread for the scenario's sizes (fixed or uniform; the container
// takes one radius).
void heap_radius(const SizeDistribution& sizes, const std::string& file, double* radius, double* spread) {
  if (sizes.kind == SizeDistribution::Kind::kFixed) {
    *radius = sizes.radius_m;
    *spread = 0.0;
  } else if (sizes.kind == SizeDistribution::Kind::kUniform) {
    *radius = 0.5 * (sizes.min_m + sizes.max_m);
    *spread = (sizes.max_m - sizes.min_m) / (sizes.max_m + sizes.min_m);
  } else {
    throw BadInput<std::runtime_error>(file + ": bulk targets run one radius or a uniform spread, not size classes");
  }
}

}  // namespace

BulkEvaluator bulk_evaluator(const ConveyorCalibrationSpec& spec, const std::string& journal, std::ostream& progress) {
  const std::string header = "material,value,se";
  auto cache = std::make_shared<std::map<std::string, BulkResult>>();
  std::size_t n = 0;
  if (std::ifstream in(journal); in) {
    for (std::string line; std::getline(in, line);) {
      if (++n == 1) {
        if (line != header)
          throw BadInput<std::runtime_error>(journal + ":1: not a bulk-test journal (columns " + line + ")");
        continue;
      }
      const std::size_t b = line.rfind(','), a = b == std::string::npos || b == 0 ? std::string::npos : line.rfind(',', b - 1);
      if (a == std::string::npos) continue;  // a line cut by a stop: run it again
      char* end = nullptr;
      const double v = std::strtod(line.c_str() + a + 1, &end);
      if (end != line.c_str() + b) continue;
      const double se = std::strtod(line.c_str() + b + 1, &end);
      if (end == line.c_str() + b + 1 || *end != '\0') continue;
      (*cache)[line.substr(0, a)] = BulkResult{v, se};
    }
  }
  if (n == 0) {
    std::ofstream out(journal);
    if (!(out << header << "\n")) throw IoFailure(journal + ": cannot write the bulk-test journal");
  }
  const toml::table scenario = tomlkeys::parse_file(spec.scenario);
  return [spec, journal, cache, scenario, &progress](const std::vector<double>& values, const BulkTarget& t) {
    const PeriodicSectionSpec s = periodic_section_from_file(with_values(scenario, spec, values), spec.scenario);
    const ConveyorMaterial& m = s.material;
    const PairProperties wall_pair = m.particle_trough.value_or(m.particle_wall);
    const int threads = spec.threads > 0 ? spec.threads : s.threads;
    double radius = 0.0, spread = 0.0;
    heap_radius(m.sizes, spec.scenario, &radius, &spread);
    const bool heap = t.test == BulkTarget::Test::kAngleOfRepose;
    if (!heap && spread > 0.0)
      throw BadInput<std::runtime_error>(spec.scenario + ": the bulk density target runs one radius, not a spread");
    std::string key = std::string(heap ? (t.measure == AngleMeasure::kCone ? "heap_cone" : "heap_line") : "container") +
                      ";particle " + material_text(m.particle) + ";r " + format_number(radius) + "/" +
                      format_number(spread) + ";pp " + pair_text(m.particle_particle) + ";wall " +
                      material_text(m.wall) + " " + pair_text(wall_pair) + ";n " + std::to_string(t.particles) +
                      ";seeds " + std::to_string(t.seeds) + ";threads " + std::to_string(threads);
    if (auto it = cache->find(key); it != cache->end()) return it->second;
    progress << "calibration " << bulk_target_name(t) << " test: " << t.particles << " spheres, " << t.seeds
             << (t.seeds == 1 ? " seed\n" : " seeds\n") << std::flush;
    std::vector<double> v;
    for (std::size_t k = 0; k < t.seeds; ++k) {
      if (heap) {
        HeapTestConfig h;
        h.particle = m.particle;
        h.wall = m.wall;
        h.radius_m = radius;
        h.radius_spread = spread;
        h.particle_particle = m.particle_particle;
        h.particle_floor = m.particle_particle;  // a bed of the material, as `auger-dem calibrate` runs it
        h.particles = t.particles;
        h.seed = static_cast<std::uint32_t>(k + 1);
        h.threads = threads;
        const HeapTestResult r = run_heap_test(h);
        v.push_back(t.measure == AngleMeasure::kCone ? r.angle_cone_deg : r.angle_deg);
      } else {
        ContainerFillConfig c;
        c.particle = m.particle;
        c.wall = m.wall;
        c.radius_m = radius;
        c.particle_particle = m.particle_particle;
        c.particle_wall = wall_pair;
        c.particles = t.particles;
        c.seed = k + 1;
        c.threads = threads;
        v.push_back(run_container_fill(c).bulk_density_kg_m3);
      }
    }
    BulkResult out;
    for (double x : v) out.value += x / static_cast<double>(v.size());
    if (v.size() > 1) {
      double var = 0.0;
      for (double x : v) var += square(x - out.value) / static_cast<double>(v.size() - 1);
      out.se = std::sqrt(var / static_cast<double>(v.size()));
    }
    std::ofstream j(journal, std::ios::app);
    j << key << "," << format_number(out.value) << "," << format_number(out.se) << "\n";
    if (!j.flush()) throw IoFailure(journal + ": cannot write the bulk-test journal (disk full?)");
    (*cache)[key] = out;
    return out;
  };
}

}  // namespace auger::dem
