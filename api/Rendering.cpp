#include "api/Rendering.h"

#include "api/Error.h"
#include "api/RenderSetup.h"
#include "render/Scene.h"

namespace volt::api {

RenderControl prepare(SceneFile& scene, const RenderOptions& o) {
    std::vector<std::string> sets;
    if (o.width > 0) sets.push_back("image.width=" + std::to_string(o.width));
    if (o.height > 0) sets.push_back("image.height=" + std::to_string(o.height));
    if (o.samples > 0) sets.push_back("image.samples=" + std::to_string(o.samples));
    if (!sets.empty()) scene.set(sets);
    if (o.threads < 0) throw std::invalid_argument("threads must be 0 (every core) or more");
    RenderControl control;
    control.tileDone = o.tileDone;
    control.cancelled = o.cancelled;
    return control;
}

Image renderFrame(SceneFile& scene, int frame, const RenderOptions& o) {
    return guarded([&] {
        const RenderControl control = prepare(scene, o);
        const Scene built = scene.build(scene.frame(frame));
        return inArena(o.threads, [&] { return render(built, o.terminalProgress ? "render" : "", &control); });
    });
}

std::unique_ptr<FrameSink> openFrames(const std::filesystem::path& output, int first, int last, double fps) {
    return guarded([&] { return openFrameSink(output, first, last, fps); });
}

FramesReport renderFrames(SceneFile& scene, int first, int last, FrameSink& sink, const RenderOptions& o) {
    return guarded([&] {
        FramesOptions options;
        options.control = prepare(scene, o);
        options.terminalProgress = o.terminalProgress;
        options.animated = scene.animated();
        options.frameDone = o.frameDone;
        // Every frame's values are checked before any is rendered.
        for (int f = first; f <= last; ++f) scene.frame(f);
        return inArena(o.threads, [&] {
            return volt::renderFrames(first, last, [&](int f) { return scene.build(scene.frame(f)); }, sink, options);
        });
    });
}

}  // namespace volt::api
