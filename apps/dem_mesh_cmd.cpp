// `auger-dem mesh` (dem_mesh_cmd.hpp): each option tagged with the kinds it applies to and refused
// for the others, mm to m, one generator per kind, then the file and its counts, bounds, volume.
#include "dem_mesh_cmd.hpp"

#include <iostream>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "auger/dem/errors.hpp"
#include "auger/dem/walls/mesh.hpp"
#include "auger/dem/walls/mesh_properties.hpp"
#include "auger/dem/walls/screw_geometry.hpp"
#include "auger/dem/io/vtk.hpp"
#include "auger/number_text.hpp"
#include "auger/units.hpp"
#include "cli_util.hpp"

namespace auger::dem_cli {

namespace {

constexpr double kDegToRad = auger::kPi / 180.0;

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

// A count given on the command line as a number: whole and within int.
int whole(double v, const std::string& option) {
  if (!(v >= -1e9 && v <= 1e9) || v != std::floor(v))
    throw dem::BadInput<std::invalid_argument>(option + ": " + format_number(v) + " is not a whole number");
  return static_cast<int>(v);
}

dem::Hand parse_hand(const std::string& text, const std::string& option) {
  if (text == "right" || text == "r") return dem::Hand::kRight;
  if (text == "left" || text == "l") return dem::Hand::kLeft;
  throw dem::BadInput<std::invalid_argument>(option + ": '" + text + "' is not a hand (right or left)");
}

// "X,Y" or "X,Y,Z" in mm, to m.
std::vector<double> mm_list(const std::string& text, std::size_t n, const std::string& option) {
  const std::vector<std::string> items = split(text, ',');
  if (items.size() != n)
    throw dem::BadInput<std::invalid_argument>(option + ": '" + text + "' needs " + std::to_string(n) + " comma-separated values");
  std::vector<double> out;
  for (const auto& s : items) out.push_back(mm_to_m(cli::parse_number(s, option)));
  return out;
}

// --segments "PITCH[/PITCH_END]:TURNS:HAND[:GAP],..." (mm).
std::vector<dem::ScrewSegment> parse_segments(const std::string& text) {
  const std::string opt = "--segments";
  std::vector<dem::ScrewSegment> out;
  for (const std::string& item : split(text, ',')) {
    const std::vector<std::string> f = split(item, ':');
    if (f.size() < 3 || f.size() > 4)
      throw dem::BadInput<std::invalid_argument>(opt + ": '" + item + "' is not PITCH_MM[/PITCH_END_MM]:TURNS:HAND[:GAP_MM]");
    dem::ScrewSegment s;
    const std::vector<std::string> p = split(f[0], '/');
    if (p.empty() || p.size() > 2)
      throw dem::BadInput<std::invalid_argument>(opt + ": '" + f[0] + "' is not PITCH_MM[/PITCH_END_MM]");
    s.pitch_m = mm_to_m(cli::parse_number(p[0], opt));
    if (p.size() == 2) s.pitch_end_m = mm_to_m(cli::parse_number(p[1], opt));
    s.turns = cli::parse_number(f[1], opt);
    s.hand = parse_hand(f[2], opt);
    if (f.size() == 4) s.gap_before_m = mm_to_m(cli::parse_number(f[3], opt));
    out.push_back(s);
  }
  if (out.empty()) throw dem::BadInput<std::invalid_argument>(opt + ": empty");
  return out;
}

}  // namespace

CLI::Option* MeshCommand::add(const std::string& name, double& value, const std::string& help, const std::string& kinds) {
  CLI::Option* o = sub_->add_option("--" + name, value, help + " [" + kinds + "]");
  options_[name] = {o, kinds};
  return o;
}

CLI::Option* MeshCommand::add_flag(const std::string& name, bool& value, const std::string& help, const std::string& kinds) {
  CLI::Option* o = sub_->add_flag("--" + name, value, help + " [" + kinds + "]");
  options_[name] = {o, kinds};
  return o;
}

bool MeshCommand::given(const std::string& name) const { return options_.at(name).first->count() > 0; }

MeshCommand::MeshCommand(CLI::App& app) {
  sub_ = app.add_subcommand("mesh", "write a generated screw, trough, tube or hopper mesh (lengths in mm)");
  sub_->add_option("kind", kind_, "screw, trough, tube or hopper")
      ->required()
      ->check(CLI::IsMember({"screw", "trough", "tube", "hopper"}));
  sub_->add_option("-o,--output", output_, "OUT.stl (binary; --ascii for text) or OUT.vtp (ParaView)")->required();
  sub_->add_flag("--ascii", ascii_, "ASCII STL");
  const std::string s = "screw";
  add("outer-diameter-mm", outer_mm_, "flight outer diameter (160)", s);
  add("outer-diameter-end-mm", outer_end_mm_, "outer diameter at the flight's end: a taper", s);
  add("shaft-diameter-mm", shaft_mm_, "shaft diameter (70)", s);
  add("pitch-mm", pitch_mm_, "pitch (75)", s);
  add("pitch-end-mm", pitch_end_mm_, "pitch at the end, linear in the flight angle", s);
  add("thickness-mm", thickness_mm_, "flight thickness along the axis (5)", s);
  add("turns", turns_, "flight turns (3)", s);
  sub_->add_option("--hand", hand_, "right or left (right) [screw]");
  options_["hand"] = {sub_->get_option("--hand"), s};
  sub_->add_option("--segments", segments_,
                   "flight segments PITCH_MM[/PITCH_END_MM]:TURNS:HAND[:GAP_MM],... (replaces --pitch-mm, --turns, "
                   "--hand; GAP > thickness starts a new flight) [screw]");
  options_["segments"] = {sub_->get_option("--segments"), s};
  add("start-angle-deg", start_deg_, "flight start angle from +y toward +z (0)", s);
  add("radial-divisions", radial_divisions_, "flight face divisions, shaft to rim (9)", s);
  add("rim-divisions", rim_divisions_, "rim divisions across the thickness (2)", s);
  add("overhang-mm", overhang_mm_, "shaft beyond the flight at each end (thickness)", s);
  add_flag("periodic", periodic_, "cut at both ends, vertices matching by the period (whole turns, one pitch)", s);
  add("length-mm", length_mm_, "length (screw: instead of --turns; trough 1000, tube 225)", "screw, trough, tube");
  add("x-start-mm", x_start_mm_, "start along x (0)", "screw, trough, tube");
  add("segments-per-turn", segments_per_turn_, "angular resolution (90: 4 degrees)", "screw, trough, tube");
  add("axial-spacing-mm", axial_mm_, "element length along x (automatic)", "screw, trough, tube");
  add("radius-mm", radius_mm_, "radius (85)", "trough, tube");
  add("side-height-mm", side_height_mm_, "side walls above the axis (85)", "trough");
  add_flag("no-end-plates", no_end_plates_, "leave the ends open", "trough");
  add_flag("end-caps", end_caps_, "close both ends", "tube");
  add_flag("circumscribed", circumscribed_, "flat faces tangent to the radius (vertices outside it)", "tube");
  sub_->add_option("--top-mm", top_mm_, "top opening X,Y (400,400) [hopper]");
  options_["top-mm"] = {sub_->get_option("--top-mm"), "hopper"};
  sub_->add_option("--bottom-mm", bottom_mm_, "bottom opening X,Y (100,100) [hopper]");
  options_["bottom-mm"] = {sub_->get_option("--bottom-mm"), "hopper"};
  add("height-mm", height_mm_, "height (300)", "hopper");
  sub_->add_option("--at-mm", at_mm_, "centre of the bottom opening X,Y,Z (0,0,0) [hopper]");
  options_["at-mm"] = {sub_->get_option("--at-mm"), "hopper"};
  add("element-mm", element_mm_, "target element size (largest size / 16)", "hopper");
  sub_->callback([this] { run(std::cout); });
}

void MeshCommand::run(std::ostream& out) const {
  for (const auto& [name, entry] : options_)
    if (entry.first->count() > 0 && entry.second.find(kind_) == std::string::npos)
      throw dem::BadInput<std::invalid_argument>("--" + name + " does not apply to " + kind_ + " (only to " + entry.second + ")");
  const bool stl = output_.size() > 4 && output_.compare(output_.size() - 4, 4, ".stl") == 0;
  const bool vtp = output_.size() > 4 && output_.compare(output_.size() - 4, 4, ".vtp") == 0;
  if (!stl && !vtp) throw dem::BadInput<std::invalid_argument>("-o: '" + output_ + "' must end in .stl or .vtp");
  if (ascii_ && !stl) throw dem::BadInput<std::invalid_argument>("--ascii: only for an .stl output");

  dem::TriangleMesh mesh;
  int open_axis = -1;  // how the volume is measured for a mesh open on planes normal to an axis
  std::string volume_label = "enclosed volume";
  if (kind_ == "screw") {
    dem::ScrewParams p;
    p.outer_diameter_m = mm_to_m(outer_mm_);
    p.outer_diameter_end_m = mm_to_m(outer_end_mm_);
    p.shaft_diameter_m = mm_to_m(shaft_mm_);
    p.thickness_m = mm_to_m(thickness_mm_);
    if (given("segments")) {
      for (const char* o : {"pitch-mm", "pitch-end-mm", "turns", "hand", "length-mm"})
        if (given(o))
          throw dem::BadInput<std::invalid_argument>(std::string("--") + o + " and --segments: give one of them");
      p.segments = parse_segments(segments_);
    } else {
      dem::ScrewSegment seg;
      seg.pitch_m = mm_to_m(pitch_mm_);
      seg.pitch_end_m = mm_to_m(pitch_end_mm_);
      seg.turns = turns_;
      seg.hand = parse_hand(hand_, "--hand");
      if (given("length-mm")) {
        if (given("turns")) throw dem::BadInput<std::invalid_argument>("--turns and --length-mm: give one of them");
        if (!(length_mm_ > 0))
          throw dem::BadInput<std::invalid_argument>("--length-mm: " + format_number(length_mm_) + " must be > 0");
        seg.length_m = mm_to_m(length_mm_);
      }
      p.segments = {seg};
    }
    p.start_angle_rad = start_deg_ * kDegToRad;
    p.x_start_m = mm_to_m(x_start_mm_);
    p.segments_per_turn = whole(segments_per_turn_, "--segments-per-turn");
    p.radial_divisions = whole(radial_divisions_, "--radial-divisions");
    p.rim_divisions = whole(rim_divisions_, "--rim-divisions");
    p.axial_spacing_m = mm_to_m(axial_mm_);
    p.shaft_overhang_m = overhang_mm_ < 0 ? -1.0 : mm_to_m(overhang_mm_);
    p.periodic = periodic_;
    mesh = dem::make_screw(p);
    if (periodic_) {
      open_axis = 0;
      volume_label = "volume over the period";
    }
  } else if (kind_ == "trough") {
    dem::TroughParams p;
    p.radius_m = mm_to_m(radius_mm_);
    p.side_height_m = mm_to_m(side_height_mm_);
    p.length_m = given("length-mm") ? mm_to_m(length_mm_) : 1.0;
    p.x_start_m = mm_to_m(x_start_mm_);
    p.end_plates = !no_end_plates_;
    p.segments_per_turn = whole(segments_per_turn_, "--segments-per-turn");
    p.axial_spacing_m = mm_to_m(axial_mm_);
    mesh = dem::make_trough(p);
    open_axis = 2;
    volume_label = p.end_plates ? "volume held up to the top of the walls" : "";
  } else if (kind_ == "tube") {
    dem::TubeParams p;
    p.radius_m = mm_to_m(radius_mm_);
    p.length_m = given("length-mm") ? mm_to_m(length_mm_) : 0.225;
    p.x_start_m = mm_to_m(x_start_mm_);
    p.end_caps = end_caps_;
    p.circumscribed = circumscribed_;
    p.segments_per_turn = whole(segments_per_turn_, "--segments-per-turn");
    p.axial_spacing_m = mm_to_m(axial_mm_);
    mesh = dem::make_tube(p);
    if (!end_caps_) {
      open_axis = 0;
      volume_label = "volume inside";
    }
  } else {
    dem::HopperParams p;
    if (!top_mm_.empty()) {
      const auto v = mm_list(top_mm_, 2, "--top-mm");
      p.top_x_m = v[0];
      p.top_y_m = v[1];
    }
    if (!bottom_mm_.empty()) {
      const auto v = mm_list(bottom_mm_, 2, "--bottom-mm");
      p.bottom_x_m = v[0];
      p.bottom_y_m = v[1];
    }
    if (!at_mm_.empty()) {
      const auto v = mm_list(at_mm_, 3, "--at-mm");
      p.position = {v[0], v[1], v[2]};
    }
    p.height_m = mm_to_m(height_mm_);
    p.element_size_m = mm_to_m(element_mm_);
    mesh = dem::make_hopper(p);
    open_axis = 2;
    volume_label = "volume held between the openings";
  }

  if (vtp) dem::write_mesh_vtp(mesh, output_);
  else if (ascii_) dem::write_stl_ascii(mesh, output_);
  else dem::write_stl(mesh, output_);

  dem::Vec3 lo, hi;
  mesh.bounds(lo, hi);
  const std::size_t open = dem::open_edge_count(mesh);
  out.precision(6);
  out << kind_ << ": " << mesh.triangle_count() << " triangles, " << mesh.vertices.size() << " vertices -> " << output_
      << "\n";
  out << "bounds (mm): x " << m_to_mm(lo.x) << " .. " << m_to_mm(hi.x) << ", y " << m_to_mm(lo.y) << " .. "
      << m_to_mm(hi.y) << ", z " << m_to_mm(lo.z) << " .. " << m_to_mm(hi.z) << "\n";
  out << "surface area " << dem::surface_area(mesh) << " m2; "
      << (open == 0 ? "closed" : std::to_string(open) + " open edges") << (periodic_ ? " (periodic cuts joined)" : "")
      << "\n";
  if (open == 0 && open_axis < 0)
    out << volume_label << " " << dem::enclosed_volume(mesh) << " m3\n";
  else if (open_axis >= 0 && !volume_label.empty())
    out << volume_label << " " << dem::enclosed_volume(mesh, open_axis) << " m3\n";
}

}  // namespace auger::dem_cli
