#pragma once
// Evaluates a parsed .csg Program into a Solid and the settings the file gives. Files the model
// names (mesh(), volume()) are read now, relative to the .csg file's folder.
// Errors (unknown function, missing or misspelled argument, wrong type) throw CsgError
// pointing at the offending expression.

#include "csg/Ast.h"
#include "csg/Source.h"
#include "csg/Solid.h"

#include <optional>
#include <string>

namespace volt::csg {

struct Model {
    SolidPtr solid;
    std::optional<double> voxelSize;     ///< `voxel_size = ...`
    std::optional<std::string> filter;   ///< `filter = "..."`
    std::optional<double> filterRadius;  ///< `filter_radius = ...`
};

Model evaluate(const Program& program, const Source& source);

}  // namespace volt::csg
