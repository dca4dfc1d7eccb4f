// volt render SCENE.toml -o IMAGE: a scene file ray traced, or every frame of its animation in
// one process, each volume opened once (api/Rendering.h).
#include "api/Distributed.h"
#include "api/Rendering.h"
#include "tools/Command.h"
#include "util/Mpi.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

namespace volt::tools {
namespace {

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
        "Ray trace a scene file to an image, or its animation to numbered frames or a video",
        {"SCENE.toml -o IMAGE.png [--width N] [--height N] [--samples N] [--set KEY=VALUE]... [--verbose]",
         "SCENE.toml -o frames/f-%04d.png | -o flight.mp4 [--frames FIRST..LAST]",
         "(under mpirun) SCENE.toml -o OUTPUT [--distribute tiles|frames|bricks]"},
        [](CLI::App& app) {
            struct Args {
                std::string scene, output, frames, distribute;
                std::vector<std::string> sets;
                int width = 0, height = 0, samples = 0;
                bool verbose = false;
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
            app.add_option("--distribute", a->distribute,
                           "under mpirun: deal out each image's tiles to the ranks (tiles, the default), "
                           "whole frames of an animation (frames), or a brick of the largest volume to each "
                           "rank, the parts of each ray merged (bricks); rank 0 writes the output")
                ->check(CLI::IsMember({"tiles", "frames", "bricks"}).description(""));
            app.add_flag("--verbose", a->verbose,
                         "also print what the scene's build chose (the camera `fit` placed)");
            return std::function<int()>([a] {
                std::vector<std::string> sets = a->sets;
                if (a->width) sets.push_back("image.width=" + std::to_string(a->width));
                if (a->height) sets.push_back("image.height=" + std::to_string(a->height));
                if (a->samples) sets.push_back("image.samples=" + std::to_string(a->samples));
                if (!a->distribute.empty() && !startedByMpi())
                    throw std::invalid_argument("--distribute is for a render under mpirun (docs/distributed.md)");
                // Under mpirun every rank opens the scene; rank 0 alone the output (api/Distributed.h).
                Mpi* mpi = startedByMpi() ? &Mpi::world() : nullptr;
                const bool root = !mpi || mpi->rank() == 0;
                std::optional<api::SceneFile> scene;
                std::pair<int, int> range;
                std::unique_ptr<FrameSink> sink;
                auto open = [&] {
                    scene.emplace(api::SceneFile::open(a->scene, sets));
                    range = a->frames.empty() ? std::pair{0, scene->frames() - 1} : frameRange(a->frames, scene->frames());
                    if (root) sink = api::openFrames(a->output, range.first, range.second, scene->framesPerSecond());
                };
                mpi ? mpi->agree(open) : open();
                const auto [first, last] = range;
                const FramesReport report =
                    mpi ? api::renderFramesAcross(*mpi, *scene, first, last, sink.get(), {},
                                                  a->distribute == "frames"   ? api::Distribute::Frames
                                                  : a->distribute == "bricks" ? api::Distribute::Bricks
                                                                              : api::Distribute::Tiles)
                        : api::renderFrames(*scene, first, last, *sink);
                if (mpi) mpi->finish();
                if (!root) endWithoutTeardown();
                for (const std::string& note : report.notes)
                    std::fprintf(stderr, "volt render: %s\n", note.c_str());
                if (a->verbose)
                    for (const std::string& detail : report.details) std::printf("%s\n", detail.c_str());
                const std::string summary = report.summary();
                if (!summary.empty()) std::printf("%s\n", summary.c_str());
                endWithoutTeardown();
                return 0;
            });
        },
        {"volt render samples/figure2/scene.toml -o figure2.png",
         "volt render scene.toml -o preview.png --width 320 --height 240 --samples 1",
         "volt render scene.toml -o close.png --set camera.fov=20 --set object.head.isovalue=60",
         "volt render samples/figure11/flight.toml -o flight.mp4   # every frame, one process",
         "mpirun -np 4 volt render scene.toml -o big.png --threads 8  # 4 ranks of 8 threads"}};
}

}  // namespace volt::tools
