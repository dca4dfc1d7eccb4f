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
}

}  // namespace
}  // namespace volt
