// The second round of hostile input (issue 37) through the volt binary: files that are not
// regular files, work that would grow faster than the file, and assignments that say more than
// one thing. Each is refused in one line of Volt's own words, quickly, with no output left.
#include "TempDir.h"
#include "support/RunVolt.h"

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::expectRefused;
using test::TempDir;
using test::volt;

std::string repeated(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

TEST(HostileInputRoundTwo, SourcesScenesAndVolumesMustBeRegularFiles) {
    // A FIFO would block its reader forever and /dev/zero never end; a folder is not a model.
    const TempDir dir;
    const fs::path out = dir / "out.vdb", fifo = dir / "fifo.csg", vdbFifo = dir / "fifo.vdb";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    ASSERT_EQ(mkfifo(vdbFifo.c_str(), 0600), 0);
    const std::string special = ": is not a regular file (a FIFO, device or socket)";
    expectRefused("csg " + fifo.string() + " -o " + out.string(), fifo.string() + special, out);
    expectRefused("csg /dev/zero -o " + out.string(), "/dev/zero" + special, out);
    expectRefused("csg " + dir.path().string() + " -o " + out.string(), dir.path().string() + ": is a directory", out);
    expectRefused("info " + vdbFifo.string(), vdbFifo.string() + special, out);
    expectRefused("texture " + vdbFifo.string() + " 'marble()' -o " + out.string(), vdbFifo.string() + special, out);
    const fs::path model = dir.write("model.csg", "import(\"fifo.csg\")\nsphere(1)\n");
    expectRefused("csg " + model.string() + " -o " + out.string(),
                  model.string() + ":1:1: import(): " + fifo.string() + special, out);
    const fs::path scene = dir / "fifo.toml";
    ASSERT_EQ(mkfifo(scene.c_str(), 0600), 0);
    expectRefused("render " + scene.string() + " -o " + (dir / "o.png").string(), scene.string() + special,
                  dir / "o.png");
    const fs::path empty = dir.write("empty.csg", "");
    expectRefused("csg " + empty.string() + " -o " + out.string(), empty.string() + ": the file is empty", out);
}

TEST(HostileInputRoundTwo, ALongNameGetsNoSuggestionTableAndIsShownShort) {
    // The did-you-mean once kept an n x m table: a 30,000-character name took gigabytes.
    const TempDir dir;
    const fs::path out = dir / "out.vdb";
    const std::string name = repeated("x", 30000);
    const fs::path model = dir.write("long.csg", "sphere(" + name + ")\n");
    const auto start = std::chrono::steady_clock::now();
    expectRefused("csg " + model.string() + " -o " + out.string(),
                  model.string() + ":1:8: unknown name '" + repeated("x", 40) + "...'", out);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

TEST(HostileInputRoundTwo, DeepDottedKeysAndMultiLineAssignmentsAreRefused) {
    // toml++ nests a table a part: 100,000 parts overflowed its stack.
    const TempDir dir;
    const fs::path png = dir / "o.png";
    const std::string scene = "[camera]\neye = [0, 0, -20]\n[[object]]\nshape = \"sphere\"\n";
    const fs::path deep = dir.write("deep.toml", scene + repeated("a.", 100000) + "a = 1\n");
    expectRefused("render " + deep.string() + " -o " + png.string(),
                  deep.string() + ":5:128: a key of more than 64 dotted parts", png);
    const fs::path ok = dir.write("ok.toml", scene);
    expectRefused("render " + ok.string() + " -o " + png.string() + " --set " + repeated("a.", 30000) + "a=1",
                  "--set " + repeated("a.", 100) + "...: a key of more than 64 dotted parts", png);
    // A value with a newline would have been two assignments, the second dropped.
    expectRefused("render " + ok.string() + " -o " + png.string() + " --set \"$(printf 'image.width=20\\nheight=9')\"",
                  "--set image.width=20; height=9: an assignment is one line (KEY=VALUE); give each its own --set",
                  png);
}

TEST(HostileInputRoundTwo, AModelThatReusesABindingIsRefusedForWhatItExpandsTo) {
    // A model is a graph: each line below doubles what the line before expands to, and the
    // sampler (or a blend's distance, or a texture's color at a point) evaluates every copy.
    const TempDir dir;
    const fs::path out = dir / "out.vdb";
    std::ostringstream doubling, blends, mixes;
    doubling << "a0 = sphere(1)\n";
    for (int i = 1; i <= 43; ++i)
        doubling << "a" << i << " = union(a" << i - 1 << ", translate([" << (1 << std::min(i, 20)) << ", 0, 0], a"
                 << i - 1 << "))\n";
    blends << "b0 = sphere(1)\n";
    for (int i = 1; i <= 27; ++i)
        blends << "b" << i << " = blend(b" << i - 1 << ", translate([0.1, 0, 0], b" << i - 1 << "), 0.2)\n";
    mixes << "t0 = marble()\n";
    for (int i = 1; i <= 30; ++i) mixes << "t" << i << " = mix(t" << i - 1 << ", t" << i - 1 << ", t" << i - 1 << ")\n";
    const fs::path a = dir.write("doubling.csg", doubling.str() + "a43\n"),
                   b = dir.write("blends.csg", blends.str() + "b27\n"),
                   t = dir.write("mixes.texture", mixes.str() + "t30\n"), ball = dir / "ball.vdb";
    const auto start = std::chrono::steady_clock::now();
    expectRefused("csg " + a.string() + " -o " + out.string(),
                  a.string() +
                      ":21:7: union(): the model would expand to 1048576 primitives, more than 1000000 (a binding "
                      "used twice counts twice: a loop of copies costs less)",
                  out);
    expectRefused("csg " + b.string() + " -o " + out.string(),
                  b.string() +
                      ":20:7: blend(): the blend would evaluate 1572862 shapes for each distance, more than 1000000 "
                      "(a binding used twice counts twice: a loop of copies costs less)",
                  out);
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + ball.string()).code, 0);
    expectRefused("texture " + ball.string() + " " + t.string() + " -o " + out.string(),
                  t.string() +
                      ":12:7: mix(): the texture would evaluate 265720 textures at every point, more than 100000 (a "
                      "texture used twice counts twice)",
                  out);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(HostileInputRoundTwo, CompressedTextInflatesNoFurtherThanItsHeadersDeclare) {
    // Gzip files that declare 8 values and inflate to 80 MB of zeros: refused at 64 MiB.
    const TempDir dir;
    const fs::path out = dir / "out.vdb";
    const std::string zeros = repeated(repeated(" 0", 1000) + "\n", 40000);  // 80 MB
    const std::pair<const char*, std::string> files[] = {
        {"zeros.cube", "cube\ncomment\n 1 0 0 0\n 2 0.5 0 0\n 2 0 0.5 0\n 2 0 0 0.5\n 1 0 0 0 0\n"},
        {"zeros.xsf", "BEGIN_BLOCK_DATAGRID_3D\ngrid\nBEGIN_DATAGRID_3D_x\n2 2 2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"},
    };
    for (const auto& [name, header] : files) {
        const fs::path text = dir.write(name, header + zeros);
        ASSERT_EQ(test::shell("gzip -1 " + text.string()).code, 0);
        const fs::path gz = text.string() + ".gz";
        expectRefused("import " + gz.string() + " -o " + out.string(),
                      gz.string() + ": holds more text than its headers declare values for (more than 0.1 GiB)", out);
    }
}

TEST(HostileInputRoundTwo, NumbersAreTakenForWhatTheyAre) {
    const TempDir dir;
    const fs::path out = dir / "out.vdb";
    // A step so small the count overflowed a 64-bit integer ("-9223372036854775808 items").
    expectRefused("csg 'union(for i in range(0, 1, 5e-324): sphere(1))' -o " + out.string(),
                  "<expr>:16: range(): that is endless, more than the 1000000 a range may have", out);
    // A point that is its own parent, and parents that lead round with no root.
    const fs::path self = dir.write("self.swc", "1 1 0 0 0 1 1\n"), cycle = dir.write("cycle.swc", "1 1 0 0 0 1 3\n2 3 1 0 0 1 1\n3 3 2 0 0 1 2\n");
    expectRefused("voxelize " + self.string() + " -o " + out.string(), self.string() + ":1:13: point 1 is its own parent",
                  out);
    expectRefused("voxelize " + cycle.string() + " -o " + out.string(),
                  cycle.string() + ": point 1's parents lead back to it (a cycle of points with no root)", out);
}

// `args` is a usage error: exit code 2, one line "volt: <message>; see 'volt CMD --help'".
void expectUsageError(const std::string& args, const std::string& message) {
    const test::Result r = volt(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("volt: " + message + "; see 'volt ", 0), 0u) << r.output;
    EXPECT_EQ(test::lines(r.output), 1u) << r.output;
}

TEST(HostileInputRoundTwo, MessagesAreInVoltsOwnWords) {
    const TempDir dir;
    const fs::path out = dir / "out.vdb", ball = dir / "ball.vdb";
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + ball.string()).code, 0);
    const fs::path scene = dir.write("scene.toml", "[camera]\neye = [0, 0, -20]\n[[object]]\nvolume = \"ball.vdb\"\n");
    // CLI11's and OpenImageIO's words, and usage errors that exited 1.
    expectUsageError("render " + scene.string() + " -o ''", "--output: the file name is empty");
    expectUsageError("render " + scene.string() + " -o x.png --width 1e3",
                     "--width: '1e3' is not a whole number from 1 to 65536");
    expectUsageError("render " + scene.string() + " -o x.png --frames 1.5", "--frames: '1.5' is not FIRST..LAST or N");
    expectRefused("render " + scene.string() + " -o " + (dir / "f.txt").string(),
                  (dir / "f.txt").string() + ": no image format is written as '.txt' (write .png, .jpg, .tif or .exr)",
                  dir / "f.txt");
    // toml++'s and tinygltf's.
    const fs::path toml = dir.write("bad.toml", "a = \n");
    expectRefused("render " + toml.string() + " -o " + (dir / "o.png").string(),
                  toml.string() + ":1:5: expected a value, found the line's end", dir / "o.png");
    const fs::path glb = dir.write("bad.glb", std::string("glTF\x02\x00\x00\x00\x10\x00\x00\x00", 12));
    expectRefused("voxelize " + glb.string() + " -o " + out.string(),
                  glb.string() + ": not a binary glTF (.glb): its header or chunk lengths are wrong or cut short", out);
    const fs::path zero = dir.write("zero.gltf", R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"/dev/zero"}]})");
    expectRefused("voxelize " + zero.string() + " -o " + out.string(),
                  zero.string() + ": the file it names, '/dev/zero', is not a regular file it could read", out);
    // A bow tie is not "collinear"; coordinates of 1e308 do not overflow into another message.
    expectRefused("csg 'extrude(polygon([[0, 0, 0], [1, 1, 0], [1, 0, 0], [0, 1, 0]]), 1)' -o " + out.string(),
                  "<expr>:9: polygon(): the polygon's edges 1 and 3 cross: give its vertices in order around it (a "
                  "simple polygon)",
                  out);
    expectRefused("csg 'polygon([[0, 0, 0], [1e308, 0, 0], [0, 1e308, 0]], 1)' -o " + out.string(),
                  "<expr>: the model spans more voxels than a grid can index at voxel size 1; use a larger voxel size",
                  out);
    // A quantized glTF whose node scales it to a micrometer: OpenVDB's "Non-zero scale values
    // required" was its only word for voxels under 1.44e-5 a side.
    const fs::path tiny = dir.write("tiny.gltf", R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_mesh_quantization"],"extensionsRequired":["KHR_mesh_quantization"],"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"scale":[1e-06,1e-06,1e-06]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"buffers":[{"byteLength":56,"uri":"data:application/octet-stream;base64,AAAAAAAAAAD/fwAAAAAAAAAA/38AAAAAAAAAAP9/AAAAAAIAAQAAAAEAAwAAAAMAAgABAAIAAwA="}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":32,"byteStride":8,"target":34962},{"buffer":0,"byteOffset":32,"byteLength":24,"target":34963}],"accessors":[{"bufferView":0,"componentType":5122,"normalized":true,"count":4,"type":"VEC3","min":[0,0,0],"max":[32767,32767,32767]},{"bufferView":1,"componentType":5123,"count":12,"type":"SCALAR"}]})");
    expectRefused("voxelize " + tiny.string() + " -o " + out.string(),
                  tiny.string() + ": voxel size 3.90625e-09 is below 1.5e-05, the smallest an OpenVDB grid holds; use "
                                  "a larger voxel size, or the model in smaller units (millimeters, not meters)",
                  out);
    expectRefused("csg 'sphere(1)' --voxel-size 1e-6 -o " + out.string(),
                  "<expr>: voxel size 1e-06 is below 1.5e-05, the smallest an OpenVDB grid holds; use a larger voxel "
                  "size, or the model in smaller units (millimeters, not meters)",
                  out);
}

TEST(HostileInputRoundTwo, OutputsKeepTheirPromise) {
    const TempDir dir;
    const fs::path ball = dir / "ball.vdb";
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + ball.string()).code, 0);
    // A replaced file keeps its mode.
    const fs::path kept = dir.write("kept.vdb", "old");
    fs::permissions(kept, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_EQ(volt("csg 'sphere(2)' -o " + kept.string()).code, 0);
    EXPECT_EQ(fs::status(kept).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    // An animation refused at its fourth frame has written none (fov 200 is past 180).
    const fs::path scene = dir.write("flight.toml", "[animation]\nframes = 5\n[image]\nwidth = 16\nheight = 16\n"
                                                    "[camera]\neye = [0, 0, -20]\nfov = { keys = [[0, 20], [3, 200]], "
                                                    "interpolation = \"linear\" }\n[[object]]\nvolume = \"ball.vdb\"\n");
    const fs::path first = dir.write("f-0000.png", "old");
    const test::Result r = volt("render " + scene.string() + " -o " + (dir / "f-%04d.png").string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("fov must be between 0 and 180 degrees"), std::string::npos) << r.output;
    EXPECT_EQ(fs::file_size(first), 3u);
    EXPECT_FALSE(fs::exists(dir / "f-0001.png"));
    // Terminated while writing a video, it leaves no temporary beside it.
    // (3,000 frames take half a minute; it is stopped after one second.)
    const fs::path longer = dir.write("longer.toml", "[animation]\nframes = 3000\n[image]\nwidth = 96\nheight = 96\n"
                                                     "samples = 16\n[camera]\neye = { keys = [[0, [0, 0, -20]], "
                                                     "[2999, [5, 0, -20]]] }\nlook_at = [0, 0, 0]\n[[object]]\n"
                                                     "volume = \"ball.vdb\"\n");
    const fs::path video = dir / "flight.mp4";
    test::shell(std::string(VOLT_BINARY) + " render " + longer.string() + " -o " + video.string() +
                " & pid=$!; sleep 1; kill -TERM $pid; wait $pid");
    EXPECT_FALSE(fs::exists(video));
    for (const auto& e : fs::directory_iterator(dir.path()))
        EXPECT_FALSE(e.path().filename().string().ends_with(".tmp")) << e.path();
}

TEST(HostileInputRoundTwo, AReadOnlyFileIsNotReplacedThoughItsFolderAllowsIt) {
    // An unprivileged user may rename over a file in a folder they may write: Volt checks the
    // file itself. Run as nobody (the test runs as root, as CI does).
    if (::geteuid() != 0) GTEST_SKIP() << "needs root to run a command as nobody";
    const TempDir dir;
    fs::permissions(dir.path(), fs::perms::all);
    const fs::path locked = dir.write("locked.vdb", "old");
    fs::permissions(locked, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const test::Result r = test::shell("setpriv --reuid=65534 --regid=65534 --clear-groups " +
                                       std::string(VOLT_BINARY) + " csg 'sphere(2)' -o " + locked.string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_EQ(r.output, "volt: " + locked.string() + ": is read-only; Volt replaces only files it may write\n");
    EXPECT_EQ(fs::file_size(locked), 3u);
}

}  // namespace
}  // namespace volt
