#include "tools/Command.h"

#include "util/InputChecks.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace volt::tools {

namespace {

// CLI11's own range checks print the largest double in full.
CLI::Validator numberAtLeast(double least, bool strictly, const char* what) {
    return CLI::Validator(
        [=](std::string& text) {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            const bool ok = end != text.c_str() && *end == '\0' && std::isfinite(v) &&
                            (strictly ? v > least : v >= least);
            return ok ? std::string() : printable(text) + " is not " + what;
        },
        strictly ? "POSITIVE" : "NONNEGATIVE");
}

}  // namespace

const CLI::Validator kPositive = numberAtLeast(0.0, true, "a positive number");
const CLI::Validator kNonNegative = numberAtLeast(0.0, false, "a number of zero or more");
const CLI::Validator kFileName = CLI::Validator(
    [](std::string& text) { return text.empty() ? std::string("the file name is empty") : std::string(); }, "FILE");

CLI::Validator wholeNumberIn(long long lo, long long hi) {
    return CLI::Validator(
        [=](std::string& text) {
            char* end = nullptr;
            errno = 0;
            const long long v = std::strtoll(text.c_str(), &end, 10);
            const bool ok = end != text.c_str() && *end == '\0' && errno == 0 && v >= lo && v <= hi;
            return ok ? std::string()
                      : printable(text) + " is not a whole number from " + std::to_string(lo) + " to " +
                            std::to_string(hi);
        },
        "N");
}

template <typename T>
std::array<T, 3> triple(const std::string& text, const char* option) {
    std::string s = text;
    std::replace(s.begin(), s.end(), 'x', ',');
    std::istringstream in(s);
    std::array<T, 3> v{};
    char comma = 0;
    if (!(in >> v[0] >> comma >> v[1] >> comma >> v[2]) || !in.eof() || v[0] <= 0 || v[1] <= 0 || v[2] <= 0)
        throw std::runtime_error(std::string(option) + " '" + text +
                                 "' is not three positive numbers such as 256,256,128");
    return v;
}
template std::array<std::int64_t, 3> triple(const std::string&, const char*);
template std::array<double, 3> triple(const std::string&, const char*);

void endWithoutTeardown() {
#ifndef __SANITIZE_ADDRESS__
    std::fflush(nullptr);
    std::_Exit(0);
#endif
}

}  // namespace volt::tools
