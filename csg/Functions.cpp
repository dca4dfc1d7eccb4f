#include "csg/Functions.h"

#include "volume/VolumeFile.h"
#include "voxelize/MeshReader.h"
#include "voxelize/Primitives.h"
#include "voxelize/Thread.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace volt::csg {

const char* typeName(Type t) {
    switch (t) {
    case Type::Number: return "a number";
    case Type::Vector: return "a vector [x, y, z]";
    case Type::String: return "a string";
    case Type::Shape: return "a shape";
    case Type::List: return "a list of vectors [[x, y, z], ...]";
    case Type::Texture: return "a texture";
    }
    return "?";
}

Type typeOf(const Value& v) { return static_cast<Type>(v.index()); }

std::vector<SolidPtr> Args::solids() const {
    std::vector<SolidPtr> out;
    for (const Value& v : values) out.push_back(std::get<SolidPtr>(v));
    return out;
}

Param required(const char* name, Type type) { return {name, type, std::nullopt, std::nullopt}; }
Param optional(const char* name, Value value) {
    return {name, typeOf(value), std::move(value), std::nullopt};
}

openvdb::math::Mat4d rotationDegrees(const openvdb::Vec3d& degrees) {
    // About x, then y, then z (row vectors: p * Rx * Ry * Rz).
    openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
    const openvdb::math::Axis axes[3] = {openvdb::math::X_AXIS, openvdb::math::Y_AXIS, openvdb::math::Z_AXIS};
    // Whole turns first: 1e308 degrees times pi would overflow to infinity.
    for (int k = 0; k < 3; ++k) m.postRotate(axes[k], std::fmod(degrees[k], 360.0) * M_PI / 180.0);
    return m;
}

openvdb::Vec3d scaleFactors(const Value& factor) {
    const openvdb::Vec3d f = typeOf(factor) == Type::Number ? openvdb::Vec3d(std::get<double>(factor))
                                                            : std::get<openvdb::Vec3d>(factor);
    if (f[0] == 0.0 || f[1] == 0.0 || f[2] == 0.0)
        throw std::invalid_argument("a scale factor must not be 0");
    return f;
}

namespace {

template <typename T, typename... A>
Value shape(A&&... args) {
    return Solid::primitive(std::make_shared<T>(std::forward<A>(args)...));
}

Function operation(Solid::Kind kind) {
    return {{required("a", Type::Shape), required("b", Type::Shape)}, true, [kind](const Args& a) {
                return Solid::operation(kind, a.solids());
            }};
}

// Files read where the model names them; their errors, which name the file, become argument errors.
template <typename Read>
Value readFile(const Args& a, Read read) {
    try {
        return read(a.baseDir / a.string(0));
    } catch (const std::runtime_error& e) {
        throw std::invalid_argument(e.what());
    }
}

Value rotate(const Args& a) { return Solid::transform(rotationDegrees(a.vector(0)), 1.0, a.solid(1)); }

Value scale(const Args& a) {
    const openvdb::Vec3d f = scaleFactors(a.values[0]);
    openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
    m.postScale(f);
    return Solid::transform(m, std::min({std::abs(f[0]), std::abs(f[1]), std::abs(f[2])}), a.solid(1));
}

}  // namespace

const FunctionTable& functions() {
    using T = Type;
    using K = Solid::Kind;
    static const FunctionTable table = {
        {"union", operation(K::Union)},
        {"intersection", operation(K::Intersection)},
        {"difference", operation(K::Difference)},
        {"translate",
         {{required("offset", T::Vector), required("shape", T::Shape)},
          false,
          [](const Args& a) {
              openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
              m.setTranslation(a.vector(0));
              return Solid::transform(m, 1.0, a.solid(1));
          }}},
        {"rotate", {{required("degrees", T::Vector), required("shape", T::Shape)}, false, rotate}},
        {"scale",
         {{{"factor", T::Number, std::nullopt, T::Vector}, required("shape", T::Shape)}, false, scale}},
        {"color",
         {{required("rgb", T::Vector), required("shape", T::Shape)},
          false,
          [](const Args& a) { return Solid::colored(openvdb::Vec3s(a.vector(0)), a.solid(1)); }}},
        {"mesh",
         {{required("path", T::String)},
          false,
          [](const Args& a) {
              return readFile(a, [](const std::filesystem::path& p) {
                  return Solid::fromMesh(std::make_shared<const TriangleMesh>(readMesh(p)), p.string());
              });
          }}},
        {"volume",
         {{required("path", T::String)},
          false,
          [](const Args& a) {
              return readFile(a, [](const std::filesystem::path& p) {
                  auto v = std::make_shared<const Volume>(readVolume(p));
                  if (v->kind == VolumeKind::Scalar)
                      throw std::invalid_argument(
                          p.string() +
                          ": holds scanned values, not a solid; CSG takes sampled solids and level sets");
                  return Solid::fromVolume(std::move(v), p.string());
              });
          }}},
        {"sphere",
         {{required("radius", T::Number)}, false, [](const Args& a) { return shape<Sphere>(a.number(0)); }}},
        {"ellipsoid",
         {{required("radii", T::Vector)},
          false,
          [](const Args& a) { return shape<Ellipsoid>(a.vector(0)); }}},
        {"box",
         {{required("size", T::Vector)}, false, [](const Args& a) { return shape<Box>(a.vector(0)); }}},
        {"cylinder",
         {{required("radius", T::Number), required("height", T::Number)},
          false,
          [](const Args& a) { return shape<Cylinder>(a.number(0), a.number(1)); }}},
        {"cone",
         {{required("radius", T::Number), required("height", T::Number), optional("top_radius", 0.0)},
          false,
          [](const Args& a) { return shape<Cone>(a.number(0), a.number(1), a.number(2)); }}},
        {"torus",
         {{required("major_radius", T::Number), required("minor_radius", T::Number)},
          false,
          [](const Args& a) { return shape<Torus>(a.number(0), a.number(1)); }}},
        {"hex_prism",
         {{required("radius", T::Number), required("height", T::Number)},
          false,
          [](const Args& a) { return shape<HexPrism>(a.number(0), a.number(1)); }}},
        {"polygon",
         {{required("vertices", T::List), required("thickness", T::Number)},
          false,
          [](const Args& a) { return shape<Polygon>(a.list(0), a.number(1)); }}},
        {"halfspace",
         {{required("normal", T::Vector), optional("offset", 0.0)},
          false,
          [](const Args& a) { return shape<HalfSpace>(a.vector(0), a.number(1)); }}},
        {"thread",
         {{required("radius", T::Number), required("pitch", T::Number), required("height", T::Number),
           optional("depth", 0.0)},
          false,
          [](const Args& a) { return shape<Thread>(a.number(0), a.number(1), a.number(2), a.number(3)); }}},
    };
    return table;
}

}  // namespace volt::csg
