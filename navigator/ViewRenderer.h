#pragma once
// The navigator's renders: each change of the view is a new generation, which stops the older
// one's work at its next tile. A generation renders in two passes - a preview (a quarter of the
// resolution each way, one sample a pixel, no reflections or refraction), then the full image
// as the scene asks for it - and hands each tile to the sink as soon as it is done, as 8-bit
// sRGB, the bytes a PNG of the same render holds. A stale generation's tiles are not handed on.
//
//   volt::ViewRenderer renderer(session, lock, [&](const volt::ViewEvent& e) { broadcast(e); });
//   session.set(...);  const std::uint64_t mine = renderer.request();

#include "navigator/ViewSession.h"
#include "render/Renderer.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace volt {

struct ViewEvent {
    enum class Kind { Tile, PassDone, Error } kind = Kind::Tile;
    std::uint64_t generation = 0;
    int pass = 0;               ///< 0: the preview, 1: the full image
    int width = 0, height = 0;  ///< the pass's image
    TileRect tile{0, 0, 0, 0};
    std::vector<unsigned char> rgba;  ///< the tile's pixels, alpha 255
    double seconds = 0.0;             ///< PassDone: since the request
    std::string message;              ///< Error
};

/// The preview of a scene: a quarter of the size each way (at least 1), one sample, no bounces.
SceneDesc previewOf(const SceneDesc& desc);

class ViewRenderer {
public:
    using Sink = std::function<void(const ViewEvent&)>;
    /// `sessionLock` guards the session; the renderer holds it only while it builds a scene.
    ViewRenderer(ViewSession& session, std::mutex& sessionLock, Sink sink);
    ~ViewRenderer();
    ViewRenderer(const ViewRenderer&) = delete;
    ViewRenderer& operator=(const ViewRenderer&) = delete;

    /// Renders the session's current view; the generation before it stops. Returns the new one.
    std::uint64_t request();

private:
    void run();
    void renderGeneration(std::uint64_t generation);

    ViewSession& session_;
    std::mutex& sessionLock_;
    Sink sink_;
    std::atomic<std::uint64_t> wanted_{0};
    std::uint64_t started_ = 0;
    bool stop_ = false;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::thread worker_;
};

}  // namespace volt
