#pragma once
// Progress of long work (voxelizing, rendering) on a terminal; silent when stderr is not one.
// A front end that shows progress its own way (the Python module's callbacks) sets an observer,
// which every Progress also tells, at most every 100 ms and once at the end.
//
//   volt::Progress progress("render", tileCount);
//   ... progress.advance();      // from any thread
//   progress.finish();           // or let the destructor do it

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace volt {

/// Whether standard error is a terminal: progress and reports show only there (or when asked).
/// Under mpirun, whether it is rank 0's and mpirun's stderr is a terminal.
bool stderrIsTerminal();

/// One line "volt: message" on stderr, for what a user should know that does not stop the work
/// (terminal or not).
void notice(const std::string& message);

/// Called from the working threads with a Progress's label and its fraction done, 1 at the end;
/// empty: none (the default). Not for work already under way.
using ProgressObserver = std::function<void(const std::string& label, double fraction)>;
void setProgressObserver(ProgressObserver observer);

class Progress {
public:
    /// `show` false: never drawn, also on a terminal.
    Progress(std::string label, std::uint64_t total, bool show = true);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void advance(std::uint64_t n = 1);
    void finish();

private:
    void draw(std::uint64_t done);

    std::string label_;
    std::uint64_t total_;
    std::atomic<std::uint64_t> done_{0};
    bool enabled_;
    ProgressObserver observer_;  ///< the observer when this Progress began
    bool finished_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace volt
