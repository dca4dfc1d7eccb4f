#pragma once
// A piece of language text (.csg, .texture) and where it came from, and the error that points
// into it.
//
//   volt::lang::Source src = volt::lang::loadSource("samples/nut.csg");  // or inlineSource("sphere(20)")

#include "lang/Ast.h"

#include "util/Error.h"

#include <stdexcept>
#include <string>

namespace volt::lang {

struct Source {
    std::string name;  ///< a file's path, or "<expr>" for an expression on the command line
    std::string text;
    bool isInline = false;

    /// "file:line:col: message", or "<expr>:col: message" for a one-line inline expression.
    std::string format(Loc loc, const std::string& message) const;
};

/// Reads a file; throws Error "path: why" when it is not a regular file (a FIFO, a device, a
/// folder), larger than 64 MiB, or cannot be read.
Source loadSource(const std::string& path);
/// An expression given on the command line.
Source inlineSource(const std::string& expression);

/// A syntax or evaluation error, its message "file:line:col: message".
class Error : public volt::Error {
public:
    using volt::Error::Error;
};

[[noreturn]] inline void fail(const Source& src, Loc loc, const std::string& message) {
    throw Error(src.format(loc, message));
}

}  // namespace volt::lang
