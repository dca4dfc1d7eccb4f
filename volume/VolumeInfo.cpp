#include "volume/VolumeInfo.h"

#include "util/InputChecks.h"
#include "volume/Affine.h"
#include "volume/DeferredLeaves.h"
#include "volume/ValueHistogram.h"

#include <openvdb/tree/LeafManager.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <vector>
#include <limits>
#include <sstream>

namespace volt {
namespace {

// The active tiles alone: an iterator that stops above the leaves.
template <typename GridT>
typename GridT::ValueOnCIter tilesOf(const GridT& grid) {
    typename GridT::ValueOnCIter it = grid.cbeginValueOn();
    it.setMaxDepth(GridT::ValueOnCIter::LEAF_DEPTH - 1);
    return it;
}

template <typename GridT, typename ToRange>
GridInfo describeGrid(const GridT& grid, const std::string& name, ToRange toRange) {
    GridInfo info;
    info.name = name;
    info.valueType = grid.valueType();
    info.bboxIS = grid.evalActiveVoxelBoundingBox();
    info.voxelSizeWS = grid.voxelSize();
    info.activeVoxels = grid.activeVoxelCount();
    info.memoryBytes = grid.memUsage();
    // The leaves in parallel, then the active tiles.
    using Range = std::pair<double, double>;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const openvdb::tree::LeafManager<const typename GridT::TreeType> leaves(grid.tree());
    auto [lo, hi] = tbb::parallel_reduce(
        leaves.leafRange(), Range{kInf, -kInf},
        [&](const auto& range, Range r) {
            for (auto leaf = range.begin(); leaf; ++leaf)
                for (auto it = leaf->cbeginValueOn(); it; ++it) {
                    auto [a, b] = toRange(*it);
                    r.first = std::min(r.first, a), r.second = std::max(r.second, b);
                }
            return r;
        },
        [](Range a, const Range& b) { return Range{std::min(a.first, b.first), std::max(a.second, b.second)}; });
    for (auto it = tilesOf(grid); it; ++it) {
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

// One pass over the active values, in parallel by leaf: their histogram, and the box of the
// voxels inside the surface (tiles whole).
struct Survey {
    ValueHistogram values;
    openvdb::CoordBBox inside;
};

Survey survey(const openvdb::FloatGrid& grid, double lo, double hi, std::optional<double> iso, bool insideAbove) {
    auto isInside = [&](double v) { return iso && (insideAbove ? v > *iso : v < *iso); };
    const openvdb::tree::LeafManager<const openvdb::FloatTree> leaves(grid.tree());
    Survey whole = tbb::parallel_reduce(
        leaves.leafRange(), Survey{ValueHistogram(lo, hi), {}},
        [&](const auto& range, Survey part) {
            for (auto leaf = range.begin(); leaf; ++leaf)
                for (auto it = leaf->cbeginValueOn(); it; ++it) {
                    part.values.add(*it);
                    if (isInside(*it)) part.inside.expand(it.getCoord());
                }
            return part;
        },
        [](Survey a, const Survey& b) {
            a.values.merge(b.values);
            a.inside.expand(b.inside);
            return a;
        });
    // Active tiles (a solid's inside): counted and boxed whole.
    for (auto it = tilesOf(grid); it; ++it) {
        whole.values.add(*it, it.getVoxelCount());
        if (isInside(*it)) {
            openvdb::CoordBBox box;
            it.getBoundingBox(box);
            whole.inside.expand(box);
        }
    }
    return whole;
}

// How far the surface at `iso` reaches along each axis: from each voxel inside to its neighbour
// outside along the axis, the linear crossing. Only the voxels within one of the inside box's
// faces can reach past it (a crossing lies less than a voxel from its inside voxel), so only
// they are visited.
openvdb::BBoxd surfaceExtent(const openvdb::FloatGrid& grid, const openvdb::CoordBBox& inside, double iso,
                             bool insideAbove) {
    openvdb::BBoxd box(inside.min().asVec3d(), inside.max().asVec3d());  // where no crossing is nearer a face
    const auto acc = grid.getConstAccessor();
    auto isInside = [&](double v) { return insideAbove ? v > iso : v < iso; };
    openvdb::CoordBBox slabs[3][2];  // per axis, the two voxel layers at each face of the inside box
    for (int a = 0; a < 3; ++a) {
        slabs[a][0] = slabs[a][1] = inside;
        slabs[a][0].max()[a] = std::min(inside.max()[a], inside.min()[a] + 1);
        slabs[a][1].min()[a] = std::max(inside.min()[a], inside.max()[a] - 1);
    }
    // The leaves that meet a slab, their active voxels in it (a face of the box lies in leaves).
    for (auto leaf = grid.tree().cbeginLeaf(); leaf; ++leaf) {
        const openvdb::CoordBBox leafBox = leaf->getNodeBoundingBox();
        for (int a = 0; a < 3; ++a)
            for (int side = 0; side < 2; ++side) {
                const openvdb::CoordBBox& slab = slabs[a][side];
                if (!slab.hasOverlap(leafBox)) continue;
                const int s = side == 0 ? -1 : 1;
                for (auto it = leaf->cbeginValueOn(); it; ++it) {
                    const openvdb::Coord c = it.getCoord();
                    const double v = *it;
                    if (!slab.isInside(c) || !isInside(v)) continue;
                    openvdb::Coord n = c;
                    n[a] += s;
                    const double w = acc.getValue(n);
                    if (isInside(w)) continue;
                    const double at = c[a] + s * (v - iso) / (v - w);  // v inside, w not: within a voxel
                    if (side == 0)
                        box.min()[a] = std::min(box.min()[a], at);
                    else
                        box.max()[a] = std::max(box.max()[a], at);
                }
            }
    }
    return box;
}

}  // namespace

ValueHistogram valueHistogram(const Volume& volume, double lo, double hi) {
    if (volume.deferred) return volume.deferred->histogram(*volume.density, lo, hi);
    return survey(*volume.density, lo, hi, std::nullopt, true).values;
}

std::vector<GridInfo> describe(const Volume& volume, const InfoOptions& options) {
    std::vector<GridInfo> out;
    out.push_back(
        describeGrid(*volume.density, "density", [](float v) { return std::pair<double, double>(v, v); }));
    GridInfo& density = out.back();
    const std::optional<double> iso = options.isovalue ? options.isovalue : ownIsovalue(volume.kind);
    if (density.activeVoxels > 0) {
        const bool insideAbove = volume.kind != VolumeKind::LevelSet;
        const Survey s = survey(*volume.density, density.minValue, density.maxValue, iso, insideAbove);
        for (const double p : {1.0, 5.0, 25.0, 50.0, 75.0, 95.0, 99.0})
            density.percentiles.emplace_back(p, s.values.percentile(p));
        if (options.histogramBins > 0) density.histogram = s.values.coarse(options.histogramBins);
        if (iso) {
            density.isovalue = iso;
            if (!s.inside.empty()) density.surfaceIS = surfaceExtent(*volume.density, s.inside, *iso, insideAbove);
        }
    }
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
        if (!g.percentiles.empty()) {
            os << "    value percentiles (active):";
            for (const auto& [p, v] : g.percentiles) os << " " << p << "% " << v;
            os << "\n";
        }
        if (g.isovalue) {
            if (g.surfaceIS.empty()) {
                os << "    surface at " << *g.isovalue << ": none (no voxel is inside)\n";
            } else {
                // Where a floor goes: the lowest point of the surface itself, not of the padding.
                const openvdb::BBoxd s = Affine::fromTransform(volume.transform()).applyToBox(g.surfaceIS);
                os << "    surface at " << *g.isovalue << ", world bounds: [" << s.min()[0] << ", " << s.min()[1]
                   << ", " << s.min()[2] << "] .. [" << s.max()[0] << ", " << s.max()[1] << ", " << s.max()[2]
                   << "]\n";
            }
        }
        if (!g.histogram.empty()) {
            openvdb::Index64 most = 1;
            for (const openvdb::Index64 c : g.histogram) most = std::max(most, c);
            const double width = (g.maxValue - g.minValue) / double(g.histogram.size());
            os << "    histogram (active values):\n";
            for (std::size_t b = 0; b < g.histogram.size(); ++b) {
                char line[96];
                std::snprintf(line, sizeof line, "      %12.6g .. %-12.6g %10llu ", g.minValue + b * width,
                              g.minValue + (b + 1) * width, static_cast<unsigned long long>(g.histogram[b]));
                os << line << std::string(std::size_t(40.0 * double(g.histogram[b]) / double(most) + 0.5), '#')
                   << "\n";
            }
        }
        os << "    active voxels: " << g.activeVoxels << "\n";
        os << "    memory: " << humanBytes(static_cast<double>(g.memoryBytes)) << "\n";
    }
    return os.str();
}

}  // namespace volt
