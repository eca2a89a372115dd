// The parametric conveyor meshes (screw_geometry.hpp): the screw's flights laid out stretch by
// stretch and meshed with shaft and rim, and the U-trough, tube and hopper walls, each checked.
#include "auger/dem/walls/screw_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "auger/dem/errors.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"

namespace auger::dem {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kAngleTol = 1e-9;  // rad: angles closer than this are one column

// E: bad input, or a count beyond its limit (OverLimit).
template <class E = BadInput<std::invalid_argument>>
[[noreturn]] void bad(const std::string& what, const std::string& name, double value, const std::string& rule) {
  std::ostringstream m;
  m.precision(9);
  m << what << ": " << name << " = " << value << " " << rule;
  throw E(m.str());
}

void require_positive(const std::string& what, const std::string& name, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) bad(what, name, v, "must be > 0");
}

void require_at_least(const std::string& what, const std::string& name, int v, int least) {
  if (v < least) bad(what, name, v, "must be >= " + std::to_string(least));
  // Counts size the mesh: a bound keeps a typo (1e9 segments) from taking the machine's memory.
  if (v > kMaxMeshDivisions)
    bad<OverLimit<std::invalid_argument>>(what, name, v, "must be at most " + std::to_string(kMaxMeshDivisions));
}

// Collects triangles, each turned so that its normal has a positive component along a wanted
// direction: the generators then only say which side is outside.
class Builder {
 public:
  template <class Want>
  void tri(const Vec3& a, const Vec3& b, const Vec3& c, Want&& want) {
    const Vec3 n = cross(b - a, c - a);
    if (norm2(n) == 0.0) return;  // a degenerate corner of a clipped strip: no surface there
    if (mesh_.triangle_count() >= kMaxMeshTriangles)
      throw OverLimit<std::invalid_argument>("mesh: more than " + std::to_string(kMaxMeshTriangles) +
                                             " triangles; use fewer segments or divisions, or a larger spacing");
    if (dot(n, want((a + b + c) * (1.0 / 3.0))) >= 0.0)
      mesh_.add_triangle(a, b, c);
    else
      mesh_.add_triangle(a, c, b);
  }
  /// Triangulates the band between two polylines that run the same way (a zipper): each step
  /// takes the shorter diagonal. Gives l.size() + r.size() - 2 triangles.
  template <class Want>
  void strip(const std::vector<Vec3>& l, const std::vector<Vec3>& r, Want&& want) {
    std::size_t i = 0, j = 0;
    while (i + 1 < l.size() || j + 1 < r.size()) {
      bool left;
      if (i + 1 >= l.size()) left = false;
      else if (j + 1 >= r.size()) left = true;
      else left = norm2(l[i + 1] - r[j]) <= norm2(r[j + 1] - l[i]);
      if (left) {
        tri(l[i], r[j], l[i + 1], want);
        ++i;
      } else {
        tri(l[i], r[j], r[j + 1], want);
        ++j;
      }
    }
  }
  TriangleMesh finish(int axis = -1, double period_m = 0.0) {
    Vec3 lo, hi;
    mesh_.bounds(lo, hi);
    mesh_.weld(1e-9 * std::max(1e-3, norm(hi - lo)), axis, period_m);
    return std::move(mesh_);
  }

 private:
  TriangleMesh mesh_;
};

// Points from a to b in n >= 1 equal steps; both ends exact.
std::vector<double> divide(double a, double b, long n) {
  std::vector<double> out;
  for (long i = 0; i < n; ++i) out.push_back(a + (b - a) * static_cast<double>(i) / static_cast<double>(n));
  out.push_back(b);
  return out;
}

long divisions(double length, double spacing) {
  const double n = length / spacing;
  if (!(n <= static_cast<double>(kMaxMeshDivisions)))
    throw OverLimit<std::invalid_argument>("mesh: " + format_significant(n, 9) + " elements along one edge (length " +
                                           format_significant(length, 9) + " m, spacing " +
                                           format_significant(spacing, 9) + " m); at most " +
                                           std::to_string(kMaxMeshDivisions) + ": use a larger spacing");
  return std::max(1L, std::lround(n));
}

Vec3 radial(const Vec3& p) { return {0.0, p.y, p.z}; }

// ---- screw --------------------------------------------------------------------------------

// A stretch of one flight: x(phi) with the pitch linear in the flight angle phi.
struct Piece {
  double phi0, span, x0, p0, p1;
};

struct Row {
  double phi;
  std::size_t col;
  double xm, lo, hi, r_out;  // mid-surface, footprint (clipped when periodic), outer radius
  bool lower_face, upper_face;
};

struct Flight {
  int hand = 1;          // +1 right, -1 left: theta = theta0 + hand phi
  double theta0 = 0.0;
  double phi_end = 0.0;  // flight angle at its end
  std::vector<Piece> pieces;
  std::vector<Row> rows;

  double x(double phi) const {
    const Piece* pc = &pieces.front();
    for (const Piece& p : pieces)
      if (phi >= p.phi0) pc = &p;
    const double u = phi - pc->phi0;
    return pc->x0 + (pc->p0 * u + (pc->p1 - pc->p0) * u * u / (2.0 * pc->span)) / kTwoPi;
  }
};

double wrap_angle(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a;
}

// Checks the parameters and lays out the flights (pieces, start angles), no rows yet.
std::vector<Flight> plan_flights(const ScrewParams& p) {
  const std::string w = "screw";
  require_positive(w, "outer_diameter_m", p.outer_diameter_m);
  require_positive(w, "shaft_diameter_m", p.shaft_diameter_m);
  require_positive(w, "thickness_m", p.thickness_m);
  if (!(p.shaft_diameter_m < p.outer_diameter_m))
    bad(w, "shaft_diameter_m", p.shaft_diameter_m,
        "must be < outer_diameter_m = " + format_significant(p.outer_diameter_m, 9));
  if (p.outer_diameter_end_m > 0.0 && !(p.shaft_diameter_m < p.outer_diameter_end_m))
    bad(w, "outer_diameter_end_m", p.outer_diameter_end_m,
        "must be > shaft_diameter_m = " + format_significant(p.shaft_diameter_m, 9));
  if (!std::isfinite(p.outer_diameter_end_m)) bad(w, "outer_diameter_end_m", p.outer_diameter_end_m, "must be finite");
  require_at_least(w, "segments_per_turn", p.segments_per_turn, 3);
  require_at_least(w, "radial_divisions", p.radial_divisions, 1);
  require_at_least(w, "rim_divisions", p.rim_divisions, 1);
  if (!(p.axial_spacing_m >= 0.0) || !std::isfinite(p.axial_spacing_m))
    bad(w, "axial_spacing_m", p.axial_spacing_m, "must be >= 0 (0: automatic)");
  if (!std::isfinite(p.start_angle_rad)) bad(w, "start_angle_rad", p.start_angle_rad, "must be finite");
  if (!std::isfinite(p.x_start_m)) bad(w, "x_start_m", p.x_start_m, "must be finite");
  if (p.shaft_overhang_m == 0.0 || !std::isfinite(p.shaft_overhang_m))
    bad(w, "shaft_overhang_m", p.shaft_overhang_m, "must be > 0 (< 0: thickness_m)");
  if (p.segments.empty()) throw BadInput<std::invalid_argument>("screw: segments is empty (needs at least one)");

  std::vector<Flight> flights;
  double theta = p.start_angle_rad, x = p.x_start_m;
  double all_turns = 0.0;
  for (std::size_t i = 0; i < p.segments.size(); ++i) {
    const ScrewSegment& s = p.segments[i];
    const std::string n = "segments[" + std::to_string(i) + "].";
    require_positive(w, n + "pitch_m", s.pitch_m);
    if (!std::isfinite(s.pitch_end_m)) bad(w, n + "pitch_end_m", s.pitch_end_m, "must be finite");
    const double p1 = s.pitch_end_m > 0.0 ? s.pitch_end_m : s.pitch_m;
    if (!(p.thickness_m < s.pitch_m))
      bad(w, "thickness_m", p.thickness_m, "must be < " + n + "pitch_m = " + format_significant(s.pitch_m, 9));
    if (!(p.thickness_m < p1))
      bad(w, "thickness_m", p.thickness_m, "must be < " + n + "pitch_end_m = " + format_significant(p1, 9));
    double turns = s.turns;
    if (s.length_m > 0.0) {
      if (!std::isfinite(s.length_m)) bad(w, n + "length_m", s.length_m, "must be finite");
      turns = s.length_m / (0.5 * (s.pitch_m + p1));
    } else {
      require_positive(w, n + "turns", s.turns);
    }
    // Rows are made per angular step before any triangle: bound them here.
    if (!(turns * p.segments_per_turn <= static_cast<double>(kMaxMeshDivisions)))
      bad(w, n + "turns", turns,
          "times segments_per_turn is more than " + std::to_string(kMaxMeshDivisions) + " angular steps");
    all_turns += turns;
    const int hand = s.hand == Hand::kRight ? 1 : -1;
    bool new_flight = flights.empty();
    if (!new_flight) {
      if (s.gap_before_m == 0.0) {
        if (hand != flights.back().hand)
          bad(w, n + "gap_before_m", s.gap_before_m,
              "but its hand differs from the previous segment's: a reversed flight needs a gap > thickness_m");
      } else if (s.gap_before_m > p.thickness_m && std::isfinite(s.gap_before_m)) {
        new_flight = true;
        x += s.gap_before_m;
      } else {
        bad(w, n + "gap_before_m", s.gap_before_m, "must be 0 (flight goes on) or > thickness_m");
      }
    }
    if (new_flight) {
      Flight f;
      f.hand = hand;
      f.theta0 = theta;
      flights.push_back(f);
    }
    Flight& f = flights.back();
    const double span = kTwoPi * turns;
    f.pieces.push_back({f.phi_end, span, x, s.pitch_m, p1});
    f.phi_end += span;
    x = f.x(f.phi_end);
    theta = f.theta0 + f.hand * f.phi_end;
  }
  if (p.periodic) {
    if (flights.size() != 1)
      throw BadInput<std::invalid_argument>("screw: periodic needs one flight (no segment with gap_before_m > 0)");
    const Flight& f = flights.front();
    for (std::size_t i = 0; i < f.pieces.size(); ++i)
      if (f.pieces[i].p0 != f.pieces[0].p0 || f.pieces[i].p1 != f.pieces[0].p0)
        bad(w, "segments[" + std::to_string(i) + "].pitch_m", f.pieces[i].p0,
            "(or its pitch_end_m) differs from segments[0].pitch_m: periodic needs one constant pitch");
    const double turns = f.phi_end / kTwoPi;
    if (std::abs(turns - std::round(turns)) > 1e-9) bad(w, "turns", turns, "must be whole when periodic");
    if (p.outer_diameter_end_m > 0.0 && p.outer_diameter_end_m != p.outer_diameter_m)
      bad(w, "outer_diameter_end_m", p.outer_diameter_end_m, "must be <= 0 or equal outer_diameter_m when periodic");
  }
  // Both faces and the rim, per angular step: a bound on the triangles before any row is made.
  const double estimate = all_turns * p.segments_per_turn * (4.0 * p.radial_divisions + 2.0 * p.rim_divisions);
  if (estimate > static_cast<double>(kMaxMeshTriangles))
    throw OverLimit<std::invalid_argument>("screw: about " + format_significant(estimate, 9) +
                                           " triangles, more than " + std::to_string(kMaxMeshTriangles) +
                                           "; use fewer segments_per_turn, radial_divisions or rim_divisions");
  return flights;
}

}  // namespace

ScrewParams constant_pitch_screw(double outer_diameter_m, double shaft_diameter_m, double pitch_m, double thickness_m,
                                 double turns, Hand hand) {
  ScrewParams p;
  p.outer_diameter_m = outer_diameter_m;
  p.shaft_diameter_m = shaft_diameter_m;
  p.thickness_m = thickness_m;
  p.segments = {ScrewSegment{pitch_m, 0.0, turns, 0.0, hand, 0.0}};
  return p;
}

TriangleMesh make_screw(const ScrewParams& p) {
  std::vector<Flight> flights = plan_flights(p);
  const double t = p.thickness_m, half = 0.5 * t;
  const double rs = 0.5 * p.shaft_diameter_m, r0 = 0.5 * p.outer_diameter_m;
  const double r1 = p.outer_diameter_end_m > 0.0 ? 0.5 * p.outer_diameter_end_m : r0;
  const double overhang = p.shaft_overhang_m < 0.0 ? t : p.shaft_overhang_m;
  const double ax_spacing = p.axial_spacing_m > 0.0 ? p.axial_spacing_m : (std::min(r0, r1) - rs) / p.radial_divisions;
  const double rim_spacing = t / p.rim_divisions;

  // The flight-angle range that has rows: periodic screws are cut where each face meets the cut.
  double x_lo, x_hi;
  std::vector<std::pair<double, double>> phi_range;
  if (p.periodic) {
    const Flight& f = flights.front();
    const double s = f.pieces.front().p0;
    x_lo = p.x_start_m;
    x_hi = p.x_start_m + s * f.phi_end / kTwoPi;
    phi_range.push_back({-kPi * t / s, f.phi_end + kPi * t / s});
  } else {
    x_lo = flights.front().x(0.0) - half - overhang;
    x_hi = flights.back().x(flights.back().phi_end) + half + overhang;
    for (const Flight& f : flights) phi_range.push_back({0.0, f.phi_end});
  }
  const double x_tol = 1e-12 * std::max(1.0, std::abs(x_hi) + std::abs(x_lo));

  // Columns: the angular grid, plus every angle where a flight starts, ends or is cut (a flight
  // has a row at every column it passes, so the shaft between two columns sees whole footprints).
  const int n = p.segments_per_turn;
  std::vector<double> alpha;  // column angles from start_angle_rad, in [0, 2 pi)
  for (int j = 0; j < n; ++j) alpha.push_back(kTwoPi * j / n);
  for (std::size_t fi = 0; fi < flights.size(); ++fi)
    for (double phi : {phi_range[fi].first, phi_range[fi].second}) {
      const double a = wrap_angle(flights[fi].theta0 + flights[fi].hand * phi - p.start_angle_rad);
      const double g = kTwoPi / n * std::round(a * n / kTwoPi);
      bool near = std::abs(a - g) < kAngleTol || std::abs(a - kTwoPi) < kAngleTol;
      for (std::size_t k = n; k < alpha.size(); ++k) near = near || std::abs(alpha[k] - a) < kAngleTol;
      if (!near) alpha.push_back(a);
    }
  std::sort(alpha.begin(), alpha.end());
  const std::size_t ncol = alpha.size();
  std::vector<double> cs(ncol), sn(ncol);
  for (std::size_t j = 0; j < ncol; ++j) {
    cs[j] = std::cos(p.start_angle_rad + alpha[j]);
    sn[j] = std::sin(p.start_angle_rad + alpha[j]);
  }
  auto point = [&](std::size_t col, double r, double x) { return Vec3{x, r * cs[col], r * sn[col]}; };

  // Rows of each flight, at the columns in its angle range.
  const double x_first = flights.front().x(0.0), x_last = flights.back().x(flights.back().phi_end);
  for (std::size_t fi = 0; fi < flights.size(); ++fi) {
    Flight& f = flights[fi];
    const auto [plo, phi_hi] = phi_range[fi];
    const double c = p.start_angle_rad - f.theta0;
    const double ulo = std::min(f.hand * plo, f.hand * phi_hi), uhi = std::max(f.hand * plo, f.hand * phi_hi);
    const long m0 = static_cast<long>(std::floor((ulo - c) / kTwoPi)) - 1;
    const long m1 = static_cast<long>(std::ceil((uhi - c) / kTwoPi)) + 1;
    for (long m = m0; m <= m1; ++m)
      for (std::size_t j = 0; j < ncol; ++j) {
        double phi = f.hand * (c + alpha[j] + kTwoPi * static_cast<double>(m));
        if (phi < plo - kAngleTol || phi > phi_hi + kAngleTol) continue;
        phi = std::clamp(phi, plo, phi_hi);
        f.rows.push_back({phi, j, 0, 0, 0, 0, false, false});
      }
    std::sort(f.rows.begin(), f.rows.end(), [](const Row& a, const Row& b) { return a.phi < b.phi; });
    f.rows.erase(std::unique(f.rows.begin(), f.rows.end(),
                             [](const Row& a, const Row& b) { return std::abs(a.phi - b.phi) < kAngleTol; }),
                 f.rows.end());
    for (Row& r : f.rows) {
      r.xm = f.x(r.phi);
      r.lo = r.xm - half;
      r.hi = r.xm + half;
      r.lower_face = r.upper_face = true;
      if (p.periodic) {
        r.lower_face = r.lo >= x_lo - x_tol && r.lo <= x_hi + x_tol;
        r.upper_face = r.hi >= x_lo - x_tol && r.hi <= x_hi + x_tol;
        r.lo = std::clamp(r.lo, x_lo, x_hi);
        r.hi = std::clamp(r.hi, x_lo, x_hi);
        if (std::abs(r.lo - x_lo) < x_tol) r.lo = x_lo;
        if (std::abs(r.hi - x_hi) < x_tol) r.hi = x_hi;
      }
      r.r_out = x_last > x_first ? r0 + (r1 - r0) * (r.xm - x_first) / (x_last - x_first) : r0;
    }
    if (f.rows.size() < 2) throw BadInput<std::invalid_argument>("screw: a flight shorter than one angular step");
  }

  Builder b;
  auto out_radial = [](const Vec3& c) { return radial(c); };
  auto rim_column = [&](const Row& r) {
    std::vector<Vec3> pts;
    if (r.hi - r.lo <= x_tol) {
      pts.push_back(point(r.col, r.r_out, r.lo));
      return pts;
    }
    for (double x : divide(r.lo, r.hi, divisions(r.hi - r.lo, rim_spacing))) pts.push_back(point(r.col, r.r_out, x));
    return pts;
  };
  auto face_radius = [&](const Row& r, int i) {
    return i == p.radial_divisions ? r.r_out : rs + (r.r_out - rs) * i / p.radial_divisions;
  };

  // Flight faces (lower x - t/2, upper x + t/2; the same diagonals, so the flight's volume is t
  // times its projected area), rim, and the ends of a non-periodic flight.
  for (const Flight& f : flights) {
    for (std::size_t k = 0; k + 1 < f.rows.size(); ++k) {
      const Row &a = f.rows[k], &c = f.rows[k + 1];
      for (int side = 0; side < 2; ++side) {
        if (side == 0 ? !(a.lower_face && c.lower_face) : !(a.upper_face && c.upper_face)) continue;
        const double xa = side == 0 ? a.lo : a.hi, xc = side == 0 ? c.lo : c.hi;
        const Vec3 want{side == 0 ? -1.0 : 1.0, 0, 0};
        auto face_want = [want](const Vec3&) { return want; };
        for (int i = 0; i < p.radial_divisions; ++i) {
          const Vec3 p00 = point(a.col, face_radius(a, i), xa), p01 = point(a.col, face_radius(a, i + 1), xa);
          const Vec3 p10 = point(c.col, face_radius(c, i), xc), p11 = point(c.col, face_radius(c, i + 1), xc);
          b.tri(p00, p10, p11, face_want);
          b.tri(p00, p11, p01, face_want);
        }
      }
      b.strip(rim_column(a), rim_column(c), out_radial);
    }
    if (p.periodic) continue;
    for (int end = 0; end < 2; ++end) {
      const Row& r = end == 0 ? f.rows.front() : f.rows.back();
      // Outward: against the flight's direction of travel at its start, along it at its end.
      const double sgn = (end == 0 ? -1.0 : 1.0) * f.hand;
      const Vec3 want{0.0, -sgn * sn[r.col], sgn * cs[r.col]};
      auto end_want = [want](const Vec3&) { return want; };
      for (int i = 0; i < p.radial_divisions; ++i) {
        const double ra = face_radius(r, i), rb = face_radius(r, i + 1);
        const std::vector<Vec3> inner{point(r.col, ra, r.lo), point(r.col, ra, r.hi)};
        const std::vector<Vec3> outer =
            i + 1 == p.radial_divisions ? rim_column(r) : std::vector<Vec3>{point(r.col, rb, r.lo), point(r.col, rb, r.hi)};
        b.strip(inner, outer, end_want);
      }
    }
  }

  // Shaft: each column is cut by the flight footprints into free intervals; between two columns
  // the footprints of a flight that crosses both separate the bands, which are zipped.
  struct Foot {
    std::size_t flight, row, i_lo, i_hi;
    double lo, hi;
  };
  std::vector<std::vector<Foot>> feet(ncol);
  for (std::size_t fi = 0; fi < flights.size(); ++fi)
    for (std::size_t k = 0; k < flights[fi].rows.size(); ++k) {
      const Row& r = flights[fi].rows[k];
      feet[r.col].push_back({fi, k, 0, 0, r.lo, r.hi});
    }
  std::vector<std::vector<double>> colx(ncol);
  for (std::size_t j = 0; j < ncol; ++j) {
    std::vector<Foot>& fs = feet[j];
    std::sort(fs.begin(), fs.end(), [](const Foot& a, const Foot& c) { return a.lo < c.lo; });
    std::vector<double>& xs = colx[j];
    xs.push_back(x_lo);
    auto free_to = [&](double to) {
      const double from = xs.back();
      if (to < from - x_tol) throw std::logic_error("screw: flight footprints overlap on the shaft");
      if (to - from <= x_tol) return;
      const std::vector<double> d = divide(from, to, divisions(to - from, ax_spacing));
      xs.insert(xs.end(), d.begin() + 1, d.end());
    };
    for (Foot& ft : fs) {
      free_to(ft.lo);
      ft.i_lo = xs.size() - 1;
      if (ft.hi - xs.back() > x_tol) xs.push_back(ft.hi);
      ft.i_hi = xs.size() - 1;
    }
    free_to(x_hi);
  }
  auto shaft_line = [&](std::size_t col, std::size_t from, std::size_t to) {
    std::vector<Vec3> pts;
    for (std::size_t i = from; i <= to; ++i) pts.push_back(point(col, rs, colx[col][i]));
    return pts;
  };
  for (std::size_t j = 0; j < ncol; ++j) {
    const std::size_t jn = (j + 1) % ncol;
    std::size_t pl = 0, pr = 0;
    for (const Foot& fl : feet[j]) {
      const Flight& f = flights[fl.flight];
      const long kn = static_cast<long>(fl.row) + f.hand;
      if (kn < 0 || kn >= static_cast<long>(f.rows.size()) || f.rows[static_cast<std::size_t>(kn)].col != jn) continue;
      const auto it = std::find_if(feet[jn].begin(), feet[jn].end(), [&](const Foot& q) {
        return q.flight == fl.flight && q.row == static_cast<std::size_t>(kn);
      });
      if (it == feet[jn].end() || it->i_lo < pr) throw std::logic_error("screw: flights cross between two columns");
      b.strip(shaft_line(j, pl, fl.i_lo), shaft_line(jn, pr, it->i_lo), out_radial);
      pl = fl.i_hi;
      pr = it->i_hi;
    }
    b.strip(shaft_line(j, pl, colx[j].size() - 1), shaft_line(jn, pr, colx[jn].size() - 1), out_radial);
  }

  if (p.periodic) return b.finish(0, x_hi - x_lo);
  for (int end = 0; end < 2; ++end) {
    const double x = end == 0 ? x_lo : x_hi;
    const Vec3 want{end == 0 ? -1.0 : 1.0, 0, 0};
    auto cap_want = [want](const Vec3&) { return want; };
    for (std::size_t j = 0; j < ncol; ++j) b.tri(Vec3{x, 0, 0}, point(j, rs, x), point((j + 1) % ncol, rs, x), cap_want);
  }
  return b.finish();
}

// ---- static walls -------------------------------------------------------------------------

namespace {

// Extrudes a polyline in the (y, z) plane along x from x0 to x1 in nx steps. The polyline runs
// counter-clockwise about the space it holds (y right, z up), so each segment's outside is on its
// right.
void extrude(Builder& b, const std::vector<std::pair<double, double>>& yz, double x0, double x1, long nx) {
  const std::vector<double> xs = divide(x0, x1, nx);
  for (std::size_t i = 0; i + 1 < yz.size(); ++i) {
    const Vec3 out{0.0, yz[i + 1].second - yz[i].second, yz[i].first - yz[i + 1].first};
    auto want = [out](const Vec3&) { return out; };
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
      const Vec3 a{xs[k], yz[i].first, yz[i].second}, c{xs[k], yz[i + 1].first, yz[i + 1].second};
      const Vec3 a1{xs[k + 1], yz[i].first, yz[i].second}, c1{xs[k + 1], yz[i + 1].first, yz[i + 1].second};
      b.tri(a, a1, c1, want);
      b.tri(a, c1, c, want);
    }
  }
}

}  // namespace

TriangleMesh make_trough(const TroughParams& p) {
  const std::string w = "trough";
  require_positive(w, "radius_m", p.radius_m);
  require_positive(w, "length_m", p.length_m);
  if (!(p.side_height_m >= 0.0) || !std::isfinite(p.side_height_m)) bad(w, "side_height_m", p.side_height_m, "must be >= 0");
  if (!std::isfinite(p.x_start_m)) bad(w, "x_start_m", p.x_start_m, "must be finite");
  require_at_least(w, "segments_per_turn", p.segments_per_turn, 4);
  if (p.segments_per_turn % 2 != 0) bad(w, "segments_per_turn", p.segments_per_turn, "must be even");
  if (!(p.axial_spacing_m >= 0.0) || !std::isfinite(p.axial_spacing_m))
    bad(w, "axial_spacing_m", p.axial_spacing_m, "must be >= 0 (0: automatic)");
  const int m = p.segments_per_turn / 2;
  const double r = p.radius_m, h = p.side_height_m;
  const double spacing = p.axial_spacing_m > 0.0 ? p.axial_spacing_m : 2.0 * r * std::sin(kPi / p.segments_per_turn);
  // Cross-section, counter-clockwise about the held space: down the left wall, along the
  // bottom, up the right wall.
  std::vector<std::pair<double, double>> yz;
  const long nh = h > 0.0 ? divisions(h, spacing) : 0;
  for (long i = 0; i < nh; ++i) yz.push_back({-r, h * static_cast<double>(nh - i) / static_cast<double>(nh)});
  for (int i = 0; i <= m; ++i) {
    const double a = kPi + kPi * i / m;
    yz.push_back({i == 0 ? -r : (i == m ? r : r * std::cos(a)), i == 0 || i == m ? 0.0 : r * std::sin(a)});
  }
  for (long i = 1; i <= nh; ++i) yz.push_back({r, h * static_cast<double>(i) / static_cast<double>(nh)});
  Builder b;
  const double x0 = p.x_start_m, x1 = p.x_start_m + p.length_m;
  extrude(b, yz, x0, x1, divisions(p.length_m, spacing));
  if (p.end_plates) {
    // The cross-section is convex: a fan from the middle of its open top.
    for (int end = 0; end < 2; ++end) {
      const double x = end == 0 ? x0 : x1;
      const Vec3 want{end == 0 ? -1.0 : 1.0, 0, 0};
      auto plate_want = [want](const Vec3&) { return want; };
      const Vec3 centre{x, 0.0, h > 0.0 ? h : 0.0};
      for (std::size_t i = 0; i + 1 < yz.size(); ++i)
        b.tri(centre, Vec3{x, yz[i].first, yz[i].second}, Vec3{x, yz[i + 1].first, yz[i + 1].second}, plate_want);
    }
  }
  return b.finish();
}

TriangleMesh make_tube(const TubeParams& p) {
  const std::string w = "tube";
  require_positive(w, "radius_m", p.radius_m);
  require_positive(w, "length_m", p.length_m);
  if (!std::isfinite(p.x_start_m)) bad(w, "x_start_m", p.x_start_m, "must be finite");
  require_at_least(w, "segments_per_turn", p.segments_per_turn, 3);
  if (!(p.axial_spacing_m >= 0.0) || !std::isfinite(p.axial_spacing_m))
    bad(w, "axial_spacing_m", p.axial_spacing_m, "must be >= 0 (0: automatic)");
  const int n = p.segments_per_turn;
  const double rv = p.circumscribed ? p.radius_m / std::cos(kPi / n) : p.radius_m;
  const double spacing = p.axial_spacing_m > 0.0 ? p.axial_spacing_m : 2.0 * rv * std::sin(kPi / n);
  std::vector<std::pair<double, double>> yz;
  for (int j = 0; j <= n; ++j) {
    const double a = kTwoPi * (j % n) / n;
    yz.push_back({rv * std::cos(a), rv * std::sin(a)});
  }
  Builder b;
  const double x0 = p.x_start_m, x1 = p.x_start_m + p.length_m;
  extrude(b, yz, x0, x1, divisions(p.length_m, spacing));
  if (p.end_caps)
    for (int end = 0; end < 2; ++end) {
      const double x = end == 0 ? x0 : x1;
      const Vec3 want{end == 0 ? -1.0 : 1.0, 0, 0};
      auto cap_want = [want](const Vec3&) { return want; };
      for (int j = 0; j < n; ++j)
        b.tri(Vec3{x, 0, 0}, Vec3{x, yz[j].first, yz[j].second}, Vec3{x, yz[j + 1].first, yz[j + 1].second}, cap_want);
    }
  return b.finish();
}

TriangleMesh make_hopper(const HopperParams& p) {
  const std::string w = "hopper";
  require_positive(w, "top_x_m", p.top_x_m);
  require_positive(w, "top_y_m", p.top_y_m);
  require_positive(w, "bottom_x_m", p.bottom_x_m);
  require_positive(w, "bottom_y_m", p.bottom_y_m);
  require_positive(w, "height_m", p.height_m);
  if (!(p.element_size_m >= 0.0) || !std::isfinite(p.element_size_m))
    bad(w, "element_size_m", p.element_size_m, "must be >= 0 (0: automatic)");
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p.position[k])) bad(w, "position", p.position[k], "must be finite");
  const double size =
      p.element_size_m > 0.0 ? p.element_size_m
                             : std::max({p.top_x_m, p.top_y_m, p.bottom_x_m, p.bottom_y_m, p.height_m}) / 16.0;
  // Corners counter-clockwise seen from above, bottom and top.
  const double bx = 0.5 * p.bottom_x_m, by = 0.5 * p.bottom_y_m, tx = 0.5 * p.top_x_m, ty = 0.5 * p.top_y_m;
  const Vec3 o = p.position, up{0, 0, p.height_m};
  const Vec3 bot[4] = {o + Vec3{-bx, -by, 0}, o + Vec3{bx, -by, 0}, o + Vec3{bx, by, 0}, o + Vec3{-bx, by, 0}};
  const Vec3 top[4] = {o + up + Vec3{-tx, -ty, 0}, o + up + Vec3{tx, -ty, 0}, o + up + Vec3{tx, ty, 0},
                       o + up + Vec3{-tx, ty, 0}};
  const Vec3 side_out[4] = {{0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  Builder b;
  const long nv = divisions(p.height_m, size);
  for (int s = 0; s < 4; ++s) {
    const int e = (s + 1) % 4;
    const long nu = divisions(std::max(norm(bot[e] - bot[s]), norm(top[e] - top[s])), size);
    auto want = [&side_out, s](const Vec3&) { return side_out[s]; };
    // A trapezoid: rows of points between the bottom and the top edge (planar).
    auto at = [&](long i, long k) {
      const double u = static_cast<double>(i) / static_cast<double>(nu), v = static_cast<double>(k) / static_cast<double>(nv);
      const Vec3 lo = bot[s] + (bot[e] - bot[s]) * u, hi = top[s] + (top[e] - top[s]) * u;
      return k == nv ? hi : lo + (hi - lo) * v;
    };
    for (long i = 0; i < nu; ++i)
      for (long k = 0; k < nv; ++k) {
        b.tri(at(i, k), at(i + 1, k), at(i + 1, k + 1), want);
        b.tri(at(i, k), at(i + 1, k + 1), at(i, k + 1), want);
      }
  }
  return b.finish();
}

}  // namespace auger::dem
