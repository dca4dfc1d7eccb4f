#pragma once
// A volume's isosurface as a triangle mesh for other tools (what `volt mesh` does): OBJ, PLY or glTF,
// with the color grid's colors at the vertices (mesh/IsosurfaceMesh.h, mesh/MeshWriter.h).
// Throws volt::Error.
//
//   volt::api::MeshCounts n = volt::api::writeIsosurface("nut.vdb", "nut.ply");

#include "mesh/IsosurfaceMesh.h"
#include "volume/Volume.h"

#include <cstddef>
#include <filesystem>

namespace volt::api {

struct MeshCounts {
    std::size_t vertices = 0, triangles = 0;
};

/// The isosurface of the volume in volumeFile written to meshFile (.obj, .ply, .glb, .gltf); an error about
/// the surface names the volume's file.
MeshCounts writeIsosurface(const std::filesystem::path& volumeFile, const std::filesystem::path& meshFile,
                           const IsosurfaceMeshOptions& options = {});
/// The same for a volume in memory.
MeshCounts writeIsosurface(const Volume& volume, const std::filesystem::path& meshFile,
                           const IsosurfaceMeshOptions& options = {});

}  // namespace volt::api
