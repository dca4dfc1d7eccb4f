#pragma once
// Writing a TriangleMesh for other tools (Blender, a slicer, CAD): OBJ with vertex colors as
// "v x y z r g b" and binary little-endian PLY with uchar red, green, blue, both by Volt itself,
// and glTF 2.0 (.glb, or .gltf with its buffer embedded; COLOR_0 linear) by tinygltf in the glTF
// plugin; written to a temporary and renamed into place (util/AtomicFile.h). Colors are the mesh's
// per-corner colors, linear, written as sRGB bytes (PLY) or sRGB fractions (OBJ) of each
// vertex's first corner.
//
//   volt::writeMesh(mesh, "out.ply");   // by extension: .obj, .ply, .glb, .gltf; MeshError else

#include "mesh/TriangleMesh.h"

#include <filesystem>

namespace volt {

/// Throws MeshError for another extension or a file that cannot be written.
void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& path);

}  // namespace volt
