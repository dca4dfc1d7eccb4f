// Hostile and corrupt input through the volt binary (README, "Limits"): each kind of bad input
// gets its one-line message, exit code 1, and leaves no output file; nothing that is not a
// regular file is ever replaced.
#include "TempDir.h"
#include "support/RunVolt.h"
#include "volume/VdbCheck.h"
#include "volume/VolumeFile.h"

#include <openvdb/io/File.h>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::lines;
using test::expectRefused;
using test::Result;
using test::TempDir;
using test::volt;

std::string repeat(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += s;
    return out;
}

const std::string kCamera = "[camera]\neye = [0, 0, -20]\n";
const std::string kSphere = "[[object]]\nshape = \"sphere\"\n";

TEST(HostileInput, SceneNumbersMustBeFinite) {
    TempDir dir;
    const fs::path out = dir / "out.png";
    struct Case {
        std::string text, message;
    };
    const std::vector<Case> cases = {
        {"[render]\nbackground = [nan, 0, 0]\n" + kCamera + kSphere,
         ":2:15: [render] 'background' must hold finite numbers, not nan"},
        {kCamera + "[[light]]\nposition = [0, inf, 0]\n" + kSphere,
         ":4:16: [[light]] 'position' must hold finite numbers, not inf"},
        {kCamera + "[[light]]\nintensity = inf\n" + kSphere,
         ":4:13: [[light]] 'intensity' must be a finite number, not inf"},
        {kCamera + kSphere + "material = { color = nan }\n",
         ":5:22: material 'color' must be a finite number, not nan"},
        {"[camera]\neye = [nan, 0, -60]\n" + kSphere,
         ":2:8: [camera] 'eye' must hold finite numbers, not nan"},
        {kCamera + "up = [0, 0, 0]\n" + kSphere, ":3:6: [camera] up must not be zero"},
        {"[image]\nadaptive = nan\n" + kCamera + kSphere,
         ":2:12: [image] 'adaptive' must be a finite number, not nan"},
        {kCamera + "[[object]]\nvolume = \"s.vdb\"\nisovalue = nan\n",
         ":5:12: [[object]] 'isovalue' must be a finite number, not nan"},
        {kCamera + "[[object]]\nvolume = \"s.vdb\"\nmode = \"mip\"\nclip = [{ point = [nan, 0, 0], normal = "
                   "[1, 0, 0] }]\n",
         ":6:20: clip 'point' must hold finite numbers, not nan"},
    };
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + (dir / "s.vdb").string()).code, 0);
    for (const Case& c : cases) {
        const fs::path scene = dir.write("scene.toml", c.text);
        expectRefused("render " + scene.string() + " -o " + out.string(), scene.string() + c.message, out);
    }
}

// Glass that reflects and transmits half each branches at every hit: at max_depth = 64 that would
// be 2^64 rays a pixel. A bounce counting for less than 1/256 of the pixel is not traced, so past
// depth 8 (0.5^8 = 1/256) nothing is: the image equals the one at max_depth = 8, byte for byte.
TEST(HostileInput, DeepGlassIsBoundedByTheRaysWeight) {
    TempDir dir;
    const std::string glass =
        "[image]\nwidth = 64\nheight = 64\n" + kCamera +
        "[[light]]\nposition = [0, 10, -10]\n[[object]]\nshape = \"box\"\nsize = 8\n"
        "material = { reflection = 0.5, transmission = 0.5, ior = 1.5 }\n[[object]]\nshape = \"sphere\"\n"
        "radius = 2\nmaterial = { reflection = 0.5, transmission = 0.5, ior = 1.3 }\n";
    for (const int depth : {8, 64}) {
        const fs::path scene =
            dir.write("glass.toml", "[render]\nmax_depth = " + std::to_string(depth) + "\n" + glass);
        ASSERT_EQ(volt("render " + scene.string() + " -o " +
                       (dir / ("d" + std::to_string(depth) + ".png")).string())
                      .code,
                  0);
    }
    auto bytes = [](const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    EXPECT_EQ(bytes(dir / "d8.png"), bytes(dir / "d64.png"));
    const fs::path over =
        dir.write("over.toml", kCamera + kSphere + "material = { reflection = 0.7, transmission = 0.7 }\n");
    expectRefused("render " + over.string() + " -o " + (dir / "o.png").string(),
                  over.string() + ":5:12: material reflection and transmission must add up to at most 1",
                  dir / "o.png");
}

// The image's memory is estimated before anything is allocated, against ulimit -v too.
TEST(HostileInput, ImageTooLargeForMemoryIsRefused) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer reserves more address space than ulimit -v allows";
#else
    TempDir dir;
    const fs::path scene =
        dir.write("scene.toml", "[image]\nwidth = 20000\nheight = 20000\n" + kCamera + kSphere);
    const Result r = test::shell("ulimit -v 4000000; " + std::string(VOLT_BINARY) + " render " +
                                 scene.string() + " -o " + (dir / "o.png").string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.output.rfind(
                  "volt: " + scene.string() +
                      ":1:1: [image] a 20000x20000 image needs 11.5 GiB, more than this machine allows (",
                  0),
              0u)
        << r.output;
    EXPECT_EQ(lines(r.output), 1u);
#endif
}

TEST(HostileInput, LanguageNestingIsLimitedAndLongSumsAreFine) {
    TempDir dir;
    const fs::path out = dir / "out.vdb";
    const fs::path parens =
        dir.write("parens.csg", repeat("(", 10000) + "sphere(1)" + repeat(")", 10000) + "\n");
    expectRefused("csg " + parens.string() + " -o " + out.string(),
                  parens.string() + ":1:1001: nested deeper than 1000 levels", out);
    const fs::path unions =
        dir.write("unions.csg", repeat("union(sphere(1), ", 10000) + "sphere(1)" + repeat(")", 10000));
    expectRefused("csg " + unions.string() + " -o " + out.string(),
                  unions.string() + ":1:16980: nested deeper than 1000 levels", out);
    const fs::path moves =
        dir.write("moves.texture", repeat("translate([1, 0, 0], ", 10000) + "checker()" + repeat(")", 10000));
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + (dir / "s.vdb").string()).code, 0);
    expectRefused("texture " + (dir / "s.vdb").string() + " " + moves.string() + " -o " + out.string(),
                  moves.string() + ":1:20970: nested deeper than 1000 levels", out);
    // 100,000 terms are one flat sum: 100000 / 50000 = a sphere of radius 2, as sphere(2) is.
    std::string sum = "r = 1";
    for (int i = 1; i < 100000; ++i) sum += " + 1";
    const fs::path flat = dir.write("sum.csg", sum + "\nsphere(r / 50000)\n");
    const Result r = volt("csg " + flat.string() + " -o " + out.string());
    EXPECT_EQ(r.code, 0) << r.output;
    ASSERT_EQ(volt("csg 'sphere(2)' -o " + (dir / "two.vdb").string()).code, 0);
    const std::string info = volt("info " + out.string()).output,
                      two = volt("info " + (dir / "two.vdb").string()).output;
    EXPECT_EQ(info.substr(info.find('\n')), two.substr(two.find('\n')));
}

TEST(HostileInput, LanguageBindsANameOnceAndKeepsNumbersFinite) {
    TempDir dir;
    const fs::path out = dir / "out.vdb";
    const fs::path twice = dir.write("twice.csg", "a = 1\na = 2\nsphere(a)\n");
    expectRefused("csg " + twice.string() + " -o " + out.string(),
                  twice.string() + ":2:1: 'a' is already bound at line 1; a name is bound once", out);
    const fs::path big = dir.write("big.csg", "sphere(1e300 * 1e300)\n");
    expectRefused("csg " + big.string() + " -o " + out.string(),
                  big.string() + ":1:14: the result is too large to be a number", out);
    const fs::path zero = dir.write("zero.csg", "voxel_size = 0\nsphere(3)\n");
    expectRefused("csg " + zero.string() + " -o " + out.string(),
                  zero.string() + ":1:14: setting 'voxel_size' must be positive", out);
    // A rotation by a huge angle is a rotation by its remainder of 360 degrees.
    EXPECT_EQ(volt("csg 'rotate([1e308, 0, 0], sphere(3))' -o " + out.string()).code, 0);
}

TEST(HostileInput, ImagesAreOnlyPicturesInRegularFiles) {
    TempDir dir;
    const fs::path vdb = dir / "s.vdb", out = dir / "out.vdb";
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + vdb.string()).code, 0);
    expectRefused("texture " + vdb.string() + " 'image(\"" + vdb.string() + "\")' -o " + out.string(),
                  "<expr>:1: image(): " + vdb.string() +
                      ": cannot read the image (the openvdb format is not a picture format Volt reads)",
                  out);
    expectRefused("texture " + vdb.string() + " 'image(\"/dev/zero\")' -o " + out.string(),
                  "<expr>:1: image(): /dev/zero: is not a regular file (a FIFO, device or socket)", out);
    const fs::path png = dir.write("fake.png", "\x89PNG\r\n\x1a\nnot really");
    const Result r =
        volt("texture " + vdb.string() + " 'image(\"" + png.string() + "\")' -o " + out.string());
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lines(r.output), 1u) << r.output;  // libpng's own complaint stays off the terminal
    EXPECT_EQ(r.output.find("libpng"), std::string::npos) << r.output;
}

TEST(HostileInput, OutputsNeverReplaceWhatIsNotARegularFile) {
    TempDir dir;
    expectRefused("csg 'sphere(3)' -o /dev/null",
                  "/dev/null: is not a regular file (a device, FIFO or socket); Volt writes only to files",
                  dir / "none");
    struct stat st {};
    ASSERT_EQ(stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expectRefused(
        "csg 'sphere(3)' -o " + fifo.string(),
        fifo.string() + ": is not a regular file (a device, FIFO or socket); Volt writes only to files",
        dir / "none");
    EXPECT_TRUE(fs::is_fifo(fifo));
    expectRefused("csg 'sphere(3)' -o " + dir.path().string(), dir.path().string() + ": is a directory",
                  dir / "none");
    // A link is followed: its target is replaced, the link stays a link.
    const fs::path target = dir.write("target.vdb", "old");
    fs::create_symlink(target, dir / "link.vdb");
    ASSERT_EQ(volt("csg 'sphere(3)' -o " + (dir / "link.vdb").string()).code, 0);
    EXPECT_TRUE(fs::is_symlink(dir / "link.vdb"));
    EXPECT_GT(fs::file_size(target), 100u);
    EXPECT_EQ(dir.fileCount(), 3u);  // fifo, target, link: no temporary left
    fs::create_symlink(dir / "missing.vdb", dir / "dangling.vdb");
    expectRefused("csg 'sphere(3)' -o " + (dir / "dangling.vdb").string(),
                  (dir / "dangling.vdb").string() + ": is a symbolic link to a missing file",
                  dir / "missing.vdb");
}

TEST(HostileInput, MeshCountsAreCheckedAgainstTheBytesPresent) {
    TempDir dir;
    const fs::path out = dir / "out.vdb";
    const std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    struct Case {
        const char* name;
        std::string text, message;
    };
    const std::vector<Case> cases = {
        {"misspelled.ply", "ply\nformat ascii 1.0\nelemnt vertex 3\n" + ply.substr(35),
         ":3:1: unknown header line 'elemnt' (did you mean 'element'?)"},
        {"cut.ply", ply.substr(0, 60), ":1:1: truncated PLY file: the header has no end_header line"},
        {"faces.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 2000000000\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 "
         "0\n3 0 1 2\n",
         ":7:14: element 'face' declares 2000000000 items, more than the rest of the file holds"},
        {"minus.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 1 2\n",
         ":6:1: a face's corner count -1 is out of range (3 to 3)"},
        {"huge.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
         ":2:3: the face count 1000000000 is out of range (0 to 22)"},
        {"blah.stl",
         "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 blah\nvertex 1 0 0\nvertex 0 1 "
         "0\nendloop\nendfacet\nendsolid\n",
         ":4:12: 'blah' is not a number (a vertex coordinate)"},
        {"scene7.gltf", R"({"asset":{"version":"2.0"},"scene":7,"scenes":[{"nodes":[]}]})",
         ": the file's scene refers to scene 7 of 1"},
        {"view.gltf",
         R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,AAAAAA=="}],)"
         R"("bufferViews":[{"buffer":0,"byteLength":400}],"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})",
         ": buffer view 0 (400 bytes at 0) reaches past the end of its 4-byte buffer"},
        // Numbers in their domains and indices in their ranges, those Volt does not use too.
        {"normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//7\n", ":5: face refers to normal 7 of 1"},
        {"vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 zero 1\nf 1 2 3\n", ":4: 'zero' is not a number"},
        {"corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n", ":4: '1/1/1/1' is not a face corner"},
        {"vcolor.obj", "v 0 0 0 2 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
         ":1: a vertex color component must be in [0, 1]"},
        {"five.obj", "v 0 0 0 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
         ":1: a vertex is 'v x y z', 'v x y z w' or 'v x y z r g b', not 5 numbers"},
        {"facecolor.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 red\n",
         ":6:9: 'red' is not a number (a face color component)"},
        {"coff.off", "COFF\n3 1 0\n0 0 0 300 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n",
         ":3:13: color component 300 is neither in [0, 1] nor a byte 0 to 255"},
        {"uchar.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n0 0 0 300 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n",
         ":13:7: red 300 is out of range (0 to 255)"},
        {"line.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 1 9\n", ":5: line refers to vertex 9 of 3"},
        {"edge.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int vertex1\n"
         "property int vertex2\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 5\n",
         ":17:3: edge 0 refers to vertex 5 of 3"},
        {"twice.gltf",
         R"({"asset":{"version":"2.0"},"nodes":[{"children":[1,2]},{"children":[2]},{}],"scenes":[{"nodes":[0]}]})",
         ": node 2 is a child of node 0 and of node 1 (glTF's nodes form trees)"},
        {"roots.gltf", R"({"asset":{"version":"2.0"},"nodes":[{}],"scenes":[{"nodes":[0,0,0]}]})",
         ": scene 0 lists node 0 twice"},
        {"draco-count.gltf", R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"],"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}}}]}],"buffers":[{"byteLength":76,"uri":"data:application/octet-stream;base64,RFJBQ08CAgEBAAAABAQAAwAAAS8BARAB/wAAAQAJAwAAAgEBAQADAwEQATADAFCCJJEEAAAAAP8HAAAAAAAAAAAAAAAAAAAAAIA/Cw=="}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":76}],"accessors":[{"componentType":5126,"count":1000000000,"type":"VEC3","min":[0,0,0],"max":[1,1,1]},{"componentType":5123,"count":12,"type":"SCALAR"}]})", ": accessor 0 declares 1000000000 positions; its Draco data holds 4"},
        {"meshopt-offset.gltf", R"({"asset":{"version":"2.0"},"extensionsUsed":["EXT_meshopt_compression"],"buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,AAAAAA=="}],"bufferViews":[{"buffer":0,"byteLength":4,"extensions":{"EXT_meshopt_compression":{"buffer":0,"byteOffset":4294967296,"byteLength":4,"byteStride":4,"count":1,"mode":"ATTRIBUTES"}}}],"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"SCALAR"}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})",
         ": 'bufferViews[0].extensions.EXT_meshopt_compression.byteOffset' is 4294967296, larger than a glTF "
         "extension's whole numbers may be (2147483647)"},
        {"camera.gltf", R"({"asset":{"version":"2.0"},"nodes":[{"camera":3}],"scenes":[{"nodes":[0]}]})",
         ": node 0 refers to camera 3 of 0"},
        {"normals.gltf",
         R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":5}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})",
         ": mesh 0's 'NORMAL' refers to accessor 5 of 0"},
    };
    for (const Case& c : cases) {
        const fs::path in = dir.write(c.name, c.text);
        expectRefused("voxelize " + in.string() + " -o " + out.string(), in.string() + c.message, out);
    }
}

// A NIfTI-1 header for 2x2x2 float samples at vox_offset 352, with these fields set; an sform
// with a NaN in it when `nanSform`.
std::string nifti(float voxOffset, float slope, const std::vector<float>& samples, bool nanSform = false) {
    std::string h(352, '\0');
    auto put = [&](std::size_t at, const auto& v) { std::memcpy(&h[at], &v, sizeof v); };
    put(0, std::int32_t(348));
    const std::int16_t dims[8] = {3, 2, 2, 2, 1, 1, 1, 1};
    std::memcpy(&h[40], dims, sizeof dims);
    put(70, std::int16_t(16));
    put(72, std::int16_t(32));
    const float pixdim[8] = {1, 1, 1, 1, 1, 1, 1, 1};
    std::memcpy(&h[76], pixdim, sizeof pixdim);
    put(108, voxOffset);
    put(112, slope);
    if (nanSform) {
        put(254, std::int16_t(1));
        const float srow[12] = {std::nanf(""), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
        std::memcpy(&h[280], srow, sizeof srow);
    }
    std::memcpy(&h[344], "n+1", 4);
    h.append(reinterpret_cast<const char*>(samples.data()), samples.size() * sizeof(float));
    return h;
}

TEST(HostileInput, ScanHeadersMustBeSane) {
    TempDir dir;
    const fs::path out = dir / "out.vdb";
    const std::vector<float> ramp = {1, 2, 3, 4, 5, 6, 7, 8};
    std::string pair = nifti(0, 1, {});
    pair.replace(344, 4, std::string("ni1\0", 4));
    struct Case {
        const char* name;
        std::string bytes, message;
    };
    const std::vector<Case> cases = {
        {"offset.nii", nifti(-100, 1, ramp),
         ": NIfTI vox_offset -100 is not a byte offset between the header's end and the file's"},
        {"nanoffset.nii", nifti(std::nanf(""), 1, ramp),
         ": NIfTI vox_offset nan is not a byte offset between the header's end and the file's"},
        {"slope.nii", nifti(352, INFINITY, ramp), ": NIfTI scl_slope or scl_inter is not a finite number"},
        {"sform.nii", nifti(352, 1, ramp, true), ": its voxel spacing, orientation or origin is not finite"},
        {"pair.hdr", pair, ": its samples belong in pair.img, which does not exist"},
        {"echo.inr", "#INRIMAGE-4#{\nXDIM=2\n\x1b[31mred\x07\n##}\n",
         ": line 3: expected KEY=VALUE, got '\\x1b[31mred\\x07'"},
        {"dims.inr", "#INRIMAGE-4#{\nXDIM=1e30\nYDIM=1\nZDIM=1\n##}\n",
         ": XDIM='1e30' is not a whole number of voxels from 1 to 2^30"},
        {"spacing.slc", "11111\n2 2 2 8\nnan 1 1\n0 0 0 0\n0 0 X\n",
         ": SLC voxel spacing 'nan' is not a finite number"},
        {"huge.slc", "11111\n65536 65536 65536 8\n1 1 1\n0 0 0 0\n0 0 X\n" + std::string(100, '\0'),
         ": truncated SLC file: 65536x65536x65536 samples do not fit in its 100 bytes of slices"},
        {"huge.xsf",
         "BEGIN_BLOCK_DATAGRID_3D\n b\n DATAGRID_3D_x\n 100000 100000 100000\n 0 0 0\n 1 0 0\n 0 1 0\n 0 0 "
         "1\n 1 2 3\n",
         ":8:6: truncated: the grid's 1e+15 values cannot fit in the 8 bytes left"},
        {"inf.xsf",
         "BEGIN_BLOCK_DATAGRID_3D\n b\n DATAGRID_3D_x\n 2 2 2\n 0 0 0\n 1 0 0\n 0 1 0\n 0 0 1e999\n",
         ":8:6: '1e999' is too large to be a spanning vector"},
    };
    for (const Case& c : cases) {
        const fs::path in = dir.write(c.name, c.bytes);
        expectRefused("import " + in.string() + " -o " + out.string(), in.string() + c.message, out);
    }
    // Morphologies, through volt voxelize.
    const std::vector<Case> cells = {
        {"inf.swc", "1 1 0 0 0 1e400 -1\n", ":1:11: '1e400' is too large to be a radius"},
        {"zero.swc", "1 1 0 0 0 0 -1\n2 3 0 0 0 0 1\n", ": the morphology has no point of positive radius"},
    };
    for (const Case& c : cells) {
        const fs::path in = dir.write(c.name, c.bytes);
        expectRefused("voxelize " + in.string() + " -o " + out.string() + " --min-radius 0",
                      in.string() + c.message, out);
    }
    // A voxel size far too fine for the cell's surface: refused from the estimate, before allocating.
    const fs::path cone = dir.write("cone.swc", "1 1 0 0 0 3 -1\n2 3 1000 0 0 2 1\n");
    const Result fine = volt("voxelize " + cone.string() + " -o " + out.string() + " --voxel-size 1e-4");
    EXPECT_EQ(fine.code, 1);
    EXPECT_EQ(fine.output.rfind("volt: " + cone.string() + ": at voxel size 0.0001 the volume needs ", 0), 0u)
        << fine.output;
    EXPECT_EQ(test::lines(fine.output), 1u);
    EXPECT_FALSE(fs::exists(out));
}

// Non-finite samples in a scan are left empty, with a notice: the rest imports as measured.
TEST(HostileInput, NonFiniteSamplesBecomeTheBackground) {
    TempDir dir;
    const fs::path in = dir.write("nan.nii", nifti(352, 1, {1, 2, std::nanf(""), 4, -INFINITY, 6, 7, 8}));
    const Result r = volt("import " + in.string() + " -o " + (dir / "out.vdb").string());
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.output, "volt: " + in.string() +
                            ": 2 samples are not finite numbers (NaN or infinity); they are left empty\n");
    const Result info = volt("info " + (dir / "out.vdb").string());
    EXPECT_NE(info.output.find("value range (declared): [1, 8]"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("active voxels: 6"), std::string::npos) << info.output;
}

// The committed corrupt files of the issue's examples (fuzz/regressions/vdb) and a future version.
TEST(HostileInput, CorruptVdbFilesAreRefusedBeforeOpenVDBReadsThem) {
    TempDir dir;
    const fs::path regressions = fs::path(VOLT_SOURCE_DIR) / "fuzz" / "regressions" / "vdb";
    struct Case {
        const char* file;
        const char* message;
    };
    const std::vector<Case> cases = {
        {"sphere-15-zeros-inserted.vdb",
         ": corrupt VDB file (a node's uncompressed block has the wrong size, at byte 9065)"},
        {"colored-box-25-bytes-deleted.vdb",
         ": corrupt VDB file (a node's uncompressed block has the wrong size, at byte 9063)"},
        {"length-2-31.vdb", ": truncated VDB file (it ends inside a grid name)"},
    };
    for (const Case& c : cases) {
        const fs::path p = regressions / c.file;
        expectRefused("info " + p.string(), p.string() + c.message, dir / "none");
    }
    std::ifstream in(regressions / "../../corpus/vdb/levelset.vdb", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes[8] = char(230);  // file version 230
    const fs::path future = dir.write("future.vdb", bytes);
    expectRefused("info " + future.string(),
                  future.string() + ": written in VDB file version 230, newer than this OpenVDB reads (224)",
                  dir / "none");
}

// The renderer reads a volume's leaves only where its rays reach them, so a leaf whose zip block
// has the right sizes and the wrong bytes is found out while rendering: one line naming the
// file, no image.
TEST(HostileInput, ACorruptLeafFoundWhileRenderingIsAnError) {
    TempDir dir;
    initializeOpenVDB();
    auto density = openvdb::FloatGrid::create(0.0f);
    density->setName("density");
    density->tree().addTile(0, openvdb::Coord(0), 1.0f, true);
    density->tree().touchLeaf(openvdb::Coord(0))->setValuesOn();  // one leaf of 1s
    const fs::path vdb = dir / "bad.vdb";
    {
        openvdb::io::File file(vdb.string());
        file.setCompression(
            openvdb::io::COMPRESS_ZIP);  // every value stored: mask, flag, size, zlib's stream
        file.write({density});
    }
    std::ifstream in(vdb, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const VdbLayout layout =
        checkVdbBytes(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), vdb);
    ASSERT_EQ(layout.grids.at(0).leaves.size(), 1u);
    const std::size_t stream = layout.grids[0].leaves[0] + 64 + 1 + 8;
    bytes[stream] = bytes[stream + 1] = char(0xff);  // zlib's header
    std::ofstream(vdb, std::ios::binary) << bytes;
    const fs::path scene = dir.write(
        "s.toml", "[camera]\neye = [4, 4, -30]\nlook_at = [4, 4, 4]\n[[object]]\nvolume = \"bad.vdb\"\n");
    expectRefused("render " + scene.string() + " -o " + (dir / "o.png").string(),
                  vdb.string() + ": corrupt VDB file (the values of leaf 0 cannot be read)", dir / "o.png");
}

}  // namespace
}  // namespace volt
