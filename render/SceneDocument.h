#pragma once
// A scene file as a TOML document, parsed once: command-line overrides applied (--set KEY=VALUE)
// and its animation. Any value may be animated,
//
//   [animation]
//   frames = 60            # frame 0 to frame 59
//   fps = 24
//   [camera]
//   eye = { keys = [[0, [0, 0, 100]], [30, [100, 0, 0]], [59, [0, 0, -100]]], interpolation = "smooth" }
//   follow = true          # look along the eye's path (instead of look_at)
//
// numbers and arrays of numbers interpolated (render/Keyframes.h: "smooth", the default, or
// "linear"; integers stay integers), strings and booleans held from their key. Each frame's
// description is read from the document as a still's is (render/SceneDesc.h), so every check
// holds at every frame.
//
//   volt::SceneDocument doc("flight.toml", {"image.width=100"});
//   for (int f = 0; f < doc.frames(); ++f) render(buildScene(doc.frame(f)));

#include "render/Keyframes.h"
#include "render/SceneDesc.h"

#include <toml++/toml.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace volt {

class SceneDocument {
public:
    /// Throws SceneError for a syntax error, a bad override ("--set KEY=VALUE: ...") or a bad
    /// [animation] table or animated value.
    explicit SceneDocument(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
    /// A scene from its text, as if read from `file`: paths in it resolve against file's folder
    /// and messages name it.
    SceneDocument(const std::filesystem::path& file, const std::string& text, const std::vector<std::string>& overrides);
    ~SceneDocument();

    int frames() const { return frames_; }
    double framesPerSecond() const { return fps_; }
    bool animated() const { return animated_; }

    /// The scene at frame f, 0 <= f < frames(). Throws SceneError (with "(frame f)" when animated).
    SceneDesc frame(int f);

    /// Applies KEY=VALUE assignments as --set does (KEY= with nothing after it removes the key,
    /// so that its default holds), then checks the whole - and, when given, `accept` the scene
    /// (a viewer opens its volumes there) - and returns the scene at frame f; on an error none of
    /// them stays (accept's errors come back as SceneError). A value set so is no longer
    /// animated, and setting the camera's eye or look_at stops it following its path or its orbit.
    SceneDesc set(const std::vector<std::string>& assignments, int f,
                  const std::function<void(const SceneDesc&)>& accept = {});
    /// The document as TOML - its animation, keys and edits - for a file beside the original
    /// (toml++ keeps neither comments nor the key order).
    std::string text();
    /// The document at the last frame asked for (its values, edits applied), as parsed TOML.
    const toml::table& table() const { return root_; }

private:
    struct Site;
    struct Written {  ///< where an override wrote, and what it replaced
        toml::table* table;
        std::string key;
        std::unique_ptr<toml::node> previous;
    };
    void parse(const std::string& text, const std::vector<std::string>& overrides);
    Written override(const std::string& assignment);
    void findSites(toml::table& table, const std::string& path);
    void addSite(toml::node& keyed, const std::string& path, toml::table* table, const std::string& key,
                 toml::array* array, std::size_t index);

    std::filesystem::path file_;
    toml::table root_;
    int frames_ = 1;
    double fps_ = 24.0;
    bool animated_ = false;
    std::vector<std::unique_ptr<Site>> sites_;
    bool follow_ = false;  ///< the camera looks along its eye's path
    /// [camera] orbit: the eye on a circle about a center, turning `degrees` over the animation.
    struct Orbit {
        Vec3 center{0.0};
        double radius = 100.0, height = 0.0, degrees = 360.0, start = 0.0;
        bool lookAtCenter = true;  ///< no look_at of its own: it looks at the center
    };
    std::optional<Orbit> orbit_;
};

}  // namespace volt
