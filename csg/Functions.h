#pragma once
// The values of the .csg language and the functions an expression may call: each with its
// parameters (name, type, default) and a builder. Adding a primitive or an operation is one entry
// in Functions.cpp. The texture language (texture/TextureFunctions.h) has a table of its own.

#include "csg/Solid.h"

#include <openvdb/Types.h>
#include <openvdb/math/Mat4.h>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace volt {
class SolidTexture;
}

namespace volt::csg {

using SolidTexturePtr = std::shared_ptr<const SolidTexture>;
using VectorList = std::vector<openvdb::Vec3d>;
/// The order of the alternatives is that of Type; a Shape is a csg::Solid.
using Value = std::variant<double, openvdb::Vec3d, std::string, SolidPtr, VectorList, SolidTexturePtr>;
enum class Type { Number, Vector, String, Shape, List, Texture };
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
    const SolidTexturePtr& texture(size_t i) const { return std::get<SolidTexturePtr>(values[i]); }
};

struct Function {
    std::vector<Param> params;
    bool variadic = false;  ///< more positional arguments of the last parameter's type may follow
    /// Builds the value; throws std::invalid_argument for an argument out of its domain.
    std::function<Value(const Args&)> build;
};

using FunctionTable = std::map<std::string, Function>;

/// Parameter helpers for the tables: one that must be given, one with a default.
Param required(const char* name, Type type);
Param optional(const char* name, Value value);

/// rotate()'s matrix: about x, then y, then z, by degrees (row vectors, as OpenVDB's).
openvdb::math::Mat4d rotationDegrees(const openvdb::Vec3d& degrees);
/// scale()'s factor, a number or a vector, as a vector; throws std::invalid_argument for a 0.
openvdb::Vec3d scaleFactors(const Value& factor);

/// The CSG language's functions: primitives, operations, transforms, files.
const FunctionTable& functions();

}  // namespace volt::csg
