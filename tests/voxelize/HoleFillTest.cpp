// Solids with holes: their holes patched with smooth surfaces (voxelize/HoleFill.h), measured
// against the closed surface they were cut from.
#include "support/IsoVolume.h"
#include "support/SurfaceError.h"
#include "support/TestMeshes.h"
#include "volume/VolumeFile.h"
#include "voxelize/HoleFill.h"
#include "voxelize/MeshRepair.h"
#include "voxelize/VoxelizeMesh.h"

#include <gtest/gtest.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>

namespace volt {
namespace {

using openvdb::Vec3d;
using openvdb::Vec3I;

// The twelve vertices of an icosahedron, unit length: the centers of the holes.
std::vector<Vec3d> icosahedronDirections() {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3d& d : v) d.normalize();
    return v;
}

// The distance along the normal from each point to the 0.5 surface, in voxels.
std::vector<double> surfaceOffsets(const openvdb::FloatGrid& density, const std::vector<test::SurfacePoint>& pts) {
    const test::TrilinearSampler sampler(density);
    const double h = density.voxelSize()[0];
    std::vector<double> out;
    for (const test::SurfacePoint& p : pts) out.push_back(std::abs(test::surfaceOffset(sampler, h, p)) / h);
    return out;
}

TEST(HoleFill, SphereWithTwelveRoundHolesComesOutRound) {
    // A sphere of radius 40 voxels with 12 round holes of radius 6 voxels: the patched 0.5
    // surface lies within half a voxel of the sphere everywhere, and away from the holes where
    // the closed sphere's does.
    initializeOpenVDB();
    constexpr double kRadius = 40.0, kHole = 6.0;
    const TriangleMesh closed = test::icosphere(kRadius, 5);
    TriangleMesh holed = closed;
    const std::vector<Vec3d> centers = icosahedronDirections();
    auto angleToHole = [&](const Vec3d& d) {
        double best = M_PI;
        for (const Vec3d& c : centers) best = std::min(best, std::acos(std::clamp(d.unitSafe().dot(c), -1.0, 1.0)));
        return best;
    };
    const double holeAngle = kHole / kRadius;
    std::erase_if(holed.triangles, [&](const Vec3I& t) {
        return angleToHole(holed.positions[t[0]] + holed.positions[t[1]] + holed.positions[t[2]]) < holeAngle;
    });
    VoxelizeSettings s;
    s.voxelSize = 1.0;
    VoxelizeReport report;
    const Volume patched = voxelizeMesh(holed, s, "holed sphere", &report);
    EXPECT_EQ(report.patchedParts, 1u);
    EXPECT_EQ(report.patchedHoles, 12u);
    EXPECT_EQ(report.shellParts, 0u);
    const Volume whole = voxelizeMesh(closed, s, "sphere");

    const std::vector<test::SurfacePoint> pts = test::spherePoints(kRadius, 6000);
    const std::vector<double> a = surfaceOffsets(*patched.density, pts), b = surfaceOffsets(*whole.density, pts);
    double worst = 0.0, worstInHoles = 0.0, closedAway = 0.0, patchedAway = 0.0, shift = 0.0;
    int inHoles = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        worst = std::max(worst, a[i]);
        // The holes' jagged rims reach a triangle (2.5 voxels) beyond their radius.
        const double fromHole = (angleToHole(pts[i].normal) - holeAngle) * kRadius;
        if (fromHole < 0.0) worstInHoles = std::max(worstInHoles, a[i]), ++inHoles;
        if (fromHole < 6.0) continue;
        closedAway = std::max(closedAway, b[i]);
        patchedAway = std::max(patchedAway, a[i]);
        shift = std::max(shift, std::abs(a[i] - b[i]));
    }
    std::printf("worst %.3f in holes %.3f (%d points), away: closed %.3f patched %.3f, shift %.3f\n", worst,
                worstInHoles, inHoles, closedAway, patchedAway, shift);
    EXPECT_GT(inHoles, 50);
    EXPECT_LT(worst, 0.5);
    EXPECT_LT(patchedAway, closedAway + 0.01);
}

}  // namespace
}  // namespace volt
