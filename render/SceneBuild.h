#pragma once
// Building a scene to render from its description (render/SceneDesc.h): each object's kind adds
// its object to the scene through a build context, and volume objects open their files through
// a cache that the frames of an animation (and a navigator's views) share, so that each volume
// is read and indexed once.
//
//   volt::VolumeCache volumes;
//   for (int f = 0; f < doc.frames(); ++f) volt::render(volt::buildScene(doc.frame(f), &volumes));

#include "render/BrickField.h"
#include "render/Scene.h"
#include "render/SceneDesc.h"
#include "volume/Affine.h"
#include "volume/Volume.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>

namespace volt {

class VolumeCache;

/// What a kind's maker builds into: the scene, and where its volumes are opened.
struct BuildContext {
    Scene& scene;
    VolumeCache* volumes = nullptr;  ///< null: each volume opened for this scene alone
};

/// A volume object's volume, read to render (leaves as rays reach them), its render-side index
/// and where its index space lies in the world.
struct RenderVolume {
    Volume volume;
    std::shared_ptr<BrickField> field;
    Affine worldFromIndex;
};
/// What a volume's field keeps besides its ranges: the gradients of its samples (composite
/// shading), and its bricks' copies where they take at most copyBytes (render/BrickField.h).
struct FieldNeeds {
    bool gradients = false;
    std::size_t copyBytes = BrickField::kCopyBytes;
};
/// With the scene's cache, a file already opened with the same gradients is not read again,
/// whatever copies that first opening keeps (a volume seen in two modes is read once).
RenderVolume openVolume(const BuildContext& build, const ObjectDesc& desc, FieldNeeds needs);

/// The volumes opened for the frames of an animation, by file and gradients: each read and
/// indexed once, its bricks built once where rays reach them in any frame.
class VolumeCache {
public:
    std::optional<RenderVolume> find(const std::filesystem::path& file, bool gradients) const;
    void add(const std::filesystem::path& file, bool gradients, const RenderVolume& volume);

private:
    std::map<std::pair<std::filesystem::path, bool>, RenderVolume> volumes_;  ///< by file and gradients
};

/// Loads every volume the description names (each once, with a cache that the frames of an
/// animation share). Throws SceneError naming the scene file and the object's line when a volume
/// cannot be read or does not fit.
Scene buildScene(const SceneDesc& desc, VolumeCache* cache = nullptr);

}  // namespace volt
