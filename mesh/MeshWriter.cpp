#include "mesh/MeshWriter.h"

#include "mesh/GltfPlugin.h"
#include "util/AtomicFile.h"
#include "util/ColorSpace.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace volt {

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Each vertex's color: that of the first corner that uses it.
std::vector<openvdb::Vec3s> vertexColors(const TriangleMesh& mesh) {
    std::vector<openvdb::Vec3s> colors;
    if (mesh.colors.empty()) return colors;
    colors.assign(mesh.positions.size(), openvdb::Vec3s(1.0f));
    std::vector<char> seen(mesh.positions.size(), 0);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const unsigned v = mesh.triangles[t][k];
            if (!seen[v]) colors[v] = mesh.colors[3 * t + std::size_t(k)], seen[v] = 1;
        }
    return colors;
}

unsigned char byteOf(float linear) {
    const float s = linearToSrgb(std::clamp(linear, 0.0f, 1.0f));
    return static_cast<unsigned char>(std::lround(s * 255.0f));
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

void writeObj(const TriangleMesh& mesh, const std::vector<openvdb::Vec3s>& colors, std::FILE* f) {
    std::fprintf(f, "# written by Volt: %zu vertices, %zu triangles\n", mesh.positions.size(), mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const openvdb::Vec3d& p = mesh.positions[i];
        if (colors.empty())
            std::fprintf(f, "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
        else
            std::fprintf(f, "v %.9g %.9g %.9g %.6g %.6g %.6g\n", p[0], p[1], p[2], linearToSrgb(colors[i][0]),
                         linearToSrgb(colors[i][1]), linearToSrgb(colors[i][2]));
    }
    for (const openvdb::Vec3I& t : mesh.triangles) std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
}

void writePly(const TriangleMesh& mesh, const std::vector<openvdb::Vec3s>& colors, std::FILE* f) {
    std::fprintf(f, "ply\nformat binary_little_endian 1.0\ncomment written by Volt\nelement vertex %zu\n"
                    "property float x\nproperty float y\nproperty float z\n",
                 mesh.positions.size());
    if (!colors.empty()) std::fprintf(f, "property uchar red\nproperty uchar green\nproperty uchar blue\n");
    std::fprintf(f, "element face %zu\nproperty list uchar uint vertex_indices\nend_header\n", mesh.triangles.size());
    // Little-endian on the machines Volt runs on (x86-64), as the header says.
    std::vector<unsigned char> row;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        row.clear();
        for (int a = 0; a < 3; ++a) {
            const float x = static_cast<float>(mesh.positions[i][a]);
            const auto* b = reinterpret_cast<const unsigned char*>(&x);
            row.insert(row.end(), b, b + 4);
        }
        if (!colors.empty())
            for (int c = 0; c < 3; ++c) row.push_back(byteOf(colors[i][c]));
        std::fwrite(row.data(), 1, row.size(), f);
    }
    for (const openvdb::Vec3I& t : mesh.triangles) {
        unsigned char face[13];
        face[0] = 3;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = t[k];
            std::memcpy(face + 1 + 4 * k, &v, 4);
        }
        std::fwrite(face, 1, sizeof face, f);
    }
}

// glTF 2.0: one buffer of positions, linear COLOR_0 where there are colors, and uint32 indices;
// one mesh, node and scene; written by tinygltf in the glTF plugin (mesh/GltfPlugin.h).
void writeGltf(const TriangleMesh& mesh, const std::vector<openvdb::Vec3s>& colors, std::ostream& out, bool binary,
               const std::string& path) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Volt";
    tinygltf::Buffer buffer;
    auto append = [&](const void* data, std::size_t bytes) {
        const std::size_t at = buffer.data.size();
        const auto* b = static_cast<const unsigned char*>(data);
        buffer.data.insert(buffer.data.end(), b, b + bytes);
        buffer.data.resize((buffer.data.size() + 3) / 4 * 4);  // views 4-byte aligned
        return at;
    };
    auto view = [&](std::size_t offset, std::size_t bytes, int target) {
        tinygltf::BufferView v;
        v.buffer = 0, v.byteOffset = offset, v.byteLength = bytes, v.target = target;
        model.bufferViews.push_back(v);
        return int(model.bufferViews.size()) - 1;
    };
    auto accessor = [&](int bufferView, int componentType, std::size_t count, int type) {
        tinygltf::Accessor a;
        a.bufferView = bufferView, a.componentType = componentType, a.count = count, a.type = type;
        model.accessors.push_back(a);
        return int(model.accessors.size()) - 1;
    };
    std::vector<float> xyz;
    xyz.reserve(3 * mesh.positions.size());
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
    for (const openvdb::Vec3d& p : mesh.positions)
        for (int a = 0; a < 3; ++a) {
            xyz.push_back(static_cast<float>(p[a]));
            lo[std::size_t(a)] = std::min(lo[std::size_t(a)], double(xyz.back()));
            hi[std::size_t(a)] = std::max(hi[std::size_t(a)], double(xyz.back()));
        }
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const std::size_t xyzAt = append(xyz.data(), xyz.size() * sizeof(float));
    const int position = accessor(view(xyzAt, xyz.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER),
                                  TINYGLTF_COMPONENT_TYPE_FLOAT, mesh.positions.size(), TINYGLTF_TYPE_VEC3);
    model.accessors[std::size_t(position)].minValues = lo, model.accessors[std::size_t(position)].maxValues = hi;
    primitive.attributes["POSITION"] = position;
    if (!colors.empty()) {
        const std::size_t rgbAt = append(colors.data(), colors.size() * sizeof(openvdb::Vec3s));
        primitive.attributes["COLOR_0"] =
            accessor(view(rgbAt, colors.size() * sizeof(openvdb::Vec3s), TINYGLTF_TARGET_ARRAY_BUFFER),
                     TINYGLTF_COMPONENT_TYPE_FLOAT, colors.size(), TINYGLTF_TYPE_VEC3);
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * mesh.triangles.size());
    for (const openvdb::Vec3I& t : mesh.triangles) indices.insert(indices.end(), {t[0], t[1], t[2]});
    const std::size_t indexAt = append(indices.data(), indices.size() * sizeof(std::uint32_t));
    primitive.indices =
        accessor(view(indexAt, indices.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(), TINYGLTF_TYPE_SCALAR);
    tinygltf::Material material;  // matte, so that the vertex colors show as they are
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 1.0;
    model.materials.push_back(material);
    primitive.material = 0;
    model.buffers.push_back(std::move(buffer));
    tinygltf::Mesh m;
    m.primitives.push_back(primitive);
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    if (!gltfPlugin().write(&model, &out, binary)) throw MeshError(path + ": tinygltf could not write the model");
}

}  // namespace

void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& path) {
    const std::string ext = lower(path.extension().string());
    if (ext != ".obj" && ext != ".ply" && ext != ".glb" && ext != ".gltf")
        throw MeshError(path.string() + ": a mesh is written as .obj, .ply, .glb or .gltf");
    checkDestination(path);
    const std::filesystem::path tmp = temporaryBeside(path);
    try {
        if (ext == ".glb" || ext == ".gltf") {
            std::ofstream out(tmp, std::ios::binary);
            if (!out) throw MeshError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
            writeGltf(mesh, vertexColors(mesh), out, ext == ".glb", path.string());
            out.flush();
            if (!out) throw MeshError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
            out.close();
            commitTemporary(tmp, path);
            return;
        }
        std::unique_ptr<std::FILE, FileCloser> f(std::fopen(tmp.c_str(), "wb"));
        if (!f) throw MeshError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
        const std::vector<openvdb::Vec3s> colors = vertexColors(mesh);
        if (ext == ".obj")
            writeObj(mesh, colors, f.get());
        else
            writePly(mesh, colors, f.get());
        if (std::fflush(f.get()) != 0 || std::ferror(f.get()))
            throw MeshError(path.string() + ": cannot write (" + std::strerror(errno) + ")");
    } catch (...) {
        discardTemporary(tmp);
        throw;
    }
    commitTemporary(tmp, path);
}

}  // namespace volt
