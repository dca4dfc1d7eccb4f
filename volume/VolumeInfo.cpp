#include "volume/VolumeInfo.h"

#include "util/InputChecks.h"
#include "volume/Affine.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>

namespace volt {
namespace {

template <typename GridT, typename ToRange>
GridInfo describeGrid(const GridT& grid, const std::string& name, ToRange toRange) {
    GridInfo info;
    info.name = name;
    info.valueType = grid.valueType();
    info.bboxIS = grid.evalActiveVoxelBoundingBox();
    info.voxelSizeWS = grid.voxelSize();
    info.activeVoxels = grid.activeVoxelCount();
    info.memoryBytes = grid.memUsage();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (auto it = grid.cbeginValueOn(); it; ++it) {
        auto [a, b] = toRange(*it);
        lo = std::min(lo, a);
        hi = std::max(hi, b);
    }
    if (info.activeVoxels > 0) {
        info.minValue = lo;
        info.maxValue = hi;
    }
    return info;
}

std::string humanBytes(double bytes) {
    const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
    int u = 0;
    while (bytes >= 1024.0 && u < 4) bytes /= 1024.0, ++u;
    char buf[32];
    std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
    return buf;
}

}  // namespace

std::vector<GridInfo> describe(const Volume& volume) {
    std::vector<GridInfo> out;
    out.push_back(
        describeGrid(*volume.density, "density", [](float v) { return std::pair<double, double>(v, v); }));
    if (volume.color)
        out.push_back(describeGrid(*volume.color, "color", [](const openvdb::Vec3s& c) {
            return std::pair<double, double>(std::min({c.x(), c.y(), c.z()}),
                                             std::max({c.x(), c.y(), c.z()}));
        }));
    return out;
}

std::string formatInfo(const std::string& path, const Volume& volume, const std::vector<GridInfo>& grids) {
    std::ostringstream os;
    os << path << "\n";
    os << "  kind: " << toString(volume.kind);
    if (volume.kind == VolumeKind::Sampled && !volume.filter.empty())
        os << " (filter " << plain(volume.filter, 40) << ", radius " << volume.filterRadius << " voxels)";
    os << "\n";
    if (volume.valueRange)
        os << "  value range (declared): [" << (*volume.valueRange)[0] << ", " << (*volume.valueRange)[1]
           << "]\n";
    const openvdb::Vec3d originWS = volume.transform().indexToWorld(openvdb::Vec3d(0.0));
    os << "  origin (world): [" << originWS[0] << ", " << originWS[1] << ", " << originWS[2] << "]\n";
    for (const auto& [key, value] : volume.extra)
        os << "  " << plain(key, 60) << ": " << plain(value) << "\n";
    for (const GridInfo& g : grids) {
        os << "  grid " << printable(g.name, 60) << " (" << plain(g.valueType, 60) << ")\n";
        if (g.bboxIS.empty()) {
            os << "    index bbox: empty\n";
        } else {
            const openvdb::Coord lo = g.bboxIS.min(), hi = g.bboxIS.max(), dim = g.bboxIS.dim();
            os << "    index bbox: [" << lo[0] << ", " << lo[1] << ", " << lo[2] << "] .. [" << hi[0] << ", "
               << hi[1] << ", " << hi[2] << "]\n";
            os << "    dimensions: " << dim[0] << " x " << dim[1] << " x " << dim[2] << "\n";
            // Where the voxel centers lie in the world, for placing a camera (`fit`, look_at).
            const openvdb::BBoxd world = Affine::fromTransform(volume.transform())
                                             .applyToBox(openvdb::BBoxd(lo.asVec3d(), hi.asVec3d()));
            const openvdb::Vec3d wlo = world.min(), whi = world.max(), center = world.getCenter();
            os << "    world bounds: [" << wlo[0] << ", " << wlo[1] << ", " << wlo[2] << "] .. [" << whi[0]
               << ", " << whi[1] << ", " << whi[2] << "]\n";
            os << "    world center: [" << center[0] << ", " << center[1] << ", " << center[2] << "]\n";
        }
        os << "    voxel size: [" << g.voxelSizeWS[0] << ", " << g.voxelSizeWS[1] << ", " << g.voxelSizeWS[2]
           << "]\n";
        os << "    value range (active): [" << g.minValue << ", " << g.maxValue << "]\n";
        os << "    active voxels: " << g.activeVoxels << "\n";
        os << "    memory: " << humanBytes(static_cast<double>(g.memoryBytes)) << "\n";
    }
    return os.str();
}

}  // namespace volt
