#include "util/QuietStderr.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace volt {

QuietStderr::QuietStderr() {
    std::fflush(stderr);
    char name[] = "/tmp/volt-stderr-XXXXXX";
    capture_ = ::mkstemp(name);
    if (capture_ < 0) return;  // nothing captured: the library's words reach the terminal
    ::unlink(name);
    saved_ = ::dup(STDERR_FILENO);
    if (saved_ < 0 || ::dup2(capture_, STDERR_FILENO) < 0) {
        if (saved_ >= 0) ::close(saved_);
        ::close(capture_);
        saved_ = capture_ = -1;
    }
}

QuietStderr::~QuietStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    ::close(capture_);
}

std::string QuietStderr::text() const {
    if (capture_ < 0) return {};
    std::fflush(stderr);
    char buf[512];
    const ssize_t n = ::pread(capture_, buf, sizeof buf, 0);
    if (n <= 0) return {};
    std::string line;
    for (std::string_view s(buf, std::size_t(n)); !s.empty(); s.remove_prefix(1)) {
        const char c = s.front();
        if (c == '\033') {  // an ANSI colour code: ESC [ ... m
            while (!s.empty() && s.front() != 'm') s.remove_prefix(1);
            if (s.empty()) break;
            continue;
        }
        if (c == '\n') {
            if (!line.empty()) break;
            continue;
        }
        if (static_cast<unsigned char>(c) >= 0x20) line += c;
    }
    return line;
}

}  // namespace volt
