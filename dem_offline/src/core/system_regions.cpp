// System: insertion, inlets, outlets, flow planes and checkpoints (system.hpp, regions.hpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "auger/dem/core/checkpoint.hpp"
#include "auger/dem/errors.hpp"
#include "auger/dem/core/system.hpp"
#include "core/system_regions.hpp"

#include "auger/dem/core/run_limits.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

double wrap_into(double q, double lo, double L) {
  if (q >= lo && q < lo + L) return q;
  q = lo + std::fmod(q - lo, L);
  if (q < lo) q += L;
  if (q >= lo + L) q -= L;
  return q;
}

// Random sequential placement of spheres in a region, clear of the particles already there
// (a hash grid of those near the region) and of what `blocked` rejects.
class Placer {
 public:
  Placer(const Region& region, const Periodic& pb, const Particles& p, double r_new_max, double gap,
         std::function<bool(const Vec3&, double)> blocked)
      : region_(region), pb_(pb), gap_(gap), blocked_(std::move(blocked)) {
    L_ = pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0;
    free_axis_ = pb.axis >= 0 && region.spans(pb.axis, pb.lo_m, pb.hi_m) ? pb.axis : -1;
    double r_old_max = 0.0;
    for (double r : p.radius) r_old_max = std::max(r_old_max, r);
    const double reach = r_old_max + r_new_max + gap;
    h_ = std::max(2.0 * std::max(r_old_max, r_new_max) + gap, 1e-9);
    region.bounds(lo_, hi_);
    lo_ -= Vec3{reach, reach, reach};
    hi_ += Vec3{reach, reach, reach};
    for (int k = 0; k < 3; ++k) {
      ncell_[k] = 0;
      hk_[k] = h_;
      if (k == pb.axis) {
        // Whole period in cells of at least h; fewer than 3 would visit a cell twice.
        int nc = static_cast<int>(std::floor(L_ / h_));
        if (nc < 3) nc = 1;
        ncell_[k] = nc;
        hk_[k] = L_ / nc;
        lo_.at(k) = pb.lo_m;
      } else if ((hi_[k] - lo_[k]) / h_ > 1e6) {
        throw OverLimit<std::invalid_argument>("insertion: region too large for the particle size (over 1e6 cells)");
      }
    }
    region_volume_ = region.volume_m3();
    for (std::size_t i = 0; i < p.size(); ++i) {
      Vec3 x = p.x[i];
      if (pb.axis >= 0) x.at(pb.axis) = wrap_into(x[pb.axis], pb.lo_m, L_);
      bool near = true;
      for (int k = 0; k < 3; ++k)
        if (k != pb.axis && (x[k] < lo_[k] || x[k] > hi_[k])) near = false;
      if (!near) continue;
      add(x, p.radius[i]);
      if (region.contains(x)) solid_m3_ += sphere_volume(p.radius[i]);
    }
  }

  double packing_fraction() const { return solid_m3_ / region_volume_; }
  double region_volume() const { return region_volume_; }

  /// Up to `attempts` random positions; the first free one is taken and indexed.
  bool place(double r, SplitMix64& rng, int attempts, Vec3& out) {
    for (int a = 0; a < attempts; ++a) {
      Vec3 x = region_.sample(rng);
      if (pb_.axis >= 0) x.at(pb_.axis) = wrap_into(x[pb_.axis], pb_.lo_m, L_);
      if (!region_.contains_sphere(x, r, free_axis_)) continue;
      if (overlaps(x, r)) continue;
      if (blocked_ && blocked_(x, r + gap_)) continue;
      add(x, r);
      solid_m3_ += sphere_volume(r);
      out = x;
      return true;
    }
    return false;
  }

 private:
  const Region& region_;
  Periodic pb_;
  double gap_, L_ = 0.0, h_ = 0.0, hk_[3] = {0, 0, 0};
  int free_axis_ = -1;
  int ncell_[3] = {0, 0, 0};
  Vec3 lo_, hi_;
  double region_volume_ = 0.0, solid_m3_ = 0.0;
  std::function<bool(const Vec3&, double)> blocked_;
  std::vector<Vec3> xs_;
  std::vector<double> rs_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;

  int cell(const Vec3& x, int k) const {
    const int c = static_cast<int>(std::floor((x[k] - lo_[k]) / hk_[k]));
    return ncell_[k] > 0 ? ((c % ncell_[k]) + ncell_[k]) % ncell_[k] : c;
  }
  static std::uint64_t key(int a, int b, int c) {
    auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v + (1 << 20)) & 0x1fffffu); };
    return (u(a) << 42) | (u(b) << 21) | u(c);
  }
  void add(const Vec3& x, double r) {
    cells_[key(cell(x, 0), cell(x, 1), cell(x, 2))].push_back(static_cast<std::uint32_t>(xs_.size()));
    xs_.push_back(x);
    rs_.push_back(r);
  }
  bool overlaps(const Vec3& x, double r) const {
    const int c[3] = {cell(x, 0), cell(x, 1), cell(x, 2)};
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = c[k] - 1;
      hi[k] = c[k] + 1;
      if (ncell_[k] == 1) lo[k] = hi[k] = 0;
    }
    for (int a = lo[0]; a <= hi[0]; ++a)
      for (int b = lo[1]; b <= hi[1]; ++b)
        for (int q = lo[2]; q <= hi[2]; ++q) {
          int idx[3] = {a, b, q};
          for (int k = 0; k < 3; ++k)
            if (ncell_[k] > 1) idx[k] = ((idx[k] % ncell_[k]) + ncell_[k]) % ncell_[k];
          const auto it = cells_.find(key(idx[0], idx[1], idx[2]));
          if (it == cells_.end()) continue;
          for (std::uint32_t j : it->second) {
            Vec3 d = x - xs_[j];
            if (pb_.axis >= 0) {
              double& q2 = d.at(pb_.axis);
              if (q2 > 0.5 * L_) q2 -= L_;
              else if (q2 < -0.5 * L_) q2 += L_;
            }
            const double s = r + rs_[j] + gap_;
            if (norm2(d) < s * s) return true;
          }
        }
    return false;
  }
};

void check_spec(const InsertSpec& s, bool need_target) {
  s.sizes.validate();
  if (!(s.region.volume_m3() > 0.0)) throw BadInput<std::invalid_argument>("insertion: the region has no volume");
  if (need_target && s.count == 0 && !(s.mass_kg > 0.0) && !(s.packing_fraction > 0.0))
    throw BadInput<std::invalid_argument>("insertion: give a count, a mass or a packing fraction");
  if (s.packing_fraction < 0.0 || s.packing_fraction >= 1.0)
    throw BadInput<std::invalid_argument>("insertion: packing fraction must be in [0, 1)");
  if (s.max_attempts < 1) throw BadInput<std::invalid_argument>("insertion: max_attempts must be >= 1");
  if (s.gap_m < 0.0) throw BadInput<std::invalid_argument>("insertion: gap must be >= 0");
}

}  // namespace

// ---- Insertion ----

InsertReport System::insert(const InsertSpec& spec) {
  check_spec(spec, true);
  {
    // The least number of particles each target needs (every particle the largest): beyond
    // kMaxParticles the run would only exhaust memory.
    const double density = materials_.material(spec.material).density_kg_m3;
    const double v_big = sphere_volume(spec.sizes.largest_m());
    double least = static_cast<double>(spec.count);
    if (spec.mass_kg > 0.0) least = std::max(least, spec.mass_kg / (density * v_big));
    if (spec.packing_fraction > 0.0) least = std::max(least, spec.packing_fraction * spec.region.volume_m3() / v_big);
    if (!(least <= kMaxParticles)) {
      std::ostringstream os;
      os << "insertion: the target needs at least " << least << " particles; at most " << kMaxParticles
         << " may be inserted (a smaller count, mass, packing fraction or region)";
      throw OverLimit<std::invalid_argument>(os.str());
    }
  }
  if (initialized_ && spec.sizes.largest_m() > max_radius_m())
    throw BadInput<std::invalid_argument>("insertion: radii above the " + std::to_string(max_radius_m()) +
                                          " m the lists were built for (set SystemConfig::max_radius_m)");
  const double density = materials_.material(spec.material).density_kg_m3;
  SplitMix64 rng(spec.seed);
  auto blocked = [&](const Vec3& x, double r) { return touches_wall(x, r) || (spec.reject && spec.reject(x, r)); };
  Placer placer(spec.region, cfg_.periodic, p_, spec.sizes.largest_m(), spec.gap_m, blocked);
  InsertReport rep;
  const double V = placer.region_volume();
  for (;;) {
    if (spec.count > 0 && rep.inserted >= spec.count) { rep.complete = true; break; }
    const double r = spec.sizes.draw(rng);
    const double vol = sphere_volume(r);
    const double mass = density * vol;
    if (spec.mass_kg > 0.0 && rep.mass_kg + mass > spec.mass_kg) { rep.complete = true; break; }
    if (spec.packing_fraction > 0.0 && placer.packing_fraction() + vol / V > spec.packing_fraction) {
      rep.complete = true;
      break;
    }
    Vec3 x;
    if (!placer.place(r, rng, spec.max_attempts, x)) break;
    add_particle(x, spec.velocity_m_s, r, spec.material);
    ++rep.inserted;
    rep.mass_kg += mass;
  }
  rep.packing_fraction = placer.packing_fraction();
  return rep;
}

std::size_t System::add_inlet(Inlet inlet) {
  check_spec(inlet.spec, false);
  if (!(inlet.rate_kg_s >= 0.0)) throw BadInput<std::invalid_argument>("inlet '" + inlet.name + "': rate must be >= 0");
  if (inlet.every_steps == 0)
    throw BadInput<std::invalid_argument>("inlet '" + inlet.name + "': every_steps must be >= 1");
  if (initialized_ && inlet.spec.sizes.largest_m() > max_radius_m())
    throw BadInput<std::invalid_argument>("inlet '" + inlet.name + "': radii above the largest the lists were built for");
  InletState st;
  st.rng = SplitMix64(inlet.spec.seed);
  st.def = std::move(inlet);
  st.start_step = steps_;
  st.start_time_s = time_;
  regions_->inlets.push_back(std::move(st));
  regions_active_ = true;
  return regions_->inlets.size() - 1;
}

std::size_t System::add_outlet(Outlet outlet) {
  if (!(outlet.region.volume_m3() > 0.0))
    throw BadInput<std::invalid_argument>("outlet '" + outlet.name + "': no volume");
  if (outlet.every_steps == 0)
    throw BadInput<std::invalid_argument>("outlet '" + outlet.name + "': every_steps must be >= 1");
  regions_->outlets.push_back({std::move(outlet), {}, {}});
  regions_active_ = true;
  return regions_->outlets.size() - 1;
}

std::size_t System::add_flow_plane(FlowPlane plane) {
  const double l = norm(plane.normal);
  if (!(l > 0.0)) throw BadInput<std::invalid_argument>("flow plane '" + plane.name + "': normal is zero");
  plane.normal *= 1.0 / l;
  regions_->planes.push_back({std::move(plane), {}});
  regions_active_ = true;
  return regions_->planes.size() - 1;
}

void System::feed_inlet(std::size_t inlet, double mass_kg) {
  if (!(mass_kg >= 0.0)) throw BadInput<std::invalid_argument>("feed_inlet: mass must be >= 0");
  regions_->inlets.at(inlet).fed_kg += mass_kg;
}

std::size_t System::inlet_count() const { return regions_->inlets.size(); }
std::size_t System::outlet_count() const { return regions_->outlets.size(); }
std::size_t System::flow_plane_count() const { return regions_->planes.size(); }
const Tally& System::inlet_tally(std::size_t i) const { return regions_->inlets.at(i).tally; }
const Tally& System::outlet_tally(std::size_t i) const { return regions_->outlets.at(i).tally; }
const Tally& System::flow_plane_tally(std::size_t i) const { return regions_->planes.at(i).tally; }
const MassLedger& System::mass_ledger() const { return regions_->ledger; }
double System::interval_start_s() const { return regions_->interval_start_s; }

std::vector<RemovedParticle> System::take_removed(std::size_t outlet) {
  std::vector<RemovedParticle> out;
  out.swap(regions_->outlets.at(outlet).removed);
  return out;
}

void System::begin_interval() {
  Regions& g = *regions_;
  auto reset = [](Tally& t) { t.interval_mass_kg = 0.0; t.interval_count = 0; };
  for (auto& s : g.inlets) reset(s.tally);
  for (auto& s : g.outlets) reset(s.tally);
  for (auto& s : g.planes) reset(s.tally);
  g.interval_start_s = time_;
}

// ---- Step hooks ----

void System::regions_before_drift() {
  if (!regions_->planes.empty()) regions_->x_prev = p_.x;
}

void System::regions_after_drift() {
  Regions& g = *regions_;
  if (g.planes.empty()) return;
  const Periodic& pb = cfg_.periodic;
  const double L = pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0;
  const std::size_t n = p_.size();
  for (PlaneState& ps : g.planes) {
    const Vec3 o = ps.def.point, nrm = ps.def.normal;
    // The plane's periodic images lie c apart along its normal: count the images passed.
    const double c = pb.axis >= 0 ? std::abs(L * nrm[pb.axis]) : 0.0;
    const bool images = c > 1e-12 * L;
    double mass = 0.0;
    std::int64_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double s0 = dot(g.x_prev[i] - o, nrm), s1 = dot(p_.x[i] - o, nrm);
      std::int64_t k;
      if (images) k = static_cast<std::int64_t>(std::floor(s1 / c)) - static_cast<std::int64_t>(std::floor(s0 / c));
      else k = static_cast<std::int64_t>(s1 >= 0.0) - static_cast<std::int64_t>(s0 >= 0.0);
      if (k != 0) {
        mass += static_cast<double>(k) * p_.mass[i];
        count += k;
      }
    }
    if (count != 0 || mass != 0.0) ps.tally.add(mass, count);
  }
}

void System::regions_end_of_step() {
  Regions& g = *regions_;
  const Periodic& pb = cfg_.periodic;
  const double L = pb.axis >= 0 ? pb.hi_m - pb.lo_m : 0.0;
  // Outlets first, so that an inlet may take the room they free in the same step.
  for (OutletState& os : g.outlets) {
    if (steps_ % os.def.every_steps != 0) continue;
    std::vector<char> gone;
    double mass = 0.0;
    std::int64_t count = 0;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      Vec3 x = p_.x[i];
      if (pb.axis >= 0) x.at(pb.axis) = wrap_into(x[pb.axis], pb.lo_m, L);
      if (!os.def.region.contains(x)) continue;
      if (gone.empty()) gone.assign(p_.size(), 0);
      gone[i] = 1;
      mass += p_.mass[i];
      ++count;
      if (os.def.keep_removed)
        os.removed.push_back({p_.id[i], p_.x[i], p_.v[i], p_.w[i], p_.radius[i], p_.mass[i], p_.material[i], time_});
    }
    if (count == 0) continue;
    os.tally.add(mass, count);
    g.ledger.removed_kg += mass;
    g.ledger.removed += static_cast<std::uint64_t>(count);
    remove_marked(gone);
  }
  for (InletState& is : g.inlets) {
    const Inlet& d = is.def;
    if ((steps_ - is.start_step) % d.every_steps != 0) continue;
    double due = d.rate_kg_s * (time_ - is.start_time_s) + is.fed_kg - is.tally.mass_kg;
    const double density = materials_.material(d.spec.material).density_kg_m3;
    if (is.next_radius_m == 0.0) is.next_radius_m = d.spec.sizes.draw(is.rng);
    if (density * sphere_volume(is.next_radius_m) > due) continue;
    auto blocked = [&](const Vec3& x, double r) { return touches_wall(x, r) || (d.spec.reject && d.spec.reject(x, r)); };
    Placer placer(d.spec.region, pb, p_, d.spec.sizes.largest_m(), d.spec.gap_m, blocked);
    const double V = placer.region_volume();
    double mass = 0.0;
    std::int64_t count = 0;
    for (;;) {
      const double r = is.next_radius_m;
      const double vol = sphere_volume(r);
      if (density * vol > due) break;
      if (d.spec.packing_fraction > 0.0 && placer.packing_fraction() + vol / V > d.spec.packing_fraction) break;
      Vec3 x;
      if (!placer.place(r, is.rng, d.spec.max_attempts, x)) break;
      add_particle(x, d.spec.velocity_m_s, r, d.spec.material);
      due -= density * vol;
      mass += density * vol;
      ++count;
      is.next_radius_m = d.spec.sizes.draw(is.rng);
    }
    if (count > 0) is.tally.add(mass, count);
  }
}

// ---- Checkpoints ----

namespace {
constexpr char kPayloadName[] = "auger-dem system state";
constexpr std::uint32_t kRegionsTag = 0x52474e31u;  // "RGN1"

void put_tally(ByteWriter& w, const Tally& t) {
  w.put(t.mass_kg); w.put(t.count); w.put(t.interval_mass_kg); w.put(t.interval_count);
}
Tally get_tally(ByteReader& r) {
  Tally t;
  t.mass_kg = r.get<double>("tally");
  t.count = r.get<std::int64_t>("tally");
  t.interval_mass_kg = r.get<double>("tally");
  t.interval_count = r.get<std::int64_t>("tally");
  return t;
}
}  // namespace

void System::save_regions(ByteWriter& w) const {
  const Regions& g = *regions_;
  w.put(kRegionsTag);
  w.put<std::uint64_t>(g.inlets.size());
  for (const InletState& s : g.inlets) {
    w.put_string(s.def.name);
    w.put(s.rng.state()); w.put(s.fed_kg); w.put(s.next_radius_m); w.put(s.start_step); w.put(s.start_time_s);
    put_tally(w, s.tally);
  }
  w.put<std::uint64_t>(g.outlets.size());
  for (const OutletState& s : g.outlets) {
    w.put_string(s.def.name);
    put_tally(w, s.tally);
    w.put<std::uint64_t>(s.removed.size());
    for (const RemovedParticle& q : s.removed) {
      w.put(q.id); w.put(q.x); w.put(q.v); w.put(q.w); w.put(q.radius_m); w.put(q.mass_kg); w.put(q.material);
      w.put(q.time_s);
    }
  }
  w.put<std::uint64_t>(g.planes.size());
  for (const PlaneState& s : g.planes) {
    w.put_string(s.def.name);
    put_tally(w, s.tally);
  }
  w.put(g.ledger.added_kg); w.put(g.ledger.added); w.put(g.ledger.removed_kg); w.put(g.ledger.removed);
  w.put(g.interval_start_s);
}

void System::load_regions(ByteReader& r) {
  Regions& g = *regions_;
  if (r.get<std::uint32_t>("regions tag") != kRegionsTag) r.fail("regions section tag not found");
  auto count = [&](const char* what, std::size_t have) {
    const auto n = r.get<std::uint64_t>(what);
    if (n != have)
      r.fail(std::string("written with ") + std::to_string(n) + " " + what + ", this set-up has " + std::to_string(have));
  };
  auto name = [&](const std::string& have) {
    const std::string n = r.get_string("region name");
    if (n != have) r.fail("region '" + n + "' in the file where this set-up has '" + have + "'");
  };
  count("inlets", g.inlets.size());
  for (InletState& s : g.inlets) {
    name(s.def.name);
    s.rng.set_state(r.get<std::uint64_t>("inlet"));
    s.fed_kg = r.get<double>("inlet");
    s.next_radius_m = r.get<double>("inlet");
    s.start_step = r.get<std::uint64_t>("inlet");
    s.start_time_s = r.get<double>("inlet");
    s.tally = get_tally(r);
  }
  count("outlets", g.outlets.size());
  for (OutletState& s : g.outlets) {
    name(s.def.name);
    s.tally = get_tally(r);
    constexpr std::size_t kRemovedBytes =
        sizeof(std::uint32_t) + 3 * sizeof(Vec3) + 3 * sizeof(double) + sizeof(MaterialIndex);
    const auto n = r.get_count("removed particles", kRemovedBytes);
    s.removed.assign(static_cast<std::size_t>(n), {});
    for (RemovedParticle& q : s.removed) {
      q.id = r.get<std::uint32_t>("removed particle");
      q.x = r.get<Vec3>("removed particle");
      q.v = r.get<Vec3>("removed particle");
      q.w = r.get<Vec3>("removed particle");
      q.radius_m = r.get<double>("removed particle");
      q.mass_kg = r.get<double>("removed particle");
      q.material = r.get<MaterialIndex>("removed particle");
      q.time_s = r.get<double>("removed particle");
    }
  }
  count("flow planes", g.planes.size());
  for (PlaneState& s : g.planes) {
    name(s.def.name);
    s.tally = get_tally(r);
  }
  g.ledger.added_kg = r.get<double>("mass ledger");
  g.ledger.added = r.get<std::uint64_t>("mass ledger");
  g.ledger.removed_kg = r.get<double>("mass ledger");
  g.ledger.removed = r.get<std::uint64_t>("mass ledger");
  g.interval_start_s = r.get<double>("interval start");
}

void System::write_checkpoint(const std::string& path, const std::string& user) {
  if (!initialized_) initialize();
  ByteWriter w;
  w.put_string(kPayloadName);
  save_engine(w);
  save_regions(w);
  w.put_string(user);
  write_checkpoint_file(path, w.bytes());
}

std::string System::restore_checkpoint(const std::string& path) {
  if (initialized_) throw std::logic_error(path + ": restore_checkpoint needs a system before its first step");
  const std::string payload = read_checkpoint_file(path);
  ByteReader r(payload, path);
  if (r.get_string("payload name") != kPayloadName) r.fail("not a system state");
  p_ = Particles{};
  load_engine(r);
  load_regions(r);
  std::string user = r.get_string("user data");
  if (!r.at_end()) r.fail("unread bytes after the user data");
  return user;
}

}  // namespace auger::dem
