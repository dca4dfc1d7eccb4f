#include "TempDir.h"
#include "volume/VolumeFile.h"

#include <openvdb/io/File.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

Volume makeVolume() {
    initializeOpenVDB();
    Volume v;
    v.density = openvdb::FloatGrid::create(0.0f);
    v.density->tree().setValue(openvdb::Coord(1, 2, 3), 0.25f);
    v.density->tree().setValue(openvdb::Coord(-4, 0, 7), 0.75f);
    v.density->tree().addTile(1, openvdb::Coord(16, 16, 16), 1.0f, true);
    v.color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
    v.color->tree().setValue(openvdb::Coord(1, 2, 3), openvdb::Vec3s(0.1f, 0.2f, 0.3f));
    v.kind = VolumeKind::Sampled;
    v.filter = "tent";
    v.filterRadius = 1.5;
    v.valueRange = openvdb::Vec2d(0.0, 1.0);
    v.extra["source"] = "unit test";
    // Anisotropic voxels and an origin away from zero, as microscopy data have.
    auto xform = openvdb::math::Transform::createLinearTransform(1.0);
    xform->preScale(openvdb::Vec3d(0.5, 0.25, 2.0));
    xform->postTranslate(openvdb::Vec3d(10.0, -3.0, 1.5));
    v.setTransform(xform);
    return v;
}

std::string errorOf(const fs::path& path, ReadMode mode = ReadMode::Whole) {
    try {
        readVolume(path, mode);
    } catch (const VolumeError& e) {
        return e.what();
    }
    return "";
}

TEST(VolumeFile, RoundTripKeepsValuesTransformAndMetadata) {
    TempDir dir;
    const Volume in = makeVolume();
    writeVolume(in, dir / "v.vdb");
    const Volume out = readVolume(dir / "v.vdb");

    EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(1, 2, 3)), 0.25f);
    EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(-4, 0, 7)), 0.75f);
    EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(20, 20, 20)), 1.0f);
    EXPECT_EQ(out.density->activeVoxelCount(), in.density->activeVoxelCount());
    ASSERT_TRUE(out.color);
    EXPECT_EQ(out.color->tree().getValue(openvdb::Coord(1, 2, 3)), openvdb::Vec3s(0.1f, 0.2f, 0.3f));

    const openvdb::Vec3d vs = out.transform().voxelSize();
    EXPECT_DOUBLE_EQ(vs[0], 0.5);
    EXPECT_DOUBLE_EQ(vs[1], 0.25);
    EXPECT_DOUBLE_EQ(vs[2], 2.0);
    const openvdb::Vec3d p = out.transform().indexToWorld(openvdb::Vec3d(2.0, 4.0, 1.0));
    EXPECT_NEAR((p - openvdb::Vec3d(11.0, -2.0, 3.5)).length(), 0.0, 1e-12);
    EXPECT_EQ(out.color->transform(), out.density->transform());

    EXPECT_EQ(out.kind, VolumeKind::Sampled);
    EXPECT_EQ(out.filter, "tent");
    EXPECT_DOUBLE_EQ(out.filterRadius, 1.5);
    ASSERT_TRUE(out.valueRange);
    EXPECT_EQ(*out.valueRange, openvdb::Vec2d(0.0, 1.0));
    EXPECT_EQ(out.extra.at("source"), "unit test");
    EXPECT_EQ(dir.fileCount(), 1u);  // no temporary left behind
}

TEST(VolumeFile, ScalarKindHasNoFilter) {
    TempDir dir;
    Volume in = makeVolume();
    in.kind = VolumeKind::Scalar;
    in.color.reset();
    in.valueRange = openvdb::Vec2d(-1000.0, 3000.0);
    writeVolume(in, dir / "s.vdb");
    const Volume out = readVolume(dir / "s.vdb");
    EXPECT_EQ(out.kind, VolumeKind::Scalar);
    EXPECT_TRUE(out.filter.empty());
    EXPECT_FALSE(out.color);
    EXPECT_EQ(*out.valueRange, openvdb::Vec2d(-1000.0, 3000.0));
}

TEST(VolumeFile, ReadsAForeignLevelSet) {
    TempDir dir;
    initializeOpenVDB();
    auto ls = openvdb::FloatGrid::create(3.0f);
    ls->setName("surface");
    ls->setGridClass(openvdb::GRID_LEVEL_SET);
    ls->tree().setValue(openvdb::Coord(0), -0.5f);
    openvdb::io::File(fs::path(dir / "ls.vdb").string()).write({ls});
    const Volume v = readVolume(dir / "ls.vdb");
    EXPECT_EQ(v.kind, VolumeKind::LevelSet);
    EXPECT_EQ(v.density->tree().getValue(openvdb::Coord(0)), -0.5f);
}

TEST(VolumeFile, MissingFile) {
    TempDir dir;
    EXPECT_EQ(errorOf(dir / "none.vdb"), (dir / "none.vdb").string() + ": no such file");
}

TEST(VolumeFile, NotAVdbFile) {
    TempDir dir;
    const fs::path p = dir.write("mesh.vdb", "solid cube\nfacet normal 0 0 1\n");
    EXPECT_EQ(errorOf(p), p.string() + ": not a VDB file");
    EXPECT_EQ(errorOf(dir.write("empty.vdb", "")), (dir / "empty.vdb").string() + ": not a VDB file");
}

TEST(VolumeFile, TruncatedFilesAreErrorsNotCrashes) {
    TempDir dir;
    for (const bool color : {true, false}) {  // without color grid the density is read deferred
        Volume v = makeVolume();
        if (!color) v.color.reset();
        writeVolume(v, dir / "whole.vdb");
        std::ifstream in(dir / "whole.vdb", std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_GT(bytes.size(), 200u);
        // Every cut in the header and the metadata, then 200 through the topology and the buffers.
        for (std::size_t keep = 4; keep < bytes.size(); keep += keep < 400 ? 1 : bytes.size() / 200) {
            const fs::path p = dir.write("cut.vdb", bytes.substr(0, keep));
            const std::string err = errorOf(p);
            EXPECT_EQ(err.rfind(p.string() + ": truncated", 0), 0u) << "kept " << keep << " bytes: " << err;
            EXPECT_EQ(err.find('\n'), std::string::npos) << err;
            // Deferred, the topology is read while the check walks on: the check's error all the same.
            EXPECT_EQ(errorOf(p, ReadMode::Deferred), err) << "kept " << keep << " bytes";
        }
    }
}

TEST(VolumeFile, NoDensityGrid) {
    TempDir dir;
    initializeOpenVDB();
    auto c = openvdb::Vec3SGrid::create();
    c->setName("color");
    const fs::path p = dir / "colors.vdb";
    openvdb::io::File(p.string()).write({c});
    EXPECT_EQ(errorOf(p), p.string() + ": has no density grid (no float grid at all)");
}

TEST(VolumeFile, WriteIntoMissingFolderFailsAndLeavesNothing) {
    TempDir dir;
    EXPECT_THROW(writeVolume(makeVolume(), dir / "no" / "such" / "v.vdb"), std::exception);
    EXPECT_EQ(dir.fileCount(), 0u);
}

}  // namespace
}  // namespace volt

namespace volt {
namespace {

// NaN and infinite voxels and tiles, from another tool or a damaged file, become the background,
// inactive; every other value is kept.
TEST(VolumeFile, NonFiniteValuesBecomeTheBackgroundOnReading) {
    TempDir dir;
    Volume v = makeVolume();
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    v.density->tree().setValue(openvdb::Coord(2, 2, 3), nan);
    v.density->tree().setValue(openvdb::Coord(3, 2, 3), -inf);
    // Tiles of a lower internal node (8^3), of an upper one (128^3) and of the root (4096^3).
    v.density->tree().addTile(1, openvdb::Coord(-64, -64, -64), inf, true);
    v.density->tree().addTile(2, openvdb::Coord(-1024, 0, 0), nan, true);
    v.density->tree().addTile(3, openvdb::Coord(-8192, 0, 0), -inf, true);
    v.color->tree().setValue(openvdb::Coord(2, 2, 3), openvdb::Vec3s(nan, 0.5f, 0.5f));
    v.color->tree().addTile(2, openvdb::Coord(-1024, 0, 0), openvdb::Vec3s(0.5f, inf, 0.5f), true);
    writeVolume(v, dir / "nan.vdb");
    for (const ReadMode mode : {ReadMode::Whole, ReadMode::Deferred}) {
        const Volume out = readVolume(dir / "nan.vdb", mode);
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(-60, -60, -60)), 0.0f);
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(-1000, 5, 5)), 0.0f);
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(-5000, 5, 5)), 0.0f);
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(20, 20, 20)), 1.0f);
        for (const openvdb::Coord tile : {openvdb::Coord(-60, -60, -60), openvdb::Coord(-1000, 5, 5),
                                          openvdb::Coord(-5000, 5, 5)})
            EXPECT_FALSE(out.density->tree().isValueOn(tile));  // the tiles inactive
        EXPECT_EQ(out.color->tree().getValue(openvdb::Coord(2, 2, 3)), openvdb::Vec3s(0.0f));
        EXPECT_EQ(out.color->tree().getValue(openvdb::Coord(-1000, 5, 5)), openvdb::Vec3s(0.0f));
        EXPECT_FALSE(out.color->tree().isValueOn(openvdb::Coord(-1000, 5, 5)));
        if (mode == ReadMode::Deferred) continue;  // its leaves are cleaned as they are read
        EXPECT_EQ(out.density->activeVoxelCount(), makeVolume().density->activeVoxelCount());
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(2, 2, 3)), 0.0f);
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(3, 2, 3)), 0.0f);
        EXPECT_FALSE(out.density->tree().isValueOn(openvdb::Coord(3, 2, 3)));
        EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(1, 2, 3)), 0.25f);
        for (auto it = out.density->cbeginValueAll(); it; ++it) ASSERT_TRUE(std::isfinite(*it));
    }
}

// Metadata Volt gives a type is read only with that type.
TEST(VolumeFile, MetadataOfTheWrongTypeIsAnError) {
    TempDir dir;
    initializeOpenVDB();
    auto g = openvdb::FloatGrid::create(0.0f);
    g->setName("density");
    g->tree().setValue(openvdb::Coord(0), 1.0f);
    g->insertMeta("volt:filter_radius", openvdb::StringMetadata("three"));
    const fs::path p = dir / "meta.vdb";
    openvdb::io::File(p.string()).write({g});
    EXPECT_EQ(errorOf(p), p.string() + ": metadata volt:filter_radius is a string, not a double");
}

// A grid type beyond numeric trees, and a frustum transform, are refused before OpenVDB reads them.
TEST(VolumeFile, GridsVoltDoesNotReadAreRefusedByTheCheck) {
    TempDir dir;
    initializeOpenVDB();
    auto mask = openvdb::BoolGrid::create(false);
    mask->tree().setValue(openvdb::Coord(0), true);
    openvdb::io::File((dir / "bool.vdb").string()).write({mask});
    EXPECT_EQ(
        errorOf(dir / "bool.vdb"),
        (dir / "bool.vdb").string() + ": holds a grid of type 'Tree_bool_5_4_3', which Volt does not read");
    auto f = openvdb::FloatGrid::create(0.0f);
    f->setTransform(openvdb::math::Transform::createFrustumTransform(openvdb::BBoxd({0, 0, 0}, {10, 10, 10}),
                                                                     0.5, 10, 1));
    openvdb::io::File((dir / "frustum.vdb").string()).write({f});
    EXPECT_EQ(errorOf(dir / "frustum.vdb"),
              (dir / "frustum.vdb").string() +
                  ": a grid's transform 'NonlinearFrustumMap' is not a linear map Volt reads");
}

// Every file OpenVDB writes for the value types Volt reads passes the check: each compression,
// half floats, tiles at the root and in internal nodes.
TEST(VolumeFile, TheCheckAcceptsWhatOpenVDBWrites) {
    TempDir dir;
    initializeOpenVDB();
    using namespace openvdb::io;
    for (const std::uint32_t compression :
         {std::uint32_t(COMPRESS_NONE), std::uint32_t(COMPRESS_ZIP), std::uint32_t(COMPRESS_BLOSC),
          std::uint32_t(COMPRESS_ZIP | COMPRESS_ACTIVE_MASK),
          std::uint32_t(COMPRESS_BLOSC | COMPRESS_ACTIVE_MASK)}) {
        for (const bool half : {false, true}) {
            Volume v = makeVolume();
            v.density->tree().addTile(3, openvdb::Coord(8192, 0, 0), 0.5f, true);
            v.density->tree().addTile(2, openvdb::Coord(-4096, 0, 0), 0.5f, false);
            v.density->setSaveFloatAsHalf(half);
            auto d = openvdb::DoubleGrid::create(2.0);
            d->setName("temperature");
            d->tree().setValue(openvdb::Coord(5, 5, 5), 300.0);
            openvdb::io::File file((dir / "c.vdb").string());
            file.setCompression(compression);
            file.write({v.density, v.color, d});
            file.close();
            const Volume out = readVolume(dir / "c.vdb");
            EXPECT_NEAR(out.density->tree().getValue(openvdb::Coord(-4, 0, 7)), 0.75f, 1e-3)
                << compression << " " << half;
            EXPECT_EQ(out.density->tree().getValue(openvdb::Coord(9000, 5, 5)), 0.5f) << compression;
        }
    }
}

}  // namespace
}  // namespace volt
