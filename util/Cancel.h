#pragma once
// Stopping long work from outside it: a signal handler or another thread asks, and the loop that
// does the work - the samplers' top cells (voxelize/SparseWriter.h: CSG models, shapes, meshes,
// neurons) and a render's tiles - stops at its next step, the samplers by throwing Cancelled. The
// CLI never asks (Ctrl-C ends it); the Python module asks on Ctrl-C and raises KeyboardInterrupt.
//
//   volt::clearCancel();
//   std::signal(SIGINT, [](int) { volt::requestCancel(); });
//   try { sample(...); } catch (const volt::Cancelled&) { ... }

#include "util/Error.h"

#include <atomic>

namespace volt {

class Cancelled : public Error {
public:
    Cancelled() : Error("stopped") {}
};

inline std::atomic<bool> cancelFlag{false};  ///< lock-free: a signal handler may set it

inline void requestCancel() noexcept { cancelFlag.store(true, std::memory_order_relaxed); }
inline void clearCancel() noexcept { cancelFlag.store(false, std::memory_order_relaxed); }
inline bool cancelRequested() noexcept { return cancelFlag.load(std::memory_order_relaxed); }
inline void throwIfCancelled() {
    if (cancelRequested()) throw Cancelled();
}

}  // namespace volt
