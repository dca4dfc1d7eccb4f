// The 0.5 isosurface of volume-sampled primitives (default filter, trilinear reconstruction)
// against their exact surfaces and normals.
#include "support/SurfaceError.h"
#include "volume/VolumeFile.h"
#include "voxelize/Primitives.h"
#include "voxelize/SampleShape.h"

#include <gtest/gtest.h>

namespace volt {
namespace {

test::SurfaceError sampleAndMeasure(const Shape& shape, const std::vector<test::SurfacePoint>& pts) {
    initializeOpenVDB();
    const Volume v = sampleShape(shape, SampleSettings{});
    return test::measureSurfaceError(*v.density, pts);
}

TEST(PrimitiveAccuracy, Sphere) {
    const auto e = sampleAndMeasure(Sphere(20.0), test::spherePoints(20.0, 1000));
    EXPECT_LE(e.rmsVoxels, 0.02);
    EXPECT_LE(e.maxVoxels, 0.05);
    EXPECT_LE(e.meanAngleDeg, 0.5);
    EXPECT_LE(e.maxAngleDeg, 2.0);
}

TEST(PrimitiveAccuracy, BoxAwayFromItsEdges) {
    // Faces between voxel centers, where trilinear reconstruction is least favoured.
    const Vec3d size(30.5, 21.3, 17.7);
    const auto e = sampleAndMeasure(Box(size), test::boxPoints(size, 4.0, 600));
    EXPECT_LE(e.rmsVoxels, 0.02);
    EXPECT_LE(e.maxVoxels, 0.05);
    EXPECT_LE(e.meanAngleDeg, 0.5);
    EXPECT_LE(e.maxAngleDeg, 2.0);
}

TEST(PrimitiveAccuracy, CylinderSideAndCaps) {
    const auto e = sampleAndMeasure(Cylinder(15.3, 30.6), test::cylinderPoints(15.3, 30.6, 4.0, 800));
    EXPECT_LE(e.rmsVoxels, 0.02);
    EXPECT_LE(e.maxVoxels, 0.05);
    EXPECT_LE(e.meanAngleDeg, 0.5);
    EXPECT_LE(e.maxAngleDeg, 2.0);
}

TEST(PrimitiveAccuracy, Torus) {
    // Tube radius 10 voxels: its curvature is twice the sphere's, so allow twice the error.
    const auto e = sampleAndMeasure(Torus(25.0, 10.0), test::torusPoints(25.0, 10.0, 1000));
    EXPECT_LE(e.rmsVoxels, 0.04);
    EXPECT_LE(e.maxVoxels, 0.1);
    EXPECT_LE(e.meanAngleDeg, 1.0);
    EXPECT_LE(e.maxAngleDeg, 4.0);
}

}  // namespace
}  // namespace volt
