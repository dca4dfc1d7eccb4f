#include "csg/Functions.h"

#include "voxelize/Primitives.h"
#include "voxelize/Thread.h"

#include <memory>

namespace volt::csg {

const char* typeName(Type t) {
    switch (t) {
    case Type::Number: return "a number";
    case Type::Vector: return "a vector [x, y, z]";
    case Type::String: return "a string";
    case Type::Shape: return "a shape";
    case Type::List: return "a list of vectors [[x, y, z], ...]";
    }
    return "?";
}

Type typeOf(const Value& v) { return static_cast<Type>(v.index()); }

namespace {

template <typename T, typename... A>
Value shape(A&&... args) {
    return ShapePtr(std::make_shared<T>(std::forward<A>(args)...));
}

Param required(const char* name, Type type) { return {name, type, std::nullopt}; }
Param optional(const char* name, Value value) { return {name, typeOf(value), std::move(value)}; }

}  // namespace

const std::map<std::string, Function>& functions() {
    using T = Type;
    static const std::map<std::string, Function> table = {
        {"sphere", {{required("radius", T::Number)}, [](const Args& a) { return shape<Sphere>(a.number(0)); }}},
        {"ellipsoid", {{required("radii", T::Vector)}, [](const Args& a) { return shape<Ellipsoid>(a.vector(0)); }}},
        {"box", {{required("size", T::Vector)}, [](const Args& a) { return shape<Box>(a.vector(0)); }}},
        {"cylinder",
         {{required("radius", T::Number), required("height", T::Number)},
          [](const Args& a) { return shape<Cylinder>(a.number(0), a.number(1)); }}},
        {"cone",
         {{required("radius", T::Number), required("height", T::Number), optional("top_radius", 0.0)},
          [](const Args& a) { return shape<Cone>(a.number(0), a.number(1), a.number(2)); }}},
        {"torus",
         {{required("major_radius", T::Number), required("minor_radius", T::Number)},
          [](const Args& a) { return shape<Torus>(a.number(0), a.number(1)); }}},
        {"hex_prism",
         {{required("radius", T::Number), required("height", T::Number)},
          [](const Args& a) { return shape<HexPrism>(a.number(0), a.number(1)); }}},
        {"polygon",
         {{required("vertices", T::List), required("thickness", T::Number)},
          [](const Args& a) { return shape<Polygon>(a.list(0), a.number(1)); }}},
        {"halfspace",
         {{required("normal", T::Vector), optional("offset", 0.0)},
          [](const Args& a) { return shape<HalfSpace>(a.vector(0), a.number(1)); }}},
        {"thread",
         {{required("radius", T::Number), required("pitch", T::Number), required("height", T::Number),
           optional("depth", 0.0)},
          [](const Args& a) { return shape<Thread>(a.number(0), a.number(1), a.number(2), a.number(3)); }}},
    };
    return table;
}

}  // namespace volt::csg
