#pragma once
// Reading meshes into a TriangleMesh, by extension:
//   .obj         Volt's reader: polygons, vertex colors ("v x y z r g b"), texture coordinates,
//                .mtl materials (Kd, map_Kd); errors name the line
//   .ply .stl .off   OpenMesh (PLY and OFF vertex colors)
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
TriangleMesh readWithOpenMesh(const std::filesystem::path& path);
TriangleMesh readGltf(const std::filesystem::path& path);

/// Throws MeshError "path: ..." when the image cannot be read.
std::shared_ptr<const Texture> loadTexture(const std::filesystem::path& path);
/// A texture from a decoded image: 8- and 16-bit images are decoded from sRGB to linear.
std::shared_ptr<const Texture> textureFrom(const DecodedImage& image);

}  // namespace volt
