#pragma once
// The .csg language's functions: primitives, operations, transforms, files, each with its
// parameters (name, type, default) and a builder (lang/Evaluator.h). Adding a primitive or an
// operation is one entry in Functions.cpp. The texture language (texture/TextureFunctions.h)
// has a table of its own.

#include "csg/Solid.h"
#include "lang/Evaluator.h"

#include <openvdb/math/Mat4.h>

namespace volt::csg {

/// The language's type of shapes: a csg::Solid.
inline constexpr lang::ObjectType<Solid> kShape{{"a shape"}};

/// rotate()'s matrix: about x, then y, then z, by degrees (row vectors, as OpenVDB's).
openvdb::math::Mat4d rotationDegrees(const openvdb::Vec3d& degrees);

const lang::FunctionTable& functions();

}  // namespace volt::csg
