#pragma once
// The subcommands of `volt`. run() parses the command line and returns the exit code:
// 0 on success, 1 for an error in the input (printed as one line "volt: ..."), 2 for a usage
// error (unknown command or flag, with a hint).

namespace volt::tools {

int run(int argc, char** argv);

}  // namespace volt::tools
