#pragma once
// Errors across the API: every function of api/ throws volt::Error (util/Error.h) and nothing
// else, its what() Volt's one-line message naming the file and, where there is one, the line and
// column. What a library below throws in its own type (std::invalid_argument, std::bad_alloc,
// OpenVDB's) is turned into one here.
//
//   try {
//       volt::api::writeVolume(volt::api::importScan("head.nii.gz", {}), "head.vdb");
//   } catch (const volt::Error& e) {
//       std::fprintf(stderr, "volt: %s\n", e.what());
//   }

#include "util/Error.h"

#include <utility>

namespace volt::api {

/// Inside a catch block: throws the exception being handled as a volt::Error.
[[noreturn]] void rethrowAsError();

/// Runs f, its exceptions turned into volt::Error: every API function is one of these.
template <typename F>
auto guarded(F&& f) -> decltype(f()) {
    try {
        return std::forward<F>(f)();
    } catch (...) {
        rethrowAsError();
    }
}

}  // namespace volt::api
