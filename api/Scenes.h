#pragma once
// Scene documents through the API: a TOML scene (docs/scene-format.md) from a file or from text,
// with KEY=VALUE edits checked as the file's, and its animation's frames. The volumes it names
// are opened once and shared by every frame rendered from it (api/Rendering.h). Throws
// volt::Error (api/Error.h), "scene.toml:12:5: message" for an error in the text.
//
//   volt::api::SceneFile scene = volt::api::SceneFile::open("samples/figure2/scene.toml");
//   scene.set({"camera.fov=30", "object.nut.material.color=[1, 0, 0]"});
//   for (int f = 0; f < scene.frames(); ++f) volt::SceneDesc d = scene.frame(f);

#include "render/SceneDesc.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace volt {
struct Scene;
}

namespace volt::api {

class SceneFile {
public:
    /// `sets`: KEY=VALUE assignments over the file's values, as `volt render --set`.
    static SceneFile open(const std::filesystem::path& file, const std::vector<std::string>& sets = {});
    /// A scene's text; its paths resolve against `folder`, and messages name `folder`/`name`.
    static SceneFile fromText(const std::string& text, const std::filesystem::path& folder,
                              const std::vector<std::string>& sets = {}, const std::string& name = "scene.toml");
    SceneFile(SceneFile&&) noexcept;
    SceneFile& operator=(SceneFile&&) noexcept;
    ~SceneFile();

    /// Applies the assignments together, all or none (KEY= removes a key so its default holds).
    void set(const std::vector<std::string>& assignments);
    int frames() const;
    double framesPerSecond() const;
    bool animated() const;
    /// The description at frame f, 0 <= f < frames(): every value checked.
    SceneDesc frame(int f);
    /// A description (one of frame()'s, changed or not) built to render, its volumes from the
    /// file's cache.
    Scene build(const SceneDesc& desc);
    /// Lets the cache's volumes go (once the scenes built from them are gone, their memory is
    /// freed); a later build reads them again.
    void releaseVolumes();
    /// The document with its edits, as TOML.
    std::string text();

private:
    struct Impl;
    explicit SceneFile(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace volt::api
