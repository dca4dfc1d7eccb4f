#pragma once
// Perlin's gradient noise (his 2002 "improved noise": quintic fade, 12 edge gradients) over a
// permutation drawn from a seed, so that a texture is the same on every run and machine.
//
//   volt::PerlinNoise noise(7);
//   double n = noise(p);                 // in about [-1, 1], 0 at every integer point
//   double t = noise.turbulence(p, 6);   // sum of |noise| over 6 octaves, in [0, 2)

#include <openvdb/Types.h>

#include <array>
#include <cstdint>

namespace volt {

class PerlinNoise {
public:
    explicit PerlinNoise(std::uint64_t seed);
    double operator()(const openvdb::Vec3d& p) const;
    /// sum over octaves i of |noise(2^i p)| / 2^i
    double turbulence(const openvdb::Vec3d& p, int octaves) const;

private:
    std::array<std::uint8_t, 512> perm_;  ///< a permutation of 0..255, twice
};

}  // namespace volt
