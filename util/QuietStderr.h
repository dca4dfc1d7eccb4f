#pragma once
// Keeps what a library prints on stderr (OpenVDB's "WARN: ...", libpng's "libpng error: ...")
// off the terminal while Volt calls it, so that a failure is reported once, in Volt's words.
// The text is kept for the caller to fold into its own message.
//
//   volt::QuietStderr quiet;
//   ... call the library ...
//   const std::string said = quiet.text();   // first line of what it printed, or empty
//
// Only for short calls on one thread: a progress bar drawn meanwhile would be swallowed too.

#include <string>

namespace volt {

class QuietStderr {
public:
    QuietStderr();
    ~QuietStderr();
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

    /// The first line the library printed so far, without colour codes; empty if none.
    std::string text() const;

private:
    int saved_ = -1;
    int capture_ = -1;
};

}  // namespace volt
