// How Volt decides inside from outside on messy meshes: the winding number's tree against the
// exact sum of solid angles, the jumps counted along a segment against the exact winding
// numbers at its ends, and open edges that cancel (CAD seams, T-junctions) against real rims.
#include "support/TestMeshes.h"
#include "mesh/MeshDistance.h"
#include "mesh/MeshRepair.h"
#include "mesh/Rims.h"
#include "mesh/WindingNumber.h"

#include <gtest/gtest.h>

#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;
using openvdb::Vec3I;

// An open tube of long strips (a CAD cylinder's side: each triangle spans its length), around
// a sphere with a cap cut away.
TriangleMesh messyMesh() {
    TriangleMesh m = test::icosphere(5.0, 3);
    std::vector<Vec3I> kept;
    for (const Vec3I& t : m.triangles)
        if ((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]])[1] / 3.0 < 4.0) kept.push_back(t);
    m.triangles = kept;
    const unsigned base = unsigned(m.positions.size());
    constexpr int kSides = 24;
    for (int i = 0; i < kSides; ++i) {
        const double a = 2.0 * M_PI * i / kSides;
        m.positions.emplace_back(8.0 * std::cos(a), -20.0, 8.0 * std::sin(a));
        m.positions.emplace_back(8.0 * std::cos(a), 20.0, 8.0 * std::sin(a));
    }
    for (int i = 0; i < kSides; ++i) {
        const unsigned a = base + 2 * i, b = base + 2 * ((i + 1) % kSides);
        m.triangles.emplace_back(a, b, a + 1);
        m.triangles.emplace_back(b, b + 1, a + 1);
    }
    return m;
}

// Every cluster opened: the exact sum of the triangles' solid angles.
constexpr double kExact = 1e9;

TEST(WindingSign, ExactSumIsOneInsideAClosedSurfaceAndZeroOutside) {
    // The solid angles of a closed surface add up to 4 pi from inside, 0 from outside: a check
    // of the solid-angle formula (and its fast arctangent) against the closed form.
    const TriangleMesh m = test::icosphere(5.0, 3);
    const WindingNumber w(m.positions, m.triangles, 0.7);  // pieces too: they add up the same
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 500; ++i) {
        const Vec3d d = Vec3d(u(rng), u(rng), u(rng)).unitSafe();
        EXPECT_NEAR(w(d * 4.5 * std::abs(u(rng)), kExact), 1.0, 1e-9);
        EXPECT_NEAR(w(d * (5.5 + 10.0 * std::abs(u(rng))), kExact), 0.0, 1e-9);
    }
}

TEST(WindingSign, TreeWithSplitStripsMatchesTheExactSum) {
    const TriangleMesh m = messyMesh();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-25.0, 25.0);
    const WindingNumber whole(m.positions, m.triangles);
    for (double pieces : {std::numeric_limits<double>::infinity(), 2.0}) {
        const WindingNumber fast(m.positions, m.triangles, pieces);
        double worst = 0.0, worstCoarse = 0.0;
        int wrongSides = 0;
        for (int i = 0; i < 3000; ++i) {
            const Vec3d p(u(rng), u(rng), u(rng));
            const double exact = whole(p, kExact);
            worst = std::max(worst, std::abs(fast(p) - exact));
            worstCoarse = std::max(worstCoarse, std::abs(fast(p, WindingNumber::kCoarseBeta) - exact));
            wrongSides += std::abs(exact - 0.5) > 0.05 && fast.inside(p) != (exact > 0.5);
        }
        EXPECT_LT(worst, 0.04) << "pieces of at most " << pieces;
        EXPECT_LT(worstCoarse, WindingNumber::kCoarseMargin / 2) << "pieces of at most " << pieces;
        EXPECT_EQ(wrongSides, 0) << "pieces of at most " << pieces;
    }
}

TEST(WindingSign, JumpsAlongASegmentAreTheWindingNumbersChange) {
    // Two overlapping closed spheres and a torus: integer winding numbers 0, 1 and 2.
    TriangleMesh m = test::icosphere(6.0, 3);
    for (const TriangleMesh& part : {test::icosphere(4.0, 3), test::torusMesh(6.0, 2.0, 48, 24)}) {
        const unsigned base = unsigned(m.positions.size());
        for (const Vec3d& p : part.positions) m.positions.push_back(p + Vec3d(3.0, 0.5, 0.0));
        for (const Vec3I& t : part.triangles) m.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
    }
    const MeshDistance tree(m.positions, m.triangles);
    const WindingNumber winding(m.positions, m.triangles);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-10.0, 10.0), v(-1.5, 1.5);
    MeshDistance::NearSet near;
    MeshDistance::FaceSet faces;
    int decided = 0, tries = 0;
    for (; tries < 3000; ++tries) {
        const Vec3d center(u(rng), u(rng), u(rng)), p = center + Vec3d(v(rng), v(rng), v(rng));
        tree.near(center, (p - center).length() * 1.001, near);
        tree.facesIn(
            near,
            openvdb::BBoxd(openvdb::math::minComponent(center, p), openvdb::math::maxComponent(center, p)),
            faces);
        const auto jumps = tree.crossings(center, p, faces);
        if (!jumps) continue;
        ++decided;
        const double change = winding(p, kExact) - winding(center, kExact);
        ASSERT_NEAR(change, double(*jumps), 1e-6) << "from " << center << " to " << p;
    }
    EXPECT_GT(decided, tries * 99 / 100);
    // A segment ending on a face cannot be decided in floating point, and says so.
    const Vec3d onFace =
        (m.positions[m.triangles[0][0]] + m.positions[m.triangles[0][1]] + m.positions[m.triangles[0][2]]) /
        3.0;
    tree.near(Vec3d(0.0), onFace.length() * 1.01, near);
    tree.facesIn(near,
                 openvdb::BBoxd(openvdb::math::minComponent(Vec3d(0.0), onFace),
                                openvdb::math::maxComponent(Vec3d(0.0), onFace)),
                 faces);
    EXPECT_FALSE(tree.crossings(Vec3d(0.0), onFace, faces).has_value());
}

TEST(WindingSign, OpenEdgesOnEachOtherCancel) {
    // One long edge against two short ones running back along it (a T-junction), a partial
    // overlap, a gap within the tolerance and one beyond it.
    const std::vector<RimSegment> seam = {
        {{0, 0, 0}, {2, 0, 0}, 1}, {{2, 0, 0}, {1, 0, 0}, 1}, {{1, 0, 0}, {0, 0, 0}, 1}};
    EXPECT_EQ(uncancelledRims(seam, 1e-6), std::vector<char>(3, 0));
    const std::vector<RimSegment> partial = {{{0, 0, 0}, {3, 0, 0}, 1}, {{2, 0, 0}, {0, 0, 0}, 1}};
    EXPECT_EQ(uncancelledRims(partial, 1e-6), (std::vector<char>{1, 0}));
    const std::vector<RimSegment> sameWay = {{{0, 0, 0}, {2, 0, 0}, 1}, {{0, 0, 0}, {2, 0, 0}, 1}};
    EXPECT_EQ(uncancelledRims(sameWay, 1e-6), std::vector<char>(2, 1));
    const std::vector<RimSegment> close = {{{0, 0, 0}, {2, 0, 0}, 1}, {{2, 1e-7, 0}, {0, 1e-7, 0}, 1}};
    EXPECT_EQ(uncancelledRims(close, 1e-6), std::vector<char>(2, 0));
    EXPECT_EQ(uncancelledRims(close, 1e-8), std::vector<char>(2, 1));
    const std::vector<RimSegment> doubled = {
        {{0, 0, 0}, {2, 0, 0}, 2}, {{2, 0, 0}, {0, 0, 0}, 1}, {{2, 0, 0}, {0, 0, 0}, 1}};
    EXPECT_EQ(uncancelledRims(doubled, 1e-6), std::vector<char>(3, 0));
}

TEST(WindingSign, CadPatchesWithTJunctionsHaveNoRimsButAnOpenSheetDoes) {
    // A cube whose top face is split in four, its vertices not shared with the sides: every
    // patch edge is open, the top's against its sides' T-junctions.
    TriangleMesh cube;
    auto quad = [&](Vec3d a, Vec3d b, Vec3d c, Vec3d d) {
        const unsigned base = unsigned(cube.positions.size());
        cube.positions.insert(cube.positions.end(), {a, b, c, d});
        cube.triangles.emplace_back(base, base + 1, base + 2);
        cube.triangles.emplace_back(base, base + 2, base + 3);
    };
    quad({0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0});  // bottom, facing -z
    quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});  // -y
    quad({1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1});  // +x
    quad({1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1});  // +y
    quad({0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1});  // -x
    for (double x : {0.0, 0.5})
        for (double y : {0.0, 0.5})  // the top, facing +z, in four patches
            quad({x, y, 1}, {x + 0.5, y, 1}, {x + 0.5, y + 0.5, 1}, {x, y + 0.5, 1});
    RepairReport report;
    SolidMesh solid = repairForSolid(cube, {.rimTolerance = 1e-9}, &report);
    EXPECT_EQ(report.boundaryEdges, 12u);  // the top's outer edges, and the sides' top edges
    EXPECT_EQ(report.rimEdges, 0u);
    EXPECT_EQ(std::count(solid.rim.begin(), solid.rim.end(), 0), std::ptrdiff_t(solid.rim.size()));

    TriangleMesh sheet;
    sheet.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
    solid = repairForSolid(sheet, {.rimTolerance = 1e-9}, &report);
    EXPECT_EQ(report.rimEdges, 4u);
    EXPECT_EQ(solid.rim, (std::vector<char>{0b011, 0b110}));  // all but the shared diagonal
}

}  // namespace
}  // namespace volt
