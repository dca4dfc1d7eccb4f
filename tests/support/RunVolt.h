#pragma once
// Running the volt binary from a test: a real process, stdout and stderr together; and the check
// that a bad input is refused as Volt promises.
//
//   const volt::test::Result r = volt::test::volt("info " + path.string());
//   EXPECT_EQ(r.code, 1);

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace volt::test {

struct Result {
    int code;
    std::string output;  ///< stdout and stderr together
};

inline Result shell(const std::string& cmd) {
    FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result volt(const std::string& args) { return shell(std::string(VOLT_BINARY) + " " + args); }

inline std::size_t lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

/// `args` fails with exactly "volt: <message>" on one line, exit code 1, and writes no `output`.
inline void expectRefused(const std::string& args, const std::string& message, const std::filesystem::path& output) {
    const Result r = volt(args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.output;
    EXPECT_EQ(r.output, "volt: " + message + "\n") << args;
    EXPECT_FALSE(std::filesystem::exists(output)) << args;
}

}  // namespace volt::test
