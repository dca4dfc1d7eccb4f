#include "texture/Noise.h"

#include <cmath>
#include <numeric>

namespace volt {

namespace {

std::uint64_t splitmix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
double lerp(double t, double a, double b) { return a + t * (b - a); }

// The dot product of (x, y, z) with one of the 12 directions to a cube's edge midpoints.
double grad(int hash, double x, double y, double z) {
    const int h = hash & 15;
    const double u = h < 8 ? x : y, v = h < 4 ? y : h == 12 || h == 14 ? x : z;
    return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

}  // namespace

PerlinNoise::PerlinNoise(std::uint64_t seed) {
    std::array<std::uint8_t, 256> p;
    std::iota(p.begin(), p.end(), 0);
    std::uint64_t state = seed;
    for (int i = 255; i > 0; --i) std::swap(p[i], p[splitmix(state) % (i + 1)]);  // Fisher-Yates
    for (int i = 0; i < 512; ++i) perm_[i] = p[i & 255];
}

double PerlinNoise::operator()(const openvdb::Vec3d& q) const {
    const double fx = std::floor(q[0]), fy = std::floor(q[1]), fz = std::floor(q[2]);
    const int X = static_cast<int>(static_cast<long long>(fx) & 255),
              Y = static_cast<int>(static_cast<long long>(fy) & 255),
              Z = static_cast<int>(static_cast<long long>(fz) & 255);
    const double x = q[0] - fx, y = q[1] - fy, z = q[2] - fz;
    const double u = fade(x), v = fade(y), w = fade(z);
    const auto& P = perm_;
    const int A = P[X] + Y, AA = P[A] + Z, AB = P[A + 1] + Z, B = P[X + 1] + Y, BA = P[B] + Z,
              BB = P[B + 1] + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(P[AA], x, y, z), grad(P[BA], x - 1, y, z)),
                     lerp(u, grad(P[AB], x, y - 1, z), grad(P[BB], x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(P[AA + 1], x, y, z - 1), grad(P[BA + 1], x - 1, y, z - 1)),
                     lerp(u, grad(P[AB + 1], x, y - 1, z - 1), grad(P[BB + 1], x - 1, y - 1, z - 1))));
}

double PerlinNoise::turbulence(const openvdb::Vec3d& p, int octaves) const {
    double sum = 0.0, f = 1.0;
    for (int i = 0; i < octaves; ++i, f *= 2.0) sum += std::abs((*this)(p * f)) / f;
    return sum;
}

}  // namespace volt
