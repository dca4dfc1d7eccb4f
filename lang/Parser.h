#pragma once
// Parses language text (.csg, .texture) into a Program. Throws Error "file:line:col: message" on a syntax
// error.

#include "lang/Ast.h"
#include "lang/Source.h"

namespace volt::lang {

Program parse(const Source& source);

}  // namespace volt::lang
