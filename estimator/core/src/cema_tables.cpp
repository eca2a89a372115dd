// CEMA 350's factor tables as data, each with its source (cema_tables.hpp): diameter, bearing,
// flight, paddle and overload factors, drive efficiency and maximum speed, looked up in SI.
#include "auger/estimator/cema_tables.hpp"

#include <cmath>
#include <cstring>

namespace auger {
namespace {

// Table L, diameter factor Fd by nominal screw diameter in inches.
// Source: CEMA 350 Table L as stored in nano0018/conveyor-cema-calc data/js/tableL.js; the same
// values in the Martin/CEMA catalogue excerpt and (6 to 24 in) in JMS screw_calc.py FD_TABLE
// (reference notes section 1.2, [V]).
struct DiameterFactor {
  double diameter_in;
  double fd;
};
constexpr DiameterFactor kDiameterFactor[] = {
    {6, 18},     {9, 31},     {10, 37},    {12, 55},   {14, 78},
    {16, 106},   {18, 135},   {20, 165},   {24, 235},  {30, 360},
    {36, 512},   {42, 720},   {48, 940},   {54, 1200}, {60, 1500},
};

// Table M, hanger bearing factor Fb. Source: nano0018 data/js/tableM.js and the Martin/CEMA
// excerpt (same numeric sequence; reference notes section 1.3, [V]). Ball 1.0 (group A);
// bronze family 1.7 and plastics 2.0 (groups B & C); Gatke 2.5 and nylon 3.5 as nano0018
// assigns them (the Martin excerpt's columns put 2.5 and 3.5 on Ertalyte and melamine: the
// assignment of these two is uncertain); hard iron 4.4 (group D, cement's series 2D).
constexpr double kBearingFactor[] = {
    1.0,  // kBall
    1.7,  // kBronze
    2.0,  // kPlastic
    2.5,  // kGatke
    3.5,  // kNylon
    4.4,  // kHardIron
};
static_assert(sizeof kBearingFactor / sizeof kBearingFactor[0] ==
                  static_cast<std::size_t>(CemaBearing::kCount),
              "one Fb per bearing type");

// Table J, flight factor Ff by trough loading 15 / 30 / 45 / 95 %. Source: nano0018
// data/js/tableJ.js and the Martin excerpt (reference notes section 1.4, [V]). 0 marks the
// Martin excerpt's "NR" (not recommended), where nano0018 stores 1.5 and 1.2 placeholders.
constexpr double kFlightLoading[] = {0.15, 0.30, 0.45, 0.95};
constexpr double kFlightFactor[][4] = {
    {1.00, 1.00, 1.00, 1.00},  // kStandard
    {1.10, 1.15, 1.20, 1.30},  // kCut
    {0.00, 1.50, 1.70, 2.20},  // kCutFolded (NR at 15 %)
    {1.05, 1.14, 1.20, 0.00},  // kRibbon (NR at 95 %)
};
static_assert(sizeof kFlightFactor / sizeof kFlightFactor[0] ==
                  static_cast<std::size_t>(CemaFlight::kCount),
              "one Ff row per flight type");

// Table K, paddle factor Fp for 0..4 standard paddles per pitch set at 45 deg reverse pitch.
// Source: nano0018 data/js/tableK.js, Martin excerpt, JMS FP_TABLE (reference notes 1.5, [V]).
constexpr double kPaddleFactor[] = {1.00, 1.29, 1.58, 1.87, 2.16};

// Table G1, overall drive efficiency e. Source: nano0018 data/js/tableG1.js (reference notes
// section 1.7, [S]): direct coupled / in-line 0.94; screw conveyor drive 0.88; shaft-mount
// drive 0.88; gearmotor or helical reducer with chain and sprockets 0.85.
constexpr double kDriveEfficiency[] = {0.94, 0.88, 0.88, 0.85};
static_assert(sizeof kDriveEfficiency / sizeof kDriveEfficiency[0] ==
                  static_cast<std::size_t>(CemaDrive::kCount),
              "one e per drive arrangement");

// Overload factor Fo: log fit of CEMA's chart used by nano0018 js/main.js (loadFZero) and JMS
// screw_calc.py (_overload_factor), reference notes section 1.6 [S]. CEMA applies it below
// 5.2 hp only.
constexpr double kOverloadA = 2.024;
constexpr double kOverloadB = 0.6115;
constexpr double kOverloadLimit_hp = 5.2;

// Table D, maximum recommended speed in rpm by nominal diameter (in) and loading class
// 15 % / 30A / 30B / 45 % / 95 %. Source: nano0018 data/js/tableD.js; the 45 % rows for 6 to
// 14 in match the Martin excerpt (reference notes section 1.8, [V]).
struct MaxSpeed {
  double diameter_in;
  double rpm[5];
};
constexpr MaxSpeed kMaxSpeed[] = {
    {6, {60, 120, 60, 165, 300}},   {9, {55, 100, 55, 155, 275}},
    {12, {50, 90, 50, 145, 255}},   {14, {50, 85, 47, 140, 240}},
    {16, {45, 80, 44, 130, 220}},   {18, {45, 75, 41, 120, 210}},
    {20, {40, 70, 38, 110, 190}},   {24, {40, 65, 36, 100, 170}},
    {30, {30, 50, 27, 70, 115}},    {36, {20, 35, 19, 40, 70}},
};

struct Named {
  const char* name;
  int value;
};
constexpr Named kBearingNames[] = {
    {"ball", 0}, {"bronze", 1}, {"plastic", 2}, {"gatke", 3}, {"nylon", 4}, {"hard_iron", 5},
};
constexpr Named kFlightNames[] = {
    {"standard", 0}, {"cut", 1}, {"cut_folded", 2}, {"ribbon", 3},
};
constexpr Named kDriveNames[] = {
    {"direct", 0}, {"screw_drive", 1}, {"shaft_mount", 2}, {"gearmotor_chain", 3},
};

template <std::size_t N>
bool find_name(const Named (&table)[N], const char* name, int* value) {
  if (name == nullptr) return false;
  for (const Named& n : table) {
    if (std::strcmp(n.name, name) == 0) {
      *value = n.value;
      return true;
    }
  }
  return false;
}

}  // namespace

double cema_diameter_factor(double diameter_m) {
  if (!(diameter_m > 0.0)) return 0.0;
  const double in = diameter_m / kM_per_in;
  constexpr std::size_t n = sizeof kDiameterFactor / sizeof kDiameterFactor[0];
  if (in <= kDiameterFactor[0].diameter_in) return kDiameterFactor[0].fd;
  for (std::size_t i = 1; i < n; ++i) {
    const DiameterFactor& lo = kDiameterFactor[i - 1];
    const DiameterFactor& hi = kDiameterFactor[i];
    if (in <= hi.diameter_in) {
      const double t = (in - lo.diameter_in) / (hi.diameter_in - lo.diameter_in);
      return lo.fd + t * (hi.fd - lo.fd);
    }
  }
  return kDiameterFactor[n - 1].fd;
}

double cema_bearing_factor(CemaBearing bearing) {
  const auto i = static_cast<std::size_t>(bearing);
  return i < static_cast<std::size_t>(CemaBearing::kCount) ? kBearingFactor[i] : 0.0;
}

double cema_flight_factor(CemaFlight flight, double loading) {
  const auto f = static_cast<std::size_t>(flight);
  if (f >= static_cast<std::size_t>(CemaFlight::kCount) || !(loading > 0.0)) return 0.0;
  std::size_t column = 3;
  for (std::size_t c = 0; c < 3; ++c) {
    if (loading <= kFlightLoading[c] + 1e-9) {
      column = c;
      break;
    }
  }
  return kFlightFactor[f][column];
}

double cema_paddle_factor(int paddles_per_pitch) {
  if (paddles_per_pitch < 0 || paddles_per_pitch > 4) return 0.0;
  return kPaddleFactor[paddles_per_pitch];
}

double cema_drive_efficiency(CemaDrive drive) {
  const auto i = static_cast<std::size_t>(drive);
  return i < static_cast<std::size_t>(CemaDrive::kCount) ? kDriveEfficiency[i] : 0.0;
}

double cema_overload_factor(double hp) {
  if (!(hp > 0.0) || hp >= kOverloadLimit_hp) return 1.0;
  const double fo = kOverloadA - kOverloadB * std::log(hp);
  return fo;  // 1.016 at the 5.2 hp limit; the fit would reach 1 at 5.34 hp
}

double cema_max_speed_rpm(double diameter_m, CemaLoading loading) {
  const auto column = static_cast<std::size_t>(loading);
  if (column >= static_cast<std::size_t>(CemaLoading::kCount) || !(diameter_m > 0.0)) return 0.0;
  const double in = diameter_m / kM_per_in + 0.5;
  const MaxSpeed* row = &kMaxSpeed[0];
  for (const MaxSpeed& m : kMaxSpeed)
    if (m.diameter_in <= in) row = &m;
  return row->rpm[column];
}

bool cema_bearing_from_name(const char* name, CemaBearing* out) {
  int v = 0;
  if (!find_name(kBearingNames, name, &v)) return false;
  *out = static_cast<CemaBearing>(v);
  return true;
}

bool cema_flight_from_name(const char* name, CemaFlight* out) {
  int v = 0;
  if (!find_name(kFlightNames, name, &v)) return false;
  *out = static_cast<CemaFlight>(v);
  return true;
}

bool cema_drive_from_name(const char* name, CemaDrive* out) {
  int v = 0;
  if (!find_name(kDriveNames, name, &v)) return false;
  *out = static_cast<CemaDrive>(v);
  return true;
}

}  // namespace auger
