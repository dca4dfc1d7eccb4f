// The public API (api/) against closed forms and against the CLI: what a front end gets from
// one call is what `volt` writes.
#include "TempDir.h"
#include "api/Models.h"
#include "api/Rendering.h"
#include "api/Scans.h"
#include "api/Volumes.h"
#include "api/Voxelize.h"
#include "support/IsoVolume.h"
#include "support/RunVolt.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace volt {
namespace {

using test::TempDir;

double denseSum(const api::DenseArray& d) { return std::accumulate(d.values.begin(), d.values.end(), 0.0); }
double gridSum(const openvdb::FloatGrid& grid) {
    double sum = 0.0;
    for (auto it = grid.cbeginValueOn(); it; ++it) sum += double(*it) * double(it.getVoxelCount());
    return sum;
}

TEST(Api, AModelAsADenseArrayHoldsTheSphereAndComesBackVoxelForVoxel) {
    TempDir dir;
    const api::Model m = api::buildModel("sphere(radius = 6)", {csg::Overrides{.voxelSize = 0.25}, false});
    const api::DenseArray d = api::toDense(m.volume);
    EXPECT_EQ(d.channels, 1);
    EXPECT_EQ(d.values.size(), std::size_t(d.size[0] * d.size[1] * d.size[2]));
    EXPECT_DOUBLE_EQ(d.worldFromIndex[0], 0.25);
    EXPECT_NEAR(denseSum(d), gridSum(*m.volume.density), 1e-6 * denseSum(d));
    // x fastest: the sample at the box's center is inside (1), the first one outside (0).
    const std::size_t cx = std::size_t(d.size[0] / 2), cy = std::size_t(d.size[1] / 2), cz = std::size_t(d.size[2] / 2);
    EXPECT_FLOAT_EQ(d.values[cx + std::size_t(d.size[0]) * (cy + std::size_t(d.size[1]) * cz)], 1.0f);
    EXPECT_FLOAT_EQ(d.values[0], 0.0f);
    // Back to a volume, through a file, and dense again: the same samples where they were.
    api::writeVolume(api::fromDense(d, nullptr, VolumeKind::Sampled), dir / "back.vdb");
    const api::DenseArray again = api::toDense(api::readVolume(dir / "back.vdb"));
    EXPECT_EQ(again.size, d.size);
    EXPECT_EQ(again.origin, d.origin);
    EXPECT_EQ(again.values, d.values);
    EXPECT_EQ(again.worldFromIndex, d.worldFromIndex);
    EXPECT_NEAR(test::isoVolume(*api::readVolume(dir / "back.vdb").density) / (4.0 / 3.0 * M_PI * 216.0),
                1.0, 0.005);
}

TEST(Api, ABakedTextureIsAColorArrayOfTheDensitysBox) {
    const api::Model m = api::buildModel("box([4, 4, 4])", {csg::Overrides{.voxelSize = 0.5}, false});
    const Volume baked = api::bakeTexture(m.volume, "color([0.2, 0.4, 0.6])");
    const api::DenseArray density = api::toDense(baked), color = api::toDense(baked, "color");
    EXPECT_EQ(color.channels, 3);
    EXPECT_EQ(color.size, density.size);
    std::size_t inside = 0;
    for (std::size_t i = 0; i < density.values.size(); ++i)
        if (density.values[i] > 0.99f) {
            ++inside;
            EXPECT_NEAR(color.values[3 * i + 2], 0.6, 1e-6);
        }
    EXPECT_GT(inside, 20u);
}

TEST(Api, ErrorsCrossAsVoltErrorInVoltsWords) {
    TempDir dir;
    const auto message = [](auto&& call) -> std::string {
        try {
            call();
        } catch (const volt::Error& e) {
            return e.what();
        }
        return "(no volt::Error)";
    };
    EXPECT_EQ(message([&] { api::importScan(dir / "none.nii", {}); }).rfind((dir / "none.nii").string(), 0), 0u);
    EXPECT_NE(message([] { api::buildModel("sphere(radius = )", {}); }).find("<expr>:17: expected an expression"), std::string::npos);
    // What the sampler throws as std::invalid_argument arrives as volt::Error too.
    EXPECT_NE(message([] { api::buildModel("sphere(radius = 1)", {csg::Overrides{.voxelSize = 1e-6}, false}); })
                  .find("voxel size"),
              std::string::npos);
    api::DenseArray bad;
    bad.size = {2, 2, 2};
    bad.values.assign(7, 0.0f);
    EXPECT_NE(message([&] { api::fromDense(bad); }).find("holds 7 values"), std::string::npos);
    EXPECT_NE(message([&] { api::SceneFile::fromText("[image]\nwidth = 0\n", dir.path()).frame(0); })
                  .find((dir / "scene.toml").string() + ":2:9: [image] width and height must be"),
              std::string::npos);
}

// The camera's eye is the caller's: a still's or an animated one.
const char* kScene = R"(
[image]
width = 48
height = 32
[[light]]
type = "directional"
direction = [0, 0, 1]
[[object]]
volume = "ball.vdb"
isovalue = 0.5
)";
const std::string kStill = std::string(kScene) + "[camera]\neye = [0, 0, -40]\nlook_at = [0, 0, 0]\n";

// 8-bit sRGB of an image, as a PNG of it holds.
std::vector<unsigned char> bytesOf(const Image& image) { return srgbBytes(image); }

std::vector<unsigned char> pngBytes(const std::filesystem::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<unsigned char> px(std::size_t(spec.width) * spec.height * spec.nchannels);
    in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data());
    return px;
}

TEST(Api, ARenderedFrameIsTheImageVoltRenderWrites) {
    TempDir dir;
    api::writeVolume(api::buildModel("sphere(radius = 8)", {csg::Overrides{.voxelSize = 0.5}, false}).volume,
                     dir / "ball.vdb");
    const auto scene = dir.write("scene.toml", kStill);
    ASSERT_EQ(test::volt("render " + scene.string() + " --width 60 -o " + (dir / "cli.png").string()).code, 0);
    // From the text, with the file's folder for its paths; the width as an option.
    api::SceneFile file = api::SceneFile::fromText(kStill, dir.path());
    api::RenderOptions o;
    o.width = 60;
    o.terminalProgress = false;
    const Image image = api::renderFrame(file, 0, o);
    EXPECT_EQ(image.width, 60);
    EXPECT_EQ(image.height, 32);
    const std::vector<unsigned char> cli = pngBytes(dir / "cli.png"), mine = bytesOf(image);
    EXPECT_EQ(mine, cli);
    // One thread gives the same pixels, and the tiles reported cover the image.
    o.threads = 1;
    std::atomic<long> pixels{0};
    o.tileDone = [&](const Image&, const TileRect& r) { pixels += long(r.x1 - r.x0) * (r.y1 - r.y0); };
    EXPECT_EQ(bytesOf(api::renderFrame(file, 0, o)), cli);
    EXPECT_EQ(pixels.load(), 60 * 32);
    // Cancelled before its first tile, the image is left black.
    o.cancelled = [] { return true; };
    const Image stopped = api::renderFrame(file, 0, o);
    EXPECT_EQ(std::count(stopped.rgb.begin(), stopped.rgb.end(), 0.0f), long(stopped.rgb.size()));
}

// A sink of the API's renders: the frames in memory.
struct Frames final : FrameSink {
    std::vector<int> numbers;
    std::vector<std::vector<unsigned char>> images;
    bool finished = false;
    void add(int frame, const Image& image) override {
        numbers.push_back(frame);
        images.push_back(srgbBytes(image));
    }
    void finish() override { finished = true; }
};

TEST(Api, FramesOfAnAnimationGoToASinkAsVoltRenderWritesThem) {
    TempDir dir;
    api::writeVolume(api::buildModel("sphere(radius = 8)", {csg::Overrides{.voxelSize = 0.5}, false}).volume,
                     dir / "ball.vdb");
    const std::string animated = "[animation]\nframes = 4\n" + std::string(kScene) +
                                 "[camera]\nlook_at = [0, 0, 0]\neye = { keys = [[0, [0, 0, -40]], [3, [40, 0, 0]]] }\n";
    const auto scene = dir.write("flight.toml", animated);
    api::SceneFile file = api::SceneFile::open(scene);
    EXPECT_TRUE(file.animated());
    Frames frames;
    api::RenderOptions o;
    o.terminalProgress = false;
    int done = 0;
    o.frameDone = [&](int, int n) { done = n; };
    const FramesReport report = api::renderFrames(file, 1, 3, frames, o);
    EXPECT_EQ(frames.numbers, (std::vector<int>{1, 2, 3}));
    EXPECT_TRUE(frames.finished);
    EXPECT_EQ(done, 3);
    EXPECT_EQ(report.seconds.size(), 3u);
    EXPECT_NE(frames.images[0], frames.images[2]);
    ASSERT_EQ(test::volt("render " + scene.string() + " --frames 1..3 -o " + (dir / "f-%d.png").string()).code, 0);
    for (int f = 1; f <= 3; ++f)
        EXPECT_EQ(frames.images[std::size_t(f - 1)], pngBytes(dir / ("f-" + std::to_string(f) + ".png"))) << f;
    // Three frames into one unnumbered name are refused before any is rendered.
    EXPECT_THROW(api::openFrames(dir / "one.png", 0, 2, 24.0), volt::Error);
    EXPECT_FALSE(std::filesystem::exists(dir / "one.png"));
}

TEST(Api, AMeshVoxelizedIsItsExactVolume) {
    TempDir dir;
    // A closed cube of side 4 as OBJ: its sampled volume is 64 within the filter's error.
    const auto obj = dir.write("cube.obj",
                               "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nv 0 0 4\nv 4 0 4\nv 4 4 4\nv 0 4 4\n"
                               "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    api::VoxelizeOptions o;
    o.mesh.voxelSize = 0.125;
    const api::Voxelized v = api::voxelize(obj, o);
    EXPECT_FALSE(v.morphology);
    EXPECT_EQ(v.report.triangles, 12u);
    EXPECT_NEAR(test::isoVolume(*v.volume.density) / 64.0, 1.0, 0.005);
    EXPECT_NEAR(denseSum(api::toDense(v.volume)), gridSum(*v.volume.density), 1e-6 * gridSum(*v.volume.density));
    EXPECT_TRUE(v.decisions.empty());  // closed: nothing decided
}

TEST(Api, ScanFormatsAreTheTablesRows) {
    std::vector<std::string> names;
    for (const ScanFormat& f : api::scanFormats()) names.push_back(f.name);
    EXPECT_NE(std::find(names.begin(), names.end(), "XCrySDen XSF"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "NIfTI"), names.end());
}

}  // namespace
}  // namespace volt
