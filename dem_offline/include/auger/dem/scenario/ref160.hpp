#pragma once
/// The REF-160 reference case (shared/cases/REF-160/README.md): a 3-pitch periodic section of a
/// closed-tube screw conveyor, the shared screw mesh and settled start state.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "auger/dem/core/system.hpp"

namespace auger::dem {

/// REF-160 numbers from its README (SI).
struct Ref160 {
  static constexpr double kPeriod_m = 0.225;
  static constexpr double kPitch_m = 0.075;
  static constexpr double kFlightRadius_m = 0.080;
  static constexpr double kShaftRadius_m = 0.035;
  static constexpr double kTubeRadius_m = 0.085;
  static constexpr double kFlightThickness_m = 0.005;
  static constexpr double kParticleRadius_m = 0.003;
  static constexpr double kOmega50rpm_rad_s = -5.23599;  ///< 50 rpm, conveying toward +x
  static constexpr double kDt_s = 2.66e-5;
  static constexpr double kConveyorLength_m = 4.0;
  /// Spheres in the shared settled start state (its README): a file with another count is
  /// truncated or not the REF-160 start, and is refused.
  static constexpr std::size_t kSettledSpheres = 19076;
};

/// Options to build the case.
struct Ref160Options {
  std::string case_dir;                       ///< folder with screw.stl.gz and settled_xyz.txt.gz
  double omega_rad_s = Ref160::kOmega50rpm_rad_s;
  double dt_s = Ref160::kDt_s;
  int threads = 0;                            ///< 0: OpenMP default
  bool track_energy = false;
  double keep_below_z_m = std::numeric_limits<double>::infinity();  ///< keep only particles below
  double keep_fraction = 1.0;  ///< keep only this fraction of the spheres, the lowest ones (0, 1]
  double skin_m = 0.0;                        ///< 0: the engine default
  std::string rolling_model = "cdt";          ///< rolling law of both pairs (contact/registry.hpp)
  SystemConfig::MeshContacts mesh_contacts = SystemConfig::MeshContacts::kNearest;
};

/// A built case: the system and the index of the screw and tube walls.
struct Ref160System {
  std::unique_ptr<System> system;
  std::size_t screw_wall = 0;
  std::size_t tube_wall = 0;
};

/// Loads the mesh and start state from options.case_dir and builds the system. Throws
/// std::runtime_error naming the file and line on bad input, and naming the file when the start
/// state does not hold Ref160::kSettledSpheres spheres.
Ref160System make_ref160(const Ref160Options& options);

/// Reads "id x y z" lines (m; '#' comments), plain or gzip. Throws naming file and line, also for
/// a coordinate that is not finite and for an id given twice.
std::vector<Vec3> read_xyz(const std::string& path);

/// The environment variable that names the REF-160 folder (the one holding screw.stl.gz).
inline constexpr const char* kRef160DirEnv = "AUGER_REF160_DIR";

/// The REF-160 folder, found at run time (no path is built into the program): the first of
/// `candidates` that holds screw.stl.gz; else $AUGER_REF160_DIR when set (then it alone: a folder
/// without screw.stl.gz is an error); else, from the program's folder EXE, an installed layout
/// EXE/../share/auger/cases/REF-160, the build tree (EXE/../.. is the checkout: ROOT/shared/cases/
/// REF-160 or ROOT/../shared/cases/REF-160), then ../shared/cases/REF-160 and shared/cases/REF-160
/// from the current directory. Throws IoError (a std::runtime_error) listing where it looked.
std::string find_ref160_dir(const std::vector<std::string>& candidates = {});

}  // namespace auger::dem
