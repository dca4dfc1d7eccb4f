#pragma once
// The message of the language error (lang::Error, "file:line:col: message") that running `f`
// throws, or "" when it throws none: for tests of .csg and texture errors.
//
//   EXPECT_EQ(languageError([&] { buildVolume(src); }), "part.csg:2:8: ...");

#include "lang/Source.h"

#include <string>

namespace volt::test {

template <typename F>
std::string languageError(F&& f) {
    try {
        f();
    } catch (const lang::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace volt::test
