#pragma once
// Writing an output file so that no half-written file is ever left under its name, and nothing
// that is not a regular file is ever replaced: write to a temporary beside the target, then
// rename into place (atomic on one file system).
//
//   volt::checkDestination(path);             // before long work: throws if it cannot be written
//   auto tmp = volt::temporaryBeside(path);
//   ... write tmp ...
//   volt::commitTemporary(tmp, path);         // or volt::discardTemporary(tmp) on failure
//
// The destination is a new file or an existing regular file the user may write (a read-only
// one is refused, though its folder would allow the rename); a replaced file keeps its mode and
// group. A symbolic link is followed and its target replaced (the link stays a link); a
// directory, a device (including /dev/stdout), a FIFO or a socket is refused with "path: is not
// a regular file". On SIGINT, SIGTERM or SIGHUP the temporaries being written are removed
// before the process ends.

#include <filesystem>

namespace volt {

void checkDestination(const std::filesystem::path& path);
std::filesystem::path temporaryBeside(const std::filesystem::path& path);
void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path);
void discardTemporary(const std::filesystem::path& tmp) noexcept;

}  // namespace volt
