#include "csg/Functions.h"

#include "csg/Distances.h"
#include "lang/MathFunctions.h"

#include "util/InputChecks.h"
#include "volume/VolumeFile.h"
#include "mesh/MeshReader.h"
#include "voxelize/Primitives.h"
#include "voxelize/ScrewThread.h"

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

bool isProfile(const Args& a, size_t i) { return lang::typeOf(a.values[i]) == &kProfile; }
ProfilePtr profile(const Args& a, size_t i) { return a.object(kProfile, i); }
Value wrap(ShapePtr s) { return kShape.wrap(Solid::primitive(std::move(s))); }
lang::Param shapeOrProfile(const char* name) { return {name, &kShape, std::nullopt, &kProfile}; }

// Shapes with shapes, profiles with profiles.
Function operation(Solid::Kind kind) {
    return {{shapeOrProfile("a")}, true, [kind](const Args& a) {
                if (a.values.size() == 1) return a.values[0];  // of a list of one
                for (size_t i = 1; i < a.values.size(); ++i)
                    if (isProfile(a, i) != isProfile(a, 0))
                        throw std::invalid_argument("combines shapes or profiles, not both (argument " +
                                                    std::to_string(i + 1) + ")");
                if (isProfile(a, 0)) {
                    std::vector<ProfilePtr> operands;
                    for (size_t i = 0; i < a.values.size(); ++i) operands.push_back(profile(a, i));
                    return kProfile.wrap(combinedProfile(kind, std::move(operands)));
                }
                std::vector<SolidPtr> operands;
                for (size_t i = 0; i < a.values.size(); ++i) operands.push_back(solid(a, i));
                return kShape.wrap(Solid::operation(kind, std::move(operands)));
            }};
}

// A transform of a shape, or of a profile when it keeps the xy plane.
Value transformed(const Args& a, const Affine& m, double minScale, const char* planar) {
    if (!isProfile(a, 1)) return kShape.wrap(Solid::transform(m, minScale, solid(a, 1)));
    if (m.offset[2] != 0.0 || m.linear(2, 2) != 1.0 || m.linear(0, 2) != 0.0 || m.linear(1, 2) != 0.0 ||
        m.linear(2, 0) != 0.0 || m.linear(2, 1) != 0.0)
        throw std::invalid_argument(std::string("a profile stays in the xy plane: ") + planar);
    return kProfile.wrap(transformedProfile(profile(a, 1), m, minScale));
}

Value blendOf(Solid::Kind kind, const Args& a) {
    return wrap(blendShape(kind, distanceOf(*solid(a, 0), "a blend"), distanceOf(*solid(a, 1), "a blend"),
                           a.number(2)));
}

Function blending(Solid::Kind kind) {
    return {{required("a", kShape), required("b", kShape), required("radius", lang::type::Number)},
            false,
            [kind](const Args& a) { return blendOf(kind, a); }};
}

// polygon(vertices) is a profile; polygon(vertices, thickness) the slab it was before profiles.
Value polygon(const Args& a) {
    if (a.number(1) != 0.0) return shape<Polygon>(a.list(0), a.number(1));
    std::vector<openvdb::Vec2d> outline;
    for (const Vec3d& v : a.list(0)) {
        if (v[2] != 0.0) throw std::invalid_argument("a profile's vertices lie in the xy plane (z = 0)");
        outline.emplace_back(v[0], v[1]);
    }
    return kProfile.wrap(polygonProfile(outline));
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
    return transformed(a, Affine::rotation(a.vector(0)), 1.0, "rotate it about z only, [0, 0, degrees]");
}

Value scale(const Args& a) {
    openvdb::Vec3d f = lang::scaleFactors(a.values[0]);
    if (isProfile(a, 1)) f[2] = 1.0;  // a profile's z is not a length
    return transformed(a, Affine::scaling(f), std::min({std::abs(f[0]), std::abs(f[1]), std::abs(f[2])}), "");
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
         {{required("offset", T::Vector), shapeOrProfile("shape")},
          false,
          [](const Args& a) {
              return transformed(a, Affine::translation(a.vector(0)), 1.0, "move it by [x, y, 0]");
          }}},
        {"rotate", {{required("degrees", T::Vector), shapeOrProfile("shape")}, false, rotate}},
        {"scale", {{{"factor", &T::Number, std::nullopt, &T::Vector}, shapeOrProfile("shape")}, false, scale}},
        {"offset",
         {{required("r", T::Number), shapeOrProfile("shape")},
          false,
          [](const Args& a) {
              if (isProfile(a, 1)) return kProfile.wrap(offsetProfile(profile(a, 1), a.number(0)));
              return wrap(offsetShape(distanceOf(*solid(a, 1), "offset()"), a.number(0)));
          }}},
        {"shell",
         {{required("thickness", T::Number), required("shape", kShape)},
          false,
          [](const Args& a) { return wrap(shellShape(distanceOf(*solid(a, 1), "shell()"), a.number(0))); }}},
        {"blend", blending(Solid::Kind::Union)},
        {"blend_intersection", blending(Solid::Kind::Intersection)},
        {"blend_difference", blending(Solid::Kind::Difference)},
        {"circle",
         {{required("radius", T::Number)}, false, [](const Args& a) { return kProfile.wrap(circleProfile(a.number(0))); }}},
        {"rectangle",
         {{required("width", T::Number), required("height", T::Number)},
          false,
          [](const Args& a) { return kProfile.wrap(rectangleProfile(a.number(0), a.number(1))); }}},
        {"extrude",
         {{required("profile", kProfile), required("height", T::Number), optional("twist", 0.0), optional("scale", 1.0)},
          false,
          [](const Args& a) {
              return wrap(extrudeShape(profile(a, 0), a.number(1), a.number(2), a.number(3)));
          }}},
        {"revolve",
         {{required("profile", kProfile), optional("degrees", 360.0)},
          false,
          [](const Args& a) { return wrap(revolveShape(profile(a, 0), a.number(1))); }}},
        {"color",
         {{required("rgb", T::Vector), required("shape", kShape)},
          false,
          [](const Args& a) {
              requireColor(a.vector(0), "rgb");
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
        {"polygon", {{required("vertices", T::VectorList), optional("thickness", 0.0)}, false, polygon}},
        {"halfspace",
         {{required("normal", T::Vector), optional("offset", 0.0)},
          false,
          [](const Args& a) { return shape<HalfSpace>(a.vector(0), a.number(1)); }}},
        {"thread",
         {{required("radius", T::Number), required("pitch", T::Number), required("height", T::Number),
           optional("depth", std::nan(""))},  // NaN: not given (no expression yields one)
          false,
          [](const Args& a) {
              const double depth = a.number(3);
              return shape<ScrewThread>(a.number(0), a.number(1), a.number(2),
                                   std::isnan(depth) ? std::nullopt : std::optional<double>(depth));
          }}},
    });
    return table;
}

}  // namespace volt::csg
