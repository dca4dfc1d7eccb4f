#include "api/Meshes.h"

#include "api/Error.h"
#include "mesh/MeshWriter.h"
#include "util/AtomicFile.h"
#include "volume/VolumeFile.h"

namespace volt::api {

MeshCounts writeIsosurface(const std::filesystem::path& volumeFile, const std::filesystem::path& meshFile,
                           const IsosurfaceMeshOptions& options) {
    return guarded([&] {
        checkDestination(meshFile);
        const Volume volume = readVolume(volumeFile, ReadMode::Whole);
        TriangleMesh mesh;
        try {
            mesh = isosurfaceMesh(volume, options);
        } catch (const MeshError& e) {
            throw MeshError(volumeFile.string() + ": " + e.what());
        }
        writeMesh(mesh, meshFile);
        return MeshCounts{mesh.positions.size(), mesh.triangles.size()};
    });
}

}  // namespace volt::api
