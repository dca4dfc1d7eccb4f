#include "util/MemoryBudget.h"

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

}  // namespace volt
