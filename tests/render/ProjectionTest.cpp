// The projections against independent computation: maximum and mean of each voxel column, the
// opacity of a constant slab against 1 - exp(-sigma d), and its shadow against Eq. 4.

#include "TempDir.h"
#include "render/SceneBuild.h"
#include "render/SceneFile.h"
#include "render/CellWalk.h"
#include "render/AverageProjection.h"
#include "render/Compositing.h"
#include "render/ExtremeProjection.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "volume/VolumeFile.h"

#include "util/ColorSpace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace volt {
namespace {

constexpr int kX = 23, kY = 17, kZ = 29;

// Random positive values in every voxel of a kX x kY x kZ box (so all of it is active); with
// spikes, most are below 10 and one in twenty is from 50 to 100.
openvdb::FloatGrid::Ptr randomColumns(bool spikes = false) {
    auto grid = openvdb::FloatGrid::create(0.0f);
    auto acc = grid->getAccessor();
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.1f, 100.0f), low(0.1f, 10.0f), high(50.0f, 100.0f);
    for (int k = 0; k < kZ; ++k)
        for (int j = 0; j < kY; ++j)
            for (int i = 0; i < kX; ++i)
                acc.setValue(openvdb::Coord(i, j, k), !spikes           ? u(rng)
                                                      : rng() % 20 == 0 ? high(rng)
                                                                        : low(rng));
    return grid;
}

enum class ProjectionMode { Maximum, Minimum, Average };

std::unique_ptr<PointProjection> projection(openvdb::FloatGrid::ConstPtr grid, ProjectionMode mode,
                                            bool nearest) {
    auto field = std::make_shared<const BrickField>(grid, std::size_t(1) << 30);
    const Interpolation interpolation = nearest ? Interpolation::Nearest : Interpolation::Trilinear;
    const TransferFunction transfer = TransferFunction::ramp(0.0, 100.0, 1.0);
    if (mode == ProjectionMode::Average)
        return std::make_unique<AverageProjection>(field, Affine{}, interpolation, transfer);
    return std::make_unique<ExtremeProjection>(field, Affine{},
                                               mode == ProjectionMode::Maximum
                                                   ? ExtremeProjection::Extreme::Maximum
                                                   : ExtremeProjection::Extreme::Minimum,
                                               interpolation, transfer);
}

// Orthographic rays along +z through each column's voxel centers.
template <typename Check>
void eachColumn(Check check) {
    for (int j = 0; j < kY; ++j)
        for (int i = 0; i < kX; ++i) check(i, j, Ray{Vec3(i, j, -10.0), Vec3(0.0, 0.0, 1.0)});
}

TEST(Projection, NearestMaximumIsTheColumnMaximumAndWhereItIs) {
    openvdb::initialize();
    const auto grid = randomColumns();
    const auto mip = projection(grid, ProjectionMode::Maximum, true),
               minip = projection(grid, ProjectionMode::Minimum, true);
    auto acc = grid->getConstAccessor();
    int wrong = 0;
    eachColumn([&](int i, int j, const Ray& ray) {
        float hi = -1.0f, lo = 1e9f;
        int at = -1;
        for (int k = 0; k < kZ; ++k) {
            const float v = acc.getValue(openvdb::Coord(i, j, k));
            if (v > hi) hi = v, at = k;
            lo = std::min(lo, v);
        }
        double value, t;
        wrong += !mip->project(ray, 1e9, value, t) || value != hi;
        wrong += std::abs(t - (10.0 + at - 0.5)) > 1e-9;  // where the ray enters the maximal voxel
        wrong += !minip->project(ray, 1e9, value, t) || value != lo;
    });
    EXPECT_EQ(wrong, 0);
}

TEST(Projection, TrilinearMaximumOfAColumnAndItsEarlyStopAtASurface) {
    const auto grid = randomColumns();
    const auto mip = projection(grid, ProjectionMode::Maximum, false);
    auto acc = grid->getConstAccessor();
    int wrong = 0;
    eachColumn([&](int i, int j, const Ray& ray) {
        // Along a column of samples the trilinear field is piecewise linear: its maximum is the
        // largest sample; before a surface at z = 10.5 (D_min), the first 11 samples and the
        // midpoint between the 11th and the 12th.
        float hi = -1.0f, before = -1.0f;
        for (int k = 0; k < kZ; ++k) {
            const float v = acc.getValue(openvdb::Coord(i, j, k));
            hi = std::max(hi, v);
            if (k <= 10) before = std::max(before, v);
        }
        before = std::max(
            before, 0.5f * (acc.getValue(openvdb::Coord(i, j, 10)) + acc.getValue(openvdb::Coord(i, j, 11))));
        double value, t;
        wrong += !mip->project(ray, 1e9, value, t) || std::abs(value - hi) > 1e-5 * hi;
        wrong += !mip->project(ray, 10.0 + 10.5, value, t) || std::abs(value - before) > 1e-5 * before;
    });
    EXPECT_EQ(wrong, 0);
}

// The extreme (times sign) along o + t d, t in [t0, t1], searched over every voxel the ray
// crosses (nearest) or every cell's cubic (trilinear), nothing skipped.
double fullSearch(const openvdb::FloatGrid& grid, const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0,
                  double t1, double sign, bool nearest) {
    auto acc = grid.getConstAccessor();
    const openvdb::CoordBBox active(openvdb::Coord(0), openvdb::Coord(kX - 1, kY - 1, kZ - 1));
    double best = -1e300;
    walkCells(GridRay(o, d), t0, t1, nearest ? -0.5 : 0.0,
              [&](const openvdb::Coord& c, double tIn, double tOut) {
                  if (nearest) {
                      if (active.isInside(c))
                          best = std::max(best, sign * acc.getValue(c));  // not a rim it grazes
                      return false;
                  }
                  float k[8];
                  for (int n = 0; n < 8; ++n)
                      k[n] = float(sign) * acc.getValue(c.offsetBy(n & 1, (n >> 1) & 1, (n >> 2) & 1));
                  double s;
                  best = std::max(best, alongRay(k, o + d * tIn - c.asVec3d(), d).maxOn(0.0, tOut - tIn, s));
                  return false;
              });
    return best;
}

// A cubic's largest value on an interval against a dense scan of it, over random cubics and
// intervals (monotone stretches, where the ends decide, and humps, where a root does); asked to
// find only values above a threshold, it must either find the same or say that none is.
TEST(Projection, CubicMaximumEqualsADenseScan) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coefficient(-10.0, 10.0), position(-2.0, 2.0), length(0.01, 3.0);
    int humps = 0;
    for (int n = 0; n < 2000; ++n) {
        Cubic f;
        for (double& k : f.k) k = coefficient(rng);
        const double s0 = position(rng), s1 = s0 + length(rng);
        constexpr int kSamples = 20000;
        double scan = -1e300, slope = 0.0;
        for (int i = 0; i <= kSamples; ++i) {
            const double s = s0 + (s1 - s0) * i / kSamples;
            scan = std::max(scan, f(s));
            slope = std::max(slope, std::abs((3.0 * f.k[3] * s + 2.0 * f.k[2]) * s + f.k[1]));
        }
        humps += scan > std::max(f(s0), f(s1)) + 1e-9;
        const double tolerance = slope * (s1 - s0) / kSamples + 1e-9 * (1.0 + std::abs(scan));
        double at;
        const double max = f.maxOn(s0, s1, at);
        ASSERT_NEAR(max, scan, tolerance) << "cubic " << n;
        EXPECT_NEAR(f(at), max, 1e-9 * (1.0 + std::abs(max)));
        EXPECT_TRUE(at >= s0 && at <= s1);
        for (const double wanted : {scan - 1.0, scan + 1.0}) {
            const double found = f.maxOn(s0, s1, at, wanted);
            if (found >= wanted)
                EXPECT_NEAR(found, scan, tolerance) << "cubic " << n;
            else
                EXPECT_LT(scan, wanted + tolerance) << "cubic " << n;
        }
    }
    EXPECT_GT(humps, 100);  // the roots' path was taken
}

// The search for the extreme skips blocks and cells bounded below a floor taken from the
// previous ray, yet must find exactly what the full search finds. A fan of oblique rays, in
// order as a camera takes them, through uniform noise and through isolated spikes (a ray beside
// a spike its neighbour crossed).
TEST(Projection, ExtremesOfObliqueRaysEqualAFullSearch) {
    const Vec3 eye(-15.0137, -8.0291, -20.0);  // off the lattice: no ray runs exactly along a voxel edge
    for (const bool spikes : {false, true})
        for (const bool nearest : {true, false})
            for (const ProjectionMode mode : {ProjectionMode::Maximum, ProjectionMode::Minimum}) {
                const auto grid = randomColumns(spikes);
                const auto p = projection(grid, mode, nearest);
                const double sign = mode == ProjectionMode::Minimum ? -1.0 : 1.0, pad = nearest ? 0.5 : 0.0;
                const openvdb::Vec3d boxLo(-pad), boxHi(kX - 1 + pad, kY - 1 + pad, kZ - 1 + pad);
                int rays = 0, wrong = 0;
                for (int v = 0; v < 40; ++v)
                    for (int u = 0; u < 40; ++u) {
                        const Ray ray{
                            eye, (Vec3(kX * (u + 0.5) / 40.0, kY * (v + 0.5) / 40.0, kZ - 1.0) - eye).unit()};
                        const openvdb::Vec3d o(eye[0], eye[1], eye[2]), d(ray.dir[0], ray.dir[1], ray.dir[2]);
                        double t0 = 0.0, t1 = 1e9, value, t;
                        if (!clipToBox(o, d, boxLo, boxHi, t0, t1)) continue;
                        const double want = fullSearch(*grid, o, d, t0, t1, sign, nearest);
                        ++rays;
                        wrong += !p->project(ray, 1e9, value, t) ||
                                 std::abs(sign * value - want) > 1e-9 * std::abs(want);
                    }
                EXPECT_GT(rays, 1000);
                EXPECT_EQ(wrong, 0) << (nearest ? "nearest " : "trilinear ")
                                    << (sign > 0 ? "maximum" : "minimum")
                                    << (spikes ? " through spikes" : " through noise");
            }
}

TEST(Projection, AverageIsTheColumnMean) {
    const auto grid = randomColumns();
    const auto average = projection(grid, ProjectionMode::Average, true);
    auto acc = grid->getConstAccessor();
    double worst = 0.0;
    eachColumn([&](int i, int j, const Ray& ray) {
        double sum = 0.0;
        for (int k = 0; k < kZ; ++k) sum += acc.getValue(openvdb::Coord(i, j, k));
        const double mean = sum / kZ;
        double value, t;
        ASSERT_TRUE(average->project(ray, 1e9, value, t));
        worst = std::max(worst, std::abs(value - mean) / mean);
    });
    EXPECT_LE(worst, 1e-5);
}

// A slab 7 voxels thick of value 1 whose transfer function gives opacity 0.2 per voxel.
constexpr int kSlab = 7;
constexpr double kAlpha = 0.2;
openvdb::FloatGrid::Ptr slab() {
    auto grid = openvdb::FloatGrid::create(0.0f);
    grid->fill(openvdb::CoordBBox(openvdb::Coord(-20, -20, 0), openvdb::Coord(20, 20, kSlab - 1)), 1.0f,
               true);
    return grid;
}

TEST(Projection, CompositedSlabOpacityIsOneMinusExpSigmaD) {
    const auto grid = slab();
    CompositeSettings s;
    s.interpolation = Interpolation::Nearest;
    s.stepVoxels = 0.3;  // not a divisor of the thickness: the opacity correction must hold anyway
    s.transfer = TransferFunction({{0.0, Vec3(1.0), 0.0}, {1.0, Vec3(1.0), kAlpha}});
    const Compositing p(std::make_shared<const BrickField>(grid, std::size_t(1) << 30), Affine{}, s);
    const double sigma = -std::log(1.0 - kAlpha);  // per voxel
    for (const Vec3 dir : {Vec3(0, 0, 1), Vec3(0.3, 0.2, 1).unitSafe()}) {
        const VolumeSegment seg = p.integrate(Ray{Vec3(0.3, -0.2, -5.0), dir}, 1e9, {}, Vec3(0.0));
        const double d = kSlab / dir[2];  // path length through the slab, voxels
        // Each step's opacity is single precision (render/StepOpacity.h): a few float ulps a step.
        EXPECT_NEAR(seg.alpha, 1.0 - std::exp(-sigma * d), 1e-6) << dir;
        EXPECT_NEAR(seg.color[0], seg.alpha, 1e-9);  // white samples: the color is the opacity
    }
}

// With a color grid (a baked texture) colors come from it: the maximal voxel's for a nearest
// MIP, every sample's for compositing; the transfer function keeps the opacity.
TEST(Projection, ColorGridColorsTheMaximumAndTheComposite) {
    openvdb::initialize();
    const auto grid = randomColumns();
    auto colors = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));  // (k + 1, i + 1, j + 1) / size
    for (auto v = grid->cbeginValueOn(); v; ++v) {
        const openvdb::Coord c = v.getCoord();
        colors->tree().setValue(
            c, openvdb::Vec3s(float(c[2] + 1) / kZ, float(c[0] + 1) / kX, float(c[1] + 1) / kY));
    }
    const ExtremeProjection mip(std::make_shared<const BrickField>(grid, std::size_t(1) << 30), Affine{},
                                ExtremeProjection::Extreme::Maximum, Interpolation::Nearest,
                                TransferFunction::ramp(0.0, 100.0, 1.0), colors);
    auto acc = grid->getConstAccessor();
    eachColumn([&](int i, int j, const Ray& ray) {
        int at = 0;
        for (int k = 1; k < kZ; ++k)
            if (acc.getValue(openvdb::Coord(i, j, k)) > acc.getValue(openvdb::Coord(i, j, at))) at = k;
        const VolumeSegment seg = mip.integrate(ray, 1e9, {}, Vec3(0.0));
        ASSERT_GT(seg.alpha, 0.0);
        EXPECT_NEAR(seg.color[0] / seg.alpha, double(at + 1) / kZ, 1e-6) << i << " " << j;
        EXPECT_NEAR(seg.color[1] / seg.alpha, double(i + 1) / kX, 1e-6);
        EXPECT_NEAR(seg.color[2] / seg.alpha, double(j + 1) / kY, 1e-6);
    });

    const auto slabGrid = slab();
    auto red = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    red->tree().topologyUnion(slabGrid->tree());
    red->tree().voxelizeActiveTiles();
    for (auto v = red->beginValueOn(); v; ++v) v.setValue(openvdb::Vec3s(1.0f, 0.0f, 0.0f));
    CompositeSettings s;
    s.interpolation = Interpolation::Nearest;
    s.transfer =
        TransferFunction({{0.0, Vec3(1.0), 0.0}, {1.0, Vec3(1.0), kAlpha}});  // white, but the grid is red
    const Compositing composite(std::make_shared<const BrickField>(slabGrid, std::size_t(1) << 30), Affine{},
                                s, red);
    const VolumeSegment seg =
        composite.integrate(Ray{Vec3(0.3, -0.2, -5.0), Vec3(0, 0, 1)}, 1e9, {}, Vec3(0.0));
    EXPECT_NEAR(seg.alpha, 1.0 - std::pow(1.0 - kAlpha, kSlab), 1e-6);  // single-precision steps
    EXPECT_NEAR(seg.color[0], seg.alpha, 1e-9);
    EXPECT_EQ(seg.color[1], 0.0);
    EXPECT_EQ(seg.color[2], 0.0);
}

// The grid as a scanned volume (kind scalar, voxel size 1) at `path`.
void writeScan(openvdb::FloatGrid::Ptr grid, const std::filesystem::path& path) {
    Volume v;
    v.kind = VolumeKind::Scalar;
    v.density = std::move(grid);
    v.density->setName("density");
    v.setTransform(openvdb::math::Transform::createLinearTransform(1.0));
    writeVolume(v, path);
}

TEST(Projection, ShadowThroughASlabIsEquationFour) {
    openvdb::initialize();
    test::TempDir dir;
    writeScan(slab(), dir / "slab.vdb");
    // The slab (z from -0.5 to 6.5, seen through, invisible) over a floor at z = 20, lit along +z;
    // looking at the floor from behind the light, the slab's shadow covers the middle.
    const auto scene = dir.write("scene.toml", R"(
[image]
width = 60
height = 60
[camera]
type = "orthographic"
eye = [0, 0, -30]
look_at = [0, 0, 20]
height = 60
[render]
ambient = 0
[[light]]
type = "directional"
direction = [0, 0, 1]
[[object]]
volume = "slab.vdb"
mode = "composite"
interpolation = "nearest"
visible = false
transfer = [[0, 1, 1, 1, 0], [1, 1, 1, 1, 0.2]]
[[object]]
shape = "plane"
point = [0, 0, 20]
normal = [0, 0, -1]
material = { color = [1, 1, 1], diffuse = 1 }
)");
    const Image image = render(buildScene(loadSceneDesc(scene)));
    const float lit = image.rgb[0], shadowed = image.rgb[(30 * 60 + 30) * 3];  // a corner, the middle
    EXPECT_NEAR(lit, 1.0, 1e-6);
    EXPECT_NEAR(shadowed / lit, std::pow(1.0 - kAlpha, kSlab), 1e-6);  // tau = exp(-sigma d)
}

// Without a transfer function a MIP starts transparent: rays whose maximum is the data's lowest
// value show the background, not the volume's box; the highest value is opaque white.
TEST(Projection, TheDefaultTransferFunctionStartsTransparent) {
    openvdb::initialize();
    test::TempDir dir;
    auto block = openvdb::FloatGrid::create(0.0f);
    block->fill(openvdb::CoordBBox(openvdb::Coord(-10), openvdb::Coord(9)), 2.0f, true);  // the lowest
    block->fill(openvdb::CoordBBox(openvdb::Coord(-3), openvdb::Coord(2)), 10.0f, true);  // the highest
    writeScan(block, dir / "block.vdb");
    const auto scene = dir.write("scene.toml", R"(
[image]
width = 40
height = 40
[camera]
type = "orthographic"
eye = [-0.5, -0.5, -50]
look_at = [-0.5, -0.5, 0]
height = 40
[render]
background = [0.2, 0.4, 0.6]
[[object]]
volume = "block.vdb"
mode = "mip"
interpolation = "nearest"
)");
    const Image image = render(buildScene(loadSceneDesc(scene)));
    auto at = [&](int x, int y) {
        return Vec3(image.pixel(x, y)[0], image.pixel(x, y)[1], image.pixel(x, y)[2]);
    };
    EXPECT_NEAR((at(10, 10) - Vec3(0.2, 0.4, 0.6)).length(), 0.0, 1e-6);  // through the block only
    EXPECT_NEAR((at(20, 20) - Vec3(1.0)).length(), 0.0, 1e-6);            // through the core
    EXPECT_NEAR((at(1, 1) - Vec3(0.2, 0.4, 0.6)).length(), 0.0, 1e-6);    // outside
}

// A named color map over a range: its published colors (sRGB, made linear) at the ends and its
// middle, the opacity a straight line from a0 to a1, constant beyond; a name not among them is
// refused listing those that are.
TEST(Projection, NamedColorMapsHoldTheirColorsOverTheirRange) {
    const TransferFunction viridis = TransferFunction::colorMap("viridis", 10.0, 30.0, 0.1, 0.5);
    auto linear = [](double r, double g, double b) { return Vec3(srgbToLinear(r), srgbToLinear(g), srgbToLinear(b)); };
    EXPECT_NEAR((viridis.color(10.0) - linear(0.2670, 0.0049, 0.3294)).length(), 0.0, 1e-4);  // dark violet
    EXPECT_NEAR((viridis.color(30.0) - linear(0.9932, 0.9062, 0.1439)).length(), 0.0, 1e-4);  // yellow
    EXPECT_NEAR((viridis.color(20.0) - linear(0.1276, 0.5669, 0.5506)).length(), 0.0, 1e-4);  // teal, at 0.5
    EXPECT_NEAR((viridis.color(99.0) - viridis.color(30.0)).length(), 0.0, 1e-12);
    EXPECT_NEAR(viridis.alpha(10.0), 0.1, 1e-12);
    EXPECT_NEAR(viridis.alpha(25.0), 0.4, 1e-12);
    EXPECT_NEAR(viridis.alpha(-5.0), 0.1, 1e-12);
    const TransferFunction hot = TransferFunction::colorMap("hot", 0.0, 1.0, 0.0, 1.0);
    EXPECT_NEAR(hot.color(0.5)[2], 0.0, 1e-6);  // hot has no blue until its last quarter
    EXPECT_GT(hot.color(1.0)[2], 0.99);
    const TransferFunction grey = TransferFunction::colorMap("grey", 0.0, 4.0, 0.0, 1.0);
    EXPECT_NEAR(grey.color(1.0)[0], 0.25, 1e-12);  // linear, as the default ramp
    try {
        TransferFunction::colorMap("jet", 0, 1, 0, 1);
        ADD_FAILURE() << "jet is not Volt's";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "no color map 'jet' (grey, viridis, magma, bone, hot)");
    }
}

}  // namespace
}  // namespace volt
