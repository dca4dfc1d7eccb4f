#include "csg/Functions.h"
#include "lang/MathFunctions.h"

#include "volume/VolumeFile.h"
#include "voxelize/MeshReader.h"
#include "voxelize/Primitives.h"
#include "voxelize/Thread.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace volt::csg {

namespace {

using lang::Args;
using lang::Function;
using lang::optional;
using lang::required;
using lang::Value;

SolidPtr solid(const Args& a, size_t i) { return a.object(kShape, i); }

template <typename T, typename... A>
Value shape(A&&... args) {
    return kShape.wrap(Solid::primitive(std::make_shared<T>(std::forward<A>(args)...)));
}

Function operation(Solid::Kind kind) {
    return {{required("a", kShape)}, true, [kind](const Args& a) {
                if (a.values.size() == 1) return a.values[0];  // of a list of one
                std::vector<SolidPtr> operands;
                for (size_t i = 0; i < a.values.size(); ++i) operands.push_back(solid(a, i));
                return kShape.wrap(Solid::operation(kind, std::move(operands)));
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

Value rotate(const Args& a) {
    return kShape.wrap(Solid::transform(Affine::rotation(a.vector(0)), 1.0, solid(a, 1)));
}

Value scale(const Args& a) {
    const openvdb::Vec3d f = lang::scaleFactors(a.values[0]);
    return kShape.wrap(Solid::transform(
        Affine::scaling(f), std::min({std::abs(f[0]), std::abs(f[1]), std::abs(f[2])}), solid(a, 1)));
}

}  // namespace

const lang::FunctionTable& functions() {
    namespace T = lang::type;
    using K = Solid::Kind;
    static const lang::FunctionTable table = lang::withMath({
        {"union", operation(K::Union)},
        {"intersection", operation(K::Intersection)},
        {"difference", operation(K::Difference)},
        {"translate",
         {{required("offset", T::Vector), required("shape", kShape)},
          false,
          [](const Args& a) {
              return kShape.wrap(Solid::transform(Affine::translation(a.vector(0)), 1.0, solid(a, 1)));
          }}},
        {"rotate", {{required("degrees", T::Vector), required("shape", kShape)}, false, rotate}},
        {"scale",
         {{{"factor", &T::Number, std::nullopt, &T::Vector}, required("shape", kShape)}, false, scale}},
        {"color",
         {{required("rgb", T::Vector), required("shape", kShape)},
          false,
          [](const Args& a) {
              return kShape.wrap(Solid::colored(openvdb::Vec3s(a.vector(0)), solid(a, 1)));
          }}},
        {"mesh",
         {{required("path", T::String)},
          false,
          [](const Args& a) {
              return readFile(a, [](const std::filesystem::path& p) {
                  return kShape.wrap(
                      Solid::fromMesh(std::make_shared<const TriangleMesh>(readMesh(p)), p.string()));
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
                  return kShape.wrap(Solid::fromVolume(std::move(v), p.string()));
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
         {{required("vertices", T::VectorList), required("thickness", T::Number)},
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
    });
    return table;
}

}  // namespace volt::csg
