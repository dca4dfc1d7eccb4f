// The render-side brick copy of a grid against the grid itself: every value, every trilinear
// sample and every empty-space bound, on a sparse level set and on a density grid with tiles.

#include "TempDir.h"
#include "render/BrickField.h"
#include "render/CellWalk.h"
#include "render/Isosurface.h"
#include "render/MacrocellWalk.h"
#include "render/RegionSources.h"
#include "volume/VolumeFile.h"

#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace volt {
namespace {

// A density grid: background 0, a tile of 1 (a whole 8^3 leaf position and a 128^3 internal
// node), and leaves of random values next to them and far away, at negative coordinates too.
openvdb::FloatGrid::Ptr densityWithTiles() {
    auto grid = openvdb::FloatGrid::create(0.0f);
    auto acc = grid->getAccessor();
    grid->tree().addTile(1, openvdb::Coord(0, 0, 0), 1.0f, true);    // 128^3 internal tile
    grid->tree().addTile(0, openvdb::Coord(-16, 8, 0), 1.0f, true);  // one leaf-sized tile
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.5f, 1.5f);
    for (int n = 0; n < 4000; ++n) {
        const openvdb::Coord p(int(rng() % 180) - 40, int(rng() % 40) - 20, int(rng() % 30) - 10);
        if (p[0] < 0 || p[1] < 0 || p[2] < 0 || p[0] >= 128 || p[1] >= 128 || p[2] >= 128)
            acc.setValue(p, u(rng));
    }
    return grid;
}

void expectSameField(const openvdb::FloatGrid& grid, const BrickField& field) {
    auto acc = grid.getConstAccessor();
    const openvdb::Coord lo = field.lo(), hi = lo + field.dims() - openvdb::Coord(1);
    // Every voxel of the box and a layer beyond it, and every cell's corners.
    int mismatches = 0;
    for (int k = lo[2] - 2; k <= hi[2] + 2; ++k)
        for (int j = lo[1] - 2; j <= hi[1] + 2; ++j)
            for (int i = lo[0] - 2; i <= hi[0] + 2; ++i) {
                const bool inBox =
                    i >= lo[0] && j >= lo[1] && k >= lo[2] && i <= hi[0] && j <= hi[1] && k <= hi[2];
                if (inBox && field.voxel(i, j, k) != acc.getValue(openvdb::Coord(i, j, k))) ++mismatches;
                float c[8];
                field.corners(i, j, k, c);
                for (int n = 0; n < 8; ++n)
                    if (c[n] != field.voxel(i + (n & 1), j + ((n >> 1) & 1), k + ((n >> 2) & 1)))
                        ++mismatches;
            }
    EXPECT_EQ(mismatches, 0);

    // Every record built, no coarse block is left at "anything".
    const openvdb::Coord macro = field.macroDims();
    for (int c = 0; c < macro[2]; ++c)
        for (int b = 0; b < macro[1]; ++b)
            for (int a = 0; a < macro[0]; ++a) field.macrocell(a, b, c);
    int loose = 0;
    for (int level = 2; level < field.levelCount(); ++level) {
        const openvdb::Coord d = field.levelDims(level);
        for (int c = 0; c < d[2]; ++c)
            for (int b = 0; b < d[1]; ++b)
                for (int a = 0; a < d[0]; ++a)
                    loose += !std::isfinite(field.block(level, a, b, c).lo) ||
                             !std::isfinite(field.block(level, a, b, c).hi);
    }
    EXPECT_EQ(loose, 0);

    // Trilinear samples inside the box against OpenVDB's own trilinear sampler.
    std::mt19937 rng(3);
    double worst = 0.0;
    for (int n = 0; n < 20000; ++n) {
        openvdb::Vec3d p;
        for (int a = 0; a < 3; ++a)
            p[a] = lo[a] + std::uniform_real_distribution<double>(0.0, field.dims()[a] - 1.0)(rng);
        worst =
            std::max(worst, std::abs(double(field.sample(p)) - openvdb::tools::BoxSampler::sample(acc, p)));
    }
    EXPECT_LT(worst, 1e-5);

    // Each block's range, at every level, holds every corner of its cells.
    const openvdb::CoordBBox box(lo, hi);
    ASSERT_GT(field.levelCount(), 2);
    EXPECT_EQ(field.levelDims(field.levelCount() - 1), openvdb::Coord(1));  // the top block covers the field
    for (int level = 0; level < field.levelCount(); ++level) {
        const openvdb::Coord d = field.levelDims(level), o = field.origin();
        const int n = BrickField::kMacroSize << field.shift(level);
        int outside = 0;
        for (int c = 0; c < d[2]; ++c)
            for (int b = 0; b < d[1]; ++b)
                for (int a = 0; a < d[0]; ++a)
                    for (int z = 0; z <= n; ++z)
                        for (int y = 0; y <= n; ++y)
                            for (int x = 0; x <= n; ++x) {
                                const openvdb::Coord p = o + openvdb::Coord(a * n + x, b * n + y, c * n + z);
                                if (!box.isInside(p)) continue;  // rays never leave the box
                                const float v = field.voxel(p[0], p[1], p[2]);
                                if (v < field.block(level, a, b, c).lo || v > field.block(level, a, b, c).hi)
                                    ++outside;
                            }
        EXPECT_EQ(outside, 0) << "blocks of " << n;
    }

    // Each macrocell's slopes bound the trilinear field's change between any two of its points,
    // to float rounding: the guarantee that lets a march stride |value - iso| / alongRay without
    // passing a crossing.
    // (The macrocells of the box.)
    const int m = BrickField::kMacroSize;
    const openvdb::Coord first = (lo - field.origin()) >> 2,
                         count = ((hi - field.origin()) >> 2) - first + openvdb::Coord(1);
    double worstRatio = 0.0;
    for (int n = 0; n < 20000; ++n) {
        const openvdb::Coord c =
            first + openvdb::Coord(int(rng() % count[0]), int(rng() % count[1]), int(rng() % count[2]));
        openvdb::Vec3d p, q;
        for (int a = 0; a < 3; ++a) {
            std::uniform_real_distribution<double> u(field.origin()[a] + c[a] * m,
                                                     field.origin()[a] + (c[a] + 1) * m);
            p[a] = u(rng), q[a] = u(rng);
        }
        const double fp = field.sample(p), fq = field.sample(q);
        const double change = std::abs(fp - fq) - 1e-6 * std::max({1.0, std::abs(fp), std::abs(fq)});
        const openvdb::Vec3d step = p - q;
        const double bound =
            field.macrocell(c[0], c[1], c[2]).alongRay({std::abs(step[0]), std::abs(step[1]), std::abs(step[2])});
        if (change > 0.0) worstRatio = std::max(worstRatio, change / bound);
    }
    EXPECT_LE(worstRatio, 1.0);
    EXPECT_GT(worstRatio, 0.3);  // and is not so loose as to be useless
}

// A region's classification against the definition, brick by brick: a brick has content unless
// its 8 sources (leaf positions (a, b, c) + {0,1}^3, in the region or the nodes after it) are all
// tiles of one value. Leaves, leaf-sized tiles of a few values (0 and -0 among them, which are one
// value, and NaN, which is none), a 128^3 tile and missing nodes, in the region and its neighbours.
TEST(RegionSources, ContentIsEveryBrickWhoseSourcesAreNotOneConstant) {
    openvdb::initialize();
    auto grid = openvdb::FloatGrid::create(0.0f);
    auto acc = grid->getAccessor();
    std::mt19937 rng(11);
    const float values[] = {2.0f, 1.0f, -0.0f, std::numeric_limits<float>::quiet_NaN()};
    // The region at the origin and the 7 after it (leaf positions 0-31 on each axis): tiles of 0,
    // and here and there a leaf or a tile of another value, so that a brick often has one corner
    // unlike the other 7, whichever corner it is; a half space of 1 across y and a quarter space
    // of 1 across x and y, so that some bricks differ only across one face or one edge.
    for (int x = 0; x < 32; ++x)
        for (int y = 0; y < 32; ++y)
            for (int z = 0; z < 32; ++z) {
                const openvdb::Coord p(x * 8, y * 8, z * 8);
                if (x >= 16 && y < 16 && z < 16) continue;  // the +x node stays missing: background 0
                const bool block = x < 8 && z < 8 && y >= 9, quarter = x >= 12 && y >= 12 && z >= 8 && z < 16;
                const unsigned r = rng() % 100;
                if (block || quarter)
                    grid->tree().addTile(1, p, 1.0f, true);
                else if (r < 4)
                    acc.setValue(p + openvdb::Coord(int(rng() % 8), 0, 0), float(rng() % 100));  // a leaf
                else
                    grid->tree().addTile(1, p, r < 12 ? values[r % 4] : 0.0f, true);  // a tile of a lower node
            }
    grid->tree().addTile(2, openvdb::Coord(128, 128, 128), 3.0f, true);  // a 128^3 tile: the corner node
    const auto reader = grid->getConstAccessor();
    auto source = [&](const openvdb::Coord& brick, bool& leaf) {  // at a leaf position, in leaves
        const openvdb::Coord p(brick[0] * 8, brick[1] * 8, brick[2] * 8);
        leaf = reader.probeConstLeaf(p) != nullptr;
        return reader.getValue(p);
    };
    int wrong = 0, content = 0, constant = 0;
    std::set<std::uint32_t> expected;  // the constants at the 17^3 positions
    for (int x = 0; x <= 16; ++x)
        for (int y = 0; y <= 16; ++y)
            for (int z = 0; z <= 16; ++z) {
                bool leaf;
                const float v = source(openvdb::Coord(x, y, z), leaf);
                if (!leaf) expected.insert(std::bit_cast<std::uint32_t>(v));
            }
    const RegionSources sources(reader, openvdb::Coord(0));
    for (int a = 0; a < 16; ++a)
        for (int b = 0; b < 16; ++b)
            for (int c = 0; c < 16; ++c) {
                bool leaf, one = true;
                const float first = source(openvdb::Coord(a, b, c), leaf);
                for (int n = 0; n < 8; ++n) {
                    const float v = source(openvdb::Coord(a + (n & 1), b + ((n >> 1) & 1), c + (n >> 2)), leaf);
                    one &= !leaf && v == first;
                }
                const bool has = sources.content(a, b) >> c & 1;
                wrong += has == one;
                content += has, constant += !has;
            }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(content, 500);  // both kinds, many of each
    EXPECT_GT(constant, 500);
    std::vector<std::uint32_t> constants;
    sources.constants(constants);
    EXPECT_EQ(constants, std::vector<std::uint32_t>(expected.begin(), expected.end()));
}

TEST(BrickField, LevelSetSphereMatchesTheGrid) {
    openvdb::initialize();
    // Radius 60 voxels, centred off the brick lattice.
    const auto grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        60.0f, openvdb::Vec3f(3.3f, -5.1f, 7.7f), 1.0f);
    // With the bricks' copies and reading the leaves in place.
    for (const std::size_t copies : {BrickField::kCopyBytes, std::size_t(0)}) {
        const BrickField field(grid, std::size_t(1) << 30, copies);
        EXPECT_EQ(field.copied(), copies > 0);
        expectSameField(*grid, field);
    }
}

// The same fields from a file whose leaves are read only as the field's lookups reach them.
TEST(BrickField, DeferredLeavesGiveTheSameField) {
    openvdb::initialize();
    test::TempDir dir;
    const auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        30.0f, openvdb::Vec3f(3.3f, -5.1f, 7.7f), 1.0f);
    for (const openvdb::FloatGrid::Ptr& grid : {sphere, densityWithTiles()}) {
        Volume v;
        v.density = grid;
        v.kind = VolumeKind::Scalar;
        writeVolume(v, dir / "g.vdb");
        const Volume deferred = readVolume(dir / "g.vdb", ReadMode::Deferred);
        ASSERT_TRUE(deferred.deferred);
        for (const std::size_t copies : {BrickField::kCopyBytes, std::size_t(0)}) {
            const std::size_t read = deferred.deferred->bytes();
            const BrickField field(deferred.density, std::size_t(1) << 30, copies, deferred.deferred);
            EXPECT_EQ(deferred.deferred->bytes(), read);  // building the index reads no leaf
            expectSameField(*grid, field);
        }
    }
}

// A thin shell in a large box: a level set sphere of radius 700 voxels, 3 voxels thick, whose box
// holds 2.7 billion voxels. A dense grid of macrocell ranges over that box alone (12 bytes for
// 4^3 voxels) would take 494 MiB; the index fits in 128 MiB and renders the sphere: rays along z
// through a grid of points hit it where they pass within its radius, on its front surface.
TEST(BrickField, AThinShellInALargeBoxCostsItsShell) {
    openvdb::initialize();
    constexpr float kRadius = 700.0f;
    const auto grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        kRadius, openvdb::Vec3f(0.3f, -0.2f, 0.1f), 1.0f, 1.5f);
    constexpr std::size_t kBudget = std::size_t(128) << 20;
    const openvdb::Coord box = grid->evalActiveVoxelDim();
    EXPECT_GT(double(box[0]) * box[1] * box[2] / 64.0 * sizeof(BrickField::Block), 3.0 * kBudget);
    auto field = std::make_shared<const BrickField>(grid, kBudget);  // throws past the budget
    EXPECT_LT(field->bytes(), kBudget);
    EXPECT_FALSE(field->copied());  // the copies would pass kCopyBytes: the leaves are read in place

    IsosurfaceSettings settings;
    settings.insideAbove = false;  // a level set: negative inside
    settings.isovalue = 0.0;
    const Isosurface shell(field, Affine{}, settings);
    int wrong = 0, hits = 0;
    double worst = 0.0;
    for (int j = -20; j <= 20; ++j)
        for (int i = -20; i <= 20; ++i) {
            const double x = 0.3 + i * 36.0, y = -0.2 + j * 36.0, r2 = x * x + y * y;
            Ray ray{Vec3(x, y, -2000.0), Vec3(0.0, 0.0, 1.0)};
            Hit hit;
            const bool hitIt = shell.intersect(ray, hit);
            if (std::abs(std::sqrt(r2) - kRadius) < 2.0) continue;  // grazing: either is right
            if (hitIt != (r2 < kRadius * kRadius)) ++wrong;
            if (!hitIt) continue;
            ++hits;
            const Vec3 p = ray.at(hit.t) - Vec3(0.3, -0.2, 0.1);
            worst = std::max(worst, std::abs(p.length() - kRadius));
            if (p[2] > 0.0) ++wrong;  // the back
        }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(hits, 1000);
    EXPECT_LT(worst, 0.1);
}

TEST(BrickField, DensityTilesShareStorageAndMatchTheGrid) {
    openvdb::initialize();
    const auto grid = densityWithTiles();
    for (const std::size_t copies : {BrickField::kCopyBytes, std::size_t(0)}) {
        const BrickField field(grid, std::size_t(1) << 30, copies);
        EXPECT_EQ(field.copied(), copies > 0);
        expectSameField(*grid, field);
    }
}

// Stored gradients against the six-sample central differences, at random points across
// bricks, tiles next to leaves (whose rims have a gradient), flat regions and outside.
TEST(BrickField, StoredGradientsEqualTheSampledOnes) {
    openvdb::initialize();
    for (const auto& grid : {densityWithTiles(), openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
                                                     30.0f, openvdb::Vec3f(3, -2, 1), 1.0f)}) {
        const BrickField sampled(grid, std::size_t(1) << 30, 0);  // read in place
        BrickField stored(grid, std::size_t(1) << 30);
        stored.buildGradients(std::size_t(1) << 30);
        std::mt19937 rng(3);
        const openvdb::Vec3d lo = stored.lo().asVec3d() - openvdb::Vec3d(3.0),
                             size = stored.dims().asVec3d() + openvdb::Vec3d(6.0);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        double worst = 0.0;
        int nonzero = 0;
        for (int n = 0; n < 200000; ++n) {
            const openvdb::Vec3d p(lo[0] + u(rng) * size[0], lo[1] + u(rng) * size[1],
                                   lo[2] + u(rng) * size[2]);
            const openvdb::Vec3d a = stored.gradient(p), b = sampled.gradient(p);
            worst = std::max(worst, (a - b).length());
            nonzero += b.length() > 1e-3;
        }
        EXPECT_LT(worst, 1e-5);
        EXPECT_GT(nonzero, 1000);
    }
}

TEST(BrickField, RefusesACopyOverItsBudget) {
    openvdb::initialize();
    const auto grid = densityWithTiles();
    EXPECT_THROW(BrickField(grid, std::size_t(1) << 16), std::length_error);
    // The gradients, three floats a sample of every brick that is not flat, need their own room:
    // a budget that holds the copy but not them is refused, and the copy stays usable.
    BrickField field(grid, std::size_t(1) << 30);
    const std::size_t copy = field.bytes();
    EXPECT_THROW(field.buildGradients(copy + 1000), std::length_error);
    EXPECT_EQ(field.bytes(), copy);
    EXPECT_NO_THROW(field.buildGradients(std::size_t(1) << 30));
    EXPECT_GT(field.bytes(), copy);
}

// Both macrocell walks against a plain walk through every macrocell: for random rays and
// thresholds, each visits exactly the macrocells the ray crosses whose range reaches the
// threshold, in ray order and over the same stretches of the ray, though the pyramid's steps
// past whole coarser blocks that do not.
TEST(BrickField, MacrocellWalksVisitEveryMacrocellThatMatters) {
    openvdb::initialize();
    const auto grid = densityWithTiles();
    const BrickField field(grid, std::size_t(1) << 30);
    const openvdb::Coord macroDims = field.macroDims();
    const openvdb::Vec3d lo = field.lo().asVec3d(), hi = lo + field.dims().asVec3d() - openvdb::Vec3d(1.0);
    struct Visit {
        const BrickField::Block* block;
        double tIn, tOut;
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int rays = 0, mismatches[2] = {0, 0};
    std::size_t visited[2] = {0, 0}, crossed = 0;
    for (int n = 0; n < 3000; ++n) {
        openvdb::Vec3d from, to;
        for (int a = 0; a < 3; ++a) {
            from[a] = lo[a] - 20.0 + (hi[a] - lo[a] + 40.0) * u(rng);
            to[a] = lo[a] + (hi[a] - lo[a]) * u(rng);
        }
        const openvdb::Vec3d d = to - from;
        double t0 = 0.0, t1 = 10.0;
        if (!clipToBox(from, d, lo, hi, t0, t1)) continue;
        ++rays;
        const float threshold = static_cast<float>(0.05 + 1.5 * u(rng));  // above the background
        std::vector<Visit> got[2], want;
        auto skip = [&](const BrickField::Block& b) { return b.hi < threshold; };
        auto keep = [](std::vector<Visit>& into) {
            return [&into](const BrickField::Block& m, double tIn, double tOut) {
                if (tOut - tIn > 1e-9) into.push_back({&m, tIn, tOut});
                return false;
            };
        };
        walkMacrocellsFlat(field, GridRay(from, d), t0, t1, skip, keep(got[0]));
        walkMacrocellsPyramid(field, GridRay(from, d), t0, t1, skip, keep(got[1]));
        const openvdb::Vec3d local = from - field.origin().asVec3d();
        constexpr double kSize = BrickField::kMacroSize;
        walkCells(GridRay(local / kSize, d / kSize), t0, t1, 0.0,
                  [&](const openvdb::Coord& c, double tIn, double tOut) {
                      const BrickField::Block& m = field.macrocell(std::clamp(c[0], 0, macroDims[0] - 1),
                                                                   std::clamp(c[1], 0, macroDims[1] - 1),
                                                                   std::clamp(c[2], 0, macroDims[2] - 1));
                      if (m.hi >= threshold && tOut - tIn > 1e-9) want.push_back({&m, tIn, tOut});
                      crossed += tOut - tIn > 1e-9;
                      return false;
                  });
        for (int w = 0; w < 2; ++w) {
            visited[w] += got[w].size();
            bool same = got[w].size() == want.size();
            for (std::size_t k = 0; same && k < want.size(); ++k)
                same = got[w][k].block == want[k].block && std::abs(got[w][k].tIn - want[k].tIn) <= 1e-9 &&
                       std::abs(got[w][k].tOut - want[k].tOut) <= 1e-9;
            mismatches[w] += !same;
        }
    }
    EXPECT_GT(rays, 2000);
    for (int w = 0; w < 2; ++w) {
        EXPECT_EQ(mismatches[w], 0) << (w == 0 ? "flat" : "pyramid");
        // Not a walk that keeps nothing or everything.
        EXPECT_GT(visited[w], crossed / 20);
        EXPECT_LT(visited[w], crossed / 2);
    }
}

}  // namespace
}  // namespace volt
