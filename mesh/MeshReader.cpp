#include "mesh/MeshReader.h"

#include "util/ColorSpace.h"

#include "util/ImageFiles.h"
#include "util/WholeFile.h"
#include "util/InputChecks.h"
#include "util/Progress.h"

#include <algorithm>
#include <fstream>
#include <cctype>
#include <cmath>

namespace volt {
namespace fs = std::filesystem;

const std::vector<MeshFormat>& meshFormats() {
    static const std::vector<MeshFormat> formats = {
        {"OBJ", {".obj"}, readObj},                                                     // ObjReader.cpp
        {"PLY", {".ply"}, [](const fs::path& p, const MeshReadOptions&) { return readPly(p); }},  // PlyReader.cpp
        {"STL", {".stl"}, [](const fs::path& p, const MeshReadOptions&) { return readStl(p); }},  // StlReader.cpp
        {"OFF", {".off"}, [](const fs::path& p, const MeshReadOptions&) { return readOff(p); }},  // OffReader.cpp
        {"glTF", {".gltf", ".glb"}, readGltf},                                          // GltfReader.cpp
    };
    return formats;
}

TriangleMesh readMesh(const fs::path& path, const MeshReadOptions& options) {
    std::error_code ec;
    if (const std::string why = notAFile(path); !why.empty()) throw MeshError(path.string() + ": " + why);
    if (fs::file_size(path, ec) == 0) throw MeshError(path.string() + ": the file is empty");
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    std::vector<std::string> known;
    for (const MeshFormat& f : meshFormats()) {
        if (std::find(f.extensions.begin(), f.extensions.end(), ext) != f.extensions.end()) {
            TriangleMesh mesh = f.read(path, options);
            mesh.validate(path.string());
            return mesh;
        }
        known.insert(known.end(), f.extensions.begin(), f.extensions.end());
    }
    std::string list;
    for (std::size_t i = 0; i < known.size(); ++i)
        list += (i == 0 ? "" : i + 1 == known.size() ? " or " : ", ") + known[i];
    throw MeshError(path.string() + ": unknown mesh format '" + ext + "' (expected " + list + ")");
}

void appendFan(TriangleMesh& mesh, const std::vector<unsigned>& corners,
               const std::vector<openvdb::Vec3s>* vertexColors) {
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        const unsigned tri[3] = {corners[0], corners[k], corners[k + 1]};
        mesh.triangles.emplace_back(tri[0], tri[1], tri[2]);
        if (vertexColors)
            for (unsigned v : tri) mesh.colors.push_back((*vertexColors)[v]);
    }
}

std::shared_ptr<const Texture> textureFrom(const DecodedImage& img) {
    auto tex = std::make_shared<Texture>();
    tex->width = img.width;
    tex->height = img.height;
    tex->rgb.resize(std::size_t(img.width) * img.height * 3);
    for (std::size_t i = 0; i < std::size_t(img.width) * img.height; ++i)
        for (int c = 0; c < 3; ++c) {
            const float v = img.pixels[i * img.channels + (img.channels >= 3 ? c : 0)];
            tex->rgb[3 * i + c] = img.integer ? srgbToLinear(v) : v;
        }
    return tex;
}

fs::path texturePath(const fs::path& folder, std::string name) {
    std::replace(name.begin(), name.end(), '\\', '/');
    while (name.starts_with("./")) name.erase(0, 2);
    return folder / name;
}

std::shared_ptr<const Texture> loadTextureOrWarn(const fs::path& file, const std::string& where) {
    try {
        return textureFrom(readImage(file));
    } catch (const std::runtime_error& e) {
        notice(where + ": " + e.what() + "; using the material's base color");
        return nullptr;
    }
}

}  // namespace volt
