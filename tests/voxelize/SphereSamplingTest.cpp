#include "volume/VolumeFile.h"
#include "voxelize/SampleShape.h"
#include "voxelize/Primitives.h"

#include <openvdb/tools/Interpolation.h>

#include <gtest/gtest.h>

#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;

// The radius along `dir` where the trilinearly interpolated density crosses 0.5.
double isoRadius(const openvdb::FloatGrid& grid, const Vec3d& dir, double lo, double hi) {
    const openvdb::tools::GridSampler<openvdb::FloatGrid, openvdb::tools::BoxSampler> sampler(grid);
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (sampler.wsSample(dir * mid) > 0.5 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

TEST(SphereSampling, IsosurfaceRadiusWithinFiveHundredthsOfAVoxel) {
    initializeOpenVDB();
    SampleSettings s;
    s.voxelSize = 1.0;
    const Volume v = sampleShape(Sphere(20.0), s);
    std::mt19937 rng(7);
    std::normal_distribution<double> n;
    double worst = 0.0;
    for (int i = 0; i < 100; ++i) {
        const Vec3d dir = Vec3d(n(rng), n(rng), n(rng)).unit();
        worst = std::max(worst, std::abs(isoRadius(*v.density, dir, 15.0, 25.0) - 20.0));
    }
    EXPECT_LT(worst, 0.05);
}

TEST(SphereSampling, SmoothBandAndSparseInside) {
    initializeOpenVDB();
    SampleSettings s;
    s.voxelSize = 0.5;  // radius 100 voxels
    s.filter = {FilterKind::Gaussian, 2.0};
    const Volume v = sampleShape(Sphere(50.0), s);
    const auto acc = v.density->getConstAccessor();
    // Voxel (i, 0, 0) lies i - 100 voxels outside the surface.
    EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(0, 0, 0)), 1.0f);
    EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(100, 0, 0)), 0.5f);
    int fractional = 0;
    for (int i = 90; i <= 110; ++i) {
        const float d = acc.getValue(openvdb::Coord(i, 0, 0));
        if (d > 0.0f && d < 1.0f) ++fractional;
        EXPECT_LE(acc.getValue(openvdb::Coord(i + 1, 0, 0)), d);
    }
    EXPECT_EQ(fractional, 3);  // a filtered transition (|d| < 2 voxels), not a binary step
    EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(120, 0, 0)), 0.0f);
    EXPECT_FALSE(acc.isValueOn(openvdb::Coord(120, 0, 0)));
    // Most of the inside is stored as tiles, not as leaf voxels.
    const double ballVoxels = 4.0 / 3.0 * M_PI * 100.0 * 100.0 * 100.0;
    const double tileVoxels =
        double(v.density->tree().activeVoxelCount() - v.density->tree().activeLeafVoxelCount());
    EXPECT_GT(tileVoxels, 0.5 * ballVoxels);
    EXPECT_EQ(v.kind, VolumeKind::Sampled);
    EXPECT_EQ(v.filter, "gaussian");
}

TEST(SphereSampling, RefusesAGridThatCannotFit) {
    SampleSettings s;
    s.voxelSize = 1e-4;
    EXPECT_THROW(sampleShape(Sphere(100.0), s), std::invalid_argument);
}

}  // namespace
}  // namespace volt
