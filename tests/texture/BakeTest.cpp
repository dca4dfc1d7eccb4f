#include "TempDir.h"
#include "csg/CsgVolume.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "texture/Bake.h"
#include "texture/TextureFunctions.h"
#include "volume/VolumeFile.h"

#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <cmath>

namespace volt {
namespace {

using openvdb::Vec3d;

SolidTexturePtr tex(const std::string& expression) { return parseTexture(lang::inlineSource(expression)); }
csg::Overrides voxelSize(double size) {
    csg::Overrides o;
    o.voxelSize = size;
    return o;
}

TEST(Bake, ColorsExactlyTheObjectsVoxelsWithTheTextureAtTheirCenters) {
    const Volume sphere = csg::buildVolume(lang::inlineSource("sphere(radius = 6)"), voxelSize(0.25));
    const auto marble = tex("marble(scale = 2, seed = 3)");
    const Volume baked = bakeTexture(sphere, *marble);
    ASSERT_TRUE(baked.color);
    EXPECT_EQ(baked.density, sphere.density);  // the density is shared, not copied
    // The same voxels: the density's active ones, its tiles' voxels included, and no others.
    EXPECT_EQ(baked.color->activeVoxelCount(), sphere.density->activeVoxelCount());
    EXPECT_EQ(baked.color->tree().activeTileCount(), 0u);
    std::size_t checked = 0;
    auto density = sphere.density->getConstAccessor();
    for (auto v = baked.color->cbeginValueOn(); v; ++v, ++checked) {
        const openvdb::Coord ijk = v.getCoord();
        ASSERT_TRUE(density.isValueOn(ijk));
        const Vec3d want = marble->color(sphere.transform().indexToWorld(ijk), density.getValue(ijk));
        ASSERT_EQ(*v, openvdb::Vec3s(want)) << ijk;
    }
    EXPECT_GT(checked, 50000u);
}

TEST(Bake, LevelSetsAreColoredInsideTheirBandToo) {
    Volume v;
    v.density = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(10.0f, openvdb::Vec3f(0.0f), 0.5f);
    v.kind = VolumeKind::LevelSet;
    const Volume baked = bakeTexture(v, *tex("value(colors = [[1, 0, 0], [0, 0, 1]], low = -1, high = 1)"));
    auto color = baked.color->getConstAccessor();
    // The center, 20 voxels inside and far from the band, takes the value there: -background.
    EXPECT_TRUE(color.isValueOn(openvdb::Coord(0, 0, 0)));
    EXPECT_EQ(color.getValue(openvdb::Coord(0, 0, 0)), openvdb::Vec3s(1, 0, 0));
    EXPECT_TRUE(color.isValueOn(openvdb::Coord(20, 0, 0)));   // on the surface
    EXPECT_FALSE(color.isValueOn(openvdb::Coord(30, 0, 0)));  // outside the band
    // Every voxel of the ball of radius 19 voxels is colored.
    std::size_t inside = 0, missing = 0;
    for (int i = -19; i <= 19; ++i)
        for (int j = -19; j <= 19; ++j)
            for (int k = -19; k <= 19; ++k)
                if (i * i + j * j + k * k <= 19 * 19)
                    ++inside, missing += !color.isValueOn(openvdb::Coord(i, j, k));
    EXPECT_EQ(missing, 0u) << "of " << inside;
}

TEST(Bake, RefusesWhatWouldNotFitBeforeAllocating) {
    Volume v;
    v.density = openvdb::FloatGrid::create(0.0f);
    // One active tile of the root's children: 4096^3 voxels, 69 G, a terabyte of colors.
    v.density->tree().addTile(3, openvdb::Coord(0), 1.0f, true);
    try {
        bakeTexture(v, *tex("checker()"));
        FAIL() << "no error";
    } catch (const VolumeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("coloring 68719476736 voxels needs ", 0), 0u) << e.what();
    }
}

// A checkered sphere seen orthographically: each pixel shows the checker color of the analytic
// sphere's point under it (a voxel-wide margin around the checker's planes aside).
TEST(Bake, RenderedTexturedSphereShowsTheCheckerWhereTheSphereIs) {
    test::TempDir dir;
    const double R = 20.0, size = 7.0;
    const Volume sphere = csg::buildVolume(lang::inlineSource("sphere(radius = 20)"), voxelSize(0.5));
    writeVolume(bakeTexture(sphere, *tex("checker(size = 7, colors = [[0.9, 0.1, 0.1], [0.9, 0.9, 0.9]])")),
                dir / "s.vdb");
    const auto path = dir.write("scene.toml", R"(
[image]
width = 200
height = 200
[camera]
type = "orthographic"
eye = [0.3, 0.2, -100]
look_at = [0.3, 0.2, 0]
height = 50
[render]
ambient = 0.3
[[light]]
type = "directional"
direction = [0, 0, 1]
[[object]]
volume = "s.vdb"
receive_shadows = false
material = { color = [1, 1, 1], diffuse = 0.7 }
)");
    const Scene scene = buildScene(loadSceneDesc(path));
    const Image image = render(scene);
    std::size_t judged = 0, wrong = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const Ray ray = scene.camera.generate(x + 0.5, y + 0.5);
            // The ray's first point on the sphere |p| = R.
            const double b = ray.origin.dot(ray.dir), c = ray.origin.lengthSqr() - R * R, disc = b * b - c;
            if (disc < 0.0) continue;
            const Vec3d p = ray.origin + ray.dir * (-b - std::sqrt(disc));
            if (std::abs(p[2]) < 3.0) continue;  // grazing the rim
            bool nearPlane = false;
            long long parity = 0;
            for (int k = 0; k < 3; ++k) {
                const double f = p[k] / size;
                nearPlane |= std::abs(f - std::round(f)) * size < 1.0;
                parity += static_cast<long long>(std::floor(f));
            }
            if (nearPlane) continue;
            const float* px = image.pixel(x, y);
            const bool red = px[1] < 0.5f * px[0];
            ++judged;
            wrong += red != (((parity % 2) + 2) % 2 == 0);
        }
    EXPECT_GT(judged, 5000u);
    EXPECT_LT(double(wrong) / judged, 0.005) << wrong << " of " << judged;
}

}  // namespace
}  // namespace volt
