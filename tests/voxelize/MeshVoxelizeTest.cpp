// Voxelizing meshes: enclosed volumes against the meshes' exact volumes, robustness on broken
// meshes, and every reader on real files.
#include "TempDir.h"
#include "support/IsoVolume.h"
#include "support/ReadError.h"
#include "support/TestImages.h"
#include "support/TestMeshes.h"
#include "volume/VolumeFile.h"
#include "mesh/MeshReader.h"
#include "mesh/MeshRepair.h"
#include "voxelize/VoxelizeMesh.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <random>

namespace volt {
namespace {

using openvdb::Vec3d;
using openvdb::Vec3I;
using test::readError;

double voxelizedVolume(const TriangleMesh& mesh, int resolution = 128) {
    initializeOpenVDB();
    VoxelizeSettings s;
    s.resolution = resolution;
    return test::isoVolume(*voxelizeMesh(mesh, s, "test").density);
}

TEST(MeshVolume, IcosphereWithinHalfAPercent) {
    const TriangleMesh m = test::icosphere(10.0, 4);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.005);
}

TEST(MeshVolume, TorusWithinHalfAPercent) {
    const TriangleMesh m = test::torusMesh(10.0, 4.0, 96, 48);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.005);
}

TEST(MeshVolume, CubeWithAHoleWithinHalfAPercent) {
    const TriangleMesh m = test::cubeWithHole(5.0);
    ASSERT_NEAR(test::meshVolume(m), 6.0 * 125.0, 1e-9);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.005);
}

TEST(MeshRobustness, PunchedHoleGivesNearlyTheClosedSolid) {
    TriangleMesh m = test::icosphere(10.0, 4);
    const double closed = test::meshVolume(m);
    // Remove the cap around +y: about 2% of the triangles.
    std::vector<Vec3I> kept;
    for (const Vec3I& t : m.triangles)
        if ((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]])[1] / 3.0 < 9.7) kept.push_back(t);
    ASSERT_LT(kept.size(), m.triangles.size() * 0.99);
    m.triangles = kept;
    EXPECT_NEAR(voxelizedVolume(m) / closed, 1.0, 0.01);
}

TEST(MeshRobustness, FlippedAndDuplicatedFacesAndInsideOutMeshes) {
    const TriangleMesh closed = test::icosphere(10.0, 3);
    const double exact = test::meshVolume(closed);
    TriangleMesh broken = closed;
    std::mt19937 rng(5);
    for (Vec3I& t : broken.triangles)
        if (rng() % 10 == 0) std::swap(t[1], t[2]);  // 10% flipped
    const std::size_t n = broken.triangles.size();
    for (std::size_t i = 0; i < n; i += 7) broken.triangles.push_back(broken.triangles[i]);  // duplicates
    RepairReport report;
    repairForSolid(broken, {}, &report);
    EXPECT_GT(report.duplicates, 0u);
    EXPECT_GT(report.reoriented, 0u);
    EXPECT_NEAR(voxelizedVolume(broken) / exact, 1.0, 0.005);

    TriangleMesh insideOut = closed;
    for (Vec3I& t : insideOut.triangles) std::swap(t[1], t[2]);
    EXPECT_NEAR(voxelizedVolume(insideOut) / exact, 1.0, 0.005);
}

TEST(MeshRobustness, OverlappingAndSeparateComponentsUnite) {
    // Two overlapping spheres and a third apart: the solid is their union.
    TriangleMesh m = test::icosphere(6.0, 4);
    const TriangleMesh one = m;
    auto append = [&](const Vec3d& offset) {
        const unsigned base = static_cast<unsigned>(m.positions.size());
        for (const Vec3d& p : one.positions) m.positions.push_back(p + offset);
        for (const Vec3I& t : one.triangles) m.triangles.emplace_back(t[0] + base, t[1] + base, t[2] + base);
    };
    append(Vec3d(6.0, 0.0, 0.0));
    append(Vec3d(-20.0, 0.0, 0.0));
    const double sphere = test::meshVolume(one);
    // Two spheres of radius r at distance d overlap in a lens of pi (4r + d)(2r - d)^2 / 12;
    // scaled by the polyhedron's own volume for its faceting.
    const double r = 6.0, d = 6.0, ball = 4.0 / 3.0 * M_PI * r * r * r;
    const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0 * sphere / ball;
    EXPECT_NEAR(voxelizedVolume(m, 192) / (3 * sphere - lens), 1.0, 0.01);
}

TEST(MeshRobustness, CavityStaysHollow) {
    // An outer sphere with an inward-facing inner sphere: a hollow shell, not a filled ball.
    TriangleMesh m = test::icosphere(10.0, 4);
    const TriangleMesh inner = test::icosphere(6.0, 4);
    const unsigned base = static_cast<unsigned>(m.positions.size());
    m.positions.insert(m.positions.end(), inner.positions.begin(), inner.positions.end());
    for (const Vec3I& t : inner.triangles) m.triangles.emplace_back(t[0] + base, t[2] + base, t[1] + base);
    EXPECT_NEAR(voxelizedVolume(m) / test::meshVolume(m), 1.0, 0.01);
}

TEST(MeshReaders, EveryFormatGivesTheSameSolid) {
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(10.0, 3);
    test::writeObj(m, dir / "s.obj");
    test::writeStl(m, dir / "s.stl");
    test::writeOff(m, dir / "s.off");
    test::writePly(m, std::vector<std::array<int, 3>>(m.positions.size(), {255, 128, 0}), dir / "s.ply");
    test::writeGltf(m, Vec3d(100.0, 0.0, 0.0), {1.0, 0.5, 0.25, 1.0}, dir / "s.gltf");
    const double exact = test::meshVolume(m);
    for (const char* name : {"s.obj", "s.stl", "s.off", "s.ply", "s.gltf"}) {
        const TriangleMesh read = readMesh(dir / name);
        EXPECT_EQ(read.triangles.size(), m.triangles.size()) << name;
        EXPECT_NEAR(test::meshVolume(read) / exact, 1.0, 1e-6) << name;
    }
    // glTF: the node's translation is applied; PLY: byte colors are sRGB.
    const TriangleMesh gltf = readMesh(dir / "s.gltf");
    EXPECT_NEAR(gltf.bounds().min()[0], 90.0, 1e-4);
    EXPECT_NEAR(gltf.colorAt(0, 0.3, 0.3)[1], 0.5, 1e-6);
    const TriangleMesh ply = readMesh(dir / "s.ply");
    EXPECT_NEAR(ply.colorAt(0, 0.3, 0.3)[1], std::pow((128 / 255.0 + 0.055) / 1.055, 2.4), 1e-5);
}

TEST(MeshReaders, GltfOneAndRequiredExtensionsAreNamed) {
    test::TempDir dir;
    const auto old =
        dir.write("old.gltf", R"({"asset": {"version": "1.0"}, "meshes": {"box": {"primitives": []}}})");
    EXPECT_EQ(readError(old), old.string() +
                                  ": glTF 1.0 is not read; Volt reads glTF 2.0 (convert the file, say with "
                                  "`assimp export old.gltf out.glb`)");
    const auto instanced = dir.write(
        "instanced.gltf", R"({"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_mesh_gpu_instancing"],
        "extensionsRequired": ["KHR_materials_unlit", "KHR_draco_mesh_compression", "EXT_meshopt_compression",
        "KHR_mesh_quantization", "KHR_texture_transform", "EXT_mesh_gpu_instancing"], "meshes": []})");
    EXPECT_EQ(readError(instanced), instanced.string() +
                                        ": the file requires the glTF extension 'EXT_mesh_gpu_instancing', "
                                        "which Volt does not read");
    std::string glb1 = "glTF";
    glb1 += std::string("\x01\x00\x00\x00\x40\x00\x00\x00\x20\x00\x00\x00\x00\x00\x00\x00", 16) +
            std::string(44, ' ');
    const auto oldBinary = dir.write("old.glb", glb1);
    EXPECT_EQ(readError(oldBinary).find(oldBinary.string() + ": glTF 1.0 is not read"), 0u)
        << readError(oldBinary);
}

// assimp-testmodels' engine, Draco-compressed and not: the same solid, up to Draco's
// quantization of the positions (within half a unit of the engine's 770).
TEST(MeshReaders, DracoCompressedGltfGivesTheUncompressedSolid) {
    const std::filesystem::path models = "/usr/share/assimp/models/glTF2";
    const TriangleMesh draco = readMesh(models / "draco" / "2CylinderEngine.gltf");
    const TriangleMesh plain = readMesh(models / "2CylinderEngine-glTF-Binary" / "2CylinderEngine.glb");
    EXPECT_EQ(draco.triangles.size(), 110336u);  // the plain file's, less its 11,160 degenerate ones
    EXPECT_EQ(plain.triangles.size(), 121496u);
    for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(draco.bounds().min()[a], plain.bounds().min()[a], 0.5);
        EXPECT_NEAR(draco.bounds().max()[a], plain.bounds().max()[a], 0.5);
    }
    initializeOpenVDB();
    VoxelizeSettings s;
    s.voxelSize = 6.0;
    const double a = test::isoVolume(*voxelizeMesh(draco, s, "draco").density);
    const double b = test::isoVolume(*voxelizeMesh(plain, s, "plain").density);
    EXPECT_NEAR(a / b, 1.0, 0.005);
}

TEST(MeshReaders, BinaryGlbWithEmbeddedBuffer) {
    // tinygltf's own writer turns the .gltf into a .glb with its buffer inside.
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(5.0, 2);
    test::writeGltf(m, Vec3d(0.0, 7.0, 0.0), {0.2, 0.4, 0.6, 1.0}, dir / "s.gltf");
    tinygltf::TinyGLTF io;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(io.LoadASCIIFromFile(&model, &err, &warn, (dir / "s.gltf").string())) << err;
    ASSERT_TRUE(io.WriteGltfSceneToFile(&model, (dir / "s.glb").string(), true, true, false, true));
    std::filesystem::remove(dir / "s.bin");
    const TriangleMesh glb = readMesh(dir / "s.glb");
    EXPECT_EQ(glb.triangles.size(), m.triangles.size());
    EXPECT_NEAR(glb.bounds().min()[1], 2.0, 1e-4);
    EXPECT_NEAR(glb.colorAt(0, 0.2, 0.2)[2], 0.6, 1e-6);
}

TEST(MeshReaders, GltfBaseColorTextureExternalAndEmbedded) {
    test::TempDir dir;
    const TriangleMesh m = test::icosphere(5.0, 1);
    test::writeGltf(m, Vec3d(0.0), {1.0, 0.5, 1.0, 1.0}, dir / "s.gltf");
    ASSERT_TRUE(test::writeRedGreenTexture(dir / "tex.png"));  // red | green, sRGB bytes

    tinygltf::TinyGLTF io;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(io.LoadASCIIFromFile(&model, &err, &warn, (dir / "s.gltf").string())) << err;
    // Every vertex at u = 0.75, the green texel's center.
    tinygltf::Buffer& buffer = model.buffers[0];
    const std::size_t offset = buffer.data.size();
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (float f : {0.75f, 0.5f}) {
            const auto* b = reinterpret_cast<const unsigned char*>(&f);
            buffer.data.insert(buffer.data.end(), b, b + 4);
        }
    tinygltf::BufferView view;
    view.buffer = 0, view.byteOffset = offset, view.byteLength = m.positions.size() * 8;
    model.bufferViews.push_back(view);
    tinygltf::Accessor uv;
    uv.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    uv.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT, uv.type = TINYGLTF_TYPE_VEC2,
    uv.count = m.positions.size();
    model.accessors.push_back(uv);
    model.meshes[0].primitives[0].attributes["TEXCOORD_0"] = static_cast<int>(model.accessors.size() - 1);
    tinygltf::Image image;
    image.uri = "tex.png";
    model.images.push_back(image);
    tinygltf::Texture texture;
    texture.source = 0;
    model.textures.push_back(texture);
    model.materials[0].pbrMetallicRoughness.baseColorTexture.index = 0;
    buffer.uri = "s2.bin";
    ASSERT_TRUE(io.WriteGltfSceneToFile(&model, (dir / "s2.gltf").string(), false, false, false, false));
    ASSERT_TRUE(io.WriteGltfSceneToFile(&model, (dir / "s2.glb").string(), true, true, false, true));

    for (const char* name : {"s2.gltf", "s2.glb"}) {
        const TriangleMesh read = readMesh(dir / name);
        const openvdb::Vec3s c = read.colorAt(0, 0.3, 0.3);  // factor (1, 0.5, 1) x green
        EXPECT_NEAR(c[0], 0.0, 1e-6) << name;
        EXPECT_NEAR(c[1], 0.5, 1e-6) << name;
        EXPECT_NEAR(c[2], 0.0, 1e-6) << name;
    }
    // KHR_texture_transform (gltfpack's way of undoing quantized UVs): u = 0.5 * 0.75 - 0.125
    // is the red texel's center.
    using tinygltf::Value;
    model.materials[0].pbrMetallicRoughness.baseColorTexture.extensions["KHR_texture_transform"] =
        Value(Value::Object{{"offset", Value(Value::Array{Value(-0.125), Value(0.0)})},
                            {"scale", Value(Value::Array{Value(0.5), Value(1.0)})}});
    model.extensionsUsed = model.extensionsRequired = {"KHR_texture_transform"};
    buffer.uri = "s3.bin";
    ASSERT_TRUE(io.WriteGltfSceneToFile(&model, (dir / "s3.gltf").string(), false, false, false, false));
    const openvdb::Vec3s moved = readMesh(dir / "s3.gltf").colorAt(0, 0.3, 0.3);  // factor x red
    EXPECT_NEAR(moved[0], 1.0, 1e-6);
    EXPECT_NEAR(moved[1], 0.0, 1e-6);
}

}  // namespace
}  // namespace volt
