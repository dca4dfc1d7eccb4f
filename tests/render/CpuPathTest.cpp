// The vector paths (util/CpuPath.h): every path this CPU runs computes a composite step's opacity
// to single precision of its closed form and to the same bits as the baseline path, and a
// composite's batches of samples and of transfer-function lookups to the same bits as one at a
// time, and a packet's composite and its maximum and minimum in lanes to the same bits as each
// ray's alone; a transfer function's clear stretches are where its opacity is zero; VOLT_CPU
// forces a path, names it in `volt --version`, and refuses one the CPU lacks; a composited volume,
// its maximum and an isosurface over a floor render to the same bytes on every path.
#include "render/BrickField.h"
#include "render/Compositing.h"
#include "render/ExtremeProjection.h"
#include "render/StepOpacity.h"
#include "render/TransferFunction.h"
#include "util/CpuPath.h"

#include "TempDir.h"
#include "support/RunVolt.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace volt {
namespace {

std::vector<CpuPath> pathsHere() {
    std::vector<CpuPath> paths;
    for (int p = 0; p <= static_cast<int>(widestCpuPath()); ++p) paths.push_back(static_cast<CpuPath>(p));
    return paths;
}

// Random leaves with gaps between them, so that rays reach bricks not built yet, constant
// bricks, the box's faces and points past it; values in [-1, 2].
openvdb::FloatGrid::Ptr gappedLeaves(unsigned seed) {
    auto grid = openvdb::FloatGrid::create(0.25f);
    auto acc = grid->getAccessor();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 2.0f);
    for (int n = 0; n < 20000; ++n) {
        const openvdb::Coord p(int(rng() % 60) - 20, int(rng() % 50) - 10, int(rng() % 40));
        if ((p[0] >> 3) % 3 != 1) acc.setValue(p, u(rng));
    }
    return grid;
}

TEST(CpuPath, StepOpacityMatchesItsClosedFormOnEveryPath) {
    // Alphas across [0, 1] with the ends and values near them; steps from a hundredth of a voxel to 3.
    std::vector<float> alphas{0.0f, 1e-7f, 1e-4f, 0.999f, 0.9999999f, 1.0f, -0.5f, 1.5f};
    for (int i = 1; i < 200; ++i) alphas.push_back(i / 200.0f);
    const float steps[] = {0.01f, 0.3f, 0.5f, 1.0f, 2.7f};
    for (const CpuPath path : pathsHere()) {
        double worst = 0.0;
        for (std::size_t first = 0; first < alphas.size(); first += kOpacityBatch) {
            for (const float step : steps) {
                float alpha[kOpacityBatch] = {}, voxels[kOpacityBatch], got[kOpacityBatch], base[kOpacityBatch];
                for (int k = 0; k < kOpacityBatch; ++k) {
                    if (first + k < alphas.size()) alpha[k] = alphas[first + k];
                    voxels[k] = step * (1.0f + 0.1f * k);  // a different step in each lane
                }
                stepOpacities(path, alpha, voxels, got);
                stepOpacities(CpuPath::Baseline, alpha, voxels, base);
                EXPECT_EQ(std::memcmp(got, base, sizeof got), 0) << cpuPathName(path) << " differs from baseline";
                for (int k = 0; k < kOpacityBatch; ++k) {
                    const double a = std::clamp(double(alpha[k]), 0.0, 1.0);
                    const double want = 1.0 - std::pow(1.0 - a, double(voxels[k]));
                    const double error = std::abs(got[k] - want);
                    worst = std::max(worst, error);
                    // To a few ulps of the opacity, and relative where it is small.
                    EXPECT_LE(error, 4e-7 + 1e-5 * want) << cpuPathName(path) << " alpha " << alpha[k]
                                                        << " voxels " << voxels[k];
                }
            }
        }
        std::printf("%s: worst error %.2e\n", cpuPathName(path), worst);
        EXPECT_GT(worst, 0.0);  // single precision: some error there must be
    }
}

TEST(CpuPath, BatchSamplesAreEachPointsSampleOnEveryPath) {
    const openvdb::FloatGrid::Ptr grid = gappedLeaves(11);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> at(-30.0, 70.0), dir(-1.0, 1.0);
    for (const CpuPath path : pathsHere()) {
        const BrickField field(grid, std::size_t(1) << 30);
        ASSERT_TRUE(field.copied());
        int mismatches = 0, batches = 0;
        for (int ray = 0; ray < 400; ++ray) {
            const openvdb::Vec3d o(at(rng), at(rng), at(rng)), d(dir(rng), dir(rng), dir(rng));
            const int count = 1 + ray % BrickField::kBatch;
            double t[BrickField::kBatch] = {};
            for (int k = 0; k < count; ++k) t[k] = k * 3.7 + (ray % 5) * 0.31;
            float values[BrickField::kBatch];
            field.samplesAlong(path, o, d, t, count, values);
            ++batches;
            for (int k = 0; k < count; ++k)
                if (std::bit_cast<std::uint32_t>(values[k]) != std::bit_cast<std::uint32_t>(field.sample(o + d * t[k])))
                    ++mismatches;
        }
        EXPECT_EQ(mismatches, 0) << cpuPathName(path) << ", of " << batches << " batches";
    }
}

// How many of the parts (color, opacity, key) of the n rays' segments that a volume gives for the
// packet differ by a bit from what it gives each ray alone (in want).
int packetMismatches(const SeenVolume& volume, const Ray* rays, const double* tEnd, int n,
                     VolumeSegment* want) {
    VolumeSegment got[kBatch];
    volume.integratePacket(rays, tEnd, n, {}, Vec3(0.0), got);
    int mismatches = 0;
    auto differ = [](double a, double b) {
        return std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b);
    };
    for (int r = 0; r < n; ++r) {
        want[r] = volume.integrate(rays[r], tEnd[r], {}, Vec3(0.0));
        mismatches += differ(got[r].alpha, want[r].alpha) + differ(got[r].key, want[r].key);
        for (int c = 0; c < 3; ++c) mismatches += differ(got[r].color[c], want[r].color[c]);
    }
    return mismatches;
}

TEST(CpuPath, PacketCompositesAreEachRaysOwn) {
    // Clear values below 0.2 (macrocells passed over), opaque ones from 1.8 (rays that end early in
    // a block of them).
    CompositeSettings settings;
    settings.stepVoxels = 0.45;
    settings.transfer = TransferFunction({{-1.0, Vec3(0.1, 0.2, 0.3), 0.0},
                                          {0.2, Vec3(0.9, 0.4, 0.1), 0.0},
                                          {0.9, Vec3(0.2, 0.8, 0.5), 0.4},
                                          {1.8, Vec3(1.0, 1.0, 0.9), 1.0}});
    std::mt19937 rng(3);
    // Rays from anywhere around the box (and some inside it) toward points in it.
    std::uniform_real_distribution<double> at(-60.0, 90.0), in(0.0, 1.0), end(0.0, 150.0);
    const openvdb::FloatGrid::Ptr grid = gappedLeaves(11);
    grid->fill(openvdb::CoordBBox(openvdb::Coord(-5, 0, 10), openvdb::Coord(25, 30, 30)), 1.9f);  // opaque
    for (const bool cut : {false, true}) {
        int mismatches = 0, seen = 0, opaque = 0;
        for (int packet = 0; packet < 200; ++packet) {
            // A fresh field for each packet, so that its lanes are the first to reach the bricks.
            Compositing volume(std::make_shared<const BrickField>(grid, std::size_t(1) << 30), Affine{}, settings);
            // A wedge: rays that cross both of its faces are in the volume in two stretches.
            if (cut) volume.clip.planes = {{Vec3(5, 0, 0), Vec3(1, 0.3, 0)}, {Vec3(5, 0, 0), Vec3(-0.2, 1, 0)}};
            // Batches of up to kBatch rays, as the tracer hands them over.
            const int n = 1 + packet * 5 % kBatch;
            Ray rays[kBatch];
            double tEnd[kBatch];
            for (int r = 0; r < n; ++r) {
                const Vec3 from(at(rng), at(rng), at(rng)), to(-20 + 60 * in(rng), -10 + 50 * in(rng), 40 * in(rng));
                rays[r] = Ray{from, (to - from).unitSafe()};
                tEnd[r] = r % 3 == 0 ? std::numeric_limits<double>::infinity() : end(rng);  // a surface in front
            }
            VolumeSegment want[kBatch];
            mismatches += packetMismatches(volume, rays, tEnd, n, want);
            for (int r = 0; r < n; ++r) seen += want[r].alpha > 0.0, opaque += want[r].alpha > 1.0 - 1e-3;
        }
        EXPECT_EQ(mismatches, 0) << cpuPathName(cpuPath()) << (cut ? ", cut by a wedge" : "");
        EXPECT_GT(seen, 300);   // most rays see something
        EXPECT_GT(opaque, 30);  // and some end early
    }
}

TEST(CpuPath, PacketExtremesAreEachRaysOwn) {
    const TransferFunction transfer({{-1.0, Vec3(0.1, 0.2, 0.3), 0.0}, {2.0, Vec3(1.0, 0.9, 0.8), 1.0}});
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> at(-60.0, 90.0), in(0.0, 1.0), end(0.0, 150.0);
    const openvdb::FloatGrid::Ptr grid = gappedLeaves(7);
    // A bright slab and a dark one: rays that peak inside a block of equal values (ties).
    grid->fill(openvdb::CoordBBox(openvdb::Coord(-5, 0, 10), openvdb::Coord(25, 30, 14)), 1.9f);
    grid->fill(openvdb::CoordBBox(openvdb::Coord(-5, 0, 24), openvdb::Coord(25, 30, 28)), -0.9f);
    // Colors that change with the place, so that each extreme's color says where it was found.
    auto colors = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    for (auto v = grid->cbeginValueOn(); v; ++v) {
        const openvdb::Coord c = v.getCoord();
        colors->tree().setValue(c, openvdb::Vec3s(c[0] / 50.0f, c[1] / 40.0f, c[2] / 30.0f));
    }
    for (const auto extreme : {ExtremeProjection::Extreme::Maximum, ExtremeProjection::Extreme::Minimum}) {
        int mismatches = 0, seen = 0;
        for (int packet = 0; packet < 120; ++packet) {
            // A fresh field for each packet, so that its lanes are the first to reach the bricks.
            const ExtremeProjection volume(std::make_shared<const BrickField>(grid, std::size_t(1) << 30), Affine{},
                                           extreme, Interpolation::Trilinear, transfer, colors);
            // Batches of up to kBatch rays, as the tracer hands them over: every other one a fan from
            // an eye through 4x4 blocks of pixels (neighbours, as a camera's), the others from
            // anywhere around the box (and inside it) toward points in it.
            const bool fan = packet % 2 == 0;
            const int n = fan ? kBatch : 1 + packet * 5 % kBatch;
            const Vec3 eye(at(rng), at(rng), -40.0);
            Ray rays[kBatch];
            double tEnd[kBatch];
            for (int r = 0; r < n; ++r) {
                const Vec3 from = fan ? eye : Vec3(at(rng), at(rng), at(rng));
                const Vec3 to = fan ? Vec3(-20 + 4 * (r / 16 % 4 * 4 + r % 4), -10 + 4 * (r % 16 / 4), 20)
                                    : Vec3(-20 + 60 * in(rng), -10 + 50 * in(rng), 40 * in(rng));
                rays[r] = Ray{from, (to - from).unitSafe()};
                tEnd[r] = r % 3 == 0 ? std::numeric_limits<double>::infinity() : end(rng);  // a surface in front
            }
            // The key is the extreme itself (times its sign), or NaN where the ray misses; the color
            // is the color grid's where the extreme lies.
            VolumeSegment want[kBatch];
            mismatches += packetMismatches(volume, rays, tEnd, n, want);
            for (int r = 0; r < n; ++r) seen += !std::isnan(want[r].key);
        }
        EXPECT_EQ(mismatches, 0) << cpuPathName(cpuPath())
                                 << (extreme == ExtremeProjection::Extreme::Maximum ? ", maximum" : ", minimum");
        EXPECT_GT(seen, 2000);  // most rays cross the volume
    }
}

TEST(CpuPath, TransferBatchesAreOneLookupAtATimeOnEveryPath) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // Point counts that the lanes look up from registers (up to 16) and by gathers (more), a
    // constant one, and opacities of 0 in runs, alone and at the ends.
    for (const int points : {1, 2, 5, 16, 17, 40}) {
        std::vector<TransferPoint> list;
        for (int i = 0; i < points; ++i) {
            const double alpha = (i % 4 == 0 || i == points - 1 || (i % 7 == 3)) ? 0.0 : u(rng);
            list.push_back({i * 10.0 + u(rng) * 5.0, Vec3(u(rng), u(rng), u(rng)), alpha});
        }
        const TransferFunction tf(list);
        // Values below, between, at and above the points.
        std::vector<float> values;
        for (const TransferPoint& p : list) values.push_back(float(p.value));
        for (int n = 0; n < 300; ++n) values.push_back(float(-20.0 + u(rng) * (points * 10.0 + 40.0)));
        for (const CpuPath path : pathsHere()) {
            int mismatches = 0;
            for (std::size_t first = 0; first < values.size(); first += TransferFunction::kBatch) {
                const int count = int(std::min<std::size_t>(TransferFunction::kBatch, values.size() - first));
                float in[TransferFunction::kBatch] = {}, alpha[TransferFunction::kBatch];
                double color[3][TransferFunction::kBatch];
                std::copy_n(values.begin() + first, count, in);
                tf.alphaAndColors(path, in, count, alpha, color);
                for (int k = 0; k < count; ++k) {
                    Vec3 want;
                    const float wantAlpha = float(tf.alphaAndColor(in[k], want));
                    mismatches += std::bit_cast<std::uint32_t>(alpha[k]) != std::bit_cast<std::uint32_t>(wantAlpha);
                    for (int c = 0; c < 3; ++c)
                        mismatches += std::bit_cast<std::uint64_t>(color[c][k]) != std::bit_cast<std::uint64_t>(want[c]);
                }
            }
            EXPECT_EQ(mismatches, 0) << cpuPathName(path) << ", " << points << " points";
        }
        // clear(lo, hi): the opacity zero at both ends and at every point between.
        int wrong = 0, clears = 0;
        for (int n = 0; n < 2000; ++n) {
            double lo = values[rng() % values.size()], hi = values[rng() % values.size()];
            if (n % 3) lo = std::min(lo, hi), hi = std::max(lo, hi);
            bool zero = tf.alpha(lo) == 0.0 && tf.alpha(hi) == 0.0;
            for (const TransferPoint& p : list) zero &= !(p.value > lo && p.value < hi) || p.alpha == 0.0;
            wrong += tf.clear(lo, hi) != zero;
            clears += zero;
        }
        EXPECT_EQ(wrong, 0) << points << " points";
        if (points > 2) {
            EXPECT_GT(clears, 0) << points << " points";
        }
    }
}

TEST(CpuPath, VoltCpuForcesAPathAndRefusesWhatTheCpuLacks) {
    for (const CpuPath path : pathsHere()) {
        const std::string name = cpuPathName(path);
        const test::Result r = test::shell("VOLT_CPU=" + name + " " + VOLT_BINARY + " --version");
        EXPECT_EQ(r.code, 0) << r.output;
        EXPECT_NE(r.output.find("vector path " + name + ", from VOLT_CPU"), std::string::npos) << r.output;
    }
    // Not VOLT_CPU's, where the test itself runs under one (tests/CMakeLists.txt).
    const test::Result plain = test::shell(std::string("env -u VOLT_CPU ") + VOLT_BINARY + " --version");
    EXPECT_NE(plain.output.find(std::string("vector path ") + cpuPathName(widestCpuPath()) + ")"),
              std::string::npos)
        << plain.output;
    const test::Result bogus = test::shell(std::string("VOLT_CPU=avx3 ") + VOLT_BINARY + " info x.vdb");
    EXPECT_EQ(bogus.code, 2);
    EXPECT_EQ(bogus.output, "volt: VOLT_CPU=avx3: not a path (baseline, sse4, avx2 or avx512)\n");
    if (widestCpuPath() != CpuPath::Avx512) {
        const test::Result lacking = test::shell(std::string("VOLT_CPU=avx512 ") + VOLT_BINARY + " --version");
        EXPECT_EQ(lacking.code, 2) << lacking.output;
        EXPECT_NE(lacking.output.find("this CPU cannot run that path"), std::string::npos) << lacking.output;
    }
}

std::string bytesOf(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

TEST(CpuPath, ImagesAreTheSameBytesOnEveryPath) {
    const test::TempDir dir;
    const auto volume = dir / "cloud.vdb";
    // A soft ball whose density falls off from its center: opacities of every size along a ray.
    const test::Result made = test::volt("csg 'sphere(20)' --voxel-size 1 --filter-radius 6 -o " + volume.string());
    ASSERT_EQ(made.code, 0) << made.output;
    // The image, camera and light of both scenes: only the eye's height differs.
    auto view = [](int eyeHeight) {
        return "[image]\nwidth = 96\nheight = 96\n[camera]\neye = [0, " + std::to_string(eyeHeight) +
               ", -80]\nlook_at = [0, 0, 0]\nfov = 40\n[[light]]\nposition = [50, 80, -60]\n";
    };
    const std::string cloud = R"([[object]]
volume = "cloud.vdb"
mode = "composite"
transfer = [[0, 0, 0, 0, 0], [0.3, 0.9, 0.5, 0.2, 0.05], [0.7, 0.3, 0.6, 1.0, 0.4], [1, 1, 1, 1, 0.9]]
)";
    dir.write("scene.toml", view(10) + cloud + "shading = \"gradient\"\n");
    // Unshaded, the packets of camera rays are composited in lanes (render/CompositeLanes.cpp).
    dir.write("unshaded.toml", view(10) + cloud);
    // Its maximum: in lanes (render/ExtremeLanes.cpp).
    dir.write("maximum.toml", view(10) + R"([[object]]
volume = "cloud.vdb"
mode = "mip"
)");
    // The same ball as an isosurface over a floor: packets of camera rays (render/PacketWalk.h).
    dir.write("surface.toml", view(30) + R"([[object]]
volume = "cloud.vdb"
isovalue = 0.5
[[object]]
shape = "plane"
point = [0, -20, 0]
material = { reflection = 0.3 }
)");
    for (const char* scene : {"scene", "unshaded", "maximum", "surface"}) {
        std::string first;
        for (const CpuPath path : pathsHere()) {
            const auto image = dir / (std::string(scene) + "-" + cpuPathName(path) + ".png");
            const test::Result r =
                test::shell("VOLT_CPU=" + std::string(cpuPathName(path)) + " " + VOLT_BINARY + " render " +
                            (dir / (std::string(scene) + ".toml")).string() + " -o " + image.string());
            ASSERT_EQ(r.code, 0) << r.output;
            const std::string bytes = bytesOf(image);
            ASSERT_GT(bytes.size(), 1000u);
            if (first.empty())
                first = bytes;
            else
                EXPECT_EQ(bytes, first) << scene << ": " << cpuPathName(path) << "'s image differs from baseline's";
        }
    }
}

}  // namespace
}  // namespace volt
