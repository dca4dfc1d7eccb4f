#pragma once
// How much memory a job may take, and how to say so when it would take more.
//
//   if (bytes > volt::defaultMemoryLimit()) throw ...("needs " + volt::formatGiB(bytes));

#include <cstddef>
#include <string>

namespace volt {

/// 80% of the memory this process may use: the machine's physical memory, or less where a
/// limit says so (ulimit -v or -d, the cgroup's memory.max).
double defaultMemoryLimit();
/// "12.3 GiB"
std::string formatGiB(double bytes);
/// Whether `bytes` more of address space can be mapped now (ulimit -v): libraries that abort
/// where an allocation fails (blosc) are asked for work only where there is room.
bool addressSpaceRoom(std::size_t bytes);

}  // namespace volt
