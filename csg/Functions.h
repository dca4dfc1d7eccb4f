#pragma once
// The functions a .csg expression may call: each with its parameters (name, type, default) and
// a builder. Adding a primitive or an operation is one entry in Functions.cpp.

#include "csg/Solid.h"

#include <openvdb/Types.h>

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace volt::csg {

using VectorList = std::vector<openvdb::Vec3d>;
/// The order of the alternatives is that of Type; a Shape is a csg::Solid.
using Value = std::variant<double, openvdb::Vec3d, std::string, SolidPtr, VectorList>;
enum class Type { Number, Vector, String, Shape, List };
const char* typeName(Type t);
Type typeOf(const Value& v);

struct Param {
    std::string name;
    Type type;
    std::optional<Value> defaultValue;  ///< none: the argument is required
    std::optional<Type> alternative;    ///< a second type the argument may have
};

/// Arguments matched to parameters, in the parameters' order.
struct Args {
    std::vector<Value> values;
    std::filesystem::path baseDir;  ///< relative file names are taken from here
    double number(size_t i) const { return std::get<double>(values[i]); }
    const openvdb::Vec3d& vector(size_t i) const { return std::get<openvdb::Vec3d>(values[i]); }
    const std::string& string(size_t i) const { return std::get<std::string>(values[i]); }
    const SolidPtr& solid(size_t i) const { return std::get<SolidPtr>(values[i]); }
    std::vector<SolidPtr> solids() const;  ///< every argument, all solids (a variadic function's)
    const VectorList& list(size_t i) const { return std::get<VectorList>(values[i]); }
};

struct Function {
    std::vector<Param> params;
    bool variadic = false;  ///< more positional arguments of the last parameter's type may follow
    /// Builds the value; throws std::invalid_argument for an argument out of its domain.
    std::function<Value(const Args&)> build;
};

const std::map<std::string, Function>& functions();

}  // namespace volt::csg
