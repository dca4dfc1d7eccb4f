#pragma once
// Parses .csg text into a Program. Throws CsgError "file:line:col: message" on a syntax error.

#include "csg/Ast.h"
#include "csg/Source.h"

namespace volt::csg {

Program parse(const Source& source);

}  // namespace volt::csg
