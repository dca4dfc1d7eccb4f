// glTF with EXT_meshopt_compression (and KHR_mesh_quantization): files the test encodes with
// meshoptimizer itself read as the mesh they encode; corrupt or lying ones are refused in one
// line naming the buffer view.
#include "TempDir.h"
#include "support/ReadError.h"
#include "support/TestMeshes.h"
#include "mesh/MeshReader.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>

namespace volt {
namespace {

using openvdb::Vec3d;
using test::readError;

struct Encoded {
    std::vector<unsigned char> vertices, indices;
    std::size_t vertexCount, vertexStride, indexCount;
};

// Positions as floats, or as 16-bit integers normalized to the mesh's half-size `scale`.
Encoded encode(const TriangleMesh& m, bool quantized, double scale) {
    Encoded e{{}, {}, m.positions.size(), quantized ? 8u : 12u, 3 * m.triangles.size()};
    std::vector<unsigned char> raw(e.vertexCount * e.vertexStride, 0);
    for (std::size_t v = 0; v < e.vertexCount; ++v)
        for (int a = 0; a < 3; ++a) {
            if (quantized) {
                const auto q = static_cast<std::int16_t>(std::lround(m.positions[v][a] / scale * 32767.0));
                std::memcpy(&raw[v * 8 + 2 * a], &q, 2);
            } else {
                const float f = static_cast<float>(m.positions[v][a]);
                std::memcpy(&raw[v * 12 + 4 * a], &f, 4);
            }
        }
    e.vertices.resize(meshopt_encodeVertexBufferBound(e.vertexCount, e.vertexStride));
    e.vertices.resize(meshopt_encodeVertexBuffer(e.vertices.data(), e.vertices.size(), raw.data(),
                                                 e.vertexCount, e.vertexStride));
    std::vector<unsigned> idx;
    for (const auto& t : m.triangles) idx.insert(idx.end(), {t[0], t[1], t[2]});
    e.indices.resize(meshopt_encodeIndexBufferBound(idx.size(), e.vertexCount));
    e.indices.resize(meshopt_encodeIndexBuffer(e.indices.data(), e.indices.size(), idx.data(), idx.size()));
    return e;
}

// A .gltf whose two views are decoded from c.bin into a fallback buffer with no data.
void writeMeshopt(const Encoded& e, bool quantized, double scale, const std::filesystem::path& path,
                  std::size_t claimedCount = 0) {
    std::ofstream(path.parent_path() / "c.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(e.vertices.data()), std::streamsize(e.vertices.size()))
        .write(reinterpret_cast<const char*>(e.indices.data()), std::streamsize(e.indices.size()));
    const std::size_t vertexBytes = e.vertexCount * e.vertexStride, indexBytes = 4 * e.indexCount;
    auto compressed = [](std::size_t offset, std::size_t length, std::size_t stride, std::size_t count,
                         const char* mode) {
        return nlohmann::json{{"EXT_meshopt_compression",
                               {{"buffer", 0},
                                {"byteOffset", offset},
                                {"byteLength", length},
                                {"byteStride", stride},
                                {"count", count},
                                {"mode", mode}}}};
    };
    nlohmann::json required = {"EXT_meshopt_compression"};
    if (quantized) required.push_back("KHR_mesh_quantization");
    nlohmann::json node = {{"mesh", 0}};
    if (quantized) node["scale"] = {scale, scale, scale};
    const nlohmann::json gltf = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", required},
        {"extensionsRequired", required},
        {"buffers",
         {{{"uri", "c.bin"}, {"byteLength", e.vertices.size() + e.indices.size()}},
          {{"byteLength", vertexBytes + indexBytes},
           {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}},
        {"bufferViews",
         {{{"buffer", 1},
           {"byteOffset", 0},
           {"byteLength", vertexBytes},
           {"byteStride", e.vertexStride},
           {"extensions", compressed(0, e.vertices.size(), e.vertexStride,
                                     claimedCount ? claimedCount : e.vertexCount, "ATTRIBUTES")}},
          {{"buffer", 1},
           {"byteOffset", vertexBytes},
           {"byteLength", indexBytes},
           {"extensions", compressed(e.vertices.size(), e.indices.size(), 4, e.indexCount, "TRIANGLES")}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", quantized ? 5122 : 5126},
           {"normalized", quantized},
           {"count", e.vertexCount},
           {"type", "VEC3"}},
          {{"bufferView", 1}, {"componentType", 5125}, {"count", e.indexCount}, {"type", "SCALAR"}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
        {"nodes", {node}},
        {"scenes", {{{"nodes", {0}}}}},
        {"scene", 0}};
    std::ofstream(path) << gltf.dump();
}

TEST(Meshopt, CompressedGltfReadsAsTheMeshItEncodes) {
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(10.0, 3);
    writeMeshopt(encode(m, false, 1.0), false, 1.0, dir / "m.gltf");
    const TriangleMesh read = readMesh(dir / "m.gltf");
    ASSERT_EQ(read.triangles.size(), m.triangles.size());
    // The index codec keeps the triangles' order and orientation, not their first corners.
    auto corner = [](const TriangleMesh& mesh, std::size_t t, int k) {
        return Vec3d(openvdb::Vec3f(mesh.positions[mesh.triangles[t][k % 3]]));
    };
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        int rotation = 0;
        while (rotation < 3 && corner(read, t, rotation) != corner(m, t, 0)) ++rotation;
        ASSERT_LT(rotation, 3) << "triangle " << t;
        for (int k = 1; k < 3; ++k)
            EXPECT_EQ(corner(read, t, rotation + k), corner(m, t, k)) << "triangle " << t;
    }
    EXPECT_NEAR(test::meshVolume(read) / test::meshVolume(m), 1.0, 1e-6);
}

TEST(Meshopt, QuantizedPositionsAreScaledByTheirNode) {
    // KHR_mesh_quantization: 16-bit normalized positions, the node's scale restoring the size.
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(10.0, 3);
    writeMeshopt(encode(m, true, 10.0), true, 10.0, dir / "q.gltf");
    const TriangleMesh read = readMesh(dir / "q.gltf");
    ASSERT_EQ(read.positions.size(), m.positions.size());
    double worst = 0.0;
    for (std::size_t v = 0; v < m.positions.size(); ++v)
        worst = std::max(worst, (read.positions[v] - m.positions[v]).length());
    EXPECT_LT(worst, 10.0 / 32767.0);  // half a step on each axis
    EXPECT_GT(worst, 0.0);             // quantized, not copied
}

TEST(Meshopt, CorruptOrLyingViewsAreRefusedByName) {
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(10.0, 3);
    Encoded e = encode(m, false, 1.0);
    e.vertices[0] ^= 0xff;  // the codec's header byte
    writeMeshopt(e, false, 1.0, dir / "bad.gltf");
    EXPECT_NE(readError(dir / "bad.gltf")
                  .find("bad.gltf: buffer view 0: EXT_meshopt_compression data does not decode"),
              std::string::npos)
        << readError(dir / "bad.gltf");
    // A count the compressed bytes cannot hold is refused before anything is allocated.
    writeMeshopt(encode(m, false, 1.0), false, 1.0, dir / "lie.gltf", std::size_t(1) << 30);
    EXPECT_NE(readError(dir / "lie.gltf").find("more than its"), std::string::npos)
        << readError(dir / "lie.gltf");
}

}  // namespace
}  // namespace volt
