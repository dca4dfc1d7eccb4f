#pragma once
// Writing an output file so that no half-written file is ever left under its name: write to a
// temporary beside it, then rename into place (atomic on one file system).
//
//   volt::checkDestination(path);             // before long work: throws if the folder is missing
//   auto tmp = volt::temporaryBeside(path);   // throws if path's folder does not exist
//   ... write tmp ...
//   volt::commitTemporary(tmp, path);         // or volt::discardTemporary(tmp) on failure

#include <filesystem>

namespace volt {

void checkDestination(const std::filesystem::path& path);
std::filesystem::path temporaryBeside(const std::filesystem::path& path);
void commitTemporary(const std::filesystem::path& tmp, const std::filesystem::path& path);
void discardTemporary(const std::filesystem::path& tmp) noexcept;

}  // namespace volt
