#include "mesh/IsosurfaceMesh.h"

#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <cmath>
#include <string>

namespace volt {

TriangleMesh isosurfaceMesh(const Volume& volume, const IsosurfaceMeshOptions& options) {
    const std::optional<double> iso = options.isovalue ? options.isovalue : ownIsovalue(volume.kind);
    if (!iso) throw MeshError("a scan has no surface of its own: give the isovalue (--isovalue V)");
    if (!std::isfinite(*iso)) throw MeshError("the isovalue must be a finite number");
    if (!(options.adaptivity >= 0.0 && options.adaptivity <= 1.0))
        throw MeshError("the adaptivity must be between 0 and 1");
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*volume.density, points, triangles, quads, *iso, options.adaptivity);
    TriangleMesh mesh;
    mesh.positions.assign(points.begin(), points.end());
    mesh.triangles = std::move(triangles);
    for (const openvdb::Vec4I& q : quads) {
        mesh.triangles.emplace_back(q[0], q[1], q[2]);
        mesh.triangles.emplace_back(q[0], q[2], q[3]);
    }
    if (mesh.triangles.empty())
        throw MeshError("no surface at " + std::to_string(*iso) + ": no voxel is on both of its sides");
    // Outward normals: the enclosed volume comes out positive (a density's inside is above the
    // isovalue, a level set's below, and volumeToMesh winds both alike).
    double signedVolume = 0.0;
    for (const openvdb::Vec3I& t : mesh.triangles)
        signedVolume += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]]));
    if (signedVolume < 0.0)
        for (openvdb::Vec3I& t : mesh.triangles) std::swap(t[1], t[2]);
    if (options.color && volume.color) {
        // Per corner, as TriangleMesh keeps colors: the color grid's, trilinear at the vertex.
        const openvdb::tree::ValueAccessor<const openvdb::Vec3STree, false> acc(volume.color->tree());
        const openvdb::math::Transform& xform = volume.color->transform();
        std::vector<openvdb::Vec3s> atVertex(mesh.positions.size());
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            atVertex[i] = openvdb::tools::BoxSampler::sample(acc, xform.worldToIndex(mesh.positions[i]));
        mesh.colors.reserve(3 * mesh.triangles.size());
        for (const openvdb::Vec3I& t : mesh.triangles)
            for (int k = 0; k < 3; ++k) mesh.colors.push_back(atVertex[t[k]]);
    }
    return mesh;
}

}  // namespace volt
