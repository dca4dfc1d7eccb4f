#pragma once
// Frames rendered into a sink: the one loop over an animation's frames that every front end
// uses (volt render, the navigator's 'Render image', api/Rendering.h). A sink is numbered image
// files ("frames/f-%04d.png"), one image, or a video (.mp4, .mkv, .mov: H.264; .webm: VP9); it
// checks every destination before the first frame is rendered, so that an animation refused at
// its third frame has replaced nothing.
//
//   auto sink = volt::openFrameSink("frames/f-%04d.png", 0, 59, 24.0);
//   volt::FramesReport r = volt::renderFrames(0, 59, [&](int f) { return buildScene(doc.frame(f), &cache); },
//                                             *sink, {});

#include "render/Image.h"
#include "render/Renderer.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace volt {

/// Where rendered frames go, in order of their numbers.
class FrameSink {
public:
    virtual ~FrameSink() = default;
    /// Before a frame is rendered, its size: a video opens at the first (and refuses a size its
    /// codec cannot take before any work).
    virtual void expect(int width, int height) { (void)width, (void)height; }
    virtual void add(int frame, const Image& image) = 0;
    /// After the last frame (a video's trailer); nothing is left half written when it is not called.
    virtual void finish() {}
};

/// "f-%04d.png" at frame 7 is "f-0007.png"; a name without a %d is taken as it is.
class FramePattern {
public:
    /// Throws std::invalid_argument for a pattern with more than one %d or a %d that is not one.
    explicit FramePattern(const std::string& name);
    std::string at(int frame) const;
    bool numbered() const { return numbered_; }

private:
    std::string before_, after_;
    int width_ = 0;
    bool numbered_ = false;
};

/// The sink that `output` names: a video by its extension, else images by FramePattern. Frames
/// first..last: more than one needs a numbered name or a video. Every image's name, and that its
/// format can be written, are checked here; throws std::invalid_argument naming the file.
std::unique_ptr<FrameSink> openFrameSink(const std::filesystem::path& output, int first, int last, double fps);

/// One image file, named as it is (a % in it is no pattern): one frame's sink.
std::unique_ptr<FrameSink> openImageSink(const std::filesystem::path& file);

struct FramesOptions {
    /// Each frame's progress on a terminal: "render", or "frame 7 (2 of 60)" when `animated`.
    bool terminalProgress = true;
    bool animated = false;
    /// Tiles as they finish and cancellation (render/Renderer.h), for every frame.
    RenderControl control;
    /// After each frame is in the sink: its number and the frames done so far.
    std::function<void(int frame, int done)> frameDone;
};

struct FramesReport {
    std::vector<double> seconds;  ///< each frame's, from its scene's build to the sink
    double total = 0.0;
    /// The first frame's scene's notes and details (Scene::notes): what its build decided.
    std::vector<std::string> notes, details;
    /// "60 frames in 12.00 s: 0.200 s a frame (0.190 to 0.400; the first 0.400)"; empty for one.
    std::string summary() const;
};

/// Renders frames first..last, each from sceneAt(frame), into the sink, then finishes it.
FramesReport renderFrames(int first, int last, const std::function<Scene(int frame)>& sceneAt, FrameSink& sink,
                          const FramesOptions& options);

}  // namespace volt
