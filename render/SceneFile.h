#pragma once
// Reading a scene's TOML into its description (render/SceneDesc.h): the keys every object has,
// then its kind's (render/SceneKinds.h), each value checked where it stands.
//
//   volt::SceneDesc desc = volt::loadSceneDesc("samples/figure2/scene.toml");

#include "render/SceneDesc.h"

#include <toml++/toml.h>

#include <filesystem>

namespace volt {

/// Parses a scene file (its first frame, if animated: render/SceneDocument.h). Throws SceneError
/// "file:line:col: message" for a syntax error, an unknown key, a value of the wrong type or out
/// of range, or a volume file that does not exist.
SceneDesc loadSceneDesc(const std::filesystem::path& file);
/// The description of a parsed scene document (`file` for messages and relative paths).
SceneDesc readSceneDesc(const toml::table& root, const std::filesystem::path& file);

}  // namespace volt
