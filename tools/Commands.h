#pragma once
// The subcommands of `volt`. run() parses the command line and returns the exit code:
// 0 on success, 1 for an error in the input (printed as one line "volt: ..."), 2 for a usage
// error (unknown command or flag, with a hint).

#include <string>

namespace volt::tools {

int run(int argc, char** argv);

/// Every subcommand's synopsis, "volt NAME ..." a line (continued lines indented under the
/// first), then the help line: the footer of `volt --help` and the README's command list.
std::string synopses();

}  // namespace volt::tools
