#pragma once
// The texture language: the .csg language's syntax (bindings, calls with named arguments,
// vectors, lists, arithmetic; docs/textures.md) with a table of texture functions.
//
//   volt::SolidTexturePtr t = volt::parseTexture(volt::csg::inlineSource(
//       "mix(marble(scale = 4), wood(scale = 2), noise(scale = 10))"));
//
// Errors throw csg::CsgError "file:line:col: message" ("<expr>:col: ..." inline).

#include "csg/Functions.h"
#include "csg/Source.h"
#include "texture/SolidTexture.h"

namespace volt {

const csg::FunctionTable& textureFunctions();
SolidTexturePtr parseTexture(const csg::Source& source);

}  // namespace volt
