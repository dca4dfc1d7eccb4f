#include "voxelize/VoxelizeMesh.h"

#include "volume/MemoryBudget.h"
#include "voxelize/BandSampler.h"
#include "voxelize/MeshDistance.h"
#include "voxelize/MeshRepair.h"
#include "voxelize/SampleShape.h"
#include "voxelize/WindingNumber.h"

#include <tbb/parallel_invoke.h>

#include <cmath>
#include <unordered_map>

namespace volt {

using openvdb::Vec3d;
using openvdb::Vec3I;

namespace {

// Angle-weighted pseudo-normals (Baerentzen and Aanaes 2005) tell which side of the surface a
// point is on, from its closest point: the face's normal inside a face, the sum of the two
// faces' normals on an edge, the angle-weighted sum on a vertex.
class PseudoNormals {
public:
    explicit PseudoNormals(const SolidMesh& m)
        : mesh_(m), face_(m.triangles.size()), vertex_(angleWeightedVertexNormals(m.positions, m.triangles)) {
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            const Vec3I& tri = m.triangles[t];
            face_[t] = (m.positions[tri[1]] - m.positions[tri[0]]).cross(m.positions[tri[2]] - m.positions[tri[0]]).unitSafe();
            for (int k = 0; k < 3; ++k) edge_[key(tri[k], tri[(k + 1) % 3])] += face_[t];
        }
    }

    /// The pseudo-normal at the point of triangle t with barycentric coordinates b.
    Vec3d at(std::size_t t, const double b[3]) const {
        const Vec3I& tri = mesh_.triangles[t];
        int nonzero[3], count = 0;
        for (int k = 0; k < 3; ++k)
            if (b[k] >= 1e-9) nonzero[count++] = k;
        if (count == 3) return face_[t];
        if (count == 2) {
            const auto it = edge_.find(key(tri[nonzero[0]], tri[nonzero[1]]));
            return it != edge_.end() ? it->second : face_[t];
        }
        return vertex_[tri[nonzero[0]]];
    }

private:
    static std::uint64_t key(unsigned a, unsigned b) {
        return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    }
    const SolidMesh& mesh_;
    std::vector<Vec3d> face_, vertex_;
    std::unordered_map<std::uint64_t, Vec3d> edge_;
};

struct MeshField {
    static constexpr bool kHasColor = true;
    const TriangleMesh& source;
    const SolidMesh& mesh;
    const MeshDistance& distanceTree;
    const WindingNumber* winding;  ///< where some triangle is not clean
    const PseudoNormals& normals;
    const Filter& filter;
    double voxelSize;

    using Probe = MeshDistance::Closest;
    // Successive probes of one thread are near each other: the last answer is the hint.
    Probe probe(const Vec3d& p) const {
        static thread_local Probe last;
        last = distanceTree.closest(p, &last);
        return last;
    }
    // The voxels of a cell share the search for the triangles near them.
    struct Cluster {
        const MeshDistance& tree;
        const MeshDistance::NearSet& near;
        double band;
        Probe probe(const Vec3d& p) const { return tree.closestAmong(p, near, band); }
    };
    // A voxel's closest triangle, when closer than the band, is within band + radius of the
    // center; and within its distance, at most the center's plus the radius.
    Cluster cluster(const Vec3d& center, const Probe& c, double radius, double band) const {
        static thread_local MeshDistance::NearSet near;
        distanceTree.near(center, std::min(band, c.distance + radius) + radius, near);
        return {distanceTree, near, band};
    }
    // On a clean component the pseudo-normal's side is exact at any distance.
    bool inside(const Vec3d& p, const Probe& c) const {
        if (mesh.clean[c.triangle]) return (p - c.point).dot(normals.at(c.triangle, c.barycentric)) < 0.0;
        return (*winding)(p) > 0.5;
    }

    BandVoxel voxel(const Vec3d& p, const Probe& c) const {
        const double* b = c.barycentric;
        const double side = (p - c.point).dot(normals.at(c.triangle, b));
        double density;
        if (mesh.clean[c.triangle]) {
            density = filter.density((side < 0.0 ? -c.distance : c.distance) / voxelSize);
        } else {
            // Where the winding number and the pseudo-normal disagree, the closest surface is
            // not the solid's boundary (a face inside an overlapping component, say): the voxel
            // is wholly on the winding number's side. A voxel center on the surface itself takes
            // the winding number's side.
            const bool in = (*winding)(p) > 0.5;
            const bool behind = c.distance <= 1e-9 * voxelSize ? in : side < 0.0;
            if (in == behind) density = filter.density((in ? -c.distance : c.distance) / voxelSize);
            else density = in ? 1.0 : 0.0;
        }
        BandVoxel v{static_cast<float>(density)};
        if (density > 0.0 && source.hasColor()) v.color = source.colorAt(mesh.source[c.triangle], b[1], b[2]);
        return v;
    }

    openvdb::Vec3s color(const Vec3d&, const Probe& c) const {
        return source.colorAt(mesh.source[c.triangle], c.barycentric[1], c.barycentric[2]);
    }
};

}  // namespace

Volume voxelizeMesh(const TriangleMesh& mesh, const VoxelizeSettings& settings, const std::string& path) {
    auto fail = [&](const std::string& what) -> Volume { throw MeshError(path + ": " + what); };
    mesh.validate(path);
    const openvdb::BBoxd bounds = mesh.bounds();
    const double longest = std::max({bounds.extents()[0], bounds.extents()[1], bounds.extents()[2]});
    if (!(longest > 0.0)) fail("the mesh has no extent");
    double h;
    if (settings.voxelSize) h = *settings.voxelSize;
    else if (settings.resolution) h = longest / *settings.resolution;
    else h = longest / 256.0;
    if (!(h > 0.0) || !std::isfinite(h)) fail("the voxel size must be positive");

    SolidMesh solid = repairForSolid(mesh);
    if (solid.triangles.empty()) fail("every triangle of the mesh is degenerate");

    // Refuse before allocating: the band holds about area / h^2 * 2R voxels; with leaf overhead
    // and a color grid each costs about 60 bytes, and merging the threads' trees doubles it.
    double area = 0.0;
    for (const Vec3I& t : solid.triangles)
        area += 0.5 * (solid.positions[t[1]] - solid.positions[t[0]]).cross(solid.positions[t[2]] - solid.positions[t[0]]).length();
    const bool color = settings.color && mesh.hasColor();
    const double bytes = area / (h * h) * (2.0 * settings.filter.radius + 1.0) * (color ? 60.0 : 20.0) * 2.0;
    const double limit = settings.maxMemoryBytes.value_or(defaultMemoryLimit());
    if (bytes > limit)
        fail("at voxel size " + std::to_string(h) + " the volume would need about " + formatGiB(bytes) + ", more than the " +
             formatGiB(limit) + " allowed; use a coarser --resolution or a larger --voxel-size");

    std::unique_ptr<MeshDistance> distanceTree;
    std::unique_ptr<PseudoNormals> normals;
    tbb::parallel_invoke([&] { distanceTree = std::make_unique<MeshDistance>(solid.positions, solid.triangles); },
                         [&] { normals = std::make_unique<PseudoNormals>(solid); });
    excludeSelfIntersecting(solid, *distanceTree);
    // The winding number is needed only where the pseudo-normals cannot decide.
    std::unique_ptr<WindingNumber> winding;
    if (std::find(solid.clean.begin(), solid.clean.end(), 0) != solid.clean.end())
        winding = std::make_unique<WindingNumber>(solid.positions, solid.triangles);

    BandSettings band;
    band.voxelSize = h;
    band.filter = settings.filter;
    band.color = color;
    try {
        band.boxIS = bandBoxIS(bounds, h, settings.paddingVoxels.value_or(settings.filter.radius + 1.0), 1e15);
    } catch (const std::invalid_argument& e) {
        fail(e.what());
    }
    Volume volume;
    sampleBand(MeshField{mesh, solid, *distanceTree, winding.get(), *normals, settings.filter, h}, band, volume, "voxelize");
    return volume;
}

}  // namespace volt
