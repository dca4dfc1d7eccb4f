#pragma once
// The texture language: the .csg language's syntax (bindings, calls with named arguments,
// vectors, lists, arithmetic; docs/textures.md) with a table of texture functions.
//
//   volt::SolidTexturePtr t = volt::parseTexture(volt::lang::inlineSource(
//       "mix(marble(scale = 4), wood(scale = 2), noise(scale = 10))"));
//
// Errors throw lang::Error "file:line:col: message" ("<expr>:col: ..." inline).

#include "lang/Evaluator.h"
#include "lang/Source.h"
#include "texture/SolidTexture.h"

namespace volt {

/// The language's type of textures: a SolidTexture.
inline constexpr lang::ObjectType<SolidTexture> kTexture{{"a texture"}};

const lang::FunctionTable& textureFunctions();
SolidTexturePtr parseTexture(const lang::Source& source);

}  // namespace volt
