#pragma once
// Evaluates a parsed .csg Program into a Solid and the settings the file gives. Files the model
// names (mesh(), volume()) are read now, relative to the .csg file's folder.
// Errors (unknown function, missing or misspelled argument, wrong type) throw CsgError
// pointing at the offending expression.

#include "csg/Ast.h"
#include "csg/Functions.h"
#include "csg/Source.h"
#include "csg/Solid.h"

#include <map>
#include <optional>
#include <span>
#include <string>

namespace volt::csg {

/// A name that a binding sets rather than binds (`voxel_size = 0.1`), and the type it takes.
struct Setting {
    const char* name;
    Type type;
    bool positive = false;  ///< a number that must be greater than 0
};

/// The value of the program's result, the language's generic evaluator: bindings in order, each
/// call matched to `table`'s parameters. Bindings named like one of `settings` are type-checked
/// and stored in `settingsOut` instead.
Value evaluateProgram(const Program& program, const Source& source, const FunctionTable& table,
                      std::span<const Setting> settings, std::map<std::string, Value>& settingsOut);

struct Model {
    SolidPtr solid;
    std::optional<double> voxelSize;     ///< `voxel_size = ...`
    std::optional<std::string> filter;   ///< `filter = "..."`
    std::optional<double> filterRadius;  ///< `filter_radius = ...`
};

Model evaluate(const Program& program, const Source& source);

}  // namespace volt::csg
