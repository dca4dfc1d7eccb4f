// `mpirun volt render` (api/Distributed.h) against one process: tiles dealt to 1 to 4 ranks give
// the single process's image byte for byte, also adaptive (its first pass merged between the
// passes); an animation's frames dealt whole give its frames byte for byte; a rank that fails
// fails the run with one line of Volt's; commands other than render are refused under mpirun.
// Oversubscribed on this machine's cores, as Open MPI needs for more ranks than cores.

#include "TempDir.h"
#include "support/Mpirun.h"
#include "support/RunVolt.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::Result;
using test::TempDir;
using test::haveMpi;
using test::mpirun;

// A scene of the paper's kind, made here: two voxel objects over a reflective floor, a light with
// shadows; `camera` its camera table's keys, `extra` more tables.
fs::path sceneIn(const TempDir& dir, const std::string& camera = "eye = [0, 20, -60]\nlook_at = [0, 5, 0]",
                 const std::string& extra = "") {
    EXPECT_EQ(test::volt("csg 'sphere(radius = 8)' --voxel-size 0.5 -o " + (dir / "ball.vdb").string()).code, 0);
    EXPECT_EQ(test::volt("csg 'box([8, 12, 8])' --voxel-size 0.5 -o " + (dir / "block.vdb").string()).code, 0);
    return dir.write("scene.toml", "[image]\nwidth = 320\nheight = 240\nsamples = 4\n[camera]\n" + camera +
                                       "\nfov = 40\n[render]\nmax_depth = 2\n"
                                       "[[light]]\nposition = [40, 80, -60]\n"
                                       "[[object]]\nvolume = \"ball.vdb\"\n"
                                       "material = { color = [0.8, 0.3, 0.2], reflection = 0.2 }\n"
                                       "[[object]]\nvolume = \"block.vdb\"\ntransform = { translate = [12, 0, 5] }\n"
                                       "material = { color = [0.3, 0.5, 0.8] }\n"
                                       "[[object]]\nshape = \"polygon\"\n"
                                       "vertices = [[-100, -10, -100], [100, -10, -100], [100, -10, 100], [-100, -10, 100]]\n"
                                       "material = { color = [0.6, 0.6, 0.6], reflection = 0.4 }\n" +
                                       extra);
}

std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Mpi, TilesAcrossRanksAreTheOneProcessImageByteForByte) {
    if (!haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    const std::string scene = sceneIn(dir).string();
    for (const std::string& extra : {std::string(""), std::string(" --set image.adaptive=0.05")}) {
        SCOPED_TRACE(extra);
        const std::string args = scene + extra;
        const fs::path one = dir / "one.png";
        ASSERT_EQ(test::volt("render " + args + " -o " + one.string()).code, 0);
        const std::string expected = bytesOf(one);
        ASSERT_GT(expected.size(), 1000u);
        for (int ranks = 1; ranks <= 4; ++ranks) {
            const fs::path out = dir / ("ranks" + std::to_string(ranks) + ".png");
            const Result r = mpirun("-np " + std::to_string(ranks) + " " + VOLT_BINARY + " render " + args +
                                    " -o " + out.string() + " --threads 1");
            ASSERT_EQ(r.code, 0) << r.output;
            EXPECT_EQ(bytesOf(out), expected) << ranks << " ranks";
        }
    }
}

TEST(Mpi, FramesAcrossRanksAreTheOneProcessFrames) {
    if (!haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    // The scene circled by its camera over 5 frames.
    const fs::path file = sceneIn(dir, "orbit = { center = [0, 5, 0], radius = 60, height = 20, degrees = 60 }",
                                  "[animation]\nframes = 5\n");
    fs::create_directories(dir / "one");
    fs::create_directories(dir / "three");
    const std::string size = " --width 160 --height 120";
    ASSERT_EQ(test::volt("render " + file.string() + size + " -o " + (dir / "one/f-%d.png").string()).code, 0);
    const Result r = mpirun(std::string("-np 3 ") + VOLT_BINARY + " render " + file.string() + size + " -o " +
                            (dir / "three/f-%d.png").string() + " --distribute frames --threads 1");
    ASSERT_EQ(r.code, 0) << r.output;
    for (int f = 0; f < 5; ++f) {
        const std::string name = "f-" + std::to_string(f) + ".png";
        EXPECT_EQ(bytesOf(dir / "three" / name), bytesOf(dir / "one" / name)) << name;
    }
    // The frames differ: the camera moves.
    EXPECT_NE(bytesOf(dir / "one/f-1.png"), bytesOf(dir / "one/f-0.png"));
}

TEST(Mpi, ARankThatFailsFailsTheRunWithOneLine) {
    if (!haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    TempDir dir;
    const std::string scene = sceneIn(dir).string();
    const fs::path out = dir / "out.png", missing = dir / "missing.toml";
    // Two programs in one job: rank 1's scene does not exist.
    const Result r = mpirun(std::string("-np 1 ") + VOLT_BINARY + " render " + scene + " -o " + out.string() +
                            " : -np 1 " + VOLT_BINARY + " render " + missing.string() + " -o " + out.string());
    EXPECT_NE(r.code, 0);
    EXPECT_EQ(r.output, "volt: " + missing.string() + ": no such scene file (rank 1)\n");
    EXPECT_FALSE(fs::exists(out));
    // The same error on every rank is said once, by rank 0.
    const Result all = mpirun(std::string("-np 3 ") + VOLT_BINARY + " render " + missing.string() + " -o " + out.string());
    EXPECT_NE(all.code, 0);
    EXPECT_EQ(all.output, "volt: " + missing.string() + ": no such scene file\n");
}

TEST(Mpi, OnlyRenderRunsAcrossRanksAndDistributeNeedsMpirun) {
    TempDir dir;
    const fs::path out = dir / "out.png";
    test::expectRefused("render " + sceneIn(dir).string() + " -o " + out.string() + " --distribute tiles",
                        "--distribute is for a render under mpirun (docs/distributed.md)", out);
    // --threads is every command's.
    EXPECT_EQ(test::volt("csg 'sphere(2)' -o " + (dir / "s.vdb").string() + " --threads 1").code, 0);
    if (!haveMpi()) GTEST_SKIP() << "no mpirun or Volt built without MPI";
    const Result r = mpirun(std::string("-np 2 ") + VOLT_BINARY + " csg 'sphere(2)' -o " + (dir / "t.vdb").string());
    EXPECT_NE(r.code, 0);
    EXPECT_EQ(r.output, "volt csg: under mpirun only `volt render` runs across ranks; run it once\n");
    EXPECT_FALSE(fs::exists(dir / "t.vdb"));
}

}  // namespace
}  // namespace volt
