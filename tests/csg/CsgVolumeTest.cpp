// Voxel CSG: enclosed volumes of combined primitives against their closed forms, transforms,
// colors, and mesh and volume operands read from real files.
#include "TempDir.h"
#include "csg/CsgVolume.h"
#include "support/IsoVolume.h"
#include "support/LanguageError.h"
#include "support/TestMeshes.h"
#include "volume/VolumeFile.h"

#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <cmath>

namespace volt::csg {
namespace {

using openvdb::Vec3d;

Volume build(const std::string& expression, double voxelSize = 1.0) {
    Overrides o;
    o.voxelSize = voxelSize;
    return buildVolume(lang::inlineSource(expression), o);
}

double enclosed(const Volume& v) { return test::isoVolume(*v.density); }

double ball(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

TEST(CsgVolume, BoxMinusSphere) {
    // A cube of side 40 with an eighth of a ball of radius 20 bitten out of a corner.
    const double exact = 40.0 * 40.0 * 40.0 - ball(20.0) / 8.0;
    const double v = enclosed(build("difference(box([40, 40, 40]), translate([20, 20, 20], sphere(20)))"));
    EXPECT_NEAR(v / exact, 1.0, 0.005) << v << " vs " << exact;
}

TEST(CsgVolume, CylinderIntersectSphere) {
    // The ball of radius 20 within the cylinder of radius 16 (whose caps lie beyond the ball).
    const double R = 20.0, rho = 16.0;
    const double exact = 4.0 / 3.0 * M_PI * (R * R * R - std::pow(R * R - rho * rho, 1.5));
    const double v = enclosed(build("intersection(cylinder(16, 44), sphere(20))"));
    EXPECT_NEAR(v / exact, 1.0, 0.005) << v << " vs " << exact;
}

TEST(CsgVolume, UnionOfOverlappingSpheres) {
    const double r = 15.0, d = 16.0;
    const double exact = 2.0 * ball(r) - M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
    const double v =
        enclosed(build("union(translate([-8, 0, 0], sphere(15)), translate([8, 0, 0], sphere(15)))"));
    EXPECT_NEAR(v / exact, 1.0, 0.005) << v << " vs " << exact;
}

TEST(CsgVolume, TransformsMoveAndScale) {
    // Rotating by 90 degrees about z takes +x to +y.
    const Volume moved = build("rotate([0, 0, 90], translate([10, 0, 0], sphere(3)))");
    const auto acc = moved.density->getConstAccessor();
    EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(0, 10, 0)), 1.0f);
    EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(10, 0, 0)), 0.0f);
    // About x, then y (the scene's convention, volume/Affine.h): +y to +z to +x; and nested
    // transforms apply innermost first.
    const Volume turned = build("rotate([90, 90, 0], translate([0, 10, 0], sphere(3)))");
    EXPECT_FLOAT_EQ(turned.density->getConstAccessor().getValue(openvdb::Coord(10, 0, 0)), 1.0f);
    const Volume nested =
        build("translate([0, 0, 10], rotate([0, 0, 90], translate([10, 0, 0], sphere(3))))");
    EXPECT_FLOAT_EQ(nested.density->getConstAccessor().getValue(openvdb::Coord(0, 10, 10)), 1.0f);
    const double v = enclosed(build("scale(2, sphere(8))"));
    EXPECT_NEAR(v / ball(16.0), 1.0, 0.005);
    // An ellipsoid by non-uniform scale: its 0.5 surface is the scaled sphere's to within the
    // distance bound's error, which the filter profile turns into a small volume error.
    const double e = enclosed(build("scale([2, 1, 1], sphere(10))"));
    EXPECT_NEAR(e / (2.0 * ball(10.0)), 1.0, 0.01);
}

TEST(CsgVolume, ColorsFollowTheOperandThatWins) {
    const Volume v =
        build("union(color([1, 0, 0], sphere(5)), color([0, 0, 1], translate([20, 0, 0], sphere(5))))");
    ASSERT_TRUE(v.color);
    const auto acc = v.color->getConstAccessor();
    EXPECT_EQ(acc.getValue(openvdb::Coord(0, 0, 0)), openvdb::Vec3s(1, 0, 0));
    EXPECT_EQ(acc.getValue(openvdb::Coord(20, 0, 4)), openvdb::Vec3s(0, 0, 1));
    EXPECT_FALSE(build("sphere(5)").color);
}

TEST(CsgVolume, MeshOperandCutInHalf) {
    test::TempDir dir;
    const TriangleMesh mesh = test::icosphere(12.0, 4);
    test::writeObj(mesh, dir / "ball.obj");
    const lang::Source src{(dir / "half.csg").string(),
                           "voxel_size = 0.5\nintersection(mesh(\"ball.obj\"), halfspace([0, 1, 0]))\n",
                           false};
    const double v = enclosed(buildVolume(src));
    EXPECT_NEAR(v / (0.5 * test::meshVolume(mesh)), 1.0, 0.005)
        << v << " vs " << 0.5 * test::meshVolume(mesh);
}

TEST(CsgVolume, VolumesWithDifferentVoxelSizesAndOrigins) {
    test::TempDir dir;
    // A sampled ball of radius 10 at voxel size 0.5 whose grid origin is moved to x = 3.2 ...
    Volume a = build("sphere(10)", 0.5);
    auto xform = openvdb::math::Transform::createLinearTransform(0.5);
    xform->postTranslate(Vec3d(3.2, 0.0, 0.0));
    a.setTransform(xform);
    writeVolume(a, dir / "a.vdb");
    // ... and OpenVDB's own level set of a ball of radius 10 at x = -3, voxel size 0.7.
    openvdb::FloatGrid::Ptr ls =
        openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(10.0f, openvdb::Vec3f(-3, 0, 0), 0.7f);
    ls->setName("level_set");
    openvdb::io::File(dir / "b.vdb").write({ls});

    const lang::Source src{(dir / "ab.csg").string(),
                           "voxel_size = 0.4\nunion(volume(\"a.vdb\"), volume(\"b.vdb\"))\n", false};
    const double r = 10.0, d = 6.2;
    const double exact = 2.0 * ball(r) - M_PI * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
    const double v = enclosed(buildVolume(src));
    EXPECT_NEAR(v / exact, 1.0, 0.005) << v << " vs " << exact;
}

std::string errorOf(const std::string& expr) {
    return test::languageError([&] { build(expr); });
}

TEST(CsgVolume, OperandErrorsPointAtTheCall) {
    EXPECT_EQ(errorOf("union(sphere(1), mesh(\"no/such.obj\"))"),
              "<expr>:18: mesh(): no/such.obj: no such file");
    EXPECT_EQ(errorOf("union()"), "<expr>:1: union(): missing argument 'a'");
    EXPECT_EQ(errorOf("union(sphere(1), 2)"),
              "<expr>:18: union(): argument 2 takes a shape or a profile, not a number");
    EXPECT_EQ(errorOf("scale(\"x\", sphere(1))"),
              "<expr>:7: scale(): 'factor' takes a number or a vector [x, y, z], not a string");
    EXPECT_EQ(errorOf("scale(0, sphere(1))"), "<expr>:1: scale(): a scale factor must not be 0");
    EXPECT_EQ(errorOf("halfspace([0, 1, 0])"),
              "<expr>: the model is unbounded: intersect a halfspace with a bounded shape");
}

}  // namespace
}  // namespace volt::csg
