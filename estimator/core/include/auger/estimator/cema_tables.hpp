#pragma once
/// CEMA 350 factor tables for the screw conveyor horsepower method, as data.
///
/// Every value lives in cema_tables.cpp with its source in a comment (the sources are those of
/// the project's reference notes, reference/screw-conveyor-methods.md sections 1.2 to 1.8).
/// The tables are in CEMA's own units (inches, rpm); the lookups take SI and convert.
/// No heap, no exceptions: the estimator core and the controller firmware compile this.
#include <cstddef>

namespace auger {

/// Exact conversions between CEMA's imperial units and SI.
constexpr double kM_per_in = 0.0254;
constexpr double kM_per_ft = 0.3048;
constexpr double kKg_per_lb = 0.45359237;
constexpr double kW_per_hp = 745.69987158227022;  ///< mechanical horsepower, 550 ft lbf/s
constexpr double kM3_per_ft3 = kM_per_ft * kM_per_ft * kM_per_ft;
constexpr double kKg_m3_per_lb_ft3 = kKg_per_lb / kM3_per_ft3;  ///< 1 lb/ft3 = 16.018 kg/m3

/// Hanger bearing type, grouped as in CEMA Table M (bearing factor Fb).
enum class CemaBearing {
  kBall,          ///< component group A
  kBronze,        ///< groups B & C: babbitt, bronze, oil-impregnated bronze or wood, ...
  kPlastic,       ///< groups B & C: Nylatron, plastic resin, Teflon, UHMW
  kGatke,         ///< groups B & C
  kNylon,         ///< groups B & C
  kHardIron,      ///< group D: chilled hard iron, hardened alloy sleeve, Stellite
  kCount
};

/// Flight type, CEMA Table J (flight factor Ff).
enum class CemaFlight { kStandard, kCut, kCutFolded, kRibbon, kCount };

/// Drive arrangement, CEMA Table G1 (overall drive efficiency e).
enum class CemaDrive { kDirectCoupled, kScrewConveyorDrive, kShaftMount, kGearmotorChain, kCount };

/// Trough loading classes of CEMA Table D (the 30B class is for heavier, abrasive materials
/// such as cement and halves the allowed speed of 30A).
enum class CemaLoading { k15, k30A, k30B, k45, k95, kCount };

/// Diameter factor Fd (CEMA Table L) for a screw of outer diameter `diameter_m`. Between the
/// table's nominal sizes (6 to 60 in) the factor is interpolated linearly in the diameter;
/// outside them it is clamped to the end values. Returns 0 for a non-positive diameter.
double cema_diameter_factor(double diameter_m);

/// Hanger bearing factor Fb (CEMA Table M). 0 for kCount.
double cema_bearing_factor(CemaBearing bearing);

/// Flight factor Ff (CEMA Table J) for the trough loading `loading` (a fraction, 0.15 to 0.95;
/// the column is the smallest tabulated loading at or above it, 95 % for anything above 45 %).
/// Returns 0 where CEMA says "not recommended" (cut & folded at 15 %, ribbon at 95 %).
double cema_flight_factor(CemaFlight flight, double loading);

/// Paddle factor Fp (CEMA Table K) for 0 to 4 standard paddles per pitch; 0 outside that.
double cema_paddle_factor(int paddles_per_pitch);

/// Overall drive efficiency e (CEMA Table G1). 0 for kCount.
double cema_drive_efficiency(CemaDrive drive);

/// Overload factor Fo for a shaft horsepower `hp` (friction plus material, in hp): the log fit
/// 2.024 - 0.6115 ln(hp) of CEMA's chart below 5.2 hp, 1 at and above. The fit is the one two
/// independent open implementations use; CEMA's chart itself was not available. For hp <= 0
/// returns 1 (nothing to overload).
double cema_overload_factor(double hp);

/// Maximum recommended speed in rpm (CEMA Table D) for a screw of outer diameter `diameter_m`
/// in loading class `loading`: the value of the largest nominal size (6 to 36 in) not above
/// the diameter plus 0.5 in, clamped to the table. 0 for kCount or a non-positive diameter.
double cema_max_speed_rpm(double diameter_m, CemaLoading loading);

/// Table names for the command line ("ball", "bronze", "plastic", "gatke", "nylon",
/// "hard_iron"; "standard", "cut", "cut_folded", "ribbon"; "direct", "screw_drive",
/// "shaft_mount", "gearmotor_chain"). False for an unknown name.
bool cema_bearing_from_name(const char* name, CemaBearing* out);
bool cema_flight_from_name(const char* name, CemaFlight* out);
bool cema_drive_from_name(const char* name, CemaDrive* out);

}  // namespace auger
