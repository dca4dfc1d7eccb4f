#include "api/Meshes.h"

#include "api/Error.h"
#include "mesh/MeshWriter.h"
#include "util/AtomicFile.h"
#include "volume/VolumeFile.h"

namespace volt::api {

namespace {

MeshCounts write(const Volume& volume, const std::filesystem::path& meshFile, const IsosurfaceMeshOptions& options,
                 const std::string& volumeName) {
    TriangleMesh mesh;
    try {
        mesh = isosurfaceMesh(volume, options);
    } catch (const MeshError& e) {
        throw MeshError(volumeName.empty() ? std::string(e.what()) : volumeName + ": " + e.what());
    }
    writeMesh(mesh, meshFile);
    return MeshCounts{mesh.positions.size(), mesh.triangles.size()};
}

}  // namespace

MeshCounts writeIsosurface(const std::filesystem::path& volumeFile, const std::filesystem::path& meshFile,
                           const IsosurfaceMeshOptions& options) {
    return guarded([&] {
        checkDestination(meshFile);
        return write(readVolume(volumeFile, ReadMode::Whole), meshFile, options, volumeFile.string());
    });
}

MeshCounts writeIsosurface(const Volume& volume, const std::filesystem::path& meshFile,
                           const IsosurfaceMeshOptions& options) {
    return guarded([&] { return write(volume, meshFile, options, ""); });
}

}  // namespace volt::api
