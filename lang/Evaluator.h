#pragma once
// The languages' evaluator: bindings in order, then the program's result, each call matched to a
// table of functions (name -> parameters and a builder). csg/Functions.cpp and
// texture/TextureFunctions.cpp each hold one table; a new function is one entry there.
// Errors (unknown function, missing or misspelled argument, wrong type) throw lang::Error
// pointing at the offending expression.
//
//   std::map<std::string, lang::Value> settings;
//   lang::Value v = lang::evaluateProgram(lang::parse(src), src, functions(), kSettings, settings);

#include "lang/Ast.h"
#include "lang/Source.h"
#include "lang/Value.h"

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace volt::lang {

struct Param {
    std::string name;
    const Type* type;
    std::optional<Value> defaultValue;  ///< none: the argument is required
    const Type* alternative = nullptr;  ///< a second type the argument may have
};

/// Parameter helpers for the tables: one that must be given, one with a default.
Param required(const char* name, const Type& type);
Param optional(const char* name, Value value);

/// Arguments matched to parameters, in the parameters' order.
struct Args {
    std::vector<Value> values;
    std::filesystem::path baseDir;  ///< relative file names are taken from here
    double number(size_t i) const { return std::get<double>(values[i]); }
    const openvdb::Vec3d& vector(size_t i) const { return std::get<openvdb::Vec3d>(values[i]); }
    const std::string& string(size_t i) const { return std::get<std::string>(values[i]); }
    VectorList list(size_t i) const { return vectorList(values[i]); }
    template <typename T>
    std::shared_ptr<const T> object(const ObjectType<T>& type, size_t i) const {
        return type.unwrap(values[i]);
    }
};

struct Function {
    std::vector<Param> params;
    bool variadic = false;  ///< more positional arguments of the last parameter's type may follow
    /// Builds the value; throws std::invalid_argument for an argument out of its domain.
    std::function<Value(const Args&)> build;
};

using FunctionTable = std::map<std::string, Function>;

/// A name that a binding sets rather than binds (`voxel_size = 0.1`), and the type it takes.
struct Setting {
    const char* name;
    const Type* type;
    bool positive = false;  ///< a number that must be greater than 0
};

/// The value of the program's result. Bindings named like one of `settings` are type-checked
/// and stored in `settingsOut` instead of bound. What looks like a mistake but is not an error -
/// a binding never used (with a did-you-mean when it resembles a setting or a parameter), a
/// shape bound but not part of the result - is added to `warnings` ("file:line:col: warning: ...").
Value evaluateProgram(const Program& program, const Source& source, const FunctionTable& table,
                      std::span<const Setting> settings, std::map<std::string, Value>& settingsOut,
                      std::vector<std::string>* warnings = nullptr);

/// The program's result, which must be of type `want`; `what` names it in the error
/// ("the model must be a shape, not a number").
Value evaluateResult(const Program& program, const Source& source, const FunctionTable& table,
                     std::span<const Setting> settings, std::map<std::string, Value>& settingsOut,
                     const Type& want, const std::string& what, std::vector<std::string>* warnings = nullptr);

}  // namespace volt::lang
