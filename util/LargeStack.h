#pragma once
// Runs a function on a thread of its own with a stack of a given size, and returns its value or
// rethrows its exception. For recursive work whose depth the input sets (the languages'
// evaluator): the stack is reserved, not committed, so only the depth actually reached costs memory,
// and the limit on depth no longer depends on the caller's thread (8 MiB on Linux's main thread,
// less on a worker, far less under AddressSanitizer's larger frames).
//
//   Value v = volt::onLargeStack(128 << 20, [&] { return evaluate(program); });

#include <cstddef>
#include <exception>
#include <functional>
#include <optional>

namespace volt {

/// Runs `work` on a thread with `stackBytes` of stack; throws std::runtime_error when no such
/// thread can be made.
void runOnLargeStack(std::size_t stackBytes, const std::function<void()>& work);

template <typename F>
auto onLargeStack(std::size_t stackBytes, F&& f) -> decltype(f()) {
    std::optional<decltype(f())> result;
    std::exception_ptr error;
    runOnLargeStack(stackBytes, [&] {
        try {
            result.emplace(f());
        } catch (...) {
            error = std::current_exception();
        }
    });
    if (error) std::rethrow_exception(error);
    return std::move(*result);
}

}  // namespace volt
