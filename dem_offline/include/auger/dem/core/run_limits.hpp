#pragma once
/// Limits of the values in scenario and sweep files that size a run's time, memory or threads,
/// checked where the files are read (docs/dem.md lists them). A value beyond them is refused
/// with the file, the line and the key, rather than running for ever or exhausting memory; the
/// refusal is a LimitError (errors.hpp).
#include <cstdint>
#include <string>

namespace auger::dem {

/// dt_s is 0 (automatic: rayleigh_fraction x the Rayleigh time) or within these (s). A DEM step
/// for conveyor particles is 1e-6 .. 1e-4 s; below 1e-9 s a second of conveying is 1e9 steps.
constexpr double kMinDt_s = 1e-9;
constexpr double kMaxDt_s = 1e-2;
/// rayleigh_fraction within these: the System refuses above max_rayleigh_fraction (0.5).
constexpr double kMinRayleighFraction = 1e-4;
constexpr double kMaxRayleighFraction = 0.5;
/// OpenMP threads at most (0: the default); each thread owns buffers sized by the particles.
constexpr int kMaxThreads = 1024;
/// Particles an insertion or a pour may create at most.
constexpr double kMaxParticles = 2e7;
/// Segments of a generated mesh (per turn, turns x per turn, around, along) at most.
constexpr double kMaxMeshSegments = 1e7;

/// Steps one run may take at most: at a 1e-5 s step that is 1e4 s of conveying, weeks of CPU
/// for a conveyor charge; what lies beyond is a mistyped time or timestep.
constexpr double kMaxRunSteps = 1e9;

/// Throws OverLimit<std::runtime_error>("<where>: dt_s ... ") (errors.hpp: a LimitError) unless
/// dt_s is 0 or within the limits.
void check_dt(double dt_s, const std::string& where);
/// Throws OverLimit<std::runtime_error>("<where>: threads ... ") unless 0 <= threads <= kMaxThreads.
void check_threads(long long threads, const std::string& where);
/// The steps of `seconds` at dt_s; throws OverLimit<std::runtime_error>("<where>: ...") when they
/// are more than kMaxRunSteps, BadInput<std::runtime_error> when not a count (a negative or NaN time).
std::uint64_t run_steps(double seconds, double dt_s, const std::string& where);

}  // namespace auger::dem
