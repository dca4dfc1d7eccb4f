#include "util/Progress.h"

#include <unistd.h>

#include <cstdio>

namespace volt {

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

void notice(const std::string& message) { std::fprintf(stderr, "volt: %s\n", message.c_str()); }

Progress::Progress(std::string label, std::uint64_t total, bool show)
    : label_(std::move(label)), total_(total ? total : 1), enabled_(show && stderrIsTerminal()) {}

Progress::~Progress() { finish(); }

void Progress::advance(std::uint64_t n) {
    const std::uint64_t done = done_.fetch_add(n) + n;
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_, std::try_to_lock);  // never make a worker wait to draw
    if (!lock || now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    draw(done);
}

void Progress::draw(std::uint64_t done) {
    std::fprintf(stderr, "\r%s: %3d%%", label_.c_str(), static_cast<int>(100.0 * done / total_));
    std::fflush(stderr);
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    if (finished_ || !enabled_) return;
    finished_ = true;
    draw(total_);
    std::fputc('\n', stderr);
}

}  // namespace volt
