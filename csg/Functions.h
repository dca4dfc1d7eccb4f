#pragma once
// The .csg language's functions: primitives, operations, transforms, files, each with its
// parameters (name, type, default) and a builder (lang/Evaluator.h). Adding a primitive or an
// operation is one entry in Functions.cpp. The texture language (texture/TextureFunctions.h)
// has a table of its own.

#include "csg/Solid.h"
#include "lang/Evaluator.h"

namespace volt::csg {

/// The language's type of shapes: a csg::Solid.
inline constexpr lang::ObjectType<Solid> kShape{{"a shape"}};

const lang::FunctionTable& functions();

}  // namespace volt::csg
