#pragma once
// `auger-dem mesh screw|trough|tube|hopper [options] -o OUT.stl|OUT.vtp`: builds a mesh with the
// generators of auger/dem/walls/screw_geometry.hpp (mm and degrees on the command line), writes it and
// prints its triangle count, bounds and volume.
#include <CLI/CLI.hpp>

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace auger::dem_cli {

class MeshCommand {
 public:
  /// Adds the `mesh` subcommand to app, run by its callback; the object must outlive app's parsing.
  explicit MeshCommand(CLI::App& app);
  MeshCommand(const MeshCommand&) = delete;
  MeshCommand& operator=(const MeshCommand&) = delete;

  /// Builds, writes and summarises the mesh. Throws std::invalid_argument naming the option for
  /// a bad or misplaced option, std::runtime_error when the file cannot be written.
  void run(std::ostream& out) const;

 private:
  CLI::Option* add(const std::string& name, double& value, const std::string& help, const std::string& kinds);
  CLI::Option* add_flag(const std::string& name, bool& value, const std::string& help, const std::string& kinds);
  bool given(const std::string& name) const;

  CLI::App* sub_ = nullptr;
  std::map<std::string, std::pair<CLI::Option*, std::string>> options_;  // name -> option, kinds it applies to
  std::string kind_, output_, hand_ = "right", segments_, top_mm_, bottom_mm_, at_mm_;
  bool ascii_ = false, periodic_ = false, no_end_plates_ = false, end_caps_ = false, circumscribed_ = false;
  double outer_mm_ = 160, outer_end_mm_ = 0, shaft_mm_ = 70, pitch_mm_ = 75, pitch_end_mm_ = 0, thickness_mm_ = 5;
  double turns_ = 3, length_mm_ = 0, start_deg_ = 0, x_start_mm_ = 0, axial_mm_ = 0, overhang_mm_ = -1;
  double segments_per_turn_ = 90, radial_divisions_ = 9, rim_divisions_ = 2;
  double radius_mm_ = 85, side_height_mm_ = 85, height_mm_ = 300, element_mm_ = 0;
};

}  // namespace auger::dem_cli
