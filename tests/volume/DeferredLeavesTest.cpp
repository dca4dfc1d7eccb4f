// Leaves left in the file until asked for (ReadMode::Deferred) against the same file read whole:
// every leaf's values for each compression OpenVDB writes, the color grid beside them, the active
// range, non-finite values, and corrupt bytes that only decompressing finds.
#include "TempDir.h"
#include "volume/DeferredLeaves.h"
#include "volume/VolumeFile.h"

#include <openvdb/io/File.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <vector>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using Lower = DeferredLeaves::Lower;

// A level set sphere (leaves with inactive values of both signs) and, after it in the file,
// leaves of random values and tiles of a density, then random colors.
openvdb::GridPtrVec grids() {
    initializeOpenVDB();
    auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        20.0f, openvdb::Vec3f(1.5f, -2.0f, 0.5f), 1.0f);
    sphere->setName("sphere");
    auto density = openvdb::FloatGrid::create(0.0f);
    density->setName("density");
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.0f, 2.0f);
    auto acc = density->getAccessor();
    for (int n = 0; n < 3000; ++n)
        acc.setValue(openvdb::Coord(int(rng() % 300) - 150, int(rng() % 40), int(rng() % 20) - 700), u(rng));
    density->tree().addTile(1, openvdb::Coord(128, 0, 0), 0.5f, true);
    auto color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    color->setName("color");
    auto paint = color->getAccessor();
    for (int n = 0; n < 2000; ++n)
        paint.setValue(openvdb::Coord(int(rng() % 300) - 150, int(rng() % 40), int(rng() % 20) - 700),
                       openvdb::Vec3s(u(rng), u(rng), u(rng)));
    return {sphere, density, color};
}

void write(const openvdb::GridPtrVec& g, const fs::path& path, std::uint32_t compression) {
    openvdb::io::File file(path.string());
    file.setCompression(compression);
    file.write(g);
    file.close();
}

// The deferred grid's leaves, each against the whole read's.
void expectSameLeaves(const Volume& whole, const Volume& deferred) {
    ASSERT_TRUE(deferred.deferred);
    std::vector<const Lower*> nodes;
    deferred.density->tree().getNodes(nodes);
    std::size_t leaves = 0, differ = 0;
    for (const Lower* node : nodes)
        for (auto child = node->cbeginChildOn(); child; ++child) {
            const float* values = deferred.deferred->values(*node, child.pos());
            const auto* leaf = whole.density->tree().probeConstLeaf(child->origin());
            ASSERT_TRUE(leaf);
            for (int i = 0; i < 512; ++i)
                differ += std::memcmp(&values[i], &leaf->buffer().data()[i], sizeof(float)) != 0;
            ++leaves;
        }
    EXPECT_EQ(leaves, whole.density->tree().leafCount());
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(deferred.deferred->bytes(), leaves * 512 * sizeof(float));
    float lo, hi, wlo, whi;
    deferred.deferred->evalMinMax(*deferred.density, lo, hi);
    whole.density->evalMinMax(wlo, whi);
    EXPECT_EQ(lo, wlo);
    EXPECT_EQ(hi, whi);
}

TEST(DeferredLeaves, EveryLeafReadsAsInAWholeRead) {
    TempDir dir;
    using namespace openvdb::io;
    for (const std::uint32_t compression :
         {std::uint32_t(COMPRESS_NONE), std::uint32_t(COMPRESS_ZIP), std::uint32_t(COMPRESS_BLOSC),
          std::uint32_t(COMPRESS_ZIP | COMPRESS_ACTIVE_MASK),
          std::uint32_t(COMPRESS_BLOSC | COMPRESS_ACTIVE_MASK)})
        for (const bool half : {false, true}) {
            openvdb::GridPtrVec g = grids();
            for (auto& grid : g) grid->setSaveFloatAsHalf(half);
            const fs::path p = dir / "g.vdb";
            write(g, p, compression);
            SCOPED_TRACE("compression " + std::to_string(compression) + (half ? ", half" : ""));
            const Volume whole = readVolume(p), deferred = readVolume(p, ReadMode::Deferred);
            EXPECT_EQ(deferred.density->getName(), "density");  // the grid named so, not the first
            EXPECT_FALSE(whole.deferred);
            expectSameLeaves(whole, deferred);
            // The colors read whole beside the deferred density.
            ASSERT_TRUE(whole.color && deferred.color);
            EXPECT_EQ(deferred.color->activeVoxelCount(), whole.color->activeVoxelCount());
            EXPECT_GT(whole.color->activeVoxelCount(), 1000u);
            std::size_t colorsDiffer = 0;
            auto wholeColors = whole.color->getConstAccessor();
            for (auto v = deferred.color->cbeginValueOn(); v; ++v)
                colorsDiffer += *v != wholeColors.getValue(v.getCoord()) || !wholeColors.isValueOn(v.getCoord());
            EXPECT_EQ(colorsDiffer, 0u);
            // And the first float grid where none is named density.
            g[1]->setName("other");
            write(g, p, compression);
            expectSameLeaves(readVolume(p), readVolume(p, ReadMode::Deferred));
        }
}

TEST(DeferredLeaves, NonFiniteValuesAreTheBackground) {
    TempDir dir;
    openvdb::GridPtrVec g = grids();
    auto density = openvdb::gridPtrCast<openvdb::FloatGrid>(g[1]);
    density->tree().setValue(openvdb::Coord(5, 5, 5), std::numeric_limits<float>::quiet_NaN());
    density->tree().setValue(openvdb::Coord(6, 5, 5), -std::numeric_limits<float>::infinity());
    density->tree().setValue(openvdb::Coord(7, 5, 5), 0.25f);
    write(g, dir / "nan.vdb", openvdb::io::COMPRESS_BLOSC);
    const Volume v = readVolume(dir / "nan.vdb", ReadMode::Deferred);
    ASSERT_TRUE(v.deferred);
    const Lower* node = v.density->tree().probeConstNode<Lower>(openvdb::Coord(5, 5, 5));
    ASSERT_TRUE(node);
    const float* values = v.deferred->values(*node, Lower::coordToOffset(openvdb::Coord(5, 5, 5)));
    EXPECT_EQ(values[(5 << 6) | (5 << 3) | 5], 0.0f);
    EXPECT_EQ(values[(6 << 6) | (5 << 3) | 5], 0.0f);
    EXPECT_EQ(values[(7 << 6) | (5 << 3) | 5], 0.25f);
}

// Leaves held by threads that read, drop and read again the same leaves at once: every leaf's
// values are the whole read's, wherever its place came from (a chunk of 2 MiB, as a volume of
// this many leaves takes, or a dropped leaf's), and the count is what is held.
TEST(DeferredLeaves, HeldLeavesKeepTheirValuesUnderDropsAndThreads) {
    TempDir dir;
    initializeOpenVDB();
    auto density = openvdb::FloatGrid::create(0.0f);
    density->setName("density");
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    auto acc = density->getAccessor();
    for (int x = 0; x < 176; x += 2)  // 22^3 = 10,648 leaves, each of its own values
        for (int y = 0; y < 176; y += 3)
            for (int z = 0; z < 176; z += 5) acc.setValue(openvdb::Coord(x, y, z), u(rng));
    const fs::path p = dir / "many.vdb";
    write({density}, p, openvdb::io::COMPRESS_BLOSC | openvdb::io::COMPRESS_ACTIVE_MASK);
    const Volume whole = readVolume(p), deferred = readVolume(p, ReadMode::Deferred);
    ASSERT_TRUE(deferred.deferred);
    std::vector<const Lower*> nodes;
    deferred.density->tree().getNodes(nodes);
    struct Leaf {
        const Lower* node;
        openvdb::Index n;
        std::size_t index;
        const float* expected;
    };
    std::vector<Leaf> leaves;
    for (const Lower* node : nodes)
        for (auto child = node->cbeginChildOn(); child; ++child)
            leaves.push_back({node, child.pos(), deferred.deferred->index(*node, child.pos()),
                              whole.density->tree().probeConstLeaf(child->origin())->buffer().data()});
    ASSERT_EQ(leaves.size(), 10648u);
    DeferredLeaves::Held held(deferred.deferred->leafCount());
    std::atomic<int> wrong{0};
    // Each leaf is asked for by 4 tasks in a random order; the last of them to be done with it
    // drops it, and its place goes to a leaf read later.
    std::vector<std::size_t> order(leaves.size() * 4);
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<std::atomic<int>> done(leaves.size());
    tbb::parallel_for(std::size_t(0), order.size(), [&](std::size_t k) {
        const Leaf& leaf = leaves[order[k] / 4];
        const float* v = held.get(*deferred.deferred, leaf.index);
        if (std::memcmp(v, leaf.expected, 512 * sizeof(float)) != 0) ++wrong;
        if (done[order[k] / 4].fetch_add(1) == 3) held.drop(leaf.index);
    });
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_EQ(held.count(), 0u);
    // Again, into the dropped places.
    tbb::parallel_for(std::size_t(0), leaves.size(), [&](std::size_t i) {
        const float* v = held.get(*deferred.deferred, leaves[i].index);
        if (std::memcmp(v, leaves[i].expected, 512 * sizeof(float)) != 0) ++wrong;
    });
    EXPECT_EQ(wrong.load(), 0);
    EXPECT_EQ(held.count(), leaves.size());
}

// A leaf's zip block whose sizes are right and whose bytes are not: the check passes it, and only
// inflating it finds it out - in a whole read at once, deferred when the leaf is asked for.
TEST(DeferredLeaves, CorruptBytesAreAnErrorNamingTheFile) {
    TempDir dir;
    initializeOpenVDB();
    auto density = openvdb::FloatGrid::create(0.0f);
    density->setName("density");
    for (int i = 0; i < 512; ++i)
        density->tree().setValue(openvdb::Coord(i >> 6, (i >> 3) & 7, i & 7), 0.001f * float(i));
    const fs::path p = dir / "bad.vdb";
    write({density}, p,
          openvdb::io::COMPRESS_ZIP);  // all values stored: mask, flag, size, then zlib's stream
    std::string bytes;
    {
        std::ifstream in(p, std::ios::binary);
        bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const VdbLayout layout =
        checkVdbBytes(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), p);
    ASSERT_EQ(layout.grids.size(), 1u);
    ASSERT_EQ(layout.grids[0].leaves.size(), 1u);
    const std::size_t stream = layout.grids[0].leaves[0] + 64 + 1 + 8;
    bytes[stream] = bytes[stream + 1] = char(0xff);  // zlib's header
    std::ofstream(p, std::ios::binary) << bytes;

    try {
        readVolume(p);
        ADD_FAILURE() << "read whole";
    } catch (const VolumeError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": ", 0), 0u) << e.what();
    }
    const Volume v = readVolume(p, ReadMode::Deferred);  // the topology is sound
    ASSERT_TRUE(v.deferred);
    const Lower* node = v.density->tree().probeConstNode<Lower>(openvdb::Coord(0));
    ASSERT_TRUE(node);
    for (int attempt = 0; attempt < 2; ++attempt) {  // and stays an error, not a crash, when asked again
        try {
            v.deferred->values(*node, 0);
            ADD_FAILURE() << "read deferred";
        } catch (const VolumeError& e) {
            EXPECT_EQ(std::string(e.what()),
                      p.string() + ": corrupt VDB file (the values of leaf 0 cannot be read)");
        }
    }
}

}  // namespace
}  // namespace volt
