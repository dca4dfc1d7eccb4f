// Colors of voxelized meshes: each voxel takes the color of its closest surface point.
#include "TempDir.h"
#include "support/TestImages.h"
#include "support/TestMeshes.h"
#include "volume/VolumeFile.h"
#include "mesh/MeshReader.h"
#include "voxelize/VoxelizeMesh.h"

#include <gtest/gtest.h>

namespace volt {
namespace {

using openvdb::Vec3d;

// A quad (two triangles) with u running along x and v along z, as an OBJ with a texture.
const char* kSlab = R"(mtllib slab.mtl
v -10 -1 -10
v 10 -1 -10
v 10 -1 10
v -10 -1 10
v -10 1 -10
v 10 1 -10
v 10 1 10
v -10 1 10
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl red
f 1 2 3 4
f 5 8 7 6
usemtl textured
f 1/1 5/1 6/2 2/2
f 2/2 6/2 7/3 3/3
f 3/3 7/3 8/4 4/4
f 4/4 8/4 5/1 1/1
)";

TEST(MeshColor, MtlDiffuseColorsEachVoxel) {
    test::TempDir dir;
    dir.write("slab.obj", kSlab);
    dir.write("slab.mtl", "newmtl red\nKd 0.8 0.1 0.05\nnewmtl textured\nKd 0.2 0.4 0.6\n");
    initializeOpenVDB();
    VoxelizeSettings s;
    s.voxelSize = 0.5;
    const Volume v = voxelizeMesh(readMesh(dir / "slab.obj"), s, "slab.obj");
    ASSERT_TRUE(v.color);
    const auto acc = v.color->getConstAccessor();
    // Just above the top face (y = 1): red. Just outside the side x = 10 away from the rims: blue-ish.
    EXPECT_NEAR((acc.getValue(openvdb::Coord(0, 2, 0)) - openvdb::Vec3s(0.8f, 0.1f, 0.05f)).length(), 0.0,
                1e-5);
    EXPECT_NEAR((acc.getValue(openvdb::Coord(21, 0, 4)) - openvdb::Vec3s(0.2f, 0.4f, 0.6f)).length(), 0.0,
                1e-5);
}

TEST(MeshColor, TextureIsSampledAtTheClosestPointsUv) {
    test::TempDir dir;
    ASSERT_TRUE(test::writeRedGreenTexture(dir / "tex.png"));  // red | green, sRGB bytes
    dir.write("slab.obj", kSlab);
    dir.write("slab.mtl", "newmtl red\nKd 1 0 0\nnewmtl textured\nKd 1 1 1\nmap_Kd tex.png\n");
    initializeOpenVDB();
    VoxelizeSettings s;
    s.voxelSize = 0.5;
    const Volume v = voxelizeMesh(readMesh(dir / "slab.obj"), s, "slab.obj");
    const auto acc = v.color->getConstAccessor();
    // The face z = -10 runs u from 0 (x = -10) to 1 (x = 10): the red texel's center at
    // x = -5 (u = 0.25), the green one's at x = 5, their bilinear mix halfway.
    const openvdb::Vec3s left = acc.getValue(openvdb::Coord(-10, 0, -21));
    const openvdb::Vec3s right = acc.getValue(openvdb::Coord(10, 0, -21));
    const openvdb::Vec3s middle = acc.getValue(openvdb::Coord(0, 0, -21));
    EXPECT_NEAR(left[0], 1.0f, 1e-5);
    EXPECT_NEAR(left[1], 0.0f, 1e-5);
    EXPECT_NEAR(right[1], 1.0f, 1e-5);
    EXPECT_NEAR(middle[0], 0.5f, 1e-3);
    EXPECT_NEAR(middle[1], 0.5f, 1e-3);
}

TEST(MeshColor, WindowsTexturePathsAreFoundAndMissingOnesFallBackToTheBaseColor) {
    test::TempDir dir;
    std::filesystem::create_directories(dir / "maps");
    ASSERT_TRUE(test::writeRedGreenTexture(dir / "maps" / "tex.png"));
    dir.write("slab.obj", kSlab);
    dir.write("slab.mtl",
              "newmtl red\nKd 1 0 0\nmap_Kd .\\maps\\missing.png\nnewmtl textured\nKd 1 1 1\nmap_Kd "
              ".\\maps\\tex.png\n");
    const TriangleMesh mesh = readMesh(dir / "slab.obj");
    ASSERT_EQ(mesh.materials.size(), 2u);
    EXPECT_FALSE(mesh.materials[0].texture);  // missing: a notice, and Kd alone
    EXPECT_EQ(mesh.materials[0].baseColor, openvdb::Vec3s(1.0f, 0.0f, 0.0f));
    ASSERT_TRUE(mesh.materials[1].texture);  // ".\maps\tex.png" is maps/tex.png
    EXPECT_EQ(mesh.materials[1].texture->width, 2);
    // Without textures no image is read: the one that exists is not loaded either.
    const TriangleMesh plain = readMesh(dir / "slab.obj", MeshReadOptions{.textures = false});
    EXPECT_FALSE(plain.materials[1].texture);
}

TEST(MeshColor, VertexColorsInterpolateAndNoColorDropsTheGrid) {
    const TriangleMesh sphere = test::icosphere(10.0, 3);
    TriangleMesh m = sphere;
    for (const openvdb::Vec3I& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            const Vec3d& p = m.positions[t[k]];
            m.colors.emplace_back(float(0.5 + p[0] / 20.0), 0.25f, float(0.5 - p[0] / 20.0));
        }
    initializeOpenVDB();
    VoxelizeSettings s;
    s.voxelSize = 0.5;
    const Volume v = voxelizeMesh(m, s, "sphere");
    const auto acc = v.color->getConstAccessor();
    // On the +x pole the color is (1, 0.25, 0); at the -x pole (0, 0.25, 1).
    EXPECT_NEAR((acc.getValue(openvdb::Coord(20, 0, 0)) - openvdb::Vec3s(1.0f, 0.25f, 0.0f)).length(), 0.0,
                0.01);
    EXPECT_NEAR((acc.getValue(openvdb::Coord(-21, 0, 0)) - openvdb::Vec3s(0.0f, 0.25f, 1.0f)).length(), 0.0,
                0.01);
    s.color = false;
    EXPECT_FALSE(voxelizeMesh(m, s, "sphere").color);
    EXPECT_FALSE(voxelizeMesh(sphere, VoxelizeSettings{}, "sphere").color);  // nothing to color with
}

}  // namespace
}  // namespace volt
