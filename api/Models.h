#pragma once
// Models and textures through the API (what `volt csg` and `volt texture` do): a .csg model
// volume-sampled (docs/csg.md), a solid texture baked into a volume's color grid
// (docs/textures.md). Each takes a file or the text itself: an argument that names a file that
// exists, or ends in the language's extension, is read as a file. Throws volt::Error
// (api/Error.h), "file:line:col: message" for an error in the text.
//
//   volt::api::Model m = volt::api::buildModel("samples/nut.csg", {});
//   volt::Volume marbled = volt::api::bakeTexture(m.volume, "marble(scale = 4)");

#include "csg/CsgVolume.h"
#include "volume/Volume.h"

#include <string>
#include <vector>

namespace volt::api {

struct ModelOptions {
    csg::Overrides overrides{};  ///< voxel size and filter over the model's own settings
    bool werror = false;         ///< the first warning is the error, before any sampling
};

struct Model {
    Volume volume;
    std::vector<std::string> warnings;  ///< an unused binding, a shape left out of the model
};

/// `model`: a .csg file or a model's text ("sphere(r = 10)").
Model buildModel(const std::string& model, const ModelOptions& options);

/// `texture`: a .texture file or a texture's text ("marble(scale = 4)"); the volume's density
/// is kept and its color grid made from the texture.
Volume bakeTexture(const Volume& volume, const std::string& texture);

/// True when `arg` names a file or ends with `extension` (else it is the language's text).
bool looksLikeFile(const std::string& arg, const char* extension);

}  // namespace volt::api
