#pragma once
// A triangle soup with what voxelization needs of its materials, as every mesh reader returns
// it: positions in world units (node transforms applied), and per corner the texture
// coordinates and colors, per triangle the material.
//
//   volt::TriangleMesh mesh = volt::readMesh("model.glb");   // mesh/MeshReader.h
//   mesh.validate("model.glb");                               // throws MeshError

#include "util/Error.h"

#include <openvdb/Types.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace volt {

class MeshError : public Error {
public:
    using Error::Error;
};
/// A mesh reader's TextCursor::Raise.
[[noreturn]] inline void raiseMeshError(const std::string& message) { throw MeshError(message); }

/// A decoded RGB image, linear, sampled bilinearly with wrapping (glTF's default sampler).
struct Texture {
    int width = 0, height = 0;
    std::vector<float> rgb;  ///< row-major from the top, 3 floats a texel, linear
    openvdb::Vec3s sample(float u, float v) const;
};

struct MeshMaterial {
    openvdb::Vec3s baseColor{1.0f};  ///< linear RGB factor
    std::shared_ptr<const Texture> texture;
};

struct TriangleMesh {
    std::vector<openvdb::Vec3d> positions;
    std::vector<openvdb::Vec3I> triangles;
    // Optional, per corner (3 per triangle, in triangle order); empty when absent.
    std::vector<openvdb::Vec2f> uvs;
    std::vector<openvdb::Vec3s> colors;  ///< linear RGB
    // Optional: per triangle an index into materials (or -1 for none).
    std::vector<int> materialOfTriangle;
    std::vector<MeshMaterial> materials;

    bool hasColor() const { return !colors.empty() || !materials.empty(); }
    /// The color at barycentric (b1, b2) of triangle t: vertex color x material factor x texture.
    openvdb::Vec3s colorAt(std::size_t t, double b1, double b2) const;
    openvdb::BBoxd bounds() const;
    /// Throws MeshError "path: ..." for no triangles, an index out of range, a coordinate that
    /// is not finite, or attribute arrays of the wrong length.
    void validate(const std::string& path) const;
};

/// Per vertex, the sum of its triangles' unit normals weighted by their angles at it (Thuermer
/// and Wuethrich): a normal independent of how the surface is triangulated. Not normalized.
std::vector<openvdb::Vec3d> angleWeightedVertexNormals(const std::vector<openvdb::Vec3d>& positions,
                                                       const std::vector<openvdb::Vec3I>& triangles);

}  // namespace volt
