// Signed distances of the primitives against independent computations.
#include "voxelize/Primitives.h"
#include "voxelize/ScrewThread.h"

#include <gtest/gtest.h>

#include <random>

namespace volt {
namespace {

std::vector<Vec3d> randomPoints(double extent, int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<Vec3d> pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
    return pts;
}

TEST(PrimitiveDistance, EllipsoidWithEqualRadiiIsASphere) {
    const Ellipsoid e(Vec3d(7.0));
    const Sphere s(7.0);
    for (const Vec3d& p : randomPoints(12.0, 500, 1))
        EXPECT_NEAR(e.signedDistance(p), s.signedDistance(p), 1e-9) << p;
}

TEST(PrimitiveDistance, EllipsoidAgainstADenseSurfaceSampling) {
    const Vec3d r(10.0, 4.0, 6.0);
    const Ellipsoid e(r);
    // Closest point by brute force over the parametric surface, refined locally.
    auto bruteForce = [&](const Vec3d& p) {
        auto at = [&](double u, double v) {
            return Vec3d(r[0] * std::cos(u) * std::cos(v), r[1] * std::sin(v),
                         r[2] * std::sin(u) * std::cos(v));
        };
        double best = 1e30, bu = 0, bv = 0;
        for (int i = 0; i < 400; ++i)
            for (int j = 0; j <= 200; ++j) {
                const double u = 2 * M_PI * i / 400, v = -M_PI / 2 + M_PI * j / 200;
                const double d = (at(u, v) - p).length();
                if (d < best) best = d, bu = u, bv = v;
            }
        for (double step = M_PI / 200; step > 1e-10; step *= 0.5)
            for (int di = -1; di <= 1; ++di)
                for (int dj = -1; dj <= 1; ++dj) {
                    const double d = (at(bu + di * step, bv + dj * step) - p).length();
                    if (d < best) best = d, bu += di * step, bv += dj * step;
                }
        return best;
    };
    for (const Vec3d& p : randomPoints(13.0, 40, 2))
        EXPECT_NEAR(std::abs(e.signedDistance(p)), bruteForce(p), 1e-6) << p;
    EXPECT_LT(e.signedDistance(Vec3d(0.0)), 0.0);
    EXPECT_NEAR(e.signedDistance(Vec3d(0.0)), -4.0, 1e-9);
    EXPECT_NEAR(e.signedDistance(Vec3d(12.0, 0.0, 0.0)), 2.0, 1e-9);
}

TEST(PrimitiveDistance, HexPrismEqualsItsPolygon) {
    // Two independent computations: folding into one sector, and the distance to 6 edges.
    const HexPrism hex(9.0, 5.0);
    std::vector<Vec3d> corners;
    for (int k = 0; k < 6; ++k)
        corners.emplace_back(9.0 * std::cos(k * M_PI / 3), 0.0, 9.0 * std::sin(k * M_PI / 3));
    const Polygon poly(corners, 5.0);
    for (const Vec3d& p : randomPoints(12.0, 2000, 3))
        EXPECT_NEAR(hex.signedDistance(p), poly.signedDistance(p), 1e-9) << p;
}

TEST(PrimitiveDistance, ConeWithEqualRadiiIsACylinderAndBoxIsExact) {
    const Cone cone(5.0, 8.0, 5.0);
    const Cylinder cyl(5.0, 8.0);
    for (const Vec3d& p : randomPoints(10.0, 1000, 4))
        EXPECT_NEAR(cone.signedDistance(p), cyl.signedDistance(p), 1e-9);
    const Box box(Vec3d(2.0, 4.0, 6.0));
    EXPECT_DOUBLE_EQ(box.signedDistance(Vec3d(0.0)), -1.0);
    EXPECT_DOUBLE_EQ(box.signedDistance(Vec3d(4.0, 5.0, 3.0)), std::sqrt(9.0 + 9.0));
    const Cone tip(3.0, 4.0, 0.0);
    EXPECT_NEAR(tip.signedDistance(Vec3d(0.0, 3.0, 0.0)), 1.0, 1e-12);  // above the apex at y = 2
    EXPECT_NEAR(tip.signedDistance(Vec3d(0.0, -2.0, 0.0)), 0.0, 1e-12);
}

TEST(PrimitiveDistance, TorusPolygonAndHalfSpace) {
    const Torus t(10.0, 2.0);
    EXPECT_DOUBLE_EQ(t.signedDistance(Vec3d(10.0, 0.0, 0.0)), -2.0);
    EXPECT_DOUBLE_EQ(t.signedDistance(Vec3d(0.0)), 8.0);
    const Polygon square({{-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5}}, 2.0);
    EXPECT_DOUBLE_EQ(square.signedDistance(Vec3d(0.0)), -1.0);
    EXPECT_DOUBLE_EQ(square.signedDistance(Vec3d(0.0, 4.0, 0.0)), 3.0);
    EXPECT_DOUBLE_EQ(square.signedDistance(Vec3d(8.0, 0.0, 0.0)), 3.0);
    EXPECT_THROW(Polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 1}}, 1.0), std::invalid_argument);
    const HalfSpace h(Vec3d(0.0, 2.0, 0.0), 4.0);  // y <= 2
    EXPECT_DOUBLE_EQ(h.signedDistance(Vec3d(1.0, 5.0, 1.0)), 3.0);
}

TEST(PrimitiveDistance, ThreadIsHelical) {
    const ScrewThread t(10.0, 2.0, 40.0);
    // Along the ray at angle theta, the crest (radius 10) repeats every pitch and is offset by
    // pitch * theta / (2 pi): a quarter turn moves it by half a millimetre.
    auto crestOffset = [&](double theta) {  // the circular mean of the crest's phase
        const Vec3d dir(std::cos(theta), 0.0, std::sin(theta));
        double c = 0, s = 0;
        for (int i = 0; i < 2000; ++i) {
            const double y = -1.0 + 2.0 * i / 2000.0;
            if (t.signedDistance(dir * 9.99 + Vec3d(0, y, 0)) < 0.0)
                c += std::cos(M_PI * y), s += std::sin(M_PI * y);
        }
        return std::atan2(s, c) / M_PI;
    };
    const double y0 = crestOffset(0.0), y1 = crestOffset(M_PI / 2);
    double shift = y1 - y0;
    shift -= 2.0 * std::round(shift / 2.0);
    EXPECT_NEAR(shift, 0.5, 0.01);
    EXPECT_NEAR(t.signedDistance(Vec3d(0.0)), -t.minorRadius(), 1e-9);
    EXPECT_NEAR(t.minorRadius(), 10.0 - 0.625 * 0.866025 * 2.0, 1e-9);
    EXPECT_GT(t.signedDistance(Vec3d(10.5, 0.0, 0.0)), 0.0);
    EXPECT_THROW(ScrewThread(10.0, 1.0, 5.0, 2.0), std::invalid_argument);  // too deep for 60 degrees
}

}  // namespace
}  // namespace volt
