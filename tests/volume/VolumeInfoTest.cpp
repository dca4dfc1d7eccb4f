#include "volume/VolumeInfo.h"
#include "volume/VolumeFile.h"

#include <gtest/gtest.h>

namespace volt {
namespace {

TEST(VolumeInfo, CountsBoundsAndRange) {
    initializeOpenVDB();
    Volume v;
    v.density = openvdb::FloatGrid::create(0.0f);
    v.density->tree().setValue(openvdb::Coord(-2, 0, 5), 0.2f);
    v.density->tree().setValue(openvdb::Coord(3, 9, 5), 0.9f);
    v.setTransform(openvdb::math::Transform::createLinearTransform(0.5));
    const std::vector<GridInfo> info = describe(v);
    ASSERT_EQ(info.size(), 1u);
    EXPECT_EQ(info[0].activeVoxels, 2u);
    EXPECT_EQ(info[0].bboxIS, openvdb::CoordBBox(openvdb::Coord(-2, 0, 5), openvdb::Coord(3, 9, 5)));
    EXPECT_FLOAT_EQ(info[0].minValue, 0.2f);
    EXPECT_FLOAT_EQ(info[0].maxValue, 0.9f);
    EXPECT_EQ(info[0].voxelSizeWS, openvdb::Vec3d(0.5));
    const std::string text = formatInfo("x.vdb", v, info);
    EXPECT_NE(text.find("dimensions: 6 x 10 x 1"), std::string::npos) << text;
    EXPECT_NE(text.find("active voxels: 2"), std::string::npos) << text;
    // Voxel centers from index (-2, 0, 5) to (3, 9, 5), half a unit apart.
    EXPECT_NE(text.find("world bounds: [-1, 0, 2.5] .. [1.5, 4.5, 2.5]"), std::string::npos) << text;
    EXPECT_NE(text.find("world center: [0.25, 2.25, 2.5]"), std::string::npos) << text;
}

TEST(VolumeInfo, WorldBoundsFollowARotatedScaledTransform) {
    initializeOpenVDB();
    Volume v;
    v.density = openvdb::FloatGrid::create(0.0f);
    v.density->tree().setValue(openvdb::Coord(0, 0, 0), 1.0f);
    v.density->tree().setValue(openvdb::Coord(4, 2, 0), 1.0f);
    // Index to world: scale by 2, a quarter turn about z (x to y), then move by (10, 0, 0).
    openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
    m.preScale(openvdb::Vec3d(2.0));
    m.postRotate(openvdb::math::Z_AXIS, M_PI / 2);
    m.postTranslate(openvdb::Vec3d(10, 0, 0));
    v.setTransform(openvdb::math::Transform::createLinearTransform(m));
    const std::string text = formatInfo("x.vdb", v, describe(v));
    // (4, 2, 0) -> (8, 4, 0) -> (-4, 8, 0) -> (6, 8, 0): x from 6 to 10, y from 0 to 8.
    EXPECT_NE(text.find("world bounds: [6, 0, 0] .. [10, 8, 0]"), std::string::npos) << text;
    EXPECT_NE(text.find("world center: [8, 4, 0]"), std::string::npos) << text;
}

}  // namespace
}  // namespace volt
