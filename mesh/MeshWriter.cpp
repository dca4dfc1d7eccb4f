#include "mesh/MeshWriter.h"

#include "util/AtomicFile.h"
#include "util/ColorSpace.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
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

}  // namespace

void writeMesh(const TriangleMesh& mesh, const std::filesystem::path& path) {
    const std::string ext = lower(path.extension().string());
    if (ext != ".obj" && ext != ".ply")
        throw MeshError(path.string() + ": a mesh is written as .obj or .ply");
    checkDestination(path);
    const std::filesystem::path tmp = temporaryBeside(path);
    try {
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
