#pragma once
// The manual page and the bash completion of `volt`, made from the command table
// (tools/Command.h) and the options each command declares, so that they list what the help does.
//
//   volt --man | man -l -
//   volt --bash-completion > /etc/bash_completion.d/volt

#include <CLI/CLI.hpp>

#include <string>

namespace volt::tools {

/// The man page (roff, section 1) of `app`, whose subcommands are the table's.
std::string manPage(const CLI::App& app);
/// A bash completion script: the commands, each command's options, file names for the rest.
std::string bashCompletion(const CLI::App& app);

}  // namespace volt::tools
