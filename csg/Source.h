#pragma once
// A piece of .csg text and where it came from, and the error that points into it.

#include "csg/Ast.h"

#include <stdexcept>
#include <string>

namespace volt::csg {

struct Source {
    std::string name;  ///< a file's path, or "<expr>" for an expression on the command line
    std::string text;
    bool isInline = false;

    /// "file:line:col: message", or "<expr>:col: message" for a one-line inline expression.
    std::string format(Loc loc, const std::string& message) const;
};

class CsgError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const Source& src, Loc loc, const std::string& message) {
    throw CsgError(src.format(loc, message));
}

}  // namespace volt::csg
