// `mpirun volt render --distribute bricks` (api/Distributed.h) against one process: isosurfaces
// with geometry, a maximum projection and a composite seen with a surface in it, each pixel within
// 2 of 255 of the one-process image with 2 to 4 ranks, the volumes' bricks cutting through their
// surfaces; scenes whose rays would leave a brick are refused in one line.

#include "TempDir.h"
#include "support/Mpirun.h"
#include "support/RunVolt.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::Result;
using test::TempDir;

// A ball and a block made here; `objects` the scene's objects over a camera and a light.
fs::path sceneIn(const TempDir& dir, const std::string& name, const std::string& objects) {
    if (!fs::exists(dir / "ball.vdb")) {
        EXPECT_EQ(test::volt("csg 'sphere(radius = 8)' --voxel-size 0.25 -o " + (dir / "ball.vdb").string()).code, 0);
        EXPECT_EQ(test::volt("csg 'box([8, 12, 8])' --voxel-size 0.5 -o " + (dir / "block.vdb").string()).code, 0);
    }
    return dir.write(name, "[image]\nwidth = 200\nheight = 150\nsamples = 4\n"
                           "[camera]\neye = [10, 20, -50]\nlook_at = [3, 0, 0]\nfov = 40\n"
                           "[render]\nbackground = [0.1, 0.2, 0.3]\n"
                           "[[light]]\nposition = [40, 80, -60]\n" +
                               objects);
}

const std::string kBall = "[[object]]\nname = \"ball\"\nvolume = \"ball.vdb\"\nreceive_shadows = false\n";
const std::string kBlock = "[[object]]\nvolume = \"block.vdb\"\ntransform = { translate = [9, 0, 3], rotate = [0, 30, 0] }\n"
                           "receive_shadows = false\nmaterial = { color = [0.3, 0.5, 0.8], specular = 0.5 }\n";
const std::string kFloor = "[[object]]\nshape = \"polygon\"\nreceive_shadows = false\n"
                           "vertices = [[-60, -8, -60], [60, -8, -60], [60, -8, 60], [-60, -8, 60]]\n";

// The 8-bit RGBA pixels of an image.
std::vector<int> pixels(const fs::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) return {};
    std::vector<unsigned char> px(std::size_t(in->spec().width) * in->spec().height * 4);
    in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data());
    return {px.begin(), px.end()};
}

void expectBricksMatchOneProcess(const TempDir& dir, const fs::path& scene) {
    const fs::path one = dir / (scene.stem().string() + "-one.png");
    ASSERT_EQ(test::volt("render " + scene.string() + " -o " + one.string()).code, 0);
    const std::vector<int> expected = pixels(one);
    ASSERT_FALSE(expected.empty());
    int covered = 0;
    for (std::size_t i = 3; i < expected.size(); i += 4) covered += expected[i] > 0;
    EXPECT_GT(covered, int(expected.size() / 4) / 8) << "the objects are in view";
    for (int ranks = 2; ranks <= 4; ++ranks) {
        SCOPED_TRACE(std::to_string(ranks) + " ranks");
        const fs::path out = dir / (scene.stem().string() + "-" + std::to_string(ranks) + ".png");
        const Result r = test::mpirun("-np " + std::to_string(ranks) + " " + VOLT_BINARY + " render " +
                                      scene.string() + " -o " + out.string() + " --distribute bricks --threads 1");
        ASSERT_EQ(r.code, 0) << r.output;
        EXPECT_NE(r.output.find("cut into " + std::to_string(ranks) + " bricks"), std::string::npos) << r.output;
        const std::vector<int> got = pixels(out);
        ASSERT_EQ(got.size(), expected.size());
        // Every pixel within 2 of 255: a part of a ray marches the macrocells it begins and ends
        // in as the whole ray does (render/Isosurface.h), so an isosurface is found at the same
        // samples; a composite's samples in a macrocell a brick's face cuts differ.
        int off = 0;
        for (std::size_t i = 0; i < got.size(); i += 4) {
            int worst = 0;
            for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(got[i + c] - expected[i + c]));
            off += worst > 2;
        }
        EXPECT_EQ(off, 0) << "pixels off by more than 2 of 255";
    }
}

TEST(MpiBricks, IsosurfacesWithGeometryAreTheOneProcessImage) {
    if (!test::haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    expectBricksMatchOneProcess(dir, sceneIn(dir, "iso.toml", kBall + kBlock + kFloor));
}

TEST(MpiBricks, AMaximumProjectionIsTheOneProcessImage) {
    if (!test::haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    expectBricksMatchOneProcess(
        dir, sceneIn(dir, "mip.toml", "[[object]]\nvolume = \"ball.vdb\"\nmode = \"mip\"\n"
                                      "transfer = [[0, 0, 0, 0, 0], [0.5, 0.9, 0.5, 0.2, 0.6], [1, 1, 1, 1, 1]]\n"));
}

TEST(MpiBricks, ACompositeWithASurfaceInItIsTheOneProcessImage) {
    if (!test::haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    expectBricksMatchOneProcess(
        dir, sceneIn(dir, "composite.toml",
                     "[[object]]\nvolume = \"ball.vdb\"\nmode = \"composite\"\nshading = \"gradient\"\n"
                     "transfer = [[0, 0, 0, 0, 0], [0.5, 0.9, 0.5, 0.2, 0.1], [1, 1, 0.9, 0.8, 0.3]]\n" +
                         kBlock + kFloor));
}

TEST(MpiBricks, WhatBricksCannotRenderIsRefusedInOneLine) {
    if (!test::haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    const fs::path out = dir / "out.png";
    auto refused = [&](const fs::path& scene) {
        const Result r = test::mpirun(std::string("-np 2 ") + VOLT_BINARY + " render " + scene.string() + " -o " +
                                      out.string() + " --distribute bricks");
        EXPECT_NE(r.code, 0);
        EXPECT_EQ(test::lines(r.output), 1u) << r.output;
        EXPECT_FALSE(fs::exists(out));
        return r.output;
    };
    const fs::path shadows = sceneIn(dir, "shadows.toml", "[[object]]\nname = \"ball\"\nvolume = \"ball.vdb\"\n" + kFloor);
    EXPECT_EQ(refused(shadows), "volt: " + shadows.string() +
                                    ": --distribute bricks: 'ball' receives shadows, whose rays cross bricks; set "
                                    "receive_shadows = false on it or cast_shadows = false on the objects "
                                    "(--distribute tiles renders it)\n");
    const fs::path mirror =
        sceneIn(dir, "mirror.toml", kBall + kFloor + "material = { reflection = 0.3 }\n");
    EXPECT_EQ(refused(mirror), "volt: " + mirror.string() +
                                   ": --distribute bricks: object 2 reflects or refracts, and rays that leave a brick "
                                   "are not followed (--distribute tiles renders it)\n");
    const fs::path mip = sceneIn(dir, "mipmix.toml", "[[object]]\nname = \"m\"\nvolume = \"ball.vdb\"\nmode = \"mip\"\n" + kFloor);
    EXPECT_EQ(refused(mip), "volt: " + mip.string() +
                                ": --distribute bricks: 'm' (a maximum or minimum along the ray) is merged by its "
                                "value: it must be the only thing seen (--distribute tiles renders it)\n");
    const fs::path average = sceneIn(dir, "average.toml", "[[object]]\nvolume = \"ball.vdb\"\nmode = \"average\"\n");
    EXPECT_EQ(refused(average), "volt: " + average.string() +
                                    ": --distribute bricks: volume 1 (an average along the ray) needs the whole "
                                    "ray's samples (--distribute tiles renders it)\n");
}

}  // namespace
}  // namespace volt
