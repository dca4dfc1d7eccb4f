// Solids with holes: their holes patched with smooth surfaces (mesh/HoleFill.h), measured
// against the closed surface they were cut from.
#include "support/IsoVolume.h"
#include "support/SurfaceError.h"
#include "support/TestMeshes.h"
#include "TempDir.h"
#include "volume/VolumeFile.h"
#include "mesh/MeshReader.h"
#include "voxelize/VoxelizeMesh.h"

#include <gtest/gtest.h>
#include <openvdb/tools/Interpolation.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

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
    EXPECT_EQ(report.filledParts, 1u);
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
    // Measured: 0.040 in the holes (a flat patch sags 0.45 there), 0.018 away, 0 shift.
    EXPECT_GT(inHoles, 50);
    EXPECT_LT(worst, 0.5);
    EXPECT_LT(worstInHoles, 0.15);
    EXPECT_LT(patchedAway, closedAway + 0.01);
    EXPECT_LT(shift, 0.01);
}

TEST(HoleFill, AHoleOfEdgesFarShorterThanAVoxelIsFound) {
    // A scan at a coarse resolution: the hole's rim edges are a seventh of a voxel long. Each
    // is a rim (nothing covers it), so the hole is found and patched, and the volume is the
    // closed sphere's.
    initializeOpenVDB();
    TriangleMesh holed = test::icosphere(40.0, 6);  // edges about 0.6
    std::erase_if(holed.triangles, [&](const Vec3I& t) {
        return (holed.positions[t[0]] + holed.positions[t[1]] + holed.positions[t[2]])[1] / 3.0 > 36.0;
    });
    VoxelizeSettings s;
    s.voxelSize = 4.0;
    VoxelizeReport report;
    const Volume v = voxelizeMesh(holed, s, "fine", &report);
    EXPECT_EQ(report.repair.rimEdges, report.repair.boundaryEdges);
    EXPECT_EQ(report.patchedHoles, 1u);
    const Volume closed = voxelizeMesh(test::icosphere(40.0, 6), s, "closed");
    EXPECT_NEAR(test::isoVolume(*v.density) / test::isoVolume(*closed.density), 1.0, 0.01);
}

// libcgal-demo's meshes, from the data archive it ships.
std::filesystem::path cgalMesh(const test::TempDir& dir, const std::string& name) {
    const std::string archive = "/usr/share/doc/libcgal-dev/data.tar.gz";
    const std::string command =
        "tar -xzf " + archive + " -C " + dir.path().string() + " data/meshes/" + name + " 2>/dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << "libcgal-demo is not installed (scripts/install-deps.sh)";
    return dir.path() / "data/meshes" / name;
}

TEST(HoleFill, ElephantWithHolesWeighsTheClosedElephant) {
    // CGAL's hole-filling test mesh: 18% of the elephant's surface missing in 106 holes. Filled by
    // default, its 0.5 surface encloses the closed elephant's volume (measured: +0.01%; as a
    // shell it held 0.12 of it).
    initializeOpenVDB();
    const test::TempDir dir;
    VoxelizeSettings s;
    s.resolution = 256;
    VoxelizeReport report;
    const Volume holed = voxelizeMesh(readMesh(cgalMesh(dir, "elephant-with-holes.off")), s, "holed", &report);
    EXPECT_EQ(report.filledParts, 1u);
    EXPECT_EQ(report.patchedHoles, 106u);
    EXPECT_EQ(report.unpatchedHoles, 0u);
    EXPECT_EQ(report.shellParts, 0u);
    const Volume closed = voxelizeMesh(readMesh(cgalMesh(dir, "elephant.off")), s, "closed");
    EXPECT_NEAR(test::isoVolume(*holed.density) / test::isoVolume(*closed.density), 1.0, 0.02);
}

TEST(HoleFill, AFilledHoleHasNoSteps) {
    // assimp's sphere with a hole in its lowest cap: across the hole the 0.5 surface, sampled
    // every tenth of a voxel, moves by far less than a voxel from one sample to the next (the
    // winding number's fill alone was a staircase of whole voxels).
    initializeOpenVDB();
    VoxelizeSettings s;
    s.resolution = 128;
    VoxelizeReport report;
    const Volume v = voxelizeMesh(readMesh("/usr/share/assimp/models/STL/sphereWithHole.stl"), s, "sphere", &report);
    EXPECT_EQ(report.patchedHoles, 1u);
    const test::TrilinearSampler sampler(*v.density);
    const double h = v.density->voxelSize()[0];
    const Vec3d center(1.5, 1.5, 1.5);
    double worstStep = 0.0, previous = 0.0;
    for (int i = 0; i <= 60; ++i) {  // a line across the hole's middle, (1.33, 1.45, 0.07)
        const Vec3d d = (Vec3d(1.0 + 0.011 * i, 1.45, 0.0) - center).unit();
        const double t = test::surfaceOffset(sampler, h, {center + d * 1.49, d}) / h;
        if (i > 0) worstStep = std::max(worstStep, std::abs(t - previous));
        previous = t;
    }
    EXPECT_LT(worstStep, 0.25);
}

}  // namespace
}  // namespace volt
