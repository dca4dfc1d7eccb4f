#include "volume/VolumeFile.h"

#include "volume/AtomicFile.h"

#include <openvdb/io/File.h>

#include <fstream>
#include <mutex>

namespace volt {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDensityName = "density";
constexpr const char* kColorName = "color";
constexpr const char* kPrefix = "volt:";

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
    throw VolumeError(path.string() + ": " + what);
}

// OpenVDB's messages carry a type prefix ("IoError: ") that says nothing to a user.
std::string reason(const std::exception& e) {
    std::string text = e.what();
    if (auto colon = text.find("Error: "); colon != std::string::npos && colon < 20)
        text = text.substr(colon + 7);
    return text;
}

bool hasVdbMagic(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    int32_t magic = 0;
    in.read(reinterpret_cast<char*>(&magic), sizeof(magic));
    return in && magic == openvdb::OPENVDB_MAGIC;
}

void storeMetadata(const Volume& v, openvdb::GridBase& grid) {
    grid.insertMeta(std::string(kPrefix) + "kind", openvdb::StringMetadata(toString(v.kind)));
    if (v.kind == VolumeKind::Sampled) {
        grid.insertMeta(std::string(kPrefix) + "filter", openvdb::StringMetadata(v.filter));
        grid.insertMeta(std::string(kPrefix) + "filter_radius", openvdb::DoubleMetadata(v.filterRadius));
    }
    if (v.valueRange)
        grid.insertMeta(std::string(kPrefix) + "value_range", openvdb::Vec2DMetadata(*v.valueRange));
    for (const auto& [key, value] : v.extra)
        grid.insertMeta(kPrefix + key, openvdb::StringMetadata(value));
}

void loadMetadata(const openvdb::GridBase& grid, Volume& v) {
    v.kind = grid.getGridClass() == openvdb::GRID_LEVEL_SET ? VolumeKind::LevelSet : VolumeKind::Scalar;
    for (auto it = grid.beginMeta(); it != grid.endMeta(); ++it) {
        const std::string& name = it->first;
        if (name.rfind(kPrefix, 0) != 0) continue;
        const std::string key = name.substr(std::char_traits<char>::length(kPrefix));
        const openvdb::Metadata& meta = *it->second;
        if (key == "kind") v.kind = volumeKindFromString(meta.str());
        else if (key == "filter") v.filter = meta.str();
        else if (key == "filter_radius" && meta.typeName() == openvdb::DoubleMetadata::staticTypeName())
            v.filterRadius = static_cast<const openvdb::DoubleMetadata&>(meta).value();
        else if (key == "value_range" && meta.typeName() == openvdb::Vec2DMetadata::staticTypeName())
            v.valueRange = static_cast<const openvdb::Vec2DMetadata&>(meta).value();
        else v.extra[key] = meta.str();
    }
}

}  // namespace

void initializeOpenVDB() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

Volume readVolume(const fs::path& path) {
    initializeOpenVDB();
    std::error_code ec;
    if (!fs::exists(path, ec)) fail(path, "no such file");
    if (fs::is_directory(path, ec)) fail(path, "is a directory, not a VDB file");
    if (!hasVdbMagic(path)) fail(path, "not a VDB file");

    Volume v;
    try {
        openvdb::io::File file(path.string());
        file.open(/*delayLoad=*/false);
        openvdb::GridPtrVecPtr grids = file.getGrids();
        file.close();

        openvdb::FloatGrid::Ptr firstFloat;
        for (const auto& grid : *grids) {
            if (auto f = openvdb::gridPtrCast<openvdb::FloatGrid>(grid)) {
                if (grid->getName() == kDensityName) v.density = f;
                else if (!firstFloat) firstFloat = f;
            } else if (auto c = openvdb::gridPtrCast<openvdb::Vec3SGrid>(grid);
                       c && grid->getName() == kColorName) {
                v.color = c;
            }
        }
        if (!v.density) v.density = firstFloat;
    } catch (const VolumeError& e) {
        fail(path, e.what());
    } catch (const std::exception& e) {
        fail(path, "truncated or corrupt VDB file (" + reason(e) + ")");
    }
    if (!v.density) fail(path, "has no density grid (no float grid at all)");
    try {
        loadMetadata(*v.density, v);
        if (v.color && v.color->transform() != v.density->transform())
            v.color->setTransform(v.density->transformPtr());
        v.validate();
    } catch (const VolumeError& e) {
        fail(path, e.what());
    }
    return v;
}

void writeVolume(const Volume& volume, const fs::path& path) {
    initializeOpenVDB();
    volume.validate();

    // Shallow copies share the trees; their metadata is rewritten from what the Volume says.
    openvdb::FloatGrid::Ptr density = volume.density->copy();
    density->clearMetadata();
    density->setName(kDensityName);
    density->setGridClass(volume.kind == VolumeKind::LevelSet ? openvdb::GRID_LEVEL_SET
                          : volume.kind == VolumeKind::Sampled ? openvdb::GRID_FOG_VOLUME
                                                               : openvdb::GRID_UNKNOWN);
    storeMetadata(volume, *density);
    openvdb::GridPtrVec grids{density};
    if (volume.color) {
        openvdb::Vec3SGrid::Ptr color = volume.color->copy();
        color->clearMetadata();
        color->setName(kColorName);
        grids.push_back(color);
    }

    const fs::path tmp = temporaryBeside(path);
    try {
        openvdb::io::File file(tmp.string());
        file.write(grids);
        file.close();
    } catch (const std::exception& e) {
        discardTemporary(tmp);
        fail(path, "cannot write (" + reason(e) + ")");
    }
    commitTemporary(tmp, path);
}

}  // namespace volt
