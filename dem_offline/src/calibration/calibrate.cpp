// Calibration on bulk tests (calibrate.hpp): the container fill, the search of rolling (and
// sliding) friction for a heap angle, and the report as JSON, Markdown and a plot. The conveyor's
// own flow and power are calibrate_conveyor.cpp's.
#include "auger/dem/calibration/calibrate.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "auger/dem/errors.hpp"
#include "auger/dem/regions/regions.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/estimator/plot.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {

// Steps until the rms speed is below the threshold (checked every 5 ms), within [min, max] s.
void settle(System& sys, double speed_m_s, double min_s, double max_s) {
  sys.initialize();  // fixes dt before it is read; a no-op after the first step
  const double t0 = sys.time_s();
  (void)run_steps(max_s, sys.dt_s(), "calibration: max_settle_s");
  const auto chunk = static_cast<std::uint64_t>(std::max(1.0, std::round(0.005 / sys.dt_s())));
  for (;;) {
    sys.step(chunk);
    const double t = sys.time_s() - t0;
    if (t >= max_s) break;
    if (t >= min_s && sys.rms_speed_m_s() < speed_m_s) break;
  }
}

double top_of(const Particles& p) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.x[i].z + p.radius[i]);
  return top;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

ContainerFillResult run_container_fill(const ContainerFillConfig& c) {
  if (c.particles < 10) throw BadInput<std::invalid_argument>("container fill: at least 10 particles");
  if (!(c.radius_m > 0.0)) throw BadInput<std::invalid_argument>("container fill: radius must be > 0");
  if (!(c.aspect > 0.0)) throw BadInput<std::invalid_argument>("container fill: aspect must be > 0");
  if (c.layers < 1) throw BadInput<std::invalid_argument>("container fill: at least one layer");
  if (!(c.layer_packing > 0.0 && c.layer_packing <= 0.4))
    throw BadInput<std::invalid_argument>("container fill: layer_packing must be in (0, 0.4]");
  if (!(c.clearance_diameters >= 0.0)) throw BadInput<std::invalid_argument>("container fill: clearance must be >= 0");
  auto log = [&](const std::string& s) {
    if (c.log) c.log(s);
  };
  const double r = c.radius_m, d = 2.0 * r;
  const double vp = 4.0 / 3.0 * kPi * r * r * r;
  const double rc = std::cbrt(static_cast<double>(c.particles) * vp / (0.6 * kPi * 2.0 * c.aspect));
  const double h_expected = 2.0 * rc * c.aspect;
  const double core_r = rc - c.clearance_diameters * d;
  if (core_r < d || h_expected < (2.0 * c.clearance_diameters + 2.0) * d) {
    std::ostringstream os;
    os << "container fill: " << c.particles << " spheres of radius " << r << " m leave no core "
       << c.clearance_diameters << " diameters from the walls (container radius " << rc << " m, fill about "
       << h_expected << " m): use more particles or a smaller clearance";
    throw BadInput<std::invalid_argument>(os.str());
  }

  MaterialTable mt;
  const MaterialIndex mp = mt.add(c.particle);
  const MaterialIndex mw = mt.add(c.wall);
  mt.set_pair(mp, mp, c.particle_particle);
  mt.set_pair(mp, mw, c.particle_wall);
  SystemConfig sc;
  sc.rayleigh_fraction = c.rayleigh_fraction;
  sc.threads = c.threads;
  sc.max_radius_m = r;
  System sys(std::move(mt), sc);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, mw, "floor"});
  sys.add_cylinder({{0, 0, 0}, {0, 0, 1}, rc, true, mw, "container"});

  // Pour in layers: each layer placed at rest just above the bed, falls and settles a little.
  std::size_t placed = 0;
  for (std::size_t k = 0; placed < c.particles; ++k) {
    const std::size_t left = c.particles - placed;
    const std::size_t n = k + 1 >= c.layers ? left : std::min(left, c.particles / c.layers);
    const double z0 = (placed == 0 ? 0.0 : top_of(sys.particles())) + 0.5 * r;
    const double len = static_cast<double>(n) * vp / (c.layer_packing * kPi * (rc - r) * (rc - r)) + 2.0 * d;
    InsertSpec spec;
    spec.region = Region::annulus({0, 0, z0}, {0, 0, 1}, len, 0.0, rc);
    spec.sizes = SizeDistribution::fixed(r);
    spec.material = mp;
    spec.count = n;
    spec.seed = c.seed * 1000003ull + k;
    const InsertReport ir = sys.insert(spec);
    if (ir.inserted == 0) {
      std::ostringstream os;
      os << "container fill: no room for layer " << k + 1 << " (" << n << " spheres in " << len << " m above z = " << z0
         << " m)";
      throw BadInput<std::runtime_error>(os.str());
    }
    placed += ir.inserted;
    settle(sys, c.settle_speed_m_s, 0.05, 0.4);
    std::ostringstream os;
    os << "fill: layer " << k + 1 << ": " << ir.inserted << " spheres (" << placed << " of " << c.particles
       << "), t = " << format_significant(sys.time_s(), 4) << " s";
    log(os.str());
    if (k > 10 * c.layers + 10) throw std::runtime_error("container fill: the layers do not take the particles");
  }
  settle(sys, c.settle_speed_m_s, c.min_settle_s, c.max_settle_s);

  const Particles& p = sys.particles();
  ContainerFillResult res;
  res.container_radius_m = rc;
  res.particles = p.size();
  res.inserted_mass_kg = sys.mass_ledger().added_kg;
  res.simulated_s = sys.time_s();
  res.steps = sys.steps();
  // Fill height: columns one diameter wide whose centre lies at least a radius inside the wall.
  const int nc = static_cast<int>(std::ceil(2.0 * rc / d));
  std::vector<double> col(static_cast<std::size_t>(nc) * static_cast<std::size_t>(nc), 0.0);
  auto cell = [&](double v) { return std::clamp(static_cast<int>((v + rc) / d), 0, nc - 1); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    double& h = col[static_cast<std::size_t>(cell(p.x[i].x)) * static_cast<std::size_t>(nc) +
                    static_cast<std::size_t>(cell(p.x[i].y))];
    h = std::max(h, p.x[i].z + p.radius[i]);
  }
  double hsum = 0.0;
  std::size_t hn = 0;
  for (int ix = 0; ix < nc; ++ix)
    for (int iy = 0; iy < nc; ++iy) {
      const double cx = -rc + (ix + 0.5) * d, cy = -rc + (iy + 0.5) * d;
      if (std::hypot(cx, cy) > rc - r) continue;
      hsum += col[static_cast<std::size_t>(ix) * static_cast<std::size_t>(nc) + static_cast<std::size_t>(iy)];
      ++hn;
    }
  res.fill_height_m = hn > 0 ? hsum / static_cast<double>(hn) : top_of(p);
  res.core_radius_m = core_r;
  res.core_z_lo_m = c.clearance_diameters * d;
  res.core_z_hi_m = res.fill_height_m - c.clearance_diameters * d;
  if (res.core_z_hi_m <= res.core_z_lo_m + d)
    throw BadInput<std::runtime_error>("container fill: the settled bed is too low for a core " +
                                       format_significant(c.clearance_diameters, 4) +
                                       " diameters from floor and surface");
  res.slab_m = d;
  res.slab_mass_kg.assign(static_cast<std::size_t>(std::ceil(top_of(p) / d)) + 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.x[i];
    res.total_mass_kg += p.mass[i];
    const auto s = static_cast<std::size_t>(std::max(0.0, x.z) / d);
    res.slab_mass_kg[std::min(s, res.slab_mass_kg.size() - 1)] += p.mass[i];
    if (std::hypot(x.x, x.y) < core_r && x.z >= res.core_z_lo_m && x.z < res.core_z_hi_m) res.core_mass_kg += p.mass[i];
  }
  const double core_v = kPi * core_r * core_r * (res.core_z_hi_m - res.core_z_lo_m);
  res.bulk_density_kg_m3 = res.core_mass_kg / core_v;
  res.solid_fraction = res.bulk_density_kg_m3 / c.particle.density_kg_m3;
  res.overall_bulk_density_kg_m3 = res.total_mass_kg / (kPi * rc * rc * res.fill_height_m);
  std::ostringstream os;
  os << "fill: " << p.size() << " spheres settled in a container of radius " << format_significant(rc, 4)
     << " m at t = " << format_significant(sys.time_s(), 4) << " s: fill height "
     << format_significant(res.fill_height_m, 4) << " m, bulk density (core) "
     << format_significant(res.bulk_density_kg_m3, 4) << " kg/m3 (solid fraction "
     << format_significant(res.solid_fraction, 3) << "), overall "
     << format_significant(res.overall_bulk_density_kg_m3, 4) << " kg/m3";
  log(os.str());
  return res;
}

// ---------------------------------------------------------------------------------------------

SearchResult search_angle(const SearchOptions& o, const HeapEvaluator& eval,
                          const std::function<void(const HeapEvaluation&, std::size_t)>& progress) {
  if (!(o.rolling_min >= 0.0 && o.rolling_min < o.rolling_max))
    throw BadInput<std::invalid_argument>("calibration: rolling friction bounds need 0 <= min < max");
  if (!(o.friction_min >= 0.0 && o.friction_min <= o.friction_max))
    throw BadInput<std::invalid_argument>("calibration: friction bounds need 0 <= min <= max");
  if (!(o.friction_start >= o.friction_min && o.friction_start <= o.friction_max))
    throw BadInput<std::invalid_argument>("calibration: start friction " + format_significant(o.friction_start, 4) +
                                          " outside [" + format_significant(o.friction_min, 4) + ", " +
                                          format_significant(o.friction_max, 4) + "]");
  if (o.grid < 2) throw BadInput<std::invalid_argument>("calibration: the grid needs at least 2 points");
  if (o.max_evaluations < 1) throw BadInput<std::invalid_argument>("calibration: the budget allows no evaluation");
  if (!(o.tolerance_deg > 0.0)) throw BadInput<std::invalid_argument>("calibration: tolerance must be > 0");
  if (!eval) throw std::invalid_argument("calibration: no evaluator");

  SearchResult res;
  auto done = [&](const std::string& why) {
    res.stop_reason = why;
    return res;
  };
  auto left = [&] { return res.evaluations.size() < o.max_evaluations; };
  auto hit = [&] {
    return !res.evaluations.empty() &&
           std::abs(res.evaluations[res.best].angle_deg - o.target_deg) <= o.tolerance_deg;
  };
  // One evaluation, clamped into the bounds; returns angle - target.
  auto f = [&](double mu, double mu_r, const char* stage) {
    mu = std::clamp(mu, o.friction_min, o.friction_max);
    mu_r = std::clamp(mu_r, o.rolling_min, o.rolling_max);
    HeapEvaluation e = eval(mu, mu_r);
    e.friction = mu;
    e.rolling_friction = mu_r;
    e.stage = stage;
    res.evaluations.push_back(e);
    const std::size_t i = res.evaluations.size() - 1;
    if (std::abs(e.angle_deg - o.target_deg) < std::abs(res.evaluations[res.best].angle_deg - o.target_deg))
      res.best = i;
    res.converged = hit();
    if (progress) progress(res.evaluations[i], i);
    return e.angle_deg - o.target_deg;
  };
  // Illinois false position on g in [a, b] with g(a) g(b) < 0 (Dowell and Jarratt 1971): the
  // retained end's value is halved when it is kept twice, so a curved g does not stall it.
  auto false_position = [&](double a, double fa, double b, double fb, const std::function<double(double)>& g) {
    int side = 0;
    while (left()) {
      if (std::abs(b - a) <= o.min_bracket)
        return done("bracket narrower than " + format_significant(o.min_bracket, 4));
      double x = (a * fb - b * fa) / (fb - fa);
      const double lo = std::min(a, b), hi = std::max(a, b);
      if (!std::isfinite(x) || x <= lo || x >= hi) x = 0.5 * (a + b);
      const double fx = g(x);
      if (hit()) return done("within tolerance");
      if (fx * fb > 0.0) {
        b = x;
        fb = fx;
        if (side == -1) fa *= 0.5;
        side = -1;
      } else {
        a = x;
        fa = fx;
        if (side == +1) fb *= 0.5;
        side = +1;
      }
    }
    return done("budget spent (" + std::to_string(o.max_evaluations) + " evaluations)");
  };

  const double mu0 = o.friction_start;
  std::vector<double> gx, gf;
  for (std::size_t i = 0; i < o.grid && left(); ++i) {
    const double x = o.rolling_min + (o.rolling_max - o.rolling_min) * static_cast<double>(i) /
                                         static_cast<double>(o.grid - 1);
    gx.push_back(x);
    gf.push_back(f(mu0, x, "grid"));
    if (hit()) return done("within tolerance on the grid");
  }
  for (std::size_t i = 0; i + 1 < gx.size(); ++i)
    if ((gf[i] < 0.0) != (gf[i + 1] < 0.0))
      return false_position(gx[i], gf[i], gx[i + 1], gf[i + 1], [&](double x) { return f(mu0, x, "rolling"); });
  if (gx.size() < o.grid) return done("budget spent on the grid (" + std::to_string(o.max_evaluations) + " evaluations)");

  // No bracket in mu_r: hold mu_r where the grid came closest, move mu to the helpful bound.
  const bool too_low = gf[0] < 0.0;
  std::size_t k = 0;
  for (std::size_t i = 1; i < gf.size(); ++i)
    if (std::abs(gf[i]) < std::abs(gf[k])) k = i;
  const double mu_r = gx[k];
  const double mu_b = too_low ? o.friction_max : o.friction_min;
  const std::string side = too_low ? "above" : "below";
  if (mu_b == mu0)
    return done("target " + side + " reach: mu_r in [" + format_significant(o.rolling_min, 4) + ", " +
                format_significant(o.rolling_max, 4) + "] at mu " + format_significant(mu0, 4) +
                " (the friction bound) cannot give it");
  if (!left()) return done("budget spent on the grid");
  const double fb = f(mu_b, mu_r, "friction");
  if (hit()) return done("within tolerance");
  if ((fb < 0.0) == too_low)
    return done("target " + side + " reach within the bounds: mu " + format_significant(mu_b, 4) + ", mu_r " +
                format_significant(mu_r, 4) + " gives " + format_significant(fb + o.target_deg, 4) + " deg");
  return false_position(mu0, gf[k], mu_b, fb, [&](double m) { return f(m, mu_r, "friction"); });
}

// ---------------------------------------------------------------------------------------------

HeapEvaluation evaluate_heap(const CalibrationConfig& cfg, double friction, double rolling_friction) {
  if (cfg.seeds < 1) throw BadInput<std::invalid_argument>("calibration: at least one seed");
  const auto t0 = std::chrono::steady_clock::now();
  HeapEvaluation e;
  e.friction = friction;
  e.rolling_friction = rolling_friction;
  for (std::size_t k = 0; k < cfg.seeds; ++k) {
    HeapTestConfig h = cfg.heap;
    h.seed = cfg.heap.seed + static_cast<std::uint32_t>(k);
    h.particle_particle.friction = friction;
    h.particle_particle.rolling_friction = rolling_friction;
    if (cfg.floor_bed) {
      h.particle_floor = h.particle_particle;
    } else {
      h.particle_floor.friction = cfg.wall_friction;
      h.particle_floor.rolling_friction = cfg.wall_rolling_friction;
    }
    h.log = {};
    HeapTestResult r = run_heap_test(h);
    if (r.spread_flat) ++e.collapsed;
    const double a = cfg.angle == AngleMeasure::kCone ? r.angle_cone_deg : r.angle_deg;
    e.seed_angles_deg.push_back(a);
    e.angle_line_deg += r.angle_deg;
    e.angle_cone_deg += r.angle_cone_deg;
    e.bulk_density_kg_m3 += r.bulk_density_kg_m3;
  }
  const double n = static_cast<double>(cfg.seeds);
  e.angle_line_deg /= n;
  e.angle_cone_deg /= n;
  e.bulk_density_kg_m3 /= n;
  e.angle_deg = cfg.angle == AngleMeasure::kCone ? e.angle_cone_deg : e.angle_line_deg;
  e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

namespace {

std::string describe(const HeapEvaluation& e) {
  std::ostringstream os;
  os << "mu " << format_significant(e.friction, 4) << ", mu_r " << format_significant(e.rolling_friction, 4)
     << ": angle " << format_significant(e.angle_deg, 3) << " deg (line " << format_significant(e.angle_line_deg, 3)
     << ", cone " << format_significant(e.angle_cone_deg, 3) << "), bulk density in the tube "
     << format_significant(e.bulk_density_kg_m3, 4) << " kg/m3, " << format_significant(e.wall_s, 3) << " s";
  if (e.collapsed > 0) os << " (" << e.collapsed << " seed(s): no heap, the bed spread flat)";
  return os.str();
}

}  // namespace

CalibrationReport run_calibration(const CalibrationConfig& cfg) {
  if (cfg.seeds < 1) throw BadInput<std::invalid_argument>("calibration: --seeds must be >= 1");
  if (cfg.budget < cfg.seeds)
    throw BadInput<std::invalid_argument>("calibration: a budget of " + std::to_string(cfg.budget) + " heap runs is less than " +
                                          std::to_string(cfg.seeds) + " seeds (one evaluation)");
  if (!(cfg.target_angle_deg > 0.0 && cfg.target_angle_deg < 90.0))
    throw BadInput<std::invalid_argument>("calibration: the target angle must be in (0, 90) deg");
  if (!(cfg.target_bulk_density_kg_m3 > 0.0))
    throw BadInput<std::invalid_argument>("calibration: the bulk density must be > 0");
  if (!(cfg.wall_friction >= 0.0 && cfg.wall_rolling_friction >= 0.0))
    throw BadInput<std::invalid_argument>("calibration: wall friction values must be >= 0");
  const auto t0 = std::chrono::steady_clock::now();
  auto log = [&](const std::string& s) {
    if (cfg.log) cfg.log(s);
  };
  CalibrationReport rep;
  rep.config = cfg;
  rep.config.log = {};
  rep.config.heap.log = {};
  rep.config.fill.log = {};
  SearchOptions so = cfg.search;
  so.target_deg = cfg.target_angle_deg;
  so.max_evaluations = cfg.budget / cfg.seeds;
  rep.config.search = so;
  {
    std::ostringstream os;
    os << "calibrate: target angle " << cfg.target_angle_deg << " deg ("
       << (cfg.angle == AngleMeasure::kCone ? "cone" : "line fit") << "), " << cfg.heap.particles << " spheres, "
       << cfg.seeds << " seed(s), up to " << so.max_evaluations << " evaluations";
    log(os.str());
  }
  rep.search = search_angle(
      so, [&](double mu, double mu_r) { return evaluate_heap(cfg, mu, mu_r); },
      [&](const HeapEvaluation& e, std::size_t i) {
        log("eval " + std::to_string(i + 1) + " [" + e.stage + "]: " + describe(e));
      });
  rep.heap_runs = rep.search.evaluations.size() * cfg.seeds;
  rep.fitted = rep.search.evaluations.at(rep.search.best);
  rep.angle_residual_deg = rep.fitted.angle_deg - cfg.target_angle_deg;
  log("search: " + rep.search.stop_reason + "; best " + describe(rep.fitted));
  if (cfg.evaluate_table3) {
    rep.table3 = evaluate_heap(cfg, 0.25, 0.1);
    rep.table3.stage = "table3";
    rep.has_table3 = true;
    rep.heap_runs += cfg.seeds;
    log("Table 3: " + describe(rep.table3));
  }
  double bulk = rep.fitted.bulk_density_kg_m3;  // the heap tube's when no fill is run
  if (cfg.fill.particles > 0) {
    ContainerFillConfig fc = cfg.fill;
    fc.particle = cfg.heap.particle;
    fc.radius_m = cfg.heap.radius_m;
    fc.threads = cfg.heap.threads;
    fc.particle_particle = cfg.heap.particle_particle;
    fc.particle_wall.friction = cfg.wall_friction;
    fc.particle_wall.rolling_friction = cfg.wall_rolling_friction;
    fc.log = cfg.log;
    fc.particle_particle.friction = rep.fitted.friction;
    fc.particle_particle.rolling_friction = rep.fitted.rolling_friction;
    rep.fill_fitted = run_container_fill(fc);
    if (cfg.evaluate_table3) {
      fc.particle_particle.friction = 0.25;
      fc.particle_particle.rolling_friction = 0.1;
      rep.fill_table3 = run_container_fill(fc);
    }
    rep.has_fill = true;
    bulk = rep.fill_fitted.bulk_density_kg_m3;
  }
  rep.bulk_residual_kg_m3 = bulk - cfg.target_bulk_density_kg_m3;
  rep.fitted_particle_density_kg_m3 = cfg.heap.particle.density_kg_m3 * cfg.target_bulk_density_kg_m3 / bulk;
  rep.fitted_solid_fraction = bulk / cfg.heap.particle.density_kg_m3;
  rep.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

// ---------------------------------------------------------------------------------------------

namespace {

nlohmann::ordered_json json_eval(const HeapEvaluation& e) {
  return {{"stage", e.stage},
          {"friction", e.friction},
          {"rolling_friction", e.rolling_friction},
          {"angle_deg", e.angle_deg},
          {"angle_line_deg", e.angle_line_deg},
          {"angle_cone_deg", e.angle_cone_deg},
          {"bulk_density_tube_kg_m3", e.bulk_density_kg_m3},
          {"collapsed_seeds", e.collapsed},
          {"seed_angles_deg", e.seed_angles_deg},
          {"wall_s", e.wall_s}};
}

nlohmann::ordered_json json_fill(const ContainerFillResult& f) {
  return {{"particles", f.particles},
          {"container_radius_m", f.container_radius_m},
          {"fill_height_m", f.fill_height_m},
          {"total_mass_kg", f.total_mass_kg},
          {"bulk_density_kg_m3", f.bulk_density_kg_m3},
          {"solid_fraction", f.solid_fraction},
          {"overall_bulk_density_kg_m3", f.overall_bulk_density_kg_m3},
          {"core_radius_m", f.core_radius_m},
          {"core_z_m", {f.core_z_lo_m, f.core_z_hi_m}},
          {"simulated_s", f.simulated_s}};
}

const char* measure_name(AngleMeasure m) { return m == AngleMeasure::kCone ? "cone" : "line"; }

}  // namespace

void write_calibration_json(const CalibrationReport& r, std::ostream& out) {
  const CalibrationConfig& c = r.config;
  const SearchOptions& s = c.search;
  nlohmann::ordered_json j;
  j["targets"] = {{"angle_deg", c.target_angle_deg},
                  {"bulk_density_kg_m3", c.target_bulk_density_kg_m3},
                  {"wall_friction", c.wall_friction},
                  {"wall_rolling_friction", c.wall_rolling_friction}};
  j["options"] = {{"particles", c.heap.particles},
                  {"radius_m", c.heap.radius_m},
                  {"particle_density_kg_m3", c.heap.particle.density_kg_m3},
                  {"seeds", c.seeds},
                  {"budget", c.budget},
                  {"angle_measure", measure_name(c.angle)},
                  {"floor", c.floor_bed ? "bed" : "wall"},
                  {"tolerance_deg", s.tolerance_deg},
                  {"friction_start", s.friction_start},
                  {"friction_bounds", {s.friction_min, s.friction_max}},
                  {"rolling_bounds", {s.rolling_min, s.rolling_max}},
                  {"grid", s.grid},
                  {"fill_particles", c.fill.particles}};
  j["evaluations"] = nlohmann::ordered_json::array();
  for (const HeapEvaluation& e : r.search.evaluations) j["evaluations"].push_back(json_eval(e));
  j["converged"] = r.search.converged;
  j["stop_reason"] = r.search.stop_reason;
  j["fitted"] = {{"friction", r.fitted.friction},
                 {"rolling_friction", r.fitted.rolling_friction},
                 {"angle_deg", r.fitted.angle_deg},
                 {"bulk_density_kg_m3", r.has_fill ? r.fill_fitted.bulk_density_kg_m3 : r.fitted.bulk_density_kg_m3},
                 {"solid_fraction", r.fitted_solid_fraction},
                 {"particle_density_for_target_bulk_kg_m3", r.fitted_particle_density_kg_m3}};
  j["residual"] = {{"angle_deg", r.angle_residual_deg},
                   {"bulk_density_kg_m3", r.bulk_residual_kg_m3},
                   {"bulk_density_fraction", r.bulk_residual_kg_m3 / c.target_bulk_density_kg_m3}};
  j["table3"] = r.has_table3 ? json_eval(r.table3) : nlohmann::ordered_json(nullptr);
  j["fill_fitted"] = r.has_fill ? json_fill(r.fill_fitted) : nlohmann::ordered_json(nullptr);
  j["fill_table3"] = r.has_fill && r.has_table3 ? json_fill(r.fill_table3) : nlohmann::ordered_json(nullptr);
  j["heap_runs"] = r.heap_runs;
  j["wall_s"] = r.wall_s;
  out << j.dump(2) << "\n";  // non-finite numbers have no JSON form: dump writes them as null
}

void write_calibration_markdown(const CalibrationReport& r, std::ostream& out, const std::string& plot_png) {
  const CalibrationConfig& c = r.config;
  const SearchOptions& s = c.search;
  const double bulk_fit = r.has_fill ? r.fill_fitted.bulk_density_kg_m3 : r.fitted.bulk_density_kg_m3;
  const char* bulk_src = r.has_fill ? "container fill, core" : "heap test tube";
  out << "# Calibration: angle of repose and bulk density\n\n"
      << "Targets (paper Table 2): angle of repose " << format_significant(c.target_angle_deg, 4)
      << " deg, bulk density " << format_significant(c.target_bulk_density_kg_m3, 4) << " kg/m3, wall friction "
      << format_significant(c.wall_friction, 4) << ".\n\n"
      << "Heap test: lifted cylinder (`run_heap_test`), " << c.heap.particles << " spheres of radius "
      << format_significant(c.heap.radius_m * 1e3, 4) << " mm, particle density "
      << format_significant(c.heap.particle.density_kg_m3, 4) << " kg/m3, " << c.seeds
      << " seed(s) per evaluation, floor " << (c.floor_bed ? "a bed of the particle material" : "steel")
      << ", matched angle: " << (c.angle == AngleMeasure::kCone ? "cone atan(H/R_b)" : "line fit of the flank")
      << ". Search: mu_r grid of " << s.grid << " over [" << format_significant(s.rolling_min, 4) << ", "
      << format_significant(s.rolling_max, 4) << "] at mu " << format_significant(s.friction_start, 4)
      << ", then false position; mu in [" << format_significant(s.friction_min, 4) << ", "
      << format_significant(s.friction_max, 4) << "]; tolerance " << format_significant(s.tolerance_deg, 4) << " deg; "
      << s.max_evaluations << " evaluations allowed.\n\n"
      << "| # | stage | mu | mu_r | angle (deg) | line fit | cone | bulk density in tube (kg/m3) | wall (s) |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  auto row = [&](const std::string& id, const HeapEvaluation& e) {
    out << "| " << id << " | " << e.stage << " | " << format_significant(e.friction, 4) << " | "
        << format_significant(e.rolling_friction, 4) << " | " << format_significant(e.angle_deg, 3) << " | "
        << format_significant(e.angle_line_deg, 3) << " | " << format_significant(e.angle_cone_deg, 3) << " | "
        << format_significant(e.bulk_density_kg_m3, 4) << " | " << format_significant(e.wall_s, 3) << " |\n";
  };
  for (std::size_t i = 0; i < r.search.evaluations.size(); ++i) row(std::to_string(i + 1), r.search.evaluations[i]);
  if (r.has_table3) row("T3", r.table3);
  out << "\nSearch ended: " << r.search.stop_reason << ".\n\n";
  if (!plot_png.empty()) out << "![angle against mu_r](" << plot_png << ")\n\n";
  out << "## Result\n\n| | mu | mu_r | angle (deg) | bulk density (kg/m3, " << bulk_src << ") | solid fraction |\n"
      << "| --- | --- | --- | --- | --- | --- |\n"
      << "| target | | | " << format_significant(c.target_angle_deg, 4) << " | "
      << format_significant(c.target_bulk_density_kg_m3, 4) << " | "
      << format_significant(c.target_bulk_density_kg_m3 / c.heap.particle.density_kg_m3, 3) << " |\n"
      << "| fitted | " << format_significant(r.fitted.friction, 4) << " | "
      << format_significant(r.fitted.rolling_friction, 4) << " | " << format_significant(r.fitted.angle_deg, 3) << " | "
      << format_significant(bulk_fit, 4) << " | " << format_significant(r.fitted_solid_fraction, 3) << " |\n";
  if (r.has_table3) {
    const double b3 = r.has_fill ? r.fill_table3.bulk_density_kg_m3 : r.table3.bulk_density_kg_m3;
    out << "| Table 3 | 0.25 | 0.1 | " << format_significant(r.table3.angle_deg, 3) << " | "
        << format_significant(b3, 4) << " | " << format_significant(b3 / c.heap.particle.density_kg_m3, 3) << " |\n";
  }
  out << "\n## What is left of the mismatch\n\n"
      << "- Angle: " << format_significant(r.fitted.angle_deg, 3) << " deg against "
      << format_significant(c.target_angle_deg, 4) << " deg, residual " << format_significant(r.angle_residual_deg, 2)
      << " deg"
      << (r.search.converged ? " (within the tolerance)."
                             : " (NOT within the tolerance: " + r.search.stop_reason + ").")
      << "\n- Bulk density: " << format_significant(bulk_fit, 4) << " kg/m3 against "
      << format_significant(c.target_bulk_density_kg_m3, 4) << " kg/m3, residual "
      << format_significant(r.bulk_residual_kg_m3, 3) << " kg/m3 ("
      << format_significant(100.0 * r.bulk_residual_kg_m3 / c.target_bulk_density_kg_m3, 3)
      << " %) at particle density " << format_significant(c.heap.particle.density_kg_m3, 4)
      << " kg/m3. Friction and rolling resistance move the packing of "
      << "monodisperse spheres only between a solid fraction of about 0.55 and 0.64; the lever for the bulk density "
      << "is the particle density: " << format_significant(r.fitted_particle_density_kg_m3, 4)
      << " kg/m3 would give the target at the fitted packing (solid fraction "
      << format_significant(r.fitted_solid_fraction, 3)
      << "). The paper's 1675 kg/m3 against 1050 kg/m3 implies a solid fraction of "
      << format_significant(c.target_bulk_density_kg_m3 / c.heap.particle.density_kg_m3, 3) << ".\n"
      << "- The angle depends on the protocol (lift speed, floor, tube friction) and, at " << c.heap.particles
      << " spheres, on the heap's few layers; one target (the angle) does not fix two parameters: other (mu, mu_r) "
      << "pairs give the same angle.\n";
  out << "\nHeap runs: " << r.heap_runs << ", wall time " << format_significant(r.wall_s, 4) << " s.\n";
}

void plot_calibration(const CalibrationReport& r, const std::string& png_path) {
  // One point set per friction value, labelled with the evaluation number.
  std::map<double, std::vector<std::size_t>> by_mu;
  for (std::size_t i = 0; i < r.search.evaluations.size(); ++i) by_mu[r.search.evaluations[i].friction].push_back(i);
  std::ostringstream gp;
  gp << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n  set terminal pngcairo noenhanced font 'sans,10' size 800,560\n"
     << "} else {\n  set terminal png noenhanced size 800,560\n}\nset output '";
  for (char ch : png_path) gp << (ch == '\'' ? std::string("''") : std::string(1, ch));
  gp << "'\n";
  std::size_t k = 0;
  for (const auto& [mu, idx] : by_mu) {
    gp << "$M" << k++ << " << EOD\n";
    for (std::size_t i : idx) {
      const HeapEvaluation& e = r.search.evaluations[i];
      gp << format_significant(e.rolling_friction, 9) << " " << format_significant(e.angle_deg, 9) << " " << i + 1
         << "\n";
    }
    gp << "EOD\n";
  }
  gp << "$T << EOD\n";
  if (r.has_table3)
    gp << format_significant(r.table3.rolling_friction, 9) << " " << format_significant(r.table3.angle_deg, 9) << "\n";
  gp << "EOD\n";
  gp << "set title 'Heap test: angle of repose against rolling resistance (" << r.config.heap.particles
     << " spheres)'\nset xlabel 'rolling resistance mu_r (particle-particle)'\nset ylabel 'angle of repose (deg)'\n"
     << "set grid\nset key right bottom box opaque\nset offsets 0.02, 0.02, 2, 2\n";
  gp << "plot " << format_significant(r.config.target_angle_deg, 9) << " with lines dt 2 lc rgb 'black' title 'target "
     << format_significant(r.config.target_angle_deg, 4) << " deg'";
  k = 0;
  for (const auto& [mu, idx] : by_mu) {
    gp << ", $M" << k << " using 1:2 with points pt 7 ps 1.3 title 'mu " << format_significant(mu, 4) << "', $M" << k
       << " using 1:2:3 with labels offset 0.8,0.8 notitle";
    ++k;
  }
  if (r.has_table3) gp << ", $T using 1:2 with points pt 5 ps 1.5 lc rgb 'red' title 'Table 3 (mu 0.25, mu_r 0.1)'";
  gp << "\n";
  run_gnuplot(gp.str(), "calibration plot " + png_path);
}

}  // namespace auger::dem
