// Voxelizing meshes: enclosed volumes against the meshes' exact volumes, robustness on broken
// meshes, and every reader on real files.
#include "TempDir.h"
#include "support/IsoVolume.h"
#include "support/TestMeshes.h"
#include "volume/VolumeFile.h"
#include "voxelize/MeshReader.h"
#include "voxelize/MeshRepair.h"
#include "voxelize/VoxelizeMesh.h"

#include <gtest/gtest.h>

#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;
using openvdb::Vec3I;

double voxelizedVolume(const TriangleMesh& mesh, int resolution = 128) {
    initializeOpenVDB();
    VoxelizeSettings s;
    s.resolution = resolution;
    return test::isoVolume(*voxelizeMesh(mesh, s, "test").density);
}

TEST(MeshVolume, IcosphereWithinHalfAPercent) {
    const TriangleMesh m = test::icosphere(10.0, 4);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.005);
}

TEST(MeshVolume, TorusWithinHalfAPercent) {
    const TriangleMesh m = test::torusMesh(10.0, 4.0, 96, 48);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.005);
}

TEST(MeshVolume, CubeWithAHoleWithinHalfAPercent) {
    const TriangleMesh m = test::cubeWithHole(5.0);
    ASSERT_NEAR(test::meshVolume(m), 6.0 * 125.0, 1e-9);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.005);
}

TEST(MeshRobustness, PunchedHoleGivesNearlyTheClosedSolid) {
    TriangleMesh m = test::icosphere(10.0, 4);
    const double closed = test::meshVolume(m);
    // Remove the cap around +y: about 2% of the triangles.
    std::vector<Vec3I> kept;
    for (const Vec3I& t : m.triangles)
        if ((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]])[1] / 3.0 < 9.7) kept.push_back(t);
    ASSERT_LT(kept.size(), m.triangles.size() * 0.99);
    m.triangles = kept;
    EXPECT_NEAR(voxelizedVolume(m) / closed, 1.0, 0.01);
}

TEST(MeshRobustness, FlippedAndDuplicatedFacesAndInsideOutMeshes) {
    const TriangleMesh closed = test::icosphere(10.0, 3);
    const double exact = test::meshVolume(closed);
    TriangleMesh broken = closed;
    std::mt19937 rng(5);
    for (Vec3I& t : broken.triangles)
        if (rng() % 10 == 0) std::swap(t[1], t[2]);  // 10% flipped
    const std::size_t n = broken.triangles.size();
    for (std::size_t i = 0; i < n; i += 7) broken.triangles.push_back(broken.triangles[i]);  // duplicates
    RepairReport report;
    repairForSolid(broken, &report);
    EXPECT_GT(report.duplicates, 0u);
    EXPECT_GT(report.reoriented, 0u);
    EXPECT_NEAR(voxelizedVolume(broken) / exact, 1.0, 0.005);

    TriangleMesh insideOut = closed;
    for (Vec3I& t : insideOut.triangles) std::swap(t[1], t[2]);
    EXPECT_NEAR(voxelizedVolume(insideOut) / exact, 1.0, 0.005);
}

TEST(MeshRobustness, OverlappingAndSeparateComponentsUnite) {
    // Two overlapping spheres and a third apart: the solid is their union.
    TriangleMesh m = test::icosphere(6.0, 4);
    const TriangleMesh one = m;
    auto append = [&](const Vec3d& offset) {
        const unsigned base = static_cast<unsigned>(m.positions.size());
        for (const Vec3d& p : one.positions) m.positions.push_back(p + offset);
        for (const Vec3I& t : one.triangles) m.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
    };
    append(Vec3d(6.0, 0.0, 0.0));
    append(Vec3d(-20.0, 0.0, 0.0));
    const double sphere = test::meshVolume(one);
    // Two spheres of radius r at distance d overlap in a lens of pi (4r + d)(2r - d)^2 / 12;
    // scaled by the polyhedron's own volume for its faceting.
    const double r = 6.0, d = 6.0, ball = 4.0 / 3.0 * M_PI * r * r * r;
    const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0 * sphere / ball;
    EXPECT_NEAR(voxelizedVolume(m, 192) / (3 * sphere - lens), 1.0, 0.01);
}

TEST(MeshRobustness, CavityStaysHollow) {
    // An outer sphere with an inward-facing inner sphere: a hollow shell, not a filled ball.
    TriangleMesh m = test::icosphere(10.0, 4);
    const TriangleMesh inner = test::icosphere(6.0, 4);
    const unsigned base = static_cast<unsigned>(m.positions.size());
    m.positions.insert(m.positions.end(), inner.positions.begin(), inner.positions.end());
    for (const Vec3I& t : inner.triangles) m.triangles.emplace_back(t[0] + base, t[2] + base, t[1] + base);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.01);
}

TEST(MeshReaders, EveryFormatGivesTheSameSolid) {
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(10.0, 3);
    test::writeObj(m, dir / "s.obj");
    test::writeStl(m, dir / "s.stl");
    test::writeOff(m, dir / "s.off");
    test::writePly(m, std::vector<std::array<int, 3>>(m.positions.size(), {255, 128, 0}), dir / "s.ply");
    test::writeGltf(m, Vec3d(100.0, 0.0, 0.0), {1.0, 0.5, 0.25, 1.0}, dir / "s.gltf");
    const double exact = test::meshVolume(m);
    for (const char* name : {"s.obj", "s.stl", "s.off", "s.ply", "s.gltf"}) {
        const TriangleMesh read = readMesh(dir / name);
        EXPECT_EQ(read.triangles.size(), m.triangles.size()) << name;
        EXPECT_NEAR(test::meshVolume(read) / exact, 1.0, 1e-6) << name;
    }
    // glTF: the node's translation is applied; PLY: byte colors are sRGB.
    const TriangleMesh gltf = readMesh(dir / "s.gltf");
    EXPECT_NEAR(gltf.bounds().min()[0], 90.0, 1e-4);
    EXPECT_NEAR(gltf.colorAt(0, 0.3, 0.3)[1], 0.5, 1e-6);
    const TriangleMesh ply = readMesh(dir / "s.ply");
    EXPECT_NEAR(ply.colorAt(0, 0.3, 0.3)[1], std::pow((128 / 255.0 + 0.055) / 1.055, 2.4), 1e-5);
}

}  // namespace
}  // namespace volt
