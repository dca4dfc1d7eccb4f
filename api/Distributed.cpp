#include "api/Distributed.h"

#include "api/DistributedBricks.h"
#include "api/RenderSetup.h"
#include "render/Scene.h"
#include "util/Progress.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>

namespace volt::api {
namespace {


// What a rank sends rank 0 before a frame's pixels (Frames): the frame's size, or its error's.
struct FrameHeader {
    std::int32_t failed = 0;
    std::int32_t width = 0, height = 0;
    std::uint32_t errorBytes = 0;
};
constexpr int kHeaderTag = 10, kPixelsTag = 11, kAlphaTag = 12, kErrorTag = 13;

std::string what(const std::exception_ptr& e) {
    try {
        std::rethrow_exception(e);
    } catch (const std::bad_alloc&) {
        return "out of memory: the job needs more than this machine could give it";
    } catch (const std::exception& x) {
        return x.what();
    } catch (...) {
        return "an error";
    }
}

FramesReport byTiles(Mpi& mpi, SceneFile& scene, int first, int last, FrameSink* sink, const RenderOptions& o) {
    FramesReport report;
    const Clock::time_point start = Clock::now();
    const bool root = mpi.rank() == 0;
    Mpi::Counter tiles(mpi);
    RenderControl base;
    mpi.agree([&] { base = prepare(scene, o); });
    const int threads = mpi.max(o.threads > 0 ? o.threads : tbb::this_task_arena::max_concurrency());
    for (int f = first; f <= last; ++f) {
        const Clock::time_point frameStart = Clock::now();
        std::optional<Scene> built;
        mpi.agree([&] {
            built.emplace(scene.build(scene.frame(f)));
            if (root) sink->expect(built->image.width, built->image.height);
        });
        if (root && f == first) report.notes = built->notes, report.details = built->details;
        const int width = built->image.width, height = built->image.height;
        const bool adaptive = built->image.adaptive > 0.0 && built->image.samples > 1;
        // The tiles of one process with as many threads as the job has.
        RenderControl control = base;
        control.tileSize = renderTileSize(width, height, threads * mpi.size());
        const int tile = control.tileSize, tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
        const long long tileCount = static_cast<long long>(tilesX) * tilesY;
        // The tiles this rank has rendered in the last pass; rank 0 shows the job's progress by
        // the numbers it draws.
        std::vector<std::atomic<bool>> mine(static_cast<std::size_t>(tileCount));
        const bool show = root && o.terminalProgress;
        std::optional<Progress> progress;
        if (show) progress.emplace("render", std::uint64_t(tileCount) * (adaptive ? 2 : 1));
        std::atomic<long long> shown{0};
        control.nextTile = [&](int& t) {
            const long long n = tiles.next();
            if (progress && n <= tileCount)  // the largest number drawn so far, as tiles done
                for (long long seen = shown.load(); n > seen;)
                    if (shown.compare_exchange_weak(seen, n)) progress->advance(std::uint64_t(n - seen));
            t = int(n);
            return n < tileCount;
        };
        control.tileDone = [&](const Image& image, const TileRect& r) {
            mine[std::size_t((r.y0 / tile) * tilesX + r.x0 / tile)] = true;
            if (base.tileDone) base.tileDone(image, r);
        };
        bool merged = false;
        auto merge = [&](Image& image, double* firstColors) {
            tiles.reset();
            mpi.sumToAll(image.rgb.data(), image.rgb.size());
            mpi.sumToAll(image.alpha.data(), image.alpha.size());
            mpi.sumToAll(firstColors, std::size_t(width) * height * 3);
            for (auto& m : mine) m = false;
            if (progress) progress->advance(std::uint64_t(std::max(0LL, tileCount - shown.exchange(0))));
            merged = true;
        };
        control.mergeFirstPass = merge;
        Image image(width, height);
        std::exception_ptr failure;
        try {
            image = inArena(o.threads, [&] { return render(*built, "", &control); });
        } catch (...) {
            failure = std::current_exception();
            image = Image(width, height);
            // The collectives the others make between the passes, with nothing of this rank's.
            if (adaptive && !merged) {
                std::vector<double> none(std::size_t(width) * height * 3, 0.0);
                merge(image, none.data());
            }
            for (auto& m : mine) m = false;
        }
        // Each pixel from the one rank that rendered its tile last: the others' zeros summed in.
        for (int t = 0; t < int(tileCount); ++t) {
            if (mine[std::size_t(t)]) continue;
            const int x0 = (t % tilesX) * tile, y0 = (t / tilesX) * tile;
            for (int y = y0; y < std::min(height, y0 + tile); ++y)
                for (int x = x0; x < std::min(width, x0 + tile); ++x) {
                    std::fill_n(image.pixel(x, y), 3, 0.0f);
                    image.alpha[std::size_t(y) * width + x] = 0.0f;
                }
        }
        mpi.sumToRoot(image.rgb.data(), image.rgb.size());
        mpi.sumToRoot(image.alpha.data(), image.alpha.size());
        tiles.reset();
        if (progress) progress->finish();
        mpi.agree([&] {
            if (failure) throw std::runtime_error(what(failure));
            if (root) sink->add(f, image);
        });
        report.seconds.push_back(since(frameStart));
        if (o.frameDone) o.frameDone(f, f - first + 1);
    }
    mpi.agree([&] {
        if (root) sink->finish();
    });
    report.total = since(start);
    return report;
}

FramesReport byFrames(Mpi& mpi, SceneFile& scene, int first, int last, FrameSink* sink, const RenderOptions& o) {
    FramesReport report;
    const Clock::time_point start = Clock::now();
    const bool root = mpi.rank() == 0;
    RenderControl control;
    mpi.agree([&] { control = prepare(scene, o); });
    std::string error;  // rank 0: the first error met, after which frames are taken but not written
    auto keep = [&](int f, const Image& image) {
        if (!error.empty()) return;
        try {
            sink->expect(image.width, image.height);
            sink->add(f, image);
        } catch (...) {
            error = what(std::current_exception());
        }
    };
    Clock::time_point last_ = start;
    for (int f = first; f <= last; ++f) {
        const int owner = (f - first) % mpi.size();
        if (owner == mpi.rank()) {
            Image image(0, 0);
            std::string failed;
            if (error.empty()) {
                try {
                    const Scene built = scene.build(scene.frame(f));
                    if (root && f == first) report.notes = built.notes, report.details = built.details;
                    const std::string label = root && o.terminalProgress
                                                  ? "frame " + std::to_string(f) + " (" + std::to_string(f - first + 1) +
                                                        " of " + std::to_string(last - first + 1) + ")"
                                                  : "";
                    image = inArena(o.threads, [&] { return render(built, label, &control); });
                } catch (...) {
                    failed = what(std::current_exception());
                }
            }
            if (!root) {
                failed.resize(std::min<std::size_t>(failed.size(), 1u << 20));
                FrameHeader h{!failed.empty(), image.width, image.height, std::uint32_t(failed.size())};
                mpi.send(&h, sizeof h, 0, kHeaderTag);
                if (h.failed) {
                    mpi.send(failed.data(), failed.size(), 0, kErrorTag);
                } else {
                    mpi.send(image.rgb.data(), image.rgb.size() * sizeof(float), 0, kPixelsTag);
                    mpi.send(image.alpha.data(), image.alpha.size() * sizeof(float), 0, kAlphaTag);
                }
                continue;
            }
            if (!failed.empty() && error.empty()) error = failed;
            keep(f, image);
        } else if (root) {
            FrameHeader h;
            mpi.receive(&h, sizeof h, owner, kHeaderTag);
            if (h.failed) {
                std::string message(std::min<std::uint32_t>(h.errorBytes, 1u << 20), '\0');
                mpi.receive(message.data(), message.size(), owner, kErrorTag);
                if (error.empty()) error = message + " (rank " + std::to_string(owner) + ")";
                continue;
            }
            Image image(h.width, h.height);
            mpi.receive(image.rgb.data(), image.rgb.size() * sizeof(float), owner, kPixelsTag);
            mpi.receive(image.alpha.data(), image.alpha.size() * sizeof(float), owner, kAlphaTag);
            keep(f, image);
        }
        if (root) {
            report.seconds.push_back(since(last_));
            last_ = Clock::now();
            if (o.frameDone) o.frameDone(f, f - first + 1);
        }
    }
    mpi.agree([&] {
        if (!root) return;
        if (!error.empty()) throw std::runtime_error(error);
        sink->finish();
    });
    report.total = since(start);
    return report;
}

}  // namespace

FramesReport renderFramesAcross(Mpi& mpi, SceneFile& scene, int first, int last, FrameSink* sink,
                                const RenderOptions& options, Distribute how) {
    // Every frame's values are checked on every rank before any is rendered.
    mpi.agree([&] {
        for (int f = first; f <= last; ++f) scene.frame(f);
    });
    switch (how) {
        case Distribute::Tiles: return byTiles(mpi, scene, first, last, sink, options);
        case Distribute::Frames: return byFrames(mpi, scene, first, last, sink, options);
        case Distribute::Bricks: return renderBricksAcross(mpi, scene, first, last, sink, options);
    }
    return {};
}

}  // namespace volt::api
