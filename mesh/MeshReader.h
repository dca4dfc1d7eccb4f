#pragma once
// Reading meshes into a TriangleMesh, by extension:
//   .obj         Volt's reader: polygons, vertex colors ("v x y z r g b"), texture coordinates,
//                .mtl materials (Kd, map_Kd); errors name the line
//   .ply .stl .off   Volt's readers: PLY ASCII and binary with vertex colors, STL ASCII and
//                binary (equal corners welded), OFF and COFF; errors name the line or byte
//   .gltf .glb   tinygltf: every mesh of the default scene with its nodes' transforms, base
//                color factor and texture, COLOR_0
// Textures are read through OpenImageIO; 8- and 16-bit images are decoded from sRGB to linear.
// A texture that cannot be read is a one-line notice, and its material keeps its base color;
// with MeshReadOptions::textures off no image is read at all. Texture names written on Windows
// (backslashes, a leading ".\") are found. Every other failure throws MeshError with a one-line
// message that starts with the file's path.

#include "util/ImageFiles.h"
#include "mesh/TriangleMesh.h"

#include <filesystem>

namespace volt {

struct MeshReadOptions {
    bool textures = true;  ///< read the materials' images (off for `volt voxelize --no-color`)
};

/// Reads the mesh by its extension (any case); an unknown one is a MeshError listing the known.
TriangleMesh readMesh(const std::filesystem::path& path, const MeshReadOptions& options = {});

/// One row a format (mesh/MeshReader.cpp), its reader in mesh/NAMEReader.cpp: readMesh's choice,
/// its error for an unknown extension, and the README's list (checked by a test) come from here.
struct MeshFormat {
    const char* name;                     ///< "OBJ"
    std::vector<std::string> extensions;  ///< lower case
    TriangleMesh (*read)(const std::filesystem::path& path, const MeshReadOptions& options);
};
const std::vector<MeshFormat>& meshFormats();

TriangleMesh readObj(const std::filesystem::path& path, const MeshReadOptions& options = {});
TriangleMesh readPly(const std::filesystem::path& path);
TriangleMesh readStl(const std::filesystem::path& path);
TriangleMesh readOff(const std::filesystem::path& path);

/// For the readers: a polygon of vertex indices as a fan of triangles, with its corners' colors
/// taken from `vertexColors` when given.
void appendFan(TriangleMesh& mesh, const std::vector<unsigned>& corners,
               const std::vector<openvdb::Vec3s>* vertexColors);
TriangleMesh readGltf(const std::filesystem::path& path, const MeshReadOptions& options = {});

/// A texture's file from its name in a model file in `folder`: backslashes are separators and
/// a leading "./" is dropped, whichever system wrote it.
std::filesystem::path texturePath(const std::filesystem::path& folder, std::string name);
/// The texture in `file`, or null after a one-line notice "where: ...; using the base color".
std::shared_ptr<const Texture> loadTextureOrWarn(const std::filesystem::path& file, const std::string& where);
/// A texture from a decoded image: 8- and 16-bit images are decoded from sRGB to linear.
std::shared_ptr<const Texture> textureFrom(const DecodedImage& image);

}  // namespace volt
