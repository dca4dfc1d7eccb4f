#include "util/MemoryBudget.h"

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace volt {

double defaultMemoryLimit() {
    double bytes = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
        rlimit limit{};
        if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
            bytes = std::min(bytes, double(limit.rlim_cur));
    }
    std::ifstream cgroup("/sys/fs/cgroup/memory.max");
    double cap = 0.0;
    if (cgroup >> cap && cap > 0.0) bytes = std::min(bytes, cap);  // "max" reads as no number
    return 0.8 * bytes;
}

std::string formatGiB(double bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / double(1u << 30));
    return buf;
}

bool addressSpaceRoom(std::size_t bytes) {
    // Reserved, never touched: under RLIMIT_AS the mapping fails exactly where an allocation would.
    void* p = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) return false;
    ::munmap(p, bytes);
    return true;
}

}  // namespace volt
