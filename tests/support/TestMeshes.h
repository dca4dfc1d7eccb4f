#pragma once
// Closed meshes the tests make themselves, their exact volumes, and writers for every mesh
// format Volt reads (so that the readers are exercised on real files).

#include "mesh/TriangleMesh.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace volt::test {

using openvdb::Vec3d;
using openvdb::Vec3I;

/// A subdivided icosahedron of the given radius, outward-oriented.
inline TriangleMesh icosphere(double radius, int subdivisions) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3d> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    std::vector<Vec3I> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (Vec3d& p : v) p.normalize();
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<unsigned, unsigned>, unsigned> mid;
        auto midpoint = [&](unsigned a, unsigned b) {
            const auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back((v[a] + v[b]).unit());
            return mid[key] = static_cast<unsigned>(v.size() - 1);
        };
        std::vector<Vec3I> next;
        for (const Vec3I& tri : f) {
            const unsigned a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                           c = midpoint(tri[2], tri[0]);
            next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
        }
        f = next;
    }
    TriangleMesh m;
    for (const Vec3d& p : v) m.positions.push_back(p * radius);
    m.triangles = f;
    return m;
}

/// A torus in the xz plane from an n x m grid, outward-oriented.
inline TriangleMesh torusMesh(double major, double minor, int n, int m) {
    TriangleMesh mesh;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
            mesh.positions.emplace_back((major + minor * std::cos(v)) * std::cos(u), minor * std::sin(v),
                                        (major + minor * std::cos(v)) * std::sin(u));
        }
    auto id = [&](int i, int j) { return static_cast<unsigned>(((i + n) % n) * m + (j + m) % m); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            mesh.triangles.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j));
            mesh.triangles.emplace_back(id(i + 1, j), id(i, j + 1), id(i + 1, j + 1));
        }
    return mesh;
}

/// The cube [-s, s]^3 with a square hole [-s/2, s/2]^2 through it along y, outward-oriented.
inline TriangleMesh cubeWithHole(double s) {
    TriangleMesh mesh;
    auto quad = [&](Vec3d a, Vec3d b, Vec3d c, Vec3d d) {  // counter-clockwise seen from outside
        const unsigned base = static_cast<unsigned>(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), {a * s, b * s, c * s, d * s});
        mesh.triangles.emplace_back(base, base + 1, base + 2);
        mesh.triangles.emplace_back(base, base + 2, base + 3);
    };
    const double h = 0.5;
    // Outer sides.
    quad({-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1});
    quad({1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1});
    quad({1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1});
    quad({-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1});
    // The hole's walls face the hole's axis.
    quad({-h, -1, h}, {-h, 1, h}, {h, 1, h}, {h, -1, h});
    quad({h, -1, -h}, {h, 1, -h}, {-h, 1, -h}, {-h, -1, -h});
    quad({h, -1, h}, {h, 1, h}, {h, 1, -h}, {h, -1, -h});
    quad({-h, -1, -h}, {-h, 1, -h}, {-h, 1, h}, {-h, -1, h});
    // Top (y = 1) and bottom rings, each four quads around the hole.
    for (int side = 0; side < 2; ++side) {
        const double y = side ? 1.0 : -1.0;
        const Vec3d o[4] = {{-1, y, -1}, {1, y, -1}, {1, y, 1}, {-1, y, 1}};
        const Vec3d in[4] = {{-h, y, -h}, {h, y, -h}, {h, y, h}, {-h, y, h}};
        for (int k = 0; k < 4; ++k) {
            const int k1 = (k + 1) % 4;
            if (side)
                quad(o[k], in[k], in[k1], o[k1]);
            else
                quad(o[k], o[k1], in[k1], in[k]);
        }
    }
    return mesh;
}

/// The volume a closed mesh encloses (divergence theorem).
inline double meshVolume(const TriangleMesh& m) {
    double v = 0;
    for (const Vec3I& t : m.triangles)
        v += m.positions[t[0]].dot(m.positions[t[1]].cross(m.positions[t[2]])) / 6.0;
    return v;
}

inline void writeObj(const TriangleMesh& m, const std::filesystem::path& path) {
    std::ofstream out(path);
    for (const Vec3d& p : m.positions) out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (const Vec3I& t : m.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

inline void writeStl(const TriangleMesh& m, const std::filesystem::path& path) {
    std::ofstream out(path);
    out.precision(17);
    out << "solid test\n";
    for (const Vec3I& t : m.triangles) {
        out << "facet normal 0 0 0\nouter loop\n";
        for (int k = 0; k < 3; ++k)
            out << "vertex " << m.positions[t[k]][0] << " " << m.positions[t[k]][1] << " "
                << m.positions[t[k]][2] << "\n";
        out << "endloop\nendfacet\n";
    }
    out << "endsolid test\n";
}

/// ASCII PLY with one byte-valued color per vertex.
inline void writePly(const TriangleMesh& m, const std::vector<std::array<int, 3>>& rgb,
                     const std::filesystem::path& path) {
    std::ofstream out(path);
    out.precision(17);
    out << "ply\nformat ascii 1.0\nelement vertex " << m.positions.size()
        << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar "
           "green\n"
           "property uchar blue\nelement face "
        << m.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        out << m.positions[i][0] << " " << m.positions[i][1] << " " << m.positions[i][2] << " " << rgb[i][0]
            << " " << rgb[i][1] << " " << rgb[i][2] << "\n";
    for (const Vec3I& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

inline void writeOff(const TriangleMesh& m, const std::filesystem::path& path) {
    std::ofstream out(path);
    out.precision(17);
    out << "OFF\n" << m.positions.size() << " " << m.triangles.size() << " 0\n";
    for (const Vec3d& p : m.positions) out << p[0] << " " << p[1] << " " << p[2] << "\n";
    for (const Vec3I& t : m.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
}

/// A .gltf with an external .bin buffer: the mesh under a node translated by `offset`, one
/// material with the given base color factor.
inline void writeGltf(const TriangleMesh& m, const Vec3d& offset, const std::array<double, 4>& baseColor,
                      const std::filesystem::path& path) {
    const std::filesystem::path bin = path.parent_path() / (path.stem().string() + ".bin");
    std::ofstream b(bin, std::ios::binary);
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (const Vec3d& p : m.positions)
        for (int a = 0; a < 3; ++a) {
            const float f = static_cast<float>(p[a]);
            b.write(reinterpret_cast<const char*>(&f), 4);
            lo[a] = std::min(lo[a], f), hi[a] = std::max(hi[a], f);
        }
    for (const Vec3I& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = t[k];
            b.write(reinterpret_cast<const char*>(&i), 4);
        }
    b.close();
    const std::size_t posBytes = m.positions.size() * 12, idxBytes = m.triangles.size() * 12;
    std::ofstream out(path);
    out << "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
        << "\"nodes\":[{\"translation\":[" << offset[0] << "," << offset[1] << "," << offset[2]
        << "],\"children\":[1]},{\"mesh\":0}],"
        << "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"material\":0}]}],"
        << "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorFactor\":[" << baseColor[0] << ","
        << baseColor[1] << "," << baseColor[2] << "," << baseColor[3] << "]}}],"
        << "\"buffers\":[{\"uri\":\"" << bin.filename().string()
        << "\",\"byteLength\":" << posBytes + idxBytes << "}],"
        << "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" << posBytes << "},"
        << "{\"buffer\":0,\"byteOffset\":" << posBytes << ",\"byteLength\":" << idxBytes << "}],"
        << "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" << m.positions.size()
        << ",\"type\":\"VEC3\",\"min\":[" << lo[0] << "," << lo[1] << "," << lo[2] << "],\"max\":[" << hi[0]
        << "," << hi[1] << "," << hi[2] << "]},"
        << "{\"bufferView\":1,\"componentType\":5125,\"count\":" << m.triangles.size() * 3
        << ",\"type\":\"SCALAR\"}]}";
}

}  // namespace volt::test
