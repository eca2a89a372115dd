// The lifted-cylinder heap test (heap_test.hpp): random placement without overlap, settling, the
// tube lifted away, and the angle of repose read from the heap's ring-by-ring surface profile.
#include "auger/dem/calibration/heap_test.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "auger/dem/errors.hpp"
#include "auger/dem/core/run_limits.hpp"
#include "auger/dem/core/system.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {

// Uniform in [0, 1) from the raw generator: the same numbers on every standard library.
double uniform(std::mt19937& rng) { return static_cast<double>(rng()) * (1.0 / 4294967296.0); }

// Random sequential addition in a cylinder r < rc, z in [0, h]: no two spheres overlap.
void place(std::size_t n, double rc, double h, const HeapTestConfig& c, std::mt19937& rng, std::vector<Vec3>& x,
           std::vector<double>& rad) {
  const double rmax = c.radius_m * (1.0 + c.radius_spread);
  const double cell = 2.0 * rmax;
  const int nxy = static_cast<int>(std::ceil(2.0 * rc / cell)) + 1;
  const int nz = static_cast<int>(std::ceil(h / cell)) + 1;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nxy) * nxy * nz);
  auto index = [&](double v, double lo, int cells) {
    return std::min(std::max(static_cast<int>((v - lo) / cell), 0), cells - 1);
  };
  const std::size_t max_tries = 1000 * n + 10000;
  std::size_t tries = 0;
  while (x.size() < n) {
    if (++tries > max_tries) {
      std::ostringstream os;
      os << "heap test: placed only " << x.size() << " of " << n << " spheres in the tube (radius " << rc
         << " m, height " << h << " m)";
      throw BadInput<std::runtime_error>(os.str());
    }
    const double r = c.radius_m * (1.0 + c.radius_spread * (2.0 * uniform(rng) - 1.0));
    const double a = 2.0 * kPi * uniform(rng);
    const double q = (rc - r) * std::sqrt(uniform(rng));
    const Vec3 p{q * std::cos(a), q * std::sin(a), r + (h - 2.0 * r) * uniform(rng)};
    const int ix = index(p.x, -rc, nxy), iy = index(p.y, -rc, nxy), iz = index(p.z, 0.0, nz);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
          if (jx < 0 || jy < 0 || jz < 0 || jx >= nxy || jy >= nxy || jz >= nz) continue;
          for (std::uint32_t k : grid[(static_cast<std::size_t>(jx) * nxy + jy) * nz + jz]) {
            const double s = r + rad[k];
            if (norm2(x[k] - p) < s * s) { free = false; break; }
          }
        }
    if (!free) continue;
    grid[(static_cast<std::size_t>(ix) * nxy + iy) * nz + iz].push_back(static_cast<std::uint32_t>(x.size()));
    x.push_back(p);
    rad.push_back(r);
  }
}

// Steps until the rms speed is below the threshold (checked every 5 ms), within [min, max] s.
void settle(System& sys, const HeapTestConfig& c) {
  const double t0 = sys.time_s();
  (void)run_steps(c.max_settle_s, sys.dt_s(), "heap test: max_settle_s");
  const auto chunk = static_cast<std::uint64_t>(std::max(1.0, std::round(0.005 / sys.dt_s())));
  for (;;) {
    sys.step(chunk);
    const double t = sys.time_s() - t0;
    if (t >= c.max_settle_s) break;
    if (t >= c.min_settle_s && sys.rms_speed_m_s() < c.settle_speed_m_s) break;
  }
}

double top_of(const Particles& p) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.x[i].z + p.radius[i]);
  return top;
}

}  // namespace

HeapTestResult measure_heap(const std::vector<Vec3>& centres, const std::vector<double>& radii, double ring_m) {
  if (!(ring_m > 0.0)) throw BadInput<std::invalid_argument>("heap profile: ring width must be > 0");
  constexpr int kSectors = 8;
  double rmax = 0.0;
  for (const Vec3& x : centres) rmax = std::max(rmax, std::hypot(x.x, x.y));
  const auto nring = static_cast<std::size_t>(rmax / ring_m) + 1;
  std::vector<double> cell(nring * kSectors, 0.0);
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const Vec3& x = centres[i];
    const auto k = static_cast<std::size_t>(std::hypot(x.x, x.y) / ring_m);
    int s = 0;
    if (k > 0) {
      const double a = std::atan2(x.y, x.x) + kPi;  // [0, 2 pi]
      s = std::min(kSectors - 1, static_cast<int>(a / (2.0 * kPi) * kSectors));
    }
    double& h = cell[k * kSectors + static_cast<std::size_t>(s)];
    h = std::max(h, x.z + radii[i]);
  }
  HeapTestResult r;
  double mean_d = 0.0;
  for (double q : radii) mean_d += 2.0 * q;
  mean_d /= static_cast<double>(std::max<std::size_t>(1, radii.size()));
  for (std::size_t k = 0; k < nring; ++k) {
    double h = cell[k * kSectors];
    if (k > 0) {
      double v[kSectors];
      std::copy(cell.begin() + static_cast<std::ptrdiff_t>(k * kSectors),
                cell.begin() + static_cast<std::ptrdiff_t>((k + 1) * kSectors), v);
      std::sort(v, v + kSectors);
      h = 0.5 * (v[kSectors / 2 - 1] + v[kSectors / 2]);
    }
    r.profile.emplace_back(k == 0 ? 0.0 : (static_cast<double>(k) + 0.5) * ring_m, h);
  }
  r.height_m = r.profile.empty() ? 0.0 : r.profile[0].second;
  r.base_radius_m = static_cast<double>(nring) * ring_m;
  for (std::size_t k = 1; k < r.profile.size(); ++k)
    if (r.profile[k].second < mean_d) {
      r.base_radius_m = static_cast<double>(k) * ring_m;
      break;
    }
  r.angle_cone_deg = std::atan2(r.height_m, r.base_radius_m) * 180.0 / kPi;
  // Least-squares line through the flank: 20-80 % of the height.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::size_t m = 0;
  for (std::size_t k = 1; k < r.profile.size(); ++k) {
    const auto [x, y] = r.profile[k];
    if (y < 0.2 * r.height_m || y > 0.8 * r.height_m) continue;
    if (r.profile[k].first > r.base_radius_m) break;
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    ++m;
  }
  r.fit_points = m;
  const double den = static_cast<double>(m) * sxx - sx * sx;
  if (m >= 2 && den > 0.0) {
    const double slope = (static_cast<double>(m) * sxy - sx * sy) / den;
    r.angle_deg = std::atan(std::max(0.0, -slope)) * 180.0 / kPi;
  } else {
    r.angle_deg = r.angle_cone_deg;
  }
  // A bed one or two layers deep has no flank: its "cone" is the centre column over the first
  // ring (atan(1.3 d / d) = 52 deg for a monolayer), so it counts as no heap.
  if (r.height_m < 2.0 * mean_d || r.base_radius_m < 3.0 * mean_d) {
    r.spread_flat = true;
    r.angle_deg = 0.0;
    r.angle_cone_deg = 0.0;
  }
  return r;
}

HeapTestResult run_heap_test(const HeapTestConfig& c) {
  if (c.particles < 10) throw BadInput<std::invalid_argument>("heap test: at least 10 particles");
  if (!(c.radius_m > 0.0)) throw BadInput<std::invalid_argument>("heap test: radius must be > 0");
  if (!(c.radius_spread >= 0.0 && c.radius_spread < 0.5))
    throw BadInput<std::invalid_argument>("heap test: radius_spread must be in [0, 0.5)");
  if (!(c.column_aspect > 0.0)) throw BadInput<std::invalid_argument>("heap test: column_aspect must be > 0");
  if (!(c.lift_speed_m_s > 0.0)) throw BadInput<std::invalid_argument>("heap test: lift speed must be > 0");
  auto log = [&](const std::string& s) {
    if (c.log) c.log(s);
  };
  // Tube radius for the wanted settled aspect, then the fill height at a loose packing.
  const double vp = 4.0 / 3.0 * kPi * c.radius_m * c.radius_m * c.radius_m * (1.0 + c.radius_spread * c.radius_spread);
  const double vsolid = static_cast<double>(c.particles) * vp;
  const double rc = std::cbrt(vsolid / (0.6 * kPi * 2.0 * c.column_aspect));
  const double h_fill = vsolid / (0.3 * kPi * (rc - c.radius_m) * (rc - c.radius_m)) + 2.0 * c.radius_m;
  std::mt19937 rng(c.seed);
  std::vector<Vec3> x;
  std::vector<double> rad;
  x.reserve(c.particles);
  rad.reserve(c.particles);
  place(c.particles, rc, h_fill, c, rng, x, rad);

  MaterialTable mt;
  const MaterialIndex mp = mt.add(c.particle);
  Material floor = c.wall, tube = c.wall;
  floor.name += " floor";
  tube.name += " tube";
  const MaterialIndex mf = mt.add(floor);
  const MaterialIndex mtube = mt.add(tube);
  mt.set_pair(mp, mp, c.particle_particle);
  mt.set_pair(mp, mf, c.particle_floor);
  mt.set_pair(mp, mtube, c.particle_tube);
  SystemConfig sc;
  sc.rayleigh_fraction = c.rayleigh_fraction;
  sc.threads = c.threads;
  System sys(std::move(mt), sc);
  sys.add_plane({{0, 0, 0}, {0, 0, 1}, mf, "floor"});
  const std::size_t tube_wall = sys.add_cylinder({{0, 0, 0}, {0, 0, 1}, rc, true, mtube, "tube"});
  for (std::size_t i = 0; i < x.size(); ++i) sys.add_particle(x[i], {}, rad[i], mp);
  sys.initialize();

  HeapTestResult res;
  res.tube_radius_m = rc;
  settle(sys, c);
  const Particles& p = sys.particles();
  res.column_height_m = top_of(p);
  {
    double m = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.x[i].z < 0.5 * res.column_height_m) m += p.mass[i];
    res.bulk_density_kg_m3 = m / (kPi * rc * rc * 0.5 * res.column_height_m);
  }
  {
    std::ostringstream os;
    os << "heap: " << c.particles << " spheres settled in the tube (radius " << rc << " m) at t = " << sys.time_s()
       << " s: column " << res.column_height_m << " m, bulk density " << res.bulk_density_kg_m3 << " kg/m3";
    log(os.str());
  }
  // Lift: the tube's lower edge rises; every 10 steps is smooth enough (under 0.03 mm at 0.1 m/s).
  const double t_lift = sys.time_s();
  while (true) {
    const double edge = c.lift_speed_m_s * (sys.time_s() - t_lift);
    if (edge > top_of(p) + c.radius_m) break;
    sys.set_cylinder_start(tube_wall, edge);
    sys.step(10);
  }
  sys.set_wall_enabled(tube_wall, false);
  {
    std::ostringstream os;
    os << "heap: tube lifted off at t = " << sys.time_s() << " s";
    log(os.str());
  }
  settle(sys, c);
  double mean_r = 0.0;
  for (double q : p.radius) mean_r += q;
  mean_r /= static_cast<double>(p.size());
  const HeapTestResult prof = measure_heap(p.x, p.radius, 2.0 * mean_r);
  res.angle_deg = prof.angle_deg;
  res.angle_cone_deg = prof.angle_cone_deg;
  res.height_m = prof.height_m;
  res.base_radius_m = prof.base_radius_m;
  res.fit_points = prof.fit_points;
  res.profile = prof.profile;
  res.simulated_s = sys.time_s();
  res.steps = sys.steps();
  {
    std::ostringstream os;
    os << "heap: settled at t = " << sys.time_s() << " s (rms speed " << sys.rms_speed_m_s() << " m/s): angle "
       << res.angle_deg << " deg (" << res.fit_points << " rings), cone " << res.angle_cone_deg << " deg, height "
       << res.height_m << " m, base radius " << res.base_radius_m << " m";
    log(os.str());
  }
  return res;
}

}  // namespace auger::dem
