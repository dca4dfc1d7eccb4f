#pragma once
// Reading meshes into a TriangleMesh, by extension:
//   .obj         Volt's reader: polygons, vertex colors ("v x y z r g b"), texture coordinates,
//                .mtl materials (Kd, map_Kd); errors name the line
//   .ply .stl .off   Volt's readers: PLY ASCII and binary with vertex colors, STL ASCII and
//                binary (equal corners welded), OFF and COFF; errors name the line or byte
//   .gltf .glb   tinygltf: every mesh of the default scene with its nodes' transforms, base
//                color factor and texture, COLOR_0
// Textures are read through OpenImageIO; 8- and 16-bit images are decoded from sRGB to linear.
// Every failure throws MeshError with a one-line message that starts with the file's path.

#include "volume/ImageFiles.h"
#include "voxelize/TriangleMesh.h"

#include <filesystem>

namespace volt {

TriangleMesh readMesh(const std::filesystem::path& path);

TriangleMesh readObj(const std::filesystem::path& path);
TriangleMesh readPly(const std::filesystem::path& path);
TriangleMesh readStl(const std::filesystem::path& path);
TriangleMesh readOff(const std::filesystem::path& path);

/// For the readers: the whole file, refused when it is not a regular file or would not fit.
std::string readWholeFile(const std::filesystem::path& path);
/// For the readers: a polygon of vertex indices as a fan of triangles, with its corners' colors
/// taken from `vertexColors` when given.
void appendFan(TriangleMesh& mesh, const std::vector<unsigned>& corners, const std::vector<openvdb::Vec3s>* vertexColors);
TriangleMesh readGltf(const std::filesystem::path& path);

/// Throws MeshError "path: ..." when the image cannot be read.
std::shared_ptr<const Texture> loadTexture(const std::filesystem::path& path);
/// A texture from a decoded image: 8- and 16-bit images are decoded from sRGB to linear.
std::shared_ptr<const Texture> textureFrom(const DecodedImage& image);

}  // namespace volt
