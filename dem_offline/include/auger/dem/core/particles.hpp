#pragma once
/// Particle storage: structure of arrays, one radius and material per particle.
#include <cstdint>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem {

using ParticleIndex = std::uint32_t;

/// Spheres. Index order may change when the engine reorders them for locality; `id` stays.
struct Particles {
  std::vector<Vec3> x;       ///< centre, m
  std::vector<Vec3> v;       ///< velocity, m/s
  std::vector<Vec3> w;       ///< angular velocity, rad/s
  std::vector<Vec3> f;       ///< force of the last evaluation, N
  std::vector<Vec3> t;       ///< torque of the last evaluation, N m
  std::vector<double> radius;       ///< m
  std::vector<double> mass;         ///< kg
  std::vector<double> inv_inertia;  ///< 1 / (2/5 m R^2), 1/(kg m^2)
  std::vector<MaterialIndex> material;
  std::vector<std::uint32_t> id;    ///< stable identity (insertion order)

  std::size_t size() const { return x.size(); }
  /// Bytes held per particle by these arrays.
  static constexpr std::size_t bytes_per_particle() {
    return 5 * sizeof(Vec3) + 3 * sizeof(double) + sizeof(MaterialIndex) + sizeof(std::uint32_t);
  }
};

}  // namespace auger::dem
