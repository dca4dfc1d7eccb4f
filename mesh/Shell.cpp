#include "mesh/Shell.h"

#include "mesh/EdgeIndex.h"
#include "mesh/MeshDistance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace volt {

using openvdb::Vec3d;

namespace {

struct ShellField {
    static constexpr bool kHasColor = true;
    const TriangleMesh& source;
    const SolidMesh& mesh;
    const MeshDistance& distanceTree;
    const EdgeIndex* borders;  ///< where the shell ends square
    const std::vector<Vec3d>& normals;
    const Filter& filter;
    double voxelSize, halfWidth;

    struct Probe {
        MeshDistance::Closest closest;
        double distance;       ///< from the faces of the shell's rounded form; at most the true one
        double border = -1.0;  ///< from the closest point to the nearest border (-1: not looked for)
    };
    Probe probe(const Vec3d& p) const {
        static thread_local MeshDistance::Closest last;
        last = distanceTree.closest(p, &last);
        return {last, std::abs(last.distance - halfWidth)};
    }
    // The voxels of a cell share the search for the triangles near them, and for the borders.
    struct Cluster {
        const ShellField& field;
        const MeshDistance::NearSet& near;
        const std::vector<int>& borders;
        double cap;
        Probe probe(const Vec3d& p) const {
            const MeshDistance::Closest c = field.distanceTree.closestAmong(p, near, cap);
            Probe out{c, std::abs(c.distance - field.halfWidth)};
            if (c.distance < cap && field.borders) out.border = field.borders->distance(c.point, borders);
            return out;
        }
        bool inside(const Vec3d& p, const Probe& c) const { return field.inside(p, c); }
    };
    // Density is fractional closer than halfWidth + band to the faces; a voxel's closest point
    // is within radius + that of the center, and its borders within the filter's reach of it.
    Cluster cluster(const Vec3d& center, const Probe& c, double radius, double band) const {
        static thread_local MeshDistance::NearSet near;
        static thread_local std::vector<int> nearBorders;
        const double cap = halfWidth + band;
        distanceTree.near(center, std::min(cap, c.closest.distance + radius) + radius, near);
        if (borders) borders->near(center, radius + cap + filter.radius * voxelSize, nearBorders);
        return {*this, near, nearBorders, cap};
    }
    bool inside(const Vec3d&, const Probe& c) const { return c.closest.distance < halfWidth; }
    BandVoxel voxel(const Vec3d& p, const Probe& c) const {
        // z: from the sheet; s: across its border along the sheet, positive beyond it. Beyond a
        // border the closest point lies on it, off the line from p along the face's normal.
        double border = std::numeric_limits<double>::infinity();
        if (borders) {
            border = c.border;
            if (border < 0.0) {  // a probe from outside a cluster
                static thread_local std::vector<int> edges;
                borders->near(c.closest.point, filter.radius * voxelSize, edges);
                border = borders->distance(c.closest.point, edges);
            }
        }
        const Vec3d v = p - c.closest.point;
        const double along = v.dot(normals[c.closest.triangle]);
        const double across2 = v.lengthSqr() - along * along;
        double z = c.closest.distance, s = -border;
        if (border <= 1e-9 * voxelSize && across2 > 1e-12 * voxelSize * voxelSize)
            z = std::abs(along), s = std::sqrt(across2);
        const double w = halfWidth / voxelSize;
        z /= voxelSize, s /= voxelSize;
        BandVoxel out{
            static_cast<float>((filter.density(z - w) - filter.density(z + w)) * filter.density(s))};
        if (out.density > 0.0f && source.hasColor()) out.color = color(p, c);
        return out;
    }
    openvdb::Vec3s color(const Vec3d&, const Probe& c) const {
        return source.colorAt(mesh.source[c.closest.triangle], c.closest.barycentric[1],
                              c.closest.barycentric[2]);
    }
};

}  // namespace

double defaultShellVoxels(const Filter& filter) {
    double w = 0.05;
    while (filter.density(0.5 - 0.5 * w) - filter.density(0.5 + 0.5 * w) < 0.55) w += 0.05;
    return std::round(w * 100.0) / 100.0;
}

Volume sampleShell(const TriangleMesh& source, const SolidMesh& sheets, const BandSettings& band,
                   double thickness) {
    const MeshDistance distanceTree(sheets.positions, sheets.triangles);
    // Square ends only where they stay within the filter's reach of the faces, which the walk
    // knows of: a shell thicker than the filter ends rounded.
    const double reach = band.filter.radius * band.voxelSize;
    std::optional<EdgeIndex> borders;
    if (0.5 * thickness <= reach) {
        std::vector<std::pair<Vec3d, Vec3d>> edges;
        for (std::size_t t = 0; t < sheets.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                if (sheets.border[t] >> k & 1)
                    edges.emplace_back(sheets.positions[sheets.triangles[t][k]],
                                       sheets.positions[sheets.triangles[t][(k + 1) % 3]]);
        borders.emplace(std::move(edges), 2.0 * reach);
    }
    std::vector<Vec3d> normals(sheets.triangles.size());
    for (std::size_t t = 0; t < normals.size(); ++t) {
        const auto& tri = sheets.triangles[t];
        const Vec3d &a = sheets.positions[tri[0]], &b = sheets.positions[tri[1]],
                    &c = sheets.positions[tri[2]];
        normals[t] = (b - a).cross(c - a).unitSafe();
    }
    Volume volume;
    const ShellField field{source,  sheets,      distanceTree,   borders ? &*borders : nullptr,
                           normals, band.filter, band.voxelSize, 0.5 * thickness};
    sampleBand(field, band, volume, "voxelize");
    return volume;
}

void unite(Volume& into, const Volume& shell) {
    std::vector<openvdb::CoordBBox> tiles;
    {
        auto density = into.density->getAccessor();
        std::optional<openvdb::Vec3SGrid::Accessor> color;
        std::optional<openvdb::Vec3SGrid::ConstAccessor> shellColor;
        if (into.color && shell.color)
            color.emplace(into.color->getAccessor()), shellColor.emplace(shell.color->getConstAccessor());
        for (auto it = shell.density->cbeginValueOn(); it; ++it) {
            if (!it.isVoxelValue()) {
                tiles.push_back(it.getBoundingBox());
                continue;
            }
            const openvdb::Coord ijk = it.getCoord();
            if (*it <= density.getValue(ijk)) continue;
            density.setValue(ijk, *it);
            if (color) color->setValue(ijk, shellColor->getValue(ijk));
        }
    }
    // A shell's tiles lie wholly inside it (density 1).
    for (const openvdb::CoordBBox& box : tiles) {
        into.density->tree().fill(box, 1.0f, true);
        if (into.color && shell.color)
            into.color->tree().fill(box, shell.color->tree().getValue(box.min()), true);
    }
}

}  // namespace volt
