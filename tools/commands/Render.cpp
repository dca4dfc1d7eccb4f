// volt render SCENE.toml -o IMAGE: a scene file ray traced (render/Renderer.h), or every frame of
// its animation in one process (render/SceneDocument.h), each volume opened once.
#include "render/Renderer.h"
#include "render/SceneDocument.h"
#include "render/SceneKinds.h"
#include "tools/Command.h"
#include "util/AtomicFile.h"
#include "util/ImageFiles.h"
#include "util/Progress.h"
#include "util/Stopwatch.h"
#include "util/VideoFile.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace volt::tools {
namespace {

// "f-%04d.png" at frame 7 is "f-0007.png"; a name without a %d is taken as it is.
struct FramePattern {
    std::string before, after;
    int width = 0;
    bool numbered = false;

    explicit FramePattern(const std::string& name) {
        const auto at = name.find('%');
        if (at == std::string::npos) {
            before = name;
            return;
        }
        std::size_t i = at + 1;
        while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
        if (i >= name.size() || name[i] != 'd' || i - at > 4 || name.find('%', i) != std::string::npos)
            throw std::invalid_argument(name + ": a frame pattern has one %d or %0Nd (f-%04d.png)");
        width = i > at + 1 ? std::stoi(name.substr(at + 1, i - at - 1)) : 0;
        before = name.substr(0, at), after = name.substr(i + 1), numbered = true;
    }
    std::string at(int frame) const {
        if (!numbered) return before;
        std::string n = std::to_string(frame);
        if (int(n.size()) < width) n.insert(0, width - n.size(), '0');
        return before + n + after;
    }
};

// "--frames 10..20" or "--frames 7": the first and last frame (inclusive).
std::pair<int, int> frameRange(const std::string& text, int frames) {
    int first = 0, last = 0;
    char tail = 0;
    if (const auto dots = text.find(".."); dots != std::string::npos) {
        if (std::sscanf(text.c_str(), "%d..%d%c", &first, &last, &tail) != 2)
            throw CLI::ValidationError("--frames", "'" + text + "' is not FIRST..LAST or N");
    } else if (std::sscanf(text.c_str(), "%d%c", &first, &tail) == 1) {
        last = first;
    } else {
        throw CLI::ValidationError("--frames", "'" + text + "' is not FIRST..LAST or N");
    }
    if (first < 0 || last >= frames || first > last)
        throw std::invalid_argument("--frames " + text + ": the scene has frames 0 to " +
                                    std::to_string(frames - 1));
    return {first, last};
}

}  // namespace

Command renderCommand() {
    return {
        "render",
        "Ray trace a scene file to an image, or its animation to numbered frames",
        {"SCENE.toml -o IMAGE.png [--width N] [--height N] [--samples N] [--set KEY=VALUE]...",
         "SCENE.toml -o frames/f-%04d.png | -o flight.mp4 [--frames FIRST..LAST]"},
        [](CLI::App& app) {
            struct Args {
                std::string scene, output, frames;
                std::vector<std::string> sets;
                int width = 0, height = 0, samples = 0;
            };
            auto a = std::make_shared<Args>();
            app.add_option("scene", a->scene, "a scene .toml file")->required();
            app.add_option("-o,--output", a->output,
                           "the image to write (.png, .exr, .tif, .jpg); for an animation a pattern "
                           "with %04d, the frame's number, or a video (.mp4, .mkv, .mov: H.264; .webm: VP9)")
                ->required()
                ->check(kFileName);
            app.add_option("--width", a->width, "the image's width, over the file's [image] width")
                ->check(wholeNumberIn(1, 65536));
            app.add_option("--height", a->height, "the image's height, over the file's")
                ->check(wholeNumberIn(1, 65536));
            app.add_option("--samples", a->samples, "samples per pixel, over the file's")
                ->check(wholeNumberIn(1, 4096));
            app.add_option("--set", a->sets,
                           "KEY=VALUE: any scene key over the file's, checked as the file's "
                           "(camera.fov=20, object.2.isovalue=0.3, object.brain.visible=false)");
            app.add_option("--frames", a->frames, "FIRST..LAST or N: the frames of the animation to render");
            return std::function<int()>([a] {
                std::vector<std::string> sets = a->sets;
                if (a->width) sets.push_back("image.width=" + std::to_string(a->width));
                if (a->height) sets.push_back("image.height=" + std::to_string(a->height));
                if (a->samples) sets.push_back("image.samples=" + std::to_string(a->samples));
                SceneDocument doc(a->scene, sets);
                const auto [first, last] =
                    a->frames.empty() ? std::pair{0, doc.frames() - 1} : frameRange(a->frames, doc.frames());
                const bool video = isVideoFile(a->output);
                const FramePattern pattern(video ? std::string() : a->output);
                if (video)
                    checkDestination(a->output);
                else if (last > first && !pattern.numbered)
                    throw std::invalid_argument(
                        a->output + ": " + std::to_string(last - first + 1) +
                        " frames need a numbered name, as frames/f-%04d.png, or a video, as flight.mp4");
                // Every frame is checked before any is written (its file name, then its values):
                // an animation refused at its third frame must not have replaced the first two.
                for (int f = first; f <= last && !video; ++f) checkDestination(pattern.at(f));
                if (!video) isLinearFormat(pattern.at(first));  // a format that can be written
                for (int f = first; f <= last; ++f) doc.frame(f);

                VolumeCache volumes;
                std::unique_ptr<VideoFile> videoFile;
                std::vector<double> seconds;
                Stopwatch all;
                for (int f = first; f <= last; ++f) {
                    Stopwatch watch;
                    const SceneDesc desc = doc.frame(f);
                    const Scene scene = buildScene(desc, &volumes);
                    const std::string label = doc.animated() ? "frame " + std::to_string(f) + " (" +
                                                                   std::to_string(f - first + 1) + " of " +
                                                                   std::to_string(last - first + 1) + ")"
                                                             : "render";
                    if (video && !videoFile)
                        videoFile = std::make_unique<VideoFile>(a->output, desc.image.width,
                                                                desc.image.height, doc.framesPerSecond());
                    const Image image = render(scene, label);
                    if (video)
                        videoFile->add(srgbBytes(image));
                    else
                        writeImage(image, pattern.at(f));
                    seconds.push_back(watch.lap());
                }
                if (videoFile) videoFile->finish();
                if (seconds.size() > 1) {
                    const auto [lo, hi] = std::minmax_element(seconds.begin(), seconds.end());
                    const double total = all.lap();
                    std::printf("%zu frames in %.2f s: %.3f s a frame (%.3f to %.3f; the first %.3f)\n",
                                seconds.size(), total, total / seconds.size(), *lo, *hi, seconds.front());
                }
                endWithoutTeardown();
                return 0;
            });
        }};
}

}  // namespace volt::tools
