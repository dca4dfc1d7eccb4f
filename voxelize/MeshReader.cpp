#include "voxelize/MeshReader.h"

#include "volume/ColorSpace.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace volt {
namespace fs = std::filesystem;

TriangleMesh readMesh(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw MeshError(path.string() + ": no such file");
    if (!fs::is_regular_file(path, ec)) throw MeshError(path.string() + ": not a file");
    if (fs::file_size(path, ec) == 0) throw MeshError(path.string() + ": the file is empty");
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    TriangleMesh mesh;
    if (ext == ".obj") mesh = readObj(path);
    else if (ext == ".ply" || ext == ".stl" || ext == ".off") mesh = readWithOpenMesh(path);
    else if (ext == ".gltf" || ext == ".glb") mesh = readGltf(path);
    else throw MeshError(path.string() + ": unknown mesh format '" + ext + "' (expected .obj, .ply, .stl, .off, .gltf or .glb)");
    mesh.validate(path.string());
    return mesh;
}

std::shared_ptr<const Texture> loadTexture(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw MeshError(path.string() + ": cannot read the texture (" + OIIO::geterror() + ")");
    const OIIO::ImageSpec& spec = in->spec();
    auto tex = std::make_shared<Texture>();
    tex->width = spec.width;
    tex->height = spec.height;
    std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw MeshError(path.string() + ": cannot read the texture (" + in->geterror() + ")");
    const bool srgb = spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16;
    auto decode = [srgb](float c) { return srgb ? srgbToLinear(c) : c; };
    tex->rgb.resize(std::size_t(spec.width) * spec.height * 3);
    for (std::size_t i = 0; i < std::size_t(spec.width) * spec.height; ++i)
        for (int c = 0; c < 3; ++c) tex->rgb[3 * i + c] = decode(pixels[i * spec.nchannels + (spec.nchannels >= 3 ? c : 0)]);
    return tex;
}

}  // namespace volt
