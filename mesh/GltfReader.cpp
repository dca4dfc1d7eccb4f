// glTF 2.0 (.gltf and .glb) through tinygltf. Its image-loader callback hands every image's
// bytes, external or embedded, to OpenImageIO.
#include "mesh/MeshReader.h"
#include "util/WholeFile.h"

#include "util/ColorSpace.h"
#include "util/ImageFiles.h"
#include "util/InputChecks.h"
#include "util/Plugin.h"
#include "util/Progress.h"
#include "mesh/GltfPlugin.h"
#include "mesh/MeshoptViews.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <cstring>
#include <fstream>

namespace volt {
namespace fs = std::filesystem;

const GltfPlugin& gltfPlugin() {
    static const GltfPlugin& p = [] {
        void* lib = loadPlugin("libvolt_gltf.so", "the glTF reader and writer");
        return *reinterpret_cast<decltype(&volt_gltf_plugin)>(
            pluginFunction(lib, "libvolt_gltf.so", "volt_gltf_plugin"))();
    }();
    return p;
}

namespace {

using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 m{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
    return m;
}

Mat4 localMatrix(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        Mat4 m;
        std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
        return m;
    }
    const std::vector<double> t =
        node.translation.size() == 3 ? node.translation : std::vector<double>{0, 0, 0};
    const std::vector<double> q = node.rotation.size() == 4 ? node.rotation : std::vector<double>{0, 0, 0, 1};
    const std::vector<double> s = node.scale.size() == 3 ? node.scale : std::vector<double>{1, 1, 1};
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[9] = {
        1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),       // column 0
        2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),       // column 1
        2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};  // column 2
    Mat4 m{};
    for (int c = 0; c < 3; ++c)
        for (int row = 0; row < 3; ++row) m[c * 4 + row] = r[c * 3 + row] * s[c];
    m[12] = t[0], m[13] = t[1], m[14] = t[2], m[15] = 1.0;
    return m;
}

class Reader {
public:
    Reader(const fs::path& path, const tinygltf::Model& model,
           std::map<int, std::shared_ptr<const Texture>>& embedded, const MeshReadOptions& options)
        : path_(path), model_(model), embedded_(embedded), options_(options) {
        checkReferences();
        decodeMeshoptViews();
    }

    TriangleMesh read() {
        if (!model_.scenes.empty()) {
            const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            for (int n : item(model_.scenes, scene, "scene").nodes) node(n, identity(), 0);
        } else {
            for (std::size_t m = 0; m < model_.meshes.size(); ++m) mesh(static_cast<int>(m), identity());
        }
        if (!anyColor_) mesh_.colors.clear();
        if (!anyUv_) mesh_.uvs.clear();
        if (mesh_.materials.empty()) mesh_.materialOfTriangle.clear();
        return std::move(mesh_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw MeshError(path_.string() + ": " + what); }

    // Every index in the file names an entry that exists - those of parts Volt does not read
    // too (cameras, skins, animations, normals, other textures): a file that refers to what it
    // lacks is broken, whatever part of it is used. Absent references are -1.
    void checkReferences() const {
        auto check = [&](int index, std::size_t size, const std::string& who, const char* what, bool required) {
            if (index == -1 && !required) return;
            if (index < 0 || std::size_t(index) >= size)
                fail(who + " refers to " + what + " " + std::to_string(index) + " of " + std::to_string(size));
        };
        const tinygltf::Model& m = model_;
        auto named = [](const char* kind, std::size_t i) { return std::string(kind) + " " + std::to_string(i); };
        for (std::size_t i = 0; i < m.accessors.size(); ++i) {
            const tinygltf::Accessor& a = m.accessors[i];
            check(a.bufferView, m.bufferViews.size(), named("accessor", i), "buffer view", false);
            if (a.sparse.isSparse) {
                check(a.sparse.indices.bufferView, m.bufferViews.size(), named("accessor", i) + "'s sparse indices",
                      "buffer view", true);
                check(a.sparse.values.bufferView, m.bufferViews.size(), named("accessor", i) + "'s sparse values",
                      "buffer view", true);
                if (a.sparse.count < 1 || std::size_t(a.sparse.count) > a.count)
                    fail(named("accessor", i) + " replaces " + std::to_string(a.sparse.count) + " of its " +
                         std::to_string(a.count) + " elements sparsely");
            }
        }
        for (std::size_t i = 0; i < m.bufferViews.size(); ++i)
            check(m.bufferViews[i].buffer, m.buffers.size(), named("buffer view", i), "buffer", true);
        for (std::size_t i = 0; i < m.images.size(); ++i)
            check(m.images[i].bufferView, m.bufferViews.size(), named("image", i), "buffer view", false);
        for (std::size_t i = 0; i < m.textures.size(); ++i) {
            check(m.textures[i].source, m.images.size(), named("texture", i), "image", false);
            check(m.textures[i].sampler, m.samplers.size(), named("texture", i), "sampler", false);
        }
        for (std::size_t i = 0; i < m.materials.size(); ++i) {
            const tinygltf::Material& mat = m.materials[i];
            for (const int t : {mat.pbrMetallicRoughness.baseColorTexture.index,
                                mat.pbrMetallicRoughness.metallicRoughnessTexture.index, mat.normalTexture.index,
                                mat.occlusionTexture.index, mat.emissiveTexture.index})
                check(t, m.textures.size(), named("material", i), "texture", false);
        }
        for (std::size_t i = 0; i < m.meshes.size(); ++i)
            for (const tinygltf::Primitive& prim : m.meshes[i].primitives) {
                const std::string who = named("mesh", i);
                for (const auto& [name, accessor] : prim.attributes)
                    check(accessor, m.accessors.size(), who + "'s " + printable(name), "accessor", true);
                for (const auto& target : prim.targets)
                    for (const auto& [name, accessor] : target)
                        check(accessor, m.accessors.size(), who + "'s morph target " + printable(name), "accessor",
                              true);
                check(prim.indices, m.accessors.size(), who + "'s indices", "accessor", false);
                check(prim.material, m.materials.size(), who, "material", false);
            }
        for (std::size_t i = 0; i < m.nodes.size(); ++i) {
            const tinygltf::Node& n = m.nodes[i];
            for (const int child : n.children) check(child, m.nodes.size(), named("node", i), "child node", true);
            check(n.mesh, m.meshes.size(), named("node", i), "mesh", false);
            check(n.camera, m.cameras.size(), named("node", i), "camera", false);
            check(n.skin, m.skins.size(), named("node", i), "skin", false);
        }
        for (std::size_t i = 0; i < m.skins.size(); ++i) {
            for (const int joint : m.skins[i].joints) check(joint, m.nodes.size(), named("skin", i), "joint node", true);
            check(m.skins[i].inverseBindMatrices, m.accessors.size(), named("skin", i), "accessor", false);
            check(m.skins[i].skeleton, m.nodes.size(), named("skin", i), "skeleton node", false);
        }
        for (std::size_t i = 0; i < m.animations.size(); ++i) {
            const tinygltf::Animation& an = m.animations[i];
            for (const tinygltf::AnimationSampler& sampler : an.samplers) {
                check(sampler.input, m.accessors.size(), named("animation", i) + "'s sampler", "accessor", true);
                check(sampler.output, m.accessors.size(), named("animation", i) + "'s sampler", "accessor", true);
            }
            for (const tinygltf::AnimationChannel& channel : an.channels) {
                check(channel.sampler, an.samplers.size(), named("animation", i) + "'s channel", "sampler", true);
                check(channel.target_node, m.nodes.size(), named("animation", i) + "'s channel", "node", false);
            }
        }
        for (std::size_t i = 0; i < m.scenes.size(); ++i)
            for (const int n : m.scenes[i].nodes) check(n, m.nodes.size(), named("scene", i), "node", true);
        check(m.defaultScene, m.scenes.size(), "the file's scene", "scene", false);
        // The nodes form trees (glTF requires it): a node listed twice as a child would be read
        // once for every path to it, 2^22 times after 22 levels of 2 KB.
        std::vector<int> parent(m.nodes.size(), -1);
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            for (const int child : m.nodes[i].children) {
                if (parent[std::size_t(child)] >= 0)
                    fail("node " + std::to_string(child) + " is a child of node " +
                         std::to_string(parent[std::size_t(child)]) + " and of node " + std::to_string(i) +
                         " (glTF's nodes form trees)");
                parent[std::size_t(child)] = int(i);
            }
        for (std::size_t i = 0; i < m.scenes.size(); ++i) {
            std::vector<char> listed(m.nodes.size(), 0);
            for (const int n : m.scenes[i].nodes) {
                if (listed[std::size_t(n)]++)
                    fail(named("scene", i) + " lists node " + std::to_string(n) + " twice");
                if (parent[std::size_t(n)] >= 0)
                    fail(named("scene", i) + " lists node " + std::to_string(n) + ", a child of node " +
                         std::to_string(parent[std::size_t(n)]) + ", as a root");
            }
        }
    }

    // Entry `index` of one of the model's arrays, or an error naming what refers to a missing one.
    template <typename T>
    const T& item(const std::vector<T>& list, int index, const char* what) const {
        if (index < 0 || std::size_t(index) >= list.size())
            fail(std::string(what) + " " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(list.size()) + ")");
        return list[std::size_t(index)];
    }

    // An accessor whose every element lies inside its buffer view, and the view inside its buffer.
    struct Span {
        const unsigned char* data;
        std::size_t stride;
        int components, size;
    };
    Span span(const tinygltf::Accessor& a, int components) const {
        const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
        if (components < 1 || size < 1) fail("an accessor has an unknown type");
        const tinygltf::BufferView& view = item(model_.bufferViews, a.bufferView, "buffer view");
        const auto [bytes, length] = viewBytes(a.bufferView);
        const std::size_t element = std::size_t(components) * std::size_t(size);
        const std::size_t stride = view.byteStride ? view.byteStride : element;
        const double last = double(a.byteOffset) + double(stride) * (double(a.count) - 1.0) + double(element);
        if (a.count > 0 && last > double(length))
            fail("an accessor of " + std::to_string(a.count) +
                 " elements reaches past the end of its buffer view");
        return {bytes + a.byteOffset, stride, components, size};
    }
    // A buffer view's bytes: decoded, when EXT_meshopt_compression compressed them.
    std::pair<const unsigned char*, std::size_t> viewBytes(int index) const {
        if (const auto it = decoded_.find(index); it != decoded_.end())
            return {it->second.data(), it->second.size()};
        const tinygltf::BufferView& view = item(model_.bufferViews, index, "buffer view");
        const tinygltf::Buffer& buffer = item(model_.buffers, view.buffer, "buffer");
        if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
            fail("buffer view " + std::to_string(index) + " (" + std::to_string(view.byteLength) +
                 " bytes at " + std::to_string(view.byteOffset) + ") reaches past the end of its " +
                 std::to_string(buffer.data.size()) + "-byte buffer");
        return {buffer.data.data() + view.byteOffset, view.byteLength};
    }
    // EXT_meshopt_compression: the view's extension names the compressed bytes, in another
    // buffer; the view's own buffer is a placeholder (withPlaceholders).
    void decodeMeshoptViews() {
        for (std::size_t i = 0; i < model_.bufferViews.size(); ++i) {
            const auto ext = model_.bufferViews[i].extensions.find("EXT_meshopt_compression");
            if (ext == model_.bufferViews[i].extensions.end()) continue;
            const tinygltf::Value& e = ext->second;
            auto number = [&](const char* key, bool required) -> std::size_t {
                const tinygltf::Value& v = e.Get(key);
                if (!v.IsNumber()) {
                    if (required)
                        fail("buffer view " + std::to_string(i) + "'s EXT_meshopt_compression has no " + key);
                    return 0;
                }
                const double d = v.GetNumberAsDouble();
                if (!(d >= 0.0 && d < 9.0e15))
                    fail("buffer view " + std::to_string(i) + "'s EXT_meshopt_compression " + key +
                         " is not a count");
                return std::size_t(d);
            };
            auto text = [&](const char* key, const char* otherwise) {
                const tinygltf::Value& v = e.Get(key);
                return v.IsString() ? v.Get<std::string>() : std::string(otherwise);
            };
            const std::size_t source = number("buffer", true), offset = number("byteOffset", false),
                              length = number("byteLength", true);
            const tinygltf::Buffer& buffer =
                item(model_.buffers, int(std::min<std::size_t>(source, 1u << 30)), "buffer");
            if (offset > buffer.data.size() || length > buffer.data.size() - offset)
                fail("buffer view " + std::to_string(i) + "'s compressed bytes (" + std::to_string(length) +
                     " at " + std::to_string(offset) + ") reach past the end of its " +
                     std::to_string(buffer.data.size()) + "-byte buffer");
            try {
                decoded_[int(i)] =
                    decodeMeshopt({buffer.data.data() + offset, length, number("count", true),
                                   number("byteStride", true), text("mode", ""), text("filter", "NONE")});
            } catch (const std::runtime_error& err) {
                fail("buffer view " + std::to_string(i) + ": " + err.what());
            }
        }
    }
    static Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

    void node(int index, const Mat4& parent, int depth) {
        if (index < 0 || index >= static_cast<int>(model_.nodes.size()))
            fail("a scene refers to a missing node");
        if (depth > 256) fail("the node hierarchy is cyclic or too deep");
        const tinygltf::Node& n = model_.nodes[index];
        const Mat4 world = multiply(parent, localMatrix(n));
        for (double x : world)
            if (!std::isfinite(x)) fail("node " + std::to_string(index) + "'s transform is not finite");
        if (n.mesh >= 0) mesh(n.mesh, world);
        for (int child : n.children) node(child, world, depth + 1);
    }

    // Element i of an accessor as up to 4 floats. Integers (KHR_mesh_quantization's positions
    // and texture coordinates, colors) are taken as they are unless normalized: then unsigned
    // ones map to [0, 1] and signed ones to [-1, 1]. Colors are normalized by definition.
    std::array<float, 4> element(const tinygltf::Accessor& a, std::size_t i, bool normalized) const {
        const Span s = span(a, tinygltf::GetNumComponentsInType(a.type));
        std::array<float, 4> out{0, 0, 0, 1};
        const unsigned char* p = s.data + i * s.stride;
        for (int c = 0; c < std::min(s.components, 4); ++c) {
            switch (a.componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                float f;
                std::memcpy(&f, p + c * 4, 4);
                if (!std::isfinite(f)) fail("an accessor holds a value that is not a finite number");
                out[c] = f;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[c] = normalized ? p[c] / 255.0f : p[c]; break;
            case TINYGLTF_COMPONENT_TYPE_BYTE: {
                const auto b = static_cast<std::int8_t>(p[c]);
                out[c] = normalized ? std::max(b / 127.0f, -1.0f) : b;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t u;
                std::memcpy(&u, p + c * 2, 2);
                out[c] = normalized ? u / 65535.0f : u;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_SHORT: {
                std::int16_t v;
                std::memcpy(&v, p + c * 2, 2);
                out[c] = normalized ? std::max(v / 32767.0f, -1.0f) : v;
                break;
            }
            default: fail("unsupported accessor component type " + std::to_string(a.componentType));
            }
        }
        return out;
    }

    std::size_t indexAt(const tinygltf::Accessor& a, std::size_t i) const {
        const Span s = span(a, 1);
        const unsigned char* p = s.data + i * s.stride;
        switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            return u;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            return u;
        }
        default: fail("unsupported index type " + std::to_string(a.componentType));
        }
    }

    const tinygltf::Accessor* attribute(const tinygltf::Primitive& prim, const std::string& name) const {
        const auto it = prim.attributes.find(name);
        if (it == prim.attributes.end()) return nullptr;
        const tinygltf::Accessor& a = item(model_.accessors, it->second, "accessor");
        if (a.sparse.isSparse)
            fail("attribute " + name + "'s accessor " + std::to_string(it->second) +
                 " is sparse, which Volt does not read (its replaced elements would be lost)");
        if (a.bufferView < 0) fail("attribute " + name + " has no buffer view");
        span(a, tinygltf::GetNumComponentsInType(a.type));
        return &a;
    }

    int material(int index) {
        if (index < 0) return -1;
        if (auto it = materials_.find(index); it != materials_.end()) return it->second;
        const tinygltf::Material& m = item(model_.materials, index, "material");
        MeshMaterial mat;
        const auto& f = m.pbrMetallicRoughness.baseColorFactor;
        if (f.size() >= 3) mat.baseColor = openvdb::Vec3s(float(f[0]), float(f[1]), float(f[2]));
        const int tex = m.pbrMetallicRoughness.baseColorTexture.index;
        if (tex >= 0 && options_.textures) {
            const int source = item(model_.textures, tex, "texture").source;
            if (source >= 0) {
                const tinygltf::Image& image = item(model_.images, source, "image");
                // tinygltf decoded what it found; a name it did not find may be a Windows one.
                if (auto e = embedded_.find(source); e != embedded_.end())
                    mat.texture = e->second;
                else if (!image.uri.empty())
                    mat.texture = loadTextureOrWarn(texturePath(path_.parent_path(), image.uri),
                                                    path_.string() + ": image " + std::to_string(source));
            }
        }
        const int id = static_cast<int>(mesh_.materials.size());
        mesh_.materials.push_back(mat);
        materials_[index] = id;
        return id;
    }

    // Which texture coordinates the base color texture takes, and how they are moved
    // (KHR_texture_transform, as gltfpack writes to undo its quantization of them).
    struct UvTransform {
        int set = 0;
        float m[6] = {1, 0, 0, 0, 1, 0};  // u' = m0 u + m1 v + m2, v' = m3 u + m4 v + m5
        openvdb::Vec2f operator()(const openvdb::Vec2f& uv) const {
            return {m[0] * uv[0] + m[1] * uv[1] + m[2], m[3] * uv[0] + m[4] * uv[1] + m[5]};
        }
    };
    UvTransform baseColorUvs(int materialIndex) const {
        UvTransform t;
        if (materialIndex < 0) return t;
        const tinygltf::TextureInfo& info =
            item(model_.materials, materialIndex, "material").pbrMetallicRoughness.baseColorTexture;
        t.set = info.texCoord;
        const auto ext = info.extensions.find("KHR_texture_transform");
        if (ext == info.extensions.end()) return t;
        auto numbers = [&](const char* key, std::vector<double> otherwise) {
            const tinygltf::Value& v = ext->second.Get(key);
            if (v.IsNumber()) return std::vector<double>{v.GetNumberAsDouble()};
            if (!v.IsArray()) return otherwise;
            std::vector<double> out;
            for (std::size_t i = 0; i < v.ArrayLen(); ++i)
                out.push_back(v.Get(int(i)).IsNumber() ? v.Get(int(i)).GetNumberAsDouble() : 0.0);
            return out.size() == otherwise.size() ? out : otherwise;
        };
        const auto offset = numbers("offset", {0, 0}), scale = numbers("scale", {1, 1}),
                   rotation = numbers("rotation", {0});
        for (double x : {offset[0], offset[1], scale[0], scale[1], rotation[0]})
            if (!std::isfinite(x))
                fail("material " + std::to_string(materialIndex) + "'s KHR_texture_transform is not finite");
        if (const tinygltf::Value& set = ext->second.Get("texCoord"); set.IsNumber())
            t.set = set.GetNumberAsInt();
        // The extension's matrix: translation * rotation * scale, rotating by -rotation.
        const double c = std::cos(rotation[0]), sn = std::sin(rotation[0]);
        const double m[6] = {c * scale[0], sn * scale[1], offset[0], -sn * scale[0], c * scale[1], offset[1]};
        for (int i = 0; i < 6; ++i) t.m[i] = float(m[i]);
        return t;
    }

    // One primitive's vertices and corners, from its accessors or from its Draco data.
    struct Primitive {
        std::vector<std::array<float, 3>> positions;
        std::vector<std::size_t> corners;
        std::vector<openvdb::Vec2f> uvs;     ///< per vertex, or empty
        std::vector<openvdb::Vec3s> colors;  ///< per vertex, or empty
    };

    Primitive fromAccessors(const tinygltf::Primitive& prim, int uvSet) const {
        Primitive out;
        const tinygltf::Accessor* pos = attribute(prim, "POSITION");
        if (!pos) fail("a primitive has no POSITION attribute");
        for (std::size_t i = 0; i < pos->count; ++i) {
            const auto p = element(*pos, i, pos->normalized);
            out.positions.push_back({p[0], p[1], p[2]});
        }
        if (prim.indices >= 0) {
            const tinygltf::Accessor& ia = item(model_.accessors, prim.indices, "accessor");
            if (ia.bufferView < 0) fail("an index accessor has no buffer view");
            span(ia, 1);
            for (std::size_t i = 0; i < ia.count; ++i) out.corners.push_back(indexAt(ia, i));
        } else {
            for (std::size_t i = 0; i < pos->count; ++i) out.corners.push_back(i);
        }
        if (const tinygltf::Accessor* uv = attribute(prim, "TEXCOORD_" + std::to_string(uvSet)))
            for (std::size_t i = 0; i < pos->count; ++i) {
                const auto t = element(*uv, i, uv->normalized);
                out.uvs.emplace_back(t[0], t[1]);
            }
        if (const tinygltf::Accessor* color = attribute(prim, "COLOR_0"))
            for (std::size_t i = 0; i < pos->count; ++i) {
                const auto c = element(*color, i, true);
                out.colors.emplace_back(c[0], c[1], c[2]);
            }
        return out;
    }

    // KHR_draco_mesh_compression: the buffer view holds the compressed mesh, and the
    // extension's attributes map glTF's names to Draco's unique ids.
    Primitive fromDraco(const tinygltf::Primitive& prim, const tinygltf::Value& ext, int uvSet) const {
        const tinygltf::Value& view = ext.Get("bufferView");
        const tinygltf::Value& names = ext.Get("attributes");
        if (!view.IsNumber() || !names.IsObject())
            fail("a KHR_draco_mesh_compression primitive lacks its bufferView or attributes");
        auto id = [&](const std::string& name) {
            const tinygltf::Value& v = names.Get(name);
            return v.IsNumber() ? v.GetNumberAsInt() : -1;
        };
        const int index = view.GetNumberAsInt();
        const tinygltf::BufferView& bv = item(model_.bufferViews, index, "buffer view");
        const tinygltf::Buffer& buffer = item(model_.buffers, bv.buffer, "buffer");
        if (bv.byteOffset > buffer.data.size() || bv.byteLength > buffer.data.size() - bv.byteOffset)
            fail("buffer view " + std::to_string(index) + " reaches past the end of its buffer");
        if (id("POSITION") < 0) fail("a KHR_draco_mesh_compression primitive has no POSITION attribute");
        DracoMesh d;
        try {
            d = gltfPlugin().decodeDraco(buffer.data.data() + bv.byteOffset, bv.byteLength,
                                     {id("POSITION"), id("TEXCOORD_" + std::to_string(uvSet)), id("COLOR_0")});
        } catch (const std::runtime_error& e) {
            fail(std::string("buffer view ") + std::to_string(index) + ": " + plain(e.what(), 200));
        }
        // The accessors say what the compressed data holds: counts that disagree are a broken
        // file, whichever is right.
        if (const auto declared = prim.attributes.find("POSITION"); declared != prim.attributes.end()) {
            const std::size_t n = item(model_.accessors, declared->second, "accessor").count;
            if (n != d.positions.size())
                fail("accessor " + std::to_string(declared->second) + " declares " + std::to_string(n) +
                     " positions; its Draco data holds " + std::to_string(d.positions.size()));
        }
        if (prim.indices >= 0 && item(model_.accessors, prim.indices, "accessor").count != d.corners.size())
            fail("accessor " + std::to_string(prim.indices) + " declares " +
                 std::to_string(model_.accessors[std::size_t(prim.indices)].count) + " indices; its Draco data holds " +
                 std::to_string(d.corners.size()));
        return {std::move(d.positions), std::move(d.corners), std::move(d.uvs), std::move(d.colors)};
    }

    void mesh(int index, const Mat4& world) {
        if (index < 0 || index >= static_cast<int>(model_.meshes.size()))
            fail("a node refers to a missing mesh");
        for (const tinygltf::Primitive& prim : model_.meshes[index].primitives) {
            const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN)
                continue;  // points and lines enclose nothing
            const int mat = material(prim.material);
            const UvTransform uvTransform = baseColorUvs(prim.material);
            const int uvSet = uvTransform.set;
            const auto draco = prim.extensions.find("KHR_draco_mesh_compression");
            const Primitive data =
                draco != prim.extensions.end() ? fromDraco(prim, draco->second, uvSet) : fromAccessors(prim, uvSet);
            const unsigned base = static_cast<unsigned>(mesh_.positions.size());
            for (const auto& p : data.positions) {
                openvdb::Vec3d w;
                for (int r = 0; r < 3; ++r)
                    w[r] = world[r] * p[0] + world[4 + r] * p[1] + world[8 + r] * p[2] + world[12 + r];
                mesh_.positions.push_back(w);
            }
            const std::vector<std::size_t>& corners = data.corners;
            const std::size_t count = data.positions.size();
            auto triangle = [&](std::size_t a, std::size_t b, std::size_t c) {
                for (std::size_t v : {a, b, c})
                    if (v >= count)
                        fail("an index (" + std::to_string(v) + ") is out of range of " +
                             std::to_string(count) + " vertices");
                mesh_.triangles.emplace_back(base + a, base + b, base + c);
                mesh_.materialOfTriangle.push_back(mat);
                for (std::size_t v : {a, b, c}) {
                    mesh_.uvs.push_back(data.uvs.empty() ? openvdb::Vec2f(0.0f) : uvTransform(data.uvs[v]));
                    mesh_.colors.push_back(data.colors.empty() ? openvdb::Vec3s(1.0f) : data.colors[v]);
                }
                anyUv_ |= !data.uvs.empty();
                anyColor_ |= !data.colors.empty();
            };
            if (mode == TINYGLTF_MODE_TRIANGLES)
                for (std::size_t i = 0; i + 2 < corners.size(); i += 3)
                    triangle(corners[i], corners[i + 1], corners[i + 2]);
            else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
                for (std::size_t i = 0; i + 2 < corners.size(); ++i)
                    i % 2 ? triangle(corners[i + 1], corners[i], corners[i + 2])
                          : triangle(corners[i], corners[i + 1], corners[i + 2]);
            else
                for (std::size_t i = 1; i + 1 < corners.size(); ++i)
                    triangle(corners[0], corners[i], corners[i + 1]);
        }
    }

    const fs::path& path_;
    const tinygltf::Model& model_;
    std::map<int, std::shared_ptr<const Texture>>& embedded_;
    const MeshReadOptions& options_;
    std::map<int, int> materials_;
    std::map<int, std::vector<unsigned char>> decoded_;  ///< EXT_meshopt_compression views
    TriangleMesh mesh_;
    bool anyColor_ = false, anyUv_ = false;
};

// Every image's bytes reach this callback; OpenImageIO decodes them, from sRGB to linear. One
// that cannot be decoded leaves its material with the base color.
struct EmbeddedImages {
    fs::path path;
    MeshReadOptions options;
    std::map<int, std::shared_ptr<const Texture>> textures;
};

bool decodeEmbedded(tinygltf::Image* image, int index, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
    auto* images = static_cast<EmbeddedImages*>(user);
    if (!images->options.textures) return true;
    const bool jpeg =
        image->mimeType == "image/jpeg" || image->uri.ends_with(".jpg") || image->uri.ends_with(".jpeg");
    try {
        images->textures[index] =
            textureFrom(readImage(bytes, static_cast<std::size_t>(size), jpeg ? "image.jpg" : "image.png"));
    } catch (const std::exception& e) {
        notice(images->path.string() + ": image " + std::to_string(index) + ": " + e.what() +
               "; using the material's base color");
        images->textures[index] = nullptr;
    }
    return true;
}

// tinygltf reads files through these: regular files only, their sizes checked against memory
// (volt::readWholeFile); paths taken as they are (its own expansion runs wordexp); and with
// textures off, images are not read at all.
bool isImageName(const std::string& name) {
    std::string ext = fs::path(name).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const char* e :
         {".png", ".jpg", ".jpeg", ".webp", ".ktx2", ".bmp", ".gif", ".tga", ".tif", ".tiff", ".exr", ".hdr"})
        if (ext == e) return true;
    return false;
}

tinygltf::FsCallbacks fileAccess(EmbeddedImages* images) {
    tinygltf::FsCallbacks fs;
    fs.FileExists = [](const std::string& path, void*) {
        std::error_code ec;
        return fs::is_regular_file(path, ec);
    };
    fs.ExpandFilePath = [](const std::string& path, void*) { return path; };
    fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& path,
                          void* user) {
        if (!static_cast<EmbeddedImages*>(user)->options.textures && isImageName(path)) {
            out->assign(1, 0);  // never decoded: decodeEmbedded returns at once
            return true;
        }
        try {
            const std::string bytes = readWholeFile(path, raiseMeshError);
            out->assign(bytes.begin(), bytes.end());
            return true;
        } catch (const MeshError& e) {
            if (err) *err += e.what();
            return false;
        }
    };
    fs.WriteWholeFile = [](std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
        return false;
    };
    fs.user_data = images;
    return fs;
}

// tinygltf's errors, one line each, joined; bytes of the file it quotes shown printable.
std::string oneLine(const std::string& s) {
    std::string out;
    for (const char c : s) out += c == '\n' ? ';' : c;
    // nlohmann::json's "[json.exception.parse_error.101] " tags say nothing to a user.
    for (std::size_t at; (at = out.find("[json.exception.")) != std::string::npos;) {
        const std::size_t end = out.find("] ", at);
        out.erase(at, end == std::string::npos ? std::string::npos : end + 2 - at);
    }
    while (!out.empty() && (out.back() == ';' || out.back() == ' ')) out.pop_back();
    return plain(out, 300);
}

// What a glTF file declares about itself, for when tinygltf cannot read it: its version (a
// binary file's header field, or the text's "version": glTF 1.0 files lack what tinygltf looks
// for first) and the extensions it requires (Draco-compressed files fail on their accessors).
struct Declared {
    std::string version;
    std::vector<std::string> required;
};

// The quoted strings after `"key":` in json - one, or those of the array that follows.
std::vector<std::string> stringsAfter(const std::string& json, const std::string& key) {
    std::vector<std::string> out;
    const std::size_t at = json.find("\"" + key + "\"");
    if (at == std::string::npos) return out;
    std::size_t i = at + key.size() + 2;
    auto skip = [&] {
        while (i < json.size() && std::isspace(static_cast<unsigned char>(json[i]))) ++i;
    };
    skip();
    if (i >= json.size() || json[i++] != ':') return out;
    skip();
    const bool list = i < json.size() && json[i] == '[';
    if (list) ++i;
    while (out.size() < 64) {
        skip();
        if (i >= json.size() || json[i] != '"') break;
        const std::size_t end = json.find('"', i + 1);
        if (end == std::string::npos || end - i > 81) break;
        out.push_back(json.substr(i + 1, end - i - 1));
        i = end + 1;
        skip();
        if (!list || i >= json.size() || json[i] != ',') break;
        ++i;
    }
    return out;
}

Declared declared(std::string json) {
    Declared d;
    if (json.size() >= 20 && json.compare(0, 4, "glTF") == 0) {
        std::uint32_t version, length;
        std::memcpy(&version, json.data() + 4, 4);
        std::memcpy(&length, json.data() + 12, 4);
        d.version = std::to_string(version) + ".0";
        json = json.substr(20, std::min<std::size_t>(length, json.size() - 20));
    }
    if (d.version.empty())
        if (const auto v = stringsAfter(json, "version"); !v.empty()) d.version = v[0];
    d.required = stringsAfter(json, "extensionsRequired");
    return d;
}

// Volt reads glTF 2.0 - Draco- or meshopt-compressed or not, quantized or not, with texture
// transforms - and no other extension a file requires but the materials' (it takes the base
// color alone).
bool readable(const std::string& extension) {
    for (const char* e : {"KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization",
                          "KHR_texture_transform"})
        if (extension == e) return true;
    return extension.starts_with("KHR_materials_");
}

void checkDeclared(const fs::path& path, const std::string& version,
                   const std::vector<std::string>& required) {
    const std::string shown =
        version.find_first_not_of("0123456789.") == std::string::npos ? version : printable(version, 16);
    if (!version.empty() && version[0] != '2')
        throw MeshError(path.string() + ": glTF " + shown +
                        " is not read; Volt reads glTF 2.0 (convert the file, " + "say with `assimp export " +
                        path.filename().string() + " out.glb`)");
    for (const std::string& ext : required)
        if (!readable(ext))
            throw MeshError(path.string() + ": the file requires the glTF extension " + printable(ext, 80) +
                            ", which Volt does not read");
}

// What tinygltf (built without Draco or meshopt) would refuse in a compressed file, patched:
// - a primitive whose index accessor has no buffer view, as KHR_draco_mesh_compression's do:
//   it is given the compressed data's view, which Reader::fromDraco reads instead;
// - a buffer with no data (EXT_meshopt_compression's fallback, whose views are decoded from
//   another buffer by Reader::decodeMeshoptViews): it is given one byte.
// A binary file's JSON chunk is rebuilt around the change.
// tinygltf keeps an extension's integers as int: a larger one would be read as another number
// (2^32 as 0, 2^32 + 4 as 4). Refused, naming where it stands.
void refuseWideExtensionIntegers(const nlohmann::json& j, const std::string& where, bool inExtension,
                                 const fs::path& path) {
    if (j.is_object()) {
        for (const auto& [key, value] : j.items())
            refuseWideExtensionIntegers(value, where.empty() ? key : where + "." + key, inExtension || key == "extensions",
                                        path);
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i)
            refuseWideExtensionIntegers(j[i], where + "[" + std::to_string(i) + "]", inExtension, path);
    } else if (inExtension && j.is_number_integer()) {
        const bool wide = j.is_number_unsigned() ? j.get<std::uint64_t>() > std::uint64_t(INT32_MAX)
                                                 : j.get<std::int64_t>() < INT32_MIN || j.get<std::int64_t>() > INT32_MAX;
        if (wide)
            throw MeshError(path.string() + ": " + printable(where, 80) + " is " + j.dump() +
                            ", larger than a glTF extension's whole numbers may be (2147483647)");
    }
}

// tinygltf's messages in Volt's words, where they are its own ("Invalid glTF binary.", "File not
// found : /dev/zero"); its property messages ("'count' property is missing in accessor.") are
// kept, on one line.
std::string gltfWords(const std::string& err) {
    const std::string text = oneLine(err);
    for (const char* binary : {"Too short data size for glTF Binary", "Invalid magic", "Invalid glTF binary"})
        if (text.rfind(binary, 0) == 0)
            return text.find("4GB") != std::string::npos
                       ? "its binary chunks reach past 4 GiB, more than a .glb may hold"
                       : "not a binary glTF (.glb): its header or chunk lengths are wrong or cut short";
    if (text.rfind("File not found : ", 0) == 0)
        return "the file it names, " + printable(text.substr(17, text.find_last_not_of(' ') - 16)) +
               ", is not a regular file it could read";
    if (text.rfind("JSON string too short", 0) == 0 || text.rfind("Failed to parse JSON", 0) == 0)
        return "not glTF: its JSON cannot be parsed";
    return text;
}

std::string withPlaceholders(const std::string& file, bool binary, const fs::path& path) {
    std::string text = file;
    std::size_t rest = 0;
    if (binary) {
        std::uint32_t length = 0, type = 0;
        if (file.size() < 20) return file;
        std::memcpy(&length, file.data() + 12, 4);
        std::memcpy(&type, file.data() + 16, 4);
        if (type != 0x4E4F534Au || length > file.size() - 20) return file;  // "JSON"
        text = file.substr(20, length);
        rest = 20 + std::size_t(length);
    }
    nlohmann::json json = nlohmann::json::parse(text, nullptr, false);
    if (json.is_discarded() || !json.is_object()) return file;
    refuseWideExtensionIntegers(json, "", false, path);
    if (!json.contains("accessors") || !json["accessors"].is_array()) return file;
    if (!json.contains("meshes") || !json["meshes"].is_array()) return file;
    if (json.contains("buffers") && json["buffers"].is_array())
        for (nlohmann::json& buffer : json["buffers"]) {
            if (!buffer.is_object() || buffer.contains("uri") || !buffer.contains("extensions")) continue;
            const nlohmann::json& ext = buffer["extensions"];
            if (!ext.is_object() || !ext.contains("EXT_meshopt_compression")) continue;
            buffer["uri"] = "data:application/octet-stream;base64,AA==";
            buffer["byteLength"] = 1;
        }
    nlohmann::json& accessors = json["accessors"];
    for (nlohmann::json& mesh : json["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (const nlohmann::json& prim : mesh["primitives"]) {
            if (!prim.is_object() || !prim.contains("indices") || !prim["indices"].is_number_unsigned())
                continue;
            const auto ext = prim.find("extensions");
            if (ext == prim.end() || !ext->is_object() || !ext->contains("KHR_draco_mesh_compression"))
                continue;
            const nlohmann::json& draco = (*ext)["KHR_draco_mesh_compression"];
            const std::size_t i = prim["indices"].get<std::size_t>();
            if (draco.is_object() && draco.contains("bufferView") && i < accessors.size() &&
                accessors[i].is_object() && !accessors[i].contains("bufferView"))
                accessors[i]["bufferView"] = draco["bufferView"];
        }
    }
    std::string patched = json.dump();
    if (!binary) return patched;
    while (patched.size() % 4) patched += ' ';
    std::string out = file.substr(0, 12);
    const std::uint32_t jsonLength = std::uint32_t(patched.size()), type = 0x4E4F534Au,
                        total = std::uint32_t(20 + patched.size() + (file.size() - rest));
    std::memcpy(out.data() + 8, &total, 4);
    out.append(reinterpret_cast<const char*>(&jsonLength), 4).append(reinterpret_cast<const char*>(&type), 4);
    return out + patched + file.substr(rest);
}

}  // namespace

TriangleMesh readGltf(const fs::path& path, const MeshReadOptions& options) {
    const GltfPlugin* functions;
    try {
        functions = &gltfPlugin();
    } catch (const std::runtime_error& e) {
        throw MeshError(path.string() + ": " + e.what());
    }
    EmbeddedImages images{path, options, {}};
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = path.extension() == ".glb" || path.extension() == ".GLB";
    std::string bytes = readWholeFile(path, raiseMeshError);
    if (bytes.find("KHR_draco_mesh_compression") != std::string::npos ||
        bytes.find("EXT_meshopt_compression") != std::string::npos)
        bytes = withPlaceholders(bytes, binary, path);
    if (!functions->parse(&model, &err, &warn, bytes, binary, path.parent_path().string(),
                          fileAccess(&images), decodeEmbedded, &images)) {
        const Declared d = declared(std::move(bytes));
        checkDeclared(path, d.version, d.required);
        throw MeshError(path.string() + ": " +
                        (err.empty() ? "cannot parse the file as glTF" : gltfWords(err)));
    }
    checkDeclared(path, model.asset.version, model.extensionsRequired);
    return Reader(path, model, images.textures, options).read();
}

}  // namespace volt
