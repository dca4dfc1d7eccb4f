#pragma once
// Evaluates a parsed .csg Program (lang/Evaluator.h, with csg/Functions.h's table) into a Solid
// and the settings the file gives. Files the model names (mesh(), volume()) are read now,
// relative to the .csg file's folder. Errors throw lang::Error pointing at the expression.

#include "csg/Solid.h"
#include "lang/Ast.h"
#include "lang/Source.h"

#include <optional>
#include <string>
#include <vector>

namespace volt::csg {

struct Model {
    SolidPtr solid;
    std::optional<double> voxelSize;     ///< `voxel_size = ...`
    std::optional<std::string> filter;   ///< `filter = "..."`
    std::optional<double> filterRadius;  ///< `filter_radius = ...`
    std::vector<std::string> warnings;   ///< "file:line:col: warning: ..." (lang/Evaluator.h)
};

Model evaluate(const lang::Program& program, const lang::Source& source);

}  // namespace volt::csg
