// Space cut into bricks of a volume's leaves (render/Bricks.h): every leaf in exactly one brick,
// the bricks' shares about equal, cuts on leaf faces; a ray's part in a brick against the
// closed form; the parts of a ray merged against front-to-back compositing worked by hand, and
// by value as a maximum projection picks.
#include "render/Bricks.h"

#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace volt {
namespace {

TEST(Bricks, EveryLeafInOneBrickOfAboutEqualShare) {
    openvdb::initialize();
    // A sphere's narrow band off the origin: leaves only near its surface, none inside.
    const auto grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(40.0f, openvdb::Vec3f(13, -7, 5), 0.5f);
    const std::size_t total = grid->tree().leafCount();
    ASSERT_GT(total, 1000u);
    for (int n = 1; n <= 7; ++n) {
        SCOPED_TRACE(n);
        const std::vector<Brick> bricks = cutIntoBricks(*grid, n);
        ASSERT_EQ(int(bricks.size()), n);
        std::size_t sum = 0, least = total, most = 0;
        for (const Brick& b : bricks) {
            sum += b.leaves, least = std::min(least, b.leaves), most = std::max(most, b.leaves);
            for (int a = 0; a < 3; ++a) {  // faces at infinity or on a leaf's face
                if (std::isfinite(b.lo[a])) {
                    EXPECT_EQ(std::fmod(b.lo[a], 8.0), 0.0);
                }
                if (std::isfinite(b.hi[a])) {
                    EXPECT_EQ(std::fmod(b.hi[a], 8.0), 0.0);
                }
            }
        }
        EXPECT_EQ(sum, total);
        EXPECT_LE(double(most), 1.25 * double(least) + 8.0);
        for (auto leaf = grid->tree().cbeginLeaf(); leaf; ++leaf) {
            const openvdb::Vec3d o = leaf->origin().asVec3d();
            int in = 0;
            for (const Brick& b : bricks)
                in += o[0] >= b.lo[0] && o[0] < b.hi[0] && o[1] >= b.lo[1] && o[1] < b.hi[1] && o[2] >= b.lo[2] &&
                      o[2] < b.hi[2];
            EXPECT_EQ(in, 1) << leaf->origin();
        }
    }
    // No leaves: one brick, all of space.
    const std::vector<Brick> none = cutIntoBricks(*openvdb::FloatGrid::create(), 4);
    ASSERT_EQ(none.size(), 1u);
    EXPECT_TRUE(std::isinf(none[0].lo[0]) && none[0].lo[0] < 0 && std::isinf(none[0].hi[2]));
}

TEST(Bricks, ARaysPartIsItsStretchInTheBrick) {
    // Index space = world scaled by 2 and moved: the brick x in [8, 16), unbounded otherwise.
    const double inf = std::numeric_limits<double>::infinity();
    const Brick b{openvdb::Vec3d(8, -inf, -inf), openvdb::Vec3d(16, inf, inf)};
    const Affine indexFromWorld{openvdb::Mat3d::identity() * 2.0, openvdb::Vec3d(1, 0, 0)};
    const Vec3 dir = Vec3(3, 4, 0) / 5.0;
    Ray ray{Vec3(0, 0, 0), dir};
    b.cut(indexFromWorld, ray);
    // index x = 1 + 2 * 0.6 t: 8 at t = 35/6, 16 at t = 75/6 (t stays world distance).
    EXPECT_NEAR(ray.tMin, 35.0 / 6.0, 1e-12);
    EXPECT_NEAR(ray.tMax, 75.0 / 6.0, 1e-12);
    Ray away{Vec3(0, 0, 0), -dir};
    b.cut(indexFromWorld, away);
    EXPECT_GE(away.tMin, away.tMax);
}

TEST(Bricks, PartsMergeFrontToBackAndByValue) {
    // Three parts of one ray, out of order: (color premultiplied, through, tIn).
    RayPart parts[3];
    auto set = [](RayPart& p, float r, float g, float b, float through, float tIn, float key) {
        p.color[0] = r, p.color[1] = g, p.color[2] = b, p.through = through, p.tIn = tIn, p.key = key;
    };
    set(parts[0], 0.10f, 0.20f, 0.05f, 0.50f, 7.0f, 3.0f);  // second
    set(parts[1], 0.30f, 0.00f, 0.10f, 0.80f, 2.0f, 5.0f);  // first
    set(parts[2], 0.25f, 0.25f, 0.25f, 0.00f, 9.5f, 5.0f);  // last, opaque (a surface)
    const RayPart whole = mergeParts(parts, 3, PartsMerge::InDepthOrder);
    const double t1 = 0.8, t2 = 0.8 * 0.5;
    EXPECT_NEAR(whole.color[0], 0.30 + t1 * 0.10 + t2 * 0.25, 1e-6);
    EXPECT_NEAR(whole.color[1], 0.00 + t1 * 0.20 + t2 * 0.25, 1e-6);
    EXPECT_NEAR(whole.color[2], 0.10 + t1 * 0.05 + t2 * 0.25, 1e-6);
    EXPECT_NEAR(whole.through, 0.0, 1e-7);
    EXPECT_EQ(whole.tIn, 2.0f);
    // By value: the greatest key; of two equal, the nearer.
    const RayPart best = mergeParts(parts, 3, PartsMerge::ByValue);
    EXPECT_EQ(best.tIn, 2.0f);
    EXPECT_EQ(best.color[0], 0.30f);
    // A part that saw nothing holds no value, whatever its key.
    parts[1].through = 1.0f;
    EXPECT_EQ(mergeParts(parts, 3, PartsMerge::ByValue).tIn, 9.5f);
    EXPECT_EQ(mergeParts(parts, 0, PartsMerge::ByValue).through, 1.0f);
    EXPECT_EQ(mergeParts(parts, 0, PartsMerge::InDepthOrder).through, 1.0f);
}

}  // namespace
}  // namespace volt
