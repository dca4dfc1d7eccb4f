// shape = "mesh": mesh, the path of an OBJ, PLY, STL, OFF or glTF file, read when it is made.
#include "render/MeshObject.h"
#include "render/SceneKinds.h"
#include "mesh/MeshReader.h"

namespace volt {

std::shared_ptr<const ObjectMaker> meshShape(const KindTable& t) {
    if (!t.keys.has("mesh"))
        t.keys.failTable("a mesh needs 'mesh' (a path to an OBJ, PLY, STL, OFF or glTF file)");
    const std::filesystem::path path = existingFile(t, "mesh");
    return shapeMaker([path](const Affine& m) {
        TriangleMesh mesh = readMesh(path);
        mesh.validate(path.string());
        return std::make_unique<MeshObject>(m, std::move(mesh));
    });
}

}  // namespace volt
