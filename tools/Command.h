#pragma once
// One subcommand of `volt`, declared once: its name, the summary `volt --help` lists, its synopsis
// (the help's footer and the README's command list print these; a test fails when the README's
// differs or a synopsis leaves out an option), and declare(), which adds its arguments and options
// to its CLI11 app and returns what runs it once they are parsed.
//
// A new subcommand: its file under tools/commands/ and one row in tools/Commands.cpp.

#include <CLI/CLI.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace volt::tools {

struct Command {
    const char* name;
    std::string summary;
    std::vector<const char*> synopsis;  ///< what follows "volt NAME", a line each
    std::function<std::function<int()>(CLI::App& app)> declare;
    /// Whole command lines the help shows under "Examples:", each with what it does after "#".
    std::vector<const char*> examples = {};
};

/// Every subcommand, in the order the help lists them.
const std::vector<Command>& commands();

// For the commands' files:

extern const CLI::Validator kPositive;     ///< a finite number > 0
extern const CLI::Validator kNonNegative;  ///< a finite number >= 0
extern const CLI::Validator kFileName;    ///< a file name that is not empty
/// A whole number from lo to hi, in Volt's words (CLI11's Range prints its own).
CLI::Validator wholeNumberIn(long long lo, long long hi);
/// "256,256,128" or "256x256x128" as three positive numbers; throws naming `option` otherwise.
template <typename T>
std::array<T, 3> triple(const std::string& text, const char* option);
/// Ends the process once its output is written, without freeing what it built (the kernel takes
/// the address space back whole: taking a render's index apart took 50 ms at 2048^3). Returns
/// only in the sanitizer build, whose leak check runs at a normal exit.
void endWithoutTeardown();

}  // namespace volt::tools
