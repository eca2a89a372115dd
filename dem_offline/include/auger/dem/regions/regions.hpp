#pragma once
/// Regions of the DEM system: where particles are inserted (inlets), where they leave
/// (outlets), planes that count the mass crossing them, and what is tallied for each.
/// System::insert, add_inlet, add_outlet and add_flow_plane (system.hpp) use these.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

/// A small, fast generator whose whole state is one 64-bit word (SplitMix64, Steele, Lea and
/// Flood 2014), so that a checkpoint can store it.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed = 0) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  std::uint64_t state() const { return state_; }
  void set_state(std::uint64_t s) { state_ = s; }

 private:
  std::uint64_t state_;
};

/// A region of space: an axis-aligned box, or a (partial) cylinder or annulus about an axis.
/// Along a periodic axis a region must lie inside the period.
struct Region {
  enum class Shape : std::uint8_t { kBox, kCylinder };
  Shape shape = Shape::kBox;
  // Box.
  Vec3 lo, hi;  ///< corners, m
  // Cylinder / annulus sector: points p with 0 <= (p - base) . axis < length_m, radius from
  // the axis in [r_inner_m, r_outer_m), angle about the axis in [angle_begin_rad, angle_end_rad)
  // measured from `reference` (a direction normal to the axis, right-handed about it).
  Vec3 base;
  Vec3 axis{1, 0, 0};
  Vec3 reference{0, 1, 0};
  double length_m = 0.0;
  double r_inner_m = 0.0;
  double r_outer_m = 0.0;
  double angle_begin_rad = 0.0;
  double angle_end_rad = 6.283185307179586;

  /// A box with corners lo < hi (m).
  static Region box(const Vec3& lo, const Vec3& hi);
  /// An annulus sector about `axis` through `base` (r_inner 0: a cylinder). `reference` is
  /// projected normal to the axis; the default angles give the full ring. Throws on bad sizes.
  static Region annulus(const Vec3& base, const Vec3& axis, double length_m, double r_inner_m, double r_outer_m,
                        double angle_begin_rad = 0.0, double angle_end_rad = 6.283185307179586,
                        const Vec3& reference = Vec3{0, 1, 0});

  /// Whether point x (m) lies inside. O(1).
  bool contains(const Vec3& x) const;
  /// Whether a sphere of radius r (m) at x lies inside; `free_axis` (0..2, or -1) is a
  /// coordinate axis along which the sphere may stick out (a region spanning the period).
  bool contains_sphere(const Vec3& x, double r_m, int free_axis = -1) const;
  /// Volume, m^3.
  double volume_m3() const;
  /// A point uniformly distributed in the region.
  Vec3 sample(SplitMix64& rng) const;
  /// Axis-aligned bounds.
  void bounds(Vec3& lo_out, Vec3& hi_out) const;
  /// Whether the region covers [lo, hi) along coordinate axis k entirely (m).
  bool spans(int k, double lo_m, double hi_m) const;
};

/// Particle radii for insertion.
struct SizeDistribution {
  enum class Kind : std::uint8_t { kFixed, kUniform, kDiscrete };
  Kind kind = Kind::kFixed;
  double radius_m = 0.003;  ///< kFixed
  double min_m = 0.0, max_m = 0.0;  ///< kUniform: radius uniform in [min, max] (number-weighted)
  std::vector<double> radii_m;         ///< kDiscrete: the classes
  std::vector<double> mass_fractions;  ///< kDiscrete: share of the inserted mass per class (sums to 1)

  static SizeDistribution fixed(double radius_m);
  static SizeDistribution uniform(double min_m, double max_m);
  /// Classes drawn with number probability proportional to fraction / r^3, so that the
  /// inserted mass splits as `mass_fractions` (same density). Throws on bad input.
  static SizeDistribution discrete(std::vector<double> radii_m, std::vector<double> mass_fractions);

  double draw(SplitMix64& rng) const;
  double smallest_m() const;
  double largest_m() const;
  /// Throws std::invalid_argument on bad values.
  void validate() const;
};

/// A one-shot insertion: spheres at random non-overlapping positions inside `region` (whole
/// spheres inside, except along a periodic axis the region spans), clear of existing
/// particles, walls and meshes, until the first target set (> 0) is reached without passing
/// it: `count` particles, `mass_kg` inserted, or a solids fraction `packing_fraction` of the
/// region (the volume of all particles whose centre lies in it, those there before included,
/// over the region's volume). Deterministic for a given seed and system state.
struct InsertSpec {
  Region region;
  SizeDistribution sizes;
  MaterialIndex material = 0;
  Vec3 velocity_m_s;
  std::size_t count = 0;
  double mass_kg = 0.0;
  double packing_fraction = 0.0;
  std::uint64_t seed = 1;
  /// Failed random positions in a row, for one particle, before insertion stops.
  int max_attempts = 2000;
  double gap_m = 0.0;  ///< extra clearance to particles and walls, m
  /// Optional: returns true for a position a sphere of radius r may not take (e.g. inside
  /// a mesh that is not a wall of the system). Called from one thread.
  std::function<bool(const Vec3& x, double r_m)> reject;
};

/// What an insertion did.
struct InsertReport {
  std::size_t inserted = 0;
  double mass_kg = 0.0;
  double packing_fraction = 0.0;  ///< of the region after insertion
  bool complete = false;          ///< the target was reached (else positions ran out)
};

/// An inlet that feeds during a run: every `every_steps` steps it inserts, what fits, the mass
/// due by `rate_kg_s` plus what System::feed_inlet handed it, minus what it inserted so far.
/// `spec.count` / `mass_kg` are ignored; `spec.packing_fraction` (> 0) caps the fill of the
/// region. Mass that does not fit waits for the next time.
struct Inlet {
  InsertSpec spec;
  double rate_kg_s = 0.0;
  std::uint64_t every_steps = 100;
  std::string name = "inlet";
};

/// An outlet: particles whose centre is inside `region` are removed (checked every
/// `every_steps` steps, after the step). keep_removed: keep them for System::take_removed.
struct Outlet {
  Region region;
  std::uint64_t every_steps = 1;
  bool keep_removed = false;
  std::string name = "outlet";
};

/// An infinite plane through `point` with unit `normal` (normalised on add); mass crossing it
/// along the normal counts positive. With a periodic boundary its periodic images count too,
/// so a plane at the period boundary counts each particle that passes once.
struct FlowPlane {
  Vec3 point;
  Vec3 normal{1, 0, 0};
  std::string name = "plane";
};

/// Mass and count through a region or plane: cumulative since the start and since the last
/// System::begin_interval(). Signed for planes (along the normal), >= 0 for inlets and outlets.
struct Tally {
  double mass_kg = 0.0;
  std::int64_t count = 0;
  double interval_mass_kg = 0.0;
  std::int64_t interval_count = 0;

  void add(double m_kg, std::int64_t n) {
    mass_kg += m_kg;
    count += n;
    interval_mass_kg += m_kg;
    interval_count += n;
  }
};

/// A removed particle as it was when it left.
struct RemovedParticle {
  std::uint32_t id = 0;
  Vec3 x, v, w;
  double radius_m = 0.0;
  double mass_kg = 0.0;
  MaterialIndex material = 0;
  double time_s = 0.0;
};

/// All particles ever added (add_particle, insert, inlets) and removed (outlets): at every
/// step, the mass present equals added_kg - removed_kg.
struct MassLedger {
  double added_kg = 0.0;
  std::uint64_t added = 0;
  double removed_kg = 0.0;
  std::uint64_t removed = 0;
};

}  // namespace auger::dem
