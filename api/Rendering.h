#pragma once
// Rendering through the API: a frame of a scene into an image buffer, or a range of frames into
// a sink - numbered image files, one image, or a video (render/Frames.h) - the one loop that
// `volt render` and the navigator use too. Throws volt::Error (api/Error.h).
//
//   volt::api::SceneFile scene = volt::api::SceneFile::open("flight.toml");
//   volt::api::RenderOptions o;  o.width = 640;  o.threads = 4;
//   o.cancelled = [&] { return stop.load(); };
//   volt::Image still = volt::api::renderFrame(scene, 0, o);   // linear RGB floats
//   auto sink = volt::api::openFrames("flight.mp4", 0, scene.frames() - 1, scene.framesPerSecond());
//   std::puts(volt::api::renderFrames(scene, 0, scene.frames() - 1, *sink, o).summary().c_str());

#include "api/Scenes.h"
#include "render/Frames.h"

#include <functional>

namespace volt::api {

struct RenderOptions {
    /// Over the scene's where above 0: set on it as `--set image.width=N` would be, so checked as
    /// the file's values are, and kept.
    int width = 0, height = 0, samples = 0;
    int threads = 0;                         ///< 0: every core this process may use
    bool terminalProgress = true;            ///< a progress line on a terminal (none off one)
    /// Called on a worker thread as each tile's pixels are final: progress, or an image built
    /// up as it renders.
    std::function<void(const Image& image, const TileRect& tile)> tileDone;
    /// Asked before each tile: true stops the render, whose image is then incomplete.
    std::function<bool()> cancelled;
    /// After each frame of renderFrames is in its sink: its number and the frames done.
    std::function<void(int frame, int done)> frameDone;
};

Image renderFrame(SceneFile& scene, int frame, const RenderOptions& options = {});

/// The sink `output` names for frames first..last (render/Frames.h): every destination checked
/// before any frame is rendered.
std::unique_ptr<FrameSink> openFrames(const std::filesystem::path& output, int first, int last, double fps);

/// Frames first..last of the scene, each checked before any is rendered, into the sink.
FramesReport renderFrames(SceneFile& scene, int first, int last, FrameSink& sink, const RenderOptions& options = {});

}  // namespace volt::api
