#pragma once
// Seconds of wall time between laps, for the stage times that reports print.
//
//   volt::Stopwatch clock;
//   ... double readSeconds = clock.lap();   // since construction or the last lap

#include <chrono>

namespace volt {

class Stopwatch {
public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }

private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace volt
