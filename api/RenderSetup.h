#pragma once
// What api/Rendering.cpp and api/Distributed*.cpp share (not part of the API): the options made
// the scene's values and a renderer's control, the options' threads as a task arena, and the
// seconds a frame's report counts.

#include "api/Rendering.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <utility>

namespace volt::api {

/// The options' sizes set on the scene as its own values (so checked as the file's), and a
/// renderer's control from the callbacks.
RenderControl prepare(SceneFile& scene, const RenderOptions& options);

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// f() on `threads` threads (0: every core this process may use).
template <typename F>
auto inArena(int threads, F&& f) {
    if (threads == 0) return f();
    tbb::task_arena arena(threads);
    return arena.execute(std::forward<F>(f));
}

}  // namespace volt::api
