#pragma once
// A volume's isosurface as a triangle mesh (OpenVDB's volumeToMesh: dual contouring of the
// voxels, quads split in two), in world units, its triangles wound so that their normals point
// out of the solid, and with the color grid's color at each vertex where the volume has one.
//
//   volt::TriangleMesh m = volt::isosurfaceMesh(volume, {.adaptivity = 0.2});
//   volt::writeMesh(m, "part.ply");   // mesh/MeshWriter.h

#include "mesh/TriangleMesh.h"
#include "volume/Volume.h"

#include <optional>

namespace volt {

struct IsosurfaceMeshOptions {
    /// none: the kind's own (0.5 for a sampled solid, 0 for a level set); a scan needs one.
    std::optional<double> isovalue;
    double adaptivity = 0.0;  ///< in [0, 1]: 0 keeps every voxel's polygon, more merges flat regions
    bool color = true;        ///< the color grid's colors at the vertices, where there is one
};

/// Throws MeshError where a scan has no isovalue, the adaptivity is outside [0, 1] or the
/// surface has no polygon.
TriangleMesh isosurfaceMesh(const Volume& volume, const IsosurfaceMeshOptions& options = {});

}  // namespace volt
