#include "volume/MemoryBudget.h"

#include <unistd.h>

#include <cstdio>

namespace volt {

double defaultMemoryLimit() { return 0.8 * double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)); }

std::string formatGiB(double bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f GiB", bytes / double(1u << 30));
    return buf;
}

}  // namespace volt
