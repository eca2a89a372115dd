// The geometry behind insertion, inlets and outlets (regions.hpp): box and annulus-sector regions
// (containment, volume, random points) and the fixed, uniform and discrete size distributions.
#include "auger/dem/regions/regions.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "auger/dem/errors.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {
constexpr double kTwoPi = 2.0 * kPi;

// The two unit directions normal to a cylinder region's axis: e1 (angle 0) and e2 (angle pi/2).
void frame(const Region& g, Vec3& e1, Vec3& e2) {
  e1 = g.reference;
  e2 = cross(g.axis, e1);
}
}  // namespace

Region Region::box(const Vec3& lo, const Vec3& hi) {
  if (!(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z))
    throw BadInput<std::invalid_argument>("box region: needs hi > lo on every axis");
  Region g;
  g.shape = Shape::kBox;
  g.lo = lo;
  g.hi = hi;
  return g;
}

Region Region::annulus(const Vec3& base, const Vec3& axis, double length_m, double r_inner_m, double r_outer_m,
                       double angle_begin_rad, double angle_end_rad, const Vec3& reference) {
  const double la = norm(axis);
  if (!(la > 0.0)) throw BadInput<std::invalid_argument>("annulus region: axis is zero");
  if (!(length_m > 0.0)) throw BadInput<std::invalid_argument>("annulus region: length must be > 0");
  if (!(r_inner_m >= 0.0 && r_outer_m > r_inner_m))
    throw BadInput<std::invalid_argument>("annulus region: needs 0 <= r_inner < r_outer");
  if (!(angle_end_rad > angle_begin_rad && angle_end_rad - angle_begin_rad <= kTwoPi + 1e-12))
    throw BadInput<std::invalid_argument>("annulus region: needs angle_begin < angle_end <= angle_begin + 2 pi");
  Region g;
  g.shape = Shape::kCylinder;
  g.base = base;
  g.axis = axis * (1.0 / la);
  Vec3 ref = reference - dot(reference, g.axis) * g.axis;
  if (norm(ref) < 1e-6) {  // reference along the axis: take any normal direction
    ref = std::abs(g.axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    ref -= dot(ref, g.axis) * g.axis;
  }
  g.reference = ref * (1.0 / norm(ref));
  g.length_m = length_m;
  g.r_inner_m = r_inner_m;
  g.r_outer_m = r_outer_m;
  g.angle_begin_rad = angle_begin_rad;
  g.angle_end_rad = angle_end_rad;
  return g;
}

bool Region::contains(const Vec3& x) const {
  if (shape == Shape::kBox)
    return x.x >= lo.x && x.x < hi.x && x.y >= lo.y && x.y < hi.y && x.z >= lo.z && x.z < hi.z;
  const Vec3 d = x - base;
  const double s = dot(d, axis);
  if (s < 0.0 || s >= length_m) return false;
  Vec3 e1, e2;
  frame(*this, e1, e2);
  const double a = dot(d, e1), b = dot(d, e2);
  const double r2 = a * a + b * b;
  if (r2 < r_inner_m * r_inner_m || r2 >= r_outer_m * r_outer_m) return false;
  if (angle_end_rad - angle_begin_rad >= kTwoPi) return true;
  double th = std::atan2(b, a) - angle_begin_rad;
  th -= kTwoPi * std::floor(th / kTwoPi);
  return th < angle_end_rad - angle_begin_rad;
}

bool Region::contains_sphere(const Vec3& x, double r, int free_axis) const {
  if (!contains(x)) return false;
  if (shape == Shape::kBox) {
    for (int k = 0; k < 3; ++k)
      if (k != free_axis && (x[k] - r < lo[k] || x[k] + r > hi[k])) return false;
    return true;
  }
  const Vec3 d = x - base;
  const double s = dot(d, axis);
  const bool axial_free = free_axis >= 0 && std::abs(axis[free_axis]) > 1.0 - 1e-12;
  if (!axial_free && (s - r < 0.0 || s + r > length_m)) return false;
  Vec3 e1, e2;
  frame(*this, e1, e2);
  const double a = dot(d, e1), b = dot(d, e2);
  const double rr = std::sqrt(a * a + b * b);
  if (rr - r < r_inner_m || rr + r > r_outer_m) return false;
  const double span = angle_end_rad - angle_begin_rad;
  if (span >= kTwoPi) return true;
  // Distance to the two flat ends of a partial sector.
  double th = std::atan2(b, a) - angle_begin_rad;
  th -= kTwoPi * std::floor(th / kTwoPi);
  auto edge = [&](double t) { return t < 0.5 * kPi ? rr * std::sin(t) : rr; };
  return edge(th) >= r && edge(span - th) >= r;
}

double Region::volume_m3() const {
  if (shape == Shape::kBox) return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  return 0.5 * (angle_end_rad - angle_begin_rad) * (r_outer_m * r_outer_m - r_inner_m * r_inner_m) * length_m;
}

Vec3 Region::sample(SplitMix64& rng) const {
  if (shape == Shape::kBox) {
    const double u = rng.uniform(), v = rng.uniform(), w = rng.uniform();
    return {lo.x + u * (hi.x - lo.x), lo.y + v * (hi.y - lo.y), lo.z + w * (hi.z - lo.z)};
  }
  const double s = rng.uniform() * length_m;
  const double ri2 = r_inner_m * r_inner_m;
  const double r = std::sqrt(ri2 + rng.uniform() * (r_outer_m * r_outer_m - ri2));  // uniform in area
  const double th = angle_begin_rad + rng.uniform() * (angle_end_rad - angle_begin_rad);
  Vec3 e1, e2;
  frame(*this, e1, e2);
  return base + s * axis + (r * std::cos(th)) * e1 + (r * std::sin(th)) * e2;
}

void Region::bounds(Vec3& lo_out, Vec3& hi_out) const {
  if (shape == Shape::kBox) {
    lo_out = lo;
    hi_out = hi;
    return;
  }
  const Vec3 end = base + length_m * axis;
  for (int k = 0; k < 3; ++k) {
    // Exact for an axis-aligned cylinder, conservative otherwise.
    const double ext = r_outer_m * std::sqrt(std::max(0.0, 1.0 - axis[k] * axis[k]));
    lo_out.at(k) = std::min(base[k], end[k]) - ext;
    hi_out.at(k) = std::max(base[k], end[k]) + ext;
  }
}

bool Region::spans(int k, double lo_m, double hi_m) const {
  if (k < 0 || k > 2) return false;
  if (shape == Shape::kBox) return lo[k] <= lo_m && hi[k] >= hi_m;
  return std::abs(axis[k]) > 1.0 - 1e-12 && length_m >= hi_m - lo_m &&
         std::min(base[k], base[k] + length_m * axis[k]) <= lo_m;
}

SizeDistribution SizeDistribution::fixed(double radius_m) {
  SizeDistribution d;
  d.kind = Kind::kFixed;
  d.radius_m = radius_m;
  d.validate();
  return d;
}

SizeDistribution SizeDistribution::uniform(double min_m, double max_m) {
  SizeDistribution d;
  d.kind = Kind::kUniform;
  d.min_m = min_m;
  d.max_m = max_m;
  d.validate();
  return d;
}

SizeDistribution SizeDistribution::discrete(std::vector<double> radii_m, std::vector<double> mass_fractions) {
  SizeDistribution d;
  d.kind = Kind::kDiscrete;
  d.radii_m = std::move(radii_m);
  d.mass_fractions = std::move(mass_fractions);
  d.validate();
  return d;
}

void SizeDistribution::validate() const {
  switch (kind) {
    case Kind::kFixed:
      if (!(radius_m > 0.0)) throw BadInput<std::invalid_argument>("size distribution: radius must be > 0");
      break;
    case Kind::kUniform:
      if (!(min_m > 0.0 && max_m >= min_m))
        throw BadInput<std::invalid_argument>("size distribution: needs 0 < min <= max");
      break;
    case Kind::kDiscrete: {
      if (radii_m.empty() || radii_m.size() != mass_fractions.size())
        throw BadInput<std::invalid_argument>("size distribution: needs as many mass fractions as radii (at least one)");
      double sum = 0.0;
      for (std::size_t k = 0; k < radii_m.size(); ++k) {
        if (!(radii_m[k] > 0.0)) throw BadInput<std::invalid_argument>("size distribution: radii must be > 0");
        if (!(mass_fractions[k] >= 0.0))
          throw BadInput<std::invalid_argument>("size distribution: mass fractions must be >= 0");
        sum += mass_fractions[k];
      }
      if (std::abs(sum - 1.0) > 1e-6)
        throw BadInput<std::invalid_argument>("size distribution: mass fractions sum to " + std::to_string(sum) + ", not 1");
      break;
    }
  }
}

double SizeDistribution::draw(SplitMix64& rng) const {
  switch (kind) {
    case Kind::kFixed: return radius_m;
    case Kind::kUniform: return min_m + rng.uniform() * (max_m - min_m);
    case Kind::kDiscrete: {
      // Number weights f_k / r_k^3 make the mass split as f_k.
      double total = 0.0;
      for (std::size_t k = 0; k < radii_m.size(); ++k) total += mass_fractions[k] / (radii_m[k] * radii_m[k] * radii_m[k]);
      double u = rng.uniform() * total;
      for (std::size_t k = 0; k < radii_m.size(); ++k) {
        u -= mass_fractions[k] / (radii_m[k] * radii_m[k] * radii_m[k]);
        if (u < 0.0) return radii_m[k];
      }
      for (std::size_t k = radii_m.size(); k-- > 0;)
        if (mass_fractions[k] > 0.0) return radii_m[k];
      return radii_m.back();
    }
  }
  return radius_m;
}

double SizeDistribution::smallest_m() const {
  switch (kind) {
    case Kind::kFixed: return radius_m;
    case Kind::kUniform: return min_m;
    case Kind::kDiscrete: return *std::min_element(radii_m.begin(), radii_m.end());
  }
  return radius_m;
}

double SizeDistribution::largest_m() const {
  switch (kind) {
    case Kind::kFixed: return radius_m;
    case Kind::kUniform: return max_m;
    case Kind::kDiscrete: return *std::max_element(radii_m.begin(), radii_m.end());
  }
  return radius_m;
}

}  // namespace auger::dem
