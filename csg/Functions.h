#pragma once
// The .csg language's functions: primitives, profiles, operations, transforms, files, each with its
// parameters (name, type, default) and a builder (lang/Evaluator.h). Adding a primitive or an
// operation is one entry in Functions.cpp. The texture language (texture/TextureFunctions.h)
// has a table of its own.

#include "csg/Profile.h"
#include "csg/Solid.h"
#include "lang/Evaluator.h"

namespace volt::csg {

/// The language's type of shapes: a csg::Solid.
inline constexpr lang::ObjectType<Solid> kShape{{"a shape"}};
/// The language's type of 2-D shapes, for extrude() and revolve(): a csg::Profile.
inline constexpr lang::ObjectType<Profile> kProfile{{"a profile"}};

const lang::FunctionTable& functions();

}  // namespace volt::csg
