#pragma once
// Progress of long work (voxelizing, rendering) on a terminal; silent when stderr is not one.
//
//   volt::Progress progress("render", tileCount);
//   ... progress.advance();      // from any thread
//   progress.finish();           // or let the destructor do it

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace volt {

/// Whether standard error is a terminal: progress and reports show only there (or when asked).
bool stderrIsTerminal();

/// One line "volt: message" on stderr, for what a user should know that does not stop the work
/// (terminal or not).
void notice(const std::string& message);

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
    bool finished_ = false;
    std::mutex mutex_;
    std::chrono::steady_clock::time_point lastDraw_;
};

}  // namespace volt
