#pragma once
// What `volt serve` keeps of a scene between requests: the document, with the page's edits
// applied as --set assignments (render/SceneDocument.h), the current description, and the
// volumes, opened once and shared by every view. Not thread-safe: the server holds its lock.
//
//   volt::ViewSession session("samples/figure2/scene.toml");
//   session.set({"camera.eye=[0, 60, -90]", "object.nut.material.color=[1, 0, 0]"});
//   volt::Scene scene = session.build(session.desc());
//   std::string json = session.outline();   // objects, lights, settings, histograms
//   std::filesystem::path saved = session.save();

#include "render/Scene.h"
#include "render/SceneDocument.h"
#include "render/SceneBuild.h"

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace volt {

class ViewSession {
public:
    /// Throws SceneError for a scene that does not load.
    explicit ViewSession(const std::filesystem::path& scene);

    /// Applies the assignments together, all or none; throws SceneError naming the bad one.
    void set(const std::vector<std::string>& assignments);
    const SceneDesc& desc() const { return desc_; }
    /// The scene of a description (the current one, or one changed for a preview), its volumes
    /// from the session's cache.
    Scene build(const SceneDesc& desc);
    /// JSON for the page: the file, the image and render settings, the camera, each object's
    /// kind, name, mode, isovalue, material, effects and transfer function with a histogram of
    /// its volume's values, each light.
    std::string outline();
    /// Writes the document with its edits to NAME-view.toml beside the scene (a new file: toml++
    /// keeps neither comments nor key order); a file of that name not written by Volt is refused.
    std::filesystem::path save();
    /// Where a rendered view goes: NAME-view.EXTENSION beside the scene.
    std::filesystem::path outputBeside(const std::string& extension) const;
    const std::filesystem::path& file() const { return file_; }
    bool animated() const { return document_->animated(); }
    /// Every frame of the animation with the edits made (one frame when still).
    std::vector<SceneDesc> frames();
    double framesPerSecond() const { return document_->framesPerSecond(); }

private:
    std::filesystem::path file_;
    std::unique_ptr<SceneDocument> document_;
    SceneDesc desc_;
    VolumeCache cache_;
    std::map<std::filesystem::path, std::string> histograms_;  ///< JSON, by volume file
};

}  // namespace volt
