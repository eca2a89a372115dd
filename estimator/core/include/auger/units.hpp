#pragma once
/// Unit conversions at the edges. Inside the code everything is SI (m, kg, s, W, rad/s);
/// rpm, mm, t/h and kW appear only in files, command lines and CAN signals.

namespace auger {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity_m_s2 = 9.81;

constexpr double rpm_to_rad_s(double rpm) { return rpm * (2.0 * kPi / 60.0); }
constexpr double rad_s_to_rpm(double rad_s) { return rad_s * (60.0 / (2.0 * kPi)); }
constexpr double mm_to_m(double mm) { return mm * 1e-3; }
constexpr double m_to_mm(double m) { return m * 1e3; }
constexpr double tph_to_kg_s(double tph) { return tph * (1000.0 / 3600.0); }
constexpr double kg_s_to_tph(double kg_s) { return kg_s * (3600.0 / 1000.0); }
constexpr double kW_to_W(double kW) { return kW * 1e3; }
constexpr double W_to_kW(double W) { return W * 1e-3; }

}  // namespace auger
