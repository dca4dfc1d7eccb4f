// Mixing volumes along a ray (Eq. 3) against closed forms: two constant composited slabs that
// overlap, and a maximum-value point inside a composited slab.
#include "render/VolumeMix.h"

#include "render/Compositing.h"
#include "render/ExtremeProjection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volt {
namespace {

// Value 1 in z = [z0, z0 + thickness - 1] (nearest reconstruction: cubes z0 - 1/2 .. z0 + thickness - 1/2).
std::shared_ptr<const BrickField> slab(int z0, int thickness) {
    openvdb::initialize();
    auto grid = openvdb::FloatGrid::create(0.0f);
    grid->fill(openvdb::CoordBBox(openvdb::Coord(-8, -8, z0), openvdb::Coord(8, 8, z0 + thickness - 1)), 1.0f,
               true);
    return std::make_shared<const BrickField>(grid, std::size_t(1) << 30);
}

TransferFunction constant(const Vec3& color, double alpha) {
    return TransferFunction({{0.0, color, 0.0}, {1.0, color, alpha}});
}

Compositing composited(std::shared_ptr<const BrickField> field, const Vec3& color, double alpha) {
    CompositeSettings s;
    s.interpolation = Interpolation::Nearest;
    s.stepVoxels = 0.37;
    s.transfer = constant(color, alpha);
    return Compositing(std::move(field), Affine{}, s);
}

const Ray kRay{Vec3(0.3, -0.2, -5.0), Vec3(0.0, 0.0, 1.0)};

// A step's opacity is computed in single precision (render/StepOpacity.h): the closed forms,
// in double, hold to a few float ulps.
constexpr double kTolerance = 1e-7;

void expectNear(const Vec3& got, const Vec3& want) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], kTolerance) << "channel " << k;
}

TEST(VolumeMix, OverlappingCompositedSlabsMixSampleBySample) {
    const Vec3 red(1, 0, 0), blue(0, 0, 1);
    // A over z in [-0.5, 9.5], B over [4.5, 14.5]: 5 voxels of A alone, 5 of both, 5 of B alone.
    const Compositing a = composited(slab(0, 10), red, 0.2);
    const Compositing b = composited(slab(5, 10), blue, 0.3);
    const double sa = -std::log(0.8), sb = -std::log(0.7);
    const double t1 = std::exp(-5 * sa), t2 = std::exp(-5 * (sa + sb)), t3 = std::exp(-5 * sb);
    const Vec3 want =
        red * (1 - t1) + (red * sa + blue * sb) / (sa + sb) * (t1 * (1 - t2)) + blue * (t1 * t2 * (1 - t3));
    for (const auto& order :
         {std::array<const SeenVolume*, 2>{&a, &b}, std::array<const SeenVolume*, 2>{&b, &a}}) {
        const VolumeSegment seen = mixVolumes(order, kRay, 1e9, {}, Vec3(0.0));
        EXPECT_NEAR(seen.alpha, 1 - t1 * t2 * t3, kTolerance);
        expectNear(seen.color, want);
    }
}

TEST(VolumeMix, MaximumPointSitsAtItsDepthInsideACompositedSlab) {
    const Vec3 red(1, 0, 0), green(0, 1, 0);
    const Compositing cloud = composited(slab(0, 10), red, 0.2);
    const ExtremeProjection bright(slab(7, 1), Affine{}, ExtremeProjection::Extreme::Maximum,
                                   Interpolation::Nearest, constant(green, 0.5));  // enters at z = 6.5
    const double s = -std::log(0.8), front = std::exp(-7 * s), back = std::exp(-3 * s);
    const Vec3 want = red * (1 - front) + green * (front * 0.5) + red * (front * 0.5 * (1 - back));
    const std::array<const SeenVolume*, 2> both{&cloud, &bright};
    const VolumeSegment seen = mixVolumes(both, kRay, 1e9, {}, Vec3(0.0));
    EXPECT_NEAR(seen.alpha, 1 - front * 0.5 * back, kTolerance);
    expectNear(seen.color, want);
    // A surface at z = 3 cuts both short (Fig. 5b): the point behind it is not seen.
    const VolumeSegment cut = mixVolumes(both, kRay, 8.0, {}, Vec3(0.0));
    EXPECT_NEAR(cut.alpha, 1 - std::exp(-3.5 * s), kTolerance);
    expectNear(cut.color, red * (1 - std::exp(-3.5 * s)));
}

}  // namespace
}  // namespace volt
