#include "navigator/ViewRenderer.h"

#include "util/Stopwatch.h"

#include <exception>

namespace volt {

SceneDesc previewOf(const SceneDesc& desc) {
    SceneDesc p = desc;
    p.image.width = std::max(1, desc.image.width / 4);
    p.image.height = std::max(1, desc.image.height / 4);
    p.image.samples = 1;
    p.image.adaptive = 0.0;
    p.render.maxDepth = 0;
    return p;
}

ViewRenderer::ViewRenderer(ViewSession& session, std::mutex& sessionLock, Sink sink)
    : session_(session), sessionLock_(sessionLock), sink_(std::move(sink)), worker_([this] { run(); }) {}

ViewRenderer::~ViewRenderer() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
        ++wanted_;  // the render under way stops at its next tile
    }
    wake_.notify_one();
    worker_.join();
}

std::uint64_t ViewRenderer::request() {
    std::uint64_t mine;
    {
        std::lock_guard lock(mutex_);
        mine = ++wanted_;
    }
    wake_.notify_one();
    return mine;
}

void ViewRenderer::run() {
    for (;;) {
        std::uint64_t generation;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || wanted_.load() > started_; });
            if (stop_) return;
            generation = started_ = wanted_.load();
        }
        try {
            renderGeneration(generation);
        } catch (const std::exception& e) {
            ViewEvent error;
            error.kind = ViewEvent::Kind::Error;
            error.generation = generation;
            error.message = e.what();
            sink_(error);
        }
    }
}

void ViewRenderer::renderGeneration(std::uint64_t generation) {
    Stopwatch clock;
    double seconds = 0.0;
    auto stale = [&] { return wanted_.load() != generation; };
    for (int pass = 0; pass < 2 && !stale(); ++pass) {
        Scene scene = [&] {
            std::lock_guard lock(sessionLock_);
            return session_.build(pass == 0 ? previewOf(session_.desc()) : session_.desc());
        }();
        RenderControl control;
        control.cancelled = stale;
        control.tileDone = [&](const Image& image, const TileRect& r) {
            if (stale()) return;  // a newer view is on its way: its tiles, not these
            ViewEvent e;
            e.generation = generation, e.pass = pass, e.width = image.width, e.height = image.height,
            e.tile = r;
            e.rgba.reserve(std::size_t(r.x1 - r.x0) * std::size_t(r.y1 - r.y0) * 4);
            for (int y = r.y0; y < r.y1; ++y)
                for (int x = r.x0; x < r.x1; ++x) {
                    const float* px = image.pixel(x, y);
                    e.rgba.insert(e.rgba.end(), {srgbByte(px[0]), srgbByte(px[1]), srgbByte(px[2]), 255});
                }
            sink_(e);
        };
        render(scene, "", &control);
        if (stale()) return;
        ViewEvent done;
        done.kind = ViewEvent::Kind::PassDone;
        done.generation = generation, done.pass = pass, done.width = scene.image.width,
        done.height = scene.image.height, done.seconds = seconds += clock.lap();
        sink_(done);
    }
}

}  // namespace volt
