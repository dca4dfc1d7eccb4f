#include "util/Progress.h"

#include "util/Mpi.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace volt {

bool stderrIsTerminal() {
    // Under mpirun: rank 0, when mpirun itself writes to a terminal (util/Mpi.h).
    static const bool terminal = isatty(STDERR_FILENO) == 1 ||
                                 (startedByMpi() && rankFromEnvironment() == 0 && launcherOnTerminal());
    return terminal;
}

void notice(const std::string& message) { std::fprintf(stderr, "volt: %s\n", message.c_str()); }

namespace {
std::mutex observing;
ProgressObserver observer;
}  // namespace

void setProgressObserver(ProgressObserver o) {
    std::lock_guard lock(observing);
    observer = std::move(o);
}

Progress::Progress(std::string label, std::uint64_t total, bool show)
    : label_(std::move(label)), total_(total ? total : 1), enabled_(show && stderrIsTerminal()) {
    std::lock_guard lock(observing);
    observer_ = observer;
}

Progress::~Progress() { finish(); }

void Progress::advance(std::uint64_t n) {
    const std::uint64_t done = done_.fetch_add(n) + n;
    if (!enabled_ && !observer_) return;
    const auto now = std::chrono::steady_clock::now();
    std::unique_lock lock(mutex_, std::try_to_lock);  // never make a worker wait to draw
    if (!lock || now - lastDraw_ < std::chrono::milliseconds(100)) return;
    lastDraw_ = now;
    draw(done);
}

void Progress::draw(std::uint64_t done) {
    if (observer_) observer_(label_, std::min(1.0, double(done) / double(total_)));
    if (!enabled_) return;
    std::fprintf(stderr, "\r%s: %3d%%", label_.c_str(), static_cast<int>(100.0 * done / total_));
    std::fflush(stderr);
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    if (finished_ || (!enabled_ && !observer_)) return;
    finished_ = true;
    draw(total_);
    if (enabled_) std::fputc('\n', stderr);
}

}  // namespace volt
