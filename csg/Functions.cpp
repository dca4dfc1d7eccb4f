#include "csg/Functions.h"

#include "voxelize/Sphere.h"

#include <memory>

namespace volt::csg {

const char* typeName(Type t) {
    switch (t) {
    case Type::Number: return "a number";
    case Type::Vector: return "a vector [x, y, z]";
    case Type::String: return "a string";
    case Type::Shape: return "a shape";
    }
    return "?";
}

Type typeOf(const Value& v) { return static_cast<Type>(v.index()); }

const std::map<std::string, Function>& functions() {
    static const std::map<std::string, Function> table = {
        {"sphere",
         {{{"radius", Type::Number, std::nullopt}},
          [](const Args& a) -> Value { return std::make_shared<Sphere>(a.number(0)); }}},
    };
    return table;
}

}  // namespace volt::csg
