#include "mesh/TriangleMesh.h"

#include <algorithm>
#include <cmath>

namespace volt {

openvdb::Vec3s Texture::sample(float u, float v) const {
    if (width == 0 || height == 0) return openvdb::Vec3s(1.0f);
    // Texel centers at (i + 0.5) / width; v = 0 is the top row (glTF's convention).
    const float x = u * width - 0.5f, y = v * height - 0.5f;
    const float fx = std::floor(x), fy = std::floor(y);
    const float tx = x - fx, ty = y - fy;
    auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    auto texel = [&](int i, int j) {
        const float* p = &rgb[(std::size_t(wrap(j, height)) * width + wrap(i, width)) * 3];
        return openvdb::Vec3s(p[0], p[1], p[2]);
    };
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    return (texel(i, j) * (1 - tx) + texel(i + 1, j) * tx) * (1 - ty) +
           (texel(i, j + 1) * (1 - tx) + texel(i + 1, j + 1) * tx) * ty;
}

openvdb::Vec3s TriangleMesh::colorAt(std::size_t t, double b1, double b2) const {
    const float w0 = static_cast<float>(1.0 - b1 - b2), w1 = static_cast<float>(b1),
                w2 = static_cast<float>(b2);
    openvdb::Vec3s c(1.0f);
    if (!colors.empty()) c = colors[3 * t] * w0 + colors[3 * t + 1] * w1 + colors[3 * t + 2] * w2;
    const int m = materialOfTriangle.empty() ? -1 : materialOfTriangle[t];
    if (m >= 0) {
        const MeshMaterial& mat = materials[m];
        c = c * mat.baseColor;
        if (mat.texture && !uvs.empty()) {
            const openvdb::Vec2f uv = uvs[3 * t] * w0 + uvs[3 * t + 1] * w1 + uvs[3 * t + 2] * w2;
            c = c * mat.texture->sample(uv[0], uv[1]);
        }
    }
    return c;
}

openvdb::BBoxd TriangleMesh::bounds() const {
    openvdb::BBoxd box;
    for (const openvdb::Vec3I& tri : triangles)
        for (int k = 0; k < 3; ++k) box.expand(positions[tri[k]]);
    return box;
}

void TriangleMesh::validate(const std::string& path) const {
    auto fail = [&](const std::string& what) { throw MeshError(path + ": " + what); };
    if (triangles.empty()) fail("the mesh has no triangles");
    for (std::size_t i = 0; i < positions.size(); ++i)
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(positions[i][a]))
                fail("vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    for (std::size_t t = 0; t < triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            if (triangles[t][k] >= positions.size())
                fail("triangle " + std::to_string(t) + " refers to vertex " +
                     std::to_string(triangles[t][k]) + " of " + std::to_string(positions.size()));
    if (!uvs.empty() && uvs.size() != 3 * triangles.size())
        fail("texture coordinates do not match the triangles");
    if (!colors.empty() && colors.size() != 3 * triangles.size())
        fail("vertex colors do not match the triangles");
    if (!materialOfTriangle.empty() && materialOfTriangle.size() != triangles.size())
        fail("materials do not match the triangles");
    for (int m : materialOfTriangle)
        if (m >= static_cast<int>(materials.size()))
            fail("a triangle refers to a material that does not exist");
}

std::vector<openvdb::Vec3d> angleWeightedVertexNormals(const std::vector<openvdb::Vec3d>& positions,
                                                       const std::vector<openvdb::Vec3I>& triangles) {
    std::vector<openvdb::Vec3d> normals(positions.size(), openvdb::Vec3d(0.0));
    for (const openvdb::Vec3I& tri : triangles) {
        const openvdb::Vec3d face =
            (positions[tri[1]] - positions[tri[0]]).cross(positions[tri[2]] - positions[tri[0]]).unitSafe();
        for (int k = 0; k < 3; ++k) {
            const openvdb::Vec3d e1 = (positions[tri[(k + 1) % 3]] - positions[tri[k]]).unitSafe();
            const openvdb::Vec3d e2 = (positions[tri[(k + 2) % 3]] - positions[tri[k]]).unitSafe();
            normals[tri[k]] += face * std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
        }
    }
    return normals;
}

}  // namespace volt
