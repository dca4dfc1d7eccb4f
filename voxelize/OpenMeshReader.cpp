// PLY, STL and OFF through OpenMesh.
#include "voxelize/MeshReader.h"

#include "volume/ColorSpace.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace volt {

namespace {
struct Traits : OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<Traits>;
}  // namespace

TriangleMesh readWithOpenMesh(const std::filesystem::path& path) {
    // OpenMesh reports what it repairs (complex edges, ...) on stderr; Volt repairs on its own.
    omerr().disable();
    omlog().disable();
    omout().disable();
    PolyMesh pm;
    pm.request_vertex_colors();
    OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexColor;
    if (!OpenMesh::IO::read_mesh(pm, path.string(), options))
        throw MeshError(path.string() + ": cannot parse the file as " + path.extension().string().substr(1));
    const bool colors = options.check(OpenMesh::IO::Options::VertexColor);

    TriangleMesh mesh;
    mesh.positions.reserve(pm.n_vertices());
    for (const auto v : pm.vertices()) {
        const auto& p = pm.point(v);
        mesh.positions.emplace_back(p[0], p[1], p[2]);
    }
    for (const auto f : pm.faces()) {
        std::vector<unsigned> corners;
        for (const auto v : pm.fv_range(f)) corners.push_back(static_cast<unsigned>(v.idx()));
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
            const unsigned tri[3] = {corners[0], corners[k], corners[k + 1]};
            mesh.triangles.emplace_back(tri[0], tri[1], tri[2]);
            if (colors)
                for (unsigned v : tri) {
                    const auto c = pm.color(PolyMesh::VertexHandle(static_cast<int>(v)));  // bytes, sRGB
                    mesh.colors.emplace_back(srgbToLinear(c[0] / 255.0f), srgbToLinear(c[1] / 255.0f),
                                             srgbToLinear(c[2] / 255.0f));
                }
        }
    }
    return mesh;
}

}  // namespace volt
