// The closest-point search shared by a cell's voxels (MeshDistance::near, closestAmong) and the
// hinted one (closest) against the exact minimum over every triangle, on a mesh with long
// strips, overlapping parts and coincident faces.
#include "support/TestMeshes.h"
#include "mesh/MeshDistance.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;
using openvdb::Vec3I;

// The distance from p to triangle (a, b, c), by the closest of: the plane inside, the edges.
double bruteDistance(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
    auto segment = [&](const Vec3d& x, const Vec3d& y) {
        const double t = std::clamp((p - x).dot(y - x) / (y - x).lengthSqr(), 0.0, 1.0);
        return (p - x - (y - x) * t).length();
    };
    const Vec3d n = (b - a).cross(c - a).unit();
    const Vec3d q = p - n * (p - a).dot(n);
    const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                        (a - c).cross(q - c).dot(n) >= 0;
    return inside ? std::abs((p - a).dot(n)) : std::min({segment(a, b), segment(b, c), segment(c, a)});
}

TEST(ClosestPoint, SharedSearchMatchesTheExactMinimum) {
    TriangleMesh m = test::icosphere(5.0, 3);
    auto append = [&](const TriangleMesh& part, const Vec3d& offset) {
        const unsigned base = unsigned(m.positions.size());
        for (const Vec3d& p : part.positions) m.positions.push_back(p + offset);
        for (const Vec3I& t : part.triangles) m.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
    };
    append(test::torusMesh(6.0, 2.0, 48, 24), Vec3d(3.0, 0.5, 0.0));
    append(test::icosphere(5.0, 3), Vec3d(0.0));  // every face twice
    constexpr int kSides = 24;                    // a tube of strips 40 long
    const unsigned base = unsigned(m.positions.size());
    for (int i = 0; i < kSides; ++i) {
        const double a = 2.0 * M_PI * i / kSides;
        m.positions.emplace_back(7.0 * std::cos(a), -20.0, 7.0 * std::sin(a));
        m.positions.emplace_back(7.0 * std::cos(a), 20.0, 7.0 * std::sin(a));
    }
    for (int i = 0; i < kSides; ++i) {
        const unsigned a = base + 2 * i, b = base + 2 * ((i + 1) % kSides);
        m.triangles.emplace_back(a, b, a + 1);
        m.triangles.emplace_back(b, b + 1, a + 1);
    }
    const MeshDistance tree(m.positions, m.triangles);
    auto exact = [&](const Vec3d& p) {
        double best = std::numeric_limits<double>::infinity();
        for (const Vec3I& t : m.triangles)
            best = std::min(best, bruteDistance(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]));
        return best;
    };
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-12.0, 12.0), v(-1.0, 1.0);
    MeshDistance::NearSet near;
    int within = 0;
    for (int cell = 0; cell < 400; ++cell) {
        // As the band walk asks: a cell of radius r, voxels exact where closer than the cap.
        const Vec3d center(u(rng), u(rng), u(rng));
        const double r = 1.0, cap = 1.5;
        const MeshDistance::Closest c = tree.closest(center);
        ASSERT_NEAR(c.distance, exact(center), 1e-9);
        tree.near(center, std::min(cap, c.distance + r) + r, near);
        for (int i = 0; i < 8; ++i) {
            const Vec3d p = center + Vec3d(v(rng), v(rng), v(rng)) * (r / std::sqrt(3.0));
            const double truth = exact(p);
            const MeshDistance::Closest q = tree.closestAmong(p, near, cap);
            // Candidates are ranked in float: among triangles within its rounding (1e-7 of their
            // size) of each other the winner may be either, its own point exact.
            if (truth < cap) {
                ++within;
                ASSERT_NEAR(q.distance, truth, 1e-6) << "at " << p;
                const Vec3I& t = m.triangles[q.triangle];
                EXPECT_NEAR(bruteDistance(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]),
                            q.distance, 1e-12);
                EXPECT_NEAR((q.point - p).length(), q.distance, 1e-12);
            } else {
                EXPECT_GE(q.distance, std::min(truth, cap) - 1e-6);
            }
        }
    }
    EXPECT_GT(within, 300);  // the test reaches the surface often enough to mean something
}

}  // namespace
}  // namespace volt
